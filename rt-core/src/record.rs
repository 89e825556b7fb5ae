//! Frames to CSV in the trajectory format of DESIGN.md §4 (`t_s,q1..q7`, then more columns), with
//! full f64 precision so a recording replays bit-for-bit.

use crate::frames::{JointFrame, JOINTS};
use std::io::Write;
use std::path::Path;

/// The header line.
pub fn header() -> String {
    let mut cols = vec!["t_s".to_string()];
    for prefix in ["q", "dq", "tau", "qc"] {
        cols.extend((1..=JOINTS).map(|j| format!("{prefix}{j}")));
    }
    cols.extend(["seq", "status", "reflex", "stamp_ns"].map(String::from));
    cols.join(",")
}

/// Writes `frames` to `out` (time relative to the first frame).
pub fn write_frames<W: Write>(out: &mut W, frames: &[JointFrame]) -> std::io::Result<()> {
    writeln!(out, "{}", header())?;
    let t0 = frames.first().map_or(0, |f| f.stamp_ns);
    for f in frames {
        write_row(out, t0, f)?;
    }
    out.flush()
}

/// Writes one frame's row, its time relative to `t0_ns` (the first frame's stamp).
pub fn write_row<W: Write>(out: &mut W, t0_ns: u64, f: &JointFrame) -> std::io::Result<()> {
    write!(out, "{}", f.stamp_ns.saturating_sub(t0_ns) as f64 / 1e9)?;
    for v in f.q_rad.iter().chain(&f.dq_rad_s).chain(&f.tau_measured_nm).chain(&f.q_cmd_rad) {
        write!(out, ",{v}")?;
    }
    writeln!(out, ",{},{},{},{}", f.seq, f.status, f.reflex, f.stamp_ns)
}

/// Writes `frames` to a file, replacing it; the data goes to `path.partial` first and is renamed
/// into place, so an interrupted write never leaves a truncated recording under the real name.
/// (The virtual clock's way; on the real-time clock [`crate::frame_log`] writes as frames come.)
pub fn write_frames_file(path: &Path, frames: &[JointFrame]) -> std::io::Result<()> {
    let partial = crate::frame_log::partial_path(path);
    {
        let mut w = std::io::BufWriter::new(std::fs::File::create(&partial)?);
        write_frames(&mut w, frames)?;
    }
    std::fs::rename(&partial, path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_is_the_trajectory_format() {
        let h = header();
        assert!(h.starts_with("t_s,q1,q2,q3,q4,q5,q6,q7,dq1"), "{h}");
        assert!(h.contains("qc7,seq,status,reflex,stamp_ns"));
    }

    #[test]
    fn values_keep_full_precision() {
        let mut f = JointFrame::ZERO;
        f.q_rad[0] = 0.1 + 0.2;
        let mut out = Vec::new();
        write_frames(&mut out, &[f]).expect("write to memory");
        let text = String::from_utf8(out).expect("utf8");
        assert!(text.contains("0.30000000000000004"), "{text}");
    }
}
