//! A twinsync recording (MCAP, as `twinsync record` writes it) as the arm's source, so any
//! session can be run again offline (`rt-core --source mcap FILE`): its `/arm/commanded_joints`
//! (what the arm was commanded, slot by slot) are replayed as joint targets on the 1 kHz grid,
//! as the CSV replay plays a recording's `qc` columns; a recording without them replays its
//! measured `/arm/joint_states`. A recording whose recorder was killed replays up to its last
//! whole chunk.

use franka_facts::limits::JOINTS;
use motion::replay::{joint_replay_from_series, JointReplay, JointReplayOptions};
use motion::series::{CsvSeries, ResampleReport};
use std::path::Path;

/// The measured joints.
pub const JOINTS_TOPIC: &str = "/arm/joint_states";
/// The commanded joints.
pub const COMMANDED_TOPIC: &str = "/arm/commanded_joints";

/// What reading a recording found.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RecordingReport {
    /// Joint states read.
    pub states: usize,
    /// Whether the commanded joints were replayed (else the measured ones).
    pub commanded: bool,
    /// Joint states dropped: not JSON of the schema, a joint missing, a value not finite.
    pub malformed: usize,
    /// Joint states dropped for a timestamp not after the one before.
    pub out_of_order: usize,
    /// Whether reading stopped at a cut record (a killed recorder's last chunk).
    pub cut: bool,
}

/// `foxglove.JointStates` as the recorder writes it, read straight into the fields used (a
/// joint's velocity and effort are skipped): a generic JSON tree first made replay (and its
/// fuzz target) spend half its time building maps it threw away.
#[derive(serde::Deserialize)]
struct JointStatesMsg<'a> {
    timestamp: Stamp,
    #[serde(borrow)]
    joints: Vec<JointMsg<'a>>,
}

#[derive(serde::Deserialize)]
struct Stamp {
    sec: u64,
    nsec: u64,
}

#[derive(serde::Deserialize)]
struct JointMsg<'a> {
    #[serde(borrow)]
    name: std::borrow::Cow<'a, str>,
    position: f64,
}

fn joints_of(data: &[u8]) -> Option<(u64, [f64; JOINTS])> {
    let v: JointStatesMsg = serde_json::from_slice(data).ok()?;
    let ns = v.timestamp.sec.checked_mul(1_000_000_000)?.checked_add(v.timestamp.nsec)?;
    let mut q = [f64::NAN; JOINTS];
    for j in &v.joints {
        let i: usize = j.name.strip_prefix("panda_joint")?.parse().ok()?;
        if (1..=JOINTS).contains(&i) {
            q[i - 1] = j.position;
        }
    }
    q.iter().all(|v| v.is_finite()).then_some((ns, q))
}

/// Why a recording cannot be replayed or indexed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordingError {
    /// The file cannot be read, or the MCAP reader refused it.
    #[error("cannot read the recording {path}: {message}")]
    Unreadable {
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
    /// It does not start with MCAP's magic.
    #[error("{path} is not an MCAP recording (no MCAP magic at its start)")]
    NotMcap {
        /// The file.
        path: String,
    },
    /// A record or chunk states a length it cannot have.
    #[error("{path} is corrupt: {why}")]
    Corrupt {
        /// The file.
        path: String,
        /// What is wrong, and where.
        why: Corruption,
    },
    /// Fewer than two joint states: nothing to replay.
    #[error(
        "the recording {path} holds {states} joint states on {JOINTS_TOPIC} ({malformed} malformed): nothing to replay"
    )]
    TooFewStates {
        /// The file.
        path: String,
        /// Joint states read.
        states: usize,
        /// Joint-state messages that could not be decoded.
        malformed: usize,
    },
    /// Its joint states span longer than a replay held in memory may.
    #[error(
        "the recording {path} spans {span_s:.3e} s from its first joint state to its last; a replay is held in \
         memory at 1 kHz and may span at most {max_h} h"
    )]
    TooLong {
        /// The file.
        path: String,
        /// Its span, s.
        span_s: f64,
        /// The most a replay may span, h.
        max_h: f64,
    },
}

/// What is corrupt in a recording.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Corruption {
    /// A record or chunk states more than [`MAX_RECORD_BYTES`] (the reader's words).
    #[error("{0} (at most {MAX_RECORD_BYTES} bytes)")]
    TooLarge(String),
    /// An uncompressed chunk's records run past the chunk.
    #[error("a chunk's records run past the chunk")]
    ChunkOverrun,
    /// A record's header inside a chunk runs past it.
    #[error("a record header runs past its chunk")]
    RecordHeaderOverrun,
    /// A record inside a chunk runs past it.
    #[error("a record of {0} bytes runs past its chunk")]
    RecordOverrun(u64),
    /// An attachment too short for its checksum.
    #[error("an attachment of {bytes} bytes ends inside its checksum (its header alone is {header} bytes)")]
    AttachmentCut {
        /// Its body's length.
        bytes: usize,
        /// Its header's.
        header: usize,
    },
}

/// Reads the arm's joint states of the recording at `path` as a replay.
pub fn load_recording(path: &Path) -> Result<(JointReplay, RecordingReport), RecordingError> {
    let data = std::fs::read(path)
        .map_err(|e| RecordingError::Unreadable { path: path.display().to_string(), message: e.to_string() })?;
    recording_from_bytes(&data, path)
}

/// The largest record, or chunk once decompressed, a recording may hold: ours are a few MB at
/// most (a chunk is half a second). A file claiming more is corrupt, and believing it would make
/// the `mcap` reader reserve what it claims up front (a fuzzed file asked for 3.4e18 bytes).
pub const MAX_RECORD_BYTES: usize = 256 << 20;

/// Reads the whole file once with every record's and chunk's stated length held to
/// [`MAX_RECORD_BYTES`] (inside chunks too), before a reader without that limit decompresses it:
/// a corrupt or hostile file is refused with an error instead of aborting the process. A file
/// cut short is not refused here (its readable part is still read).
pub fn check_chunk_sizes(data: &[u8], path: &Path) -> Result<(), RecordingError> {
    use mcap::sans_io::linear_reader::{LinearReadEvent, LinearReader, LinearReaderOptions};
    let corrupt = |why| RecordingError::Corrupt { path: path.display().to_string(), why };
    check_uncompressed_chunks(data).map_err(corrupt)?;
    let mut r = LinearReader::new_with_options(
        LinearReaderOptions::default().with_skip_end_magic(true).with_record_length_limit(MAX_RECORD_BYTES),
    );
    let mut pos = 0usize;
    while let Some(event) = r.next_event() {
        match event {
            Ok(LinearReadEvent::ReadRequest(n)) => {
                let take = n.min(data.len() - pos);
                r.insert(take).copy_from_slice(&data[pos..pos + take]);
                r.notify_read(take);
                pos += take;
            }
            Ok(LinearReadEvent::Record { opcode, data: body }) => {
                check_attachment(opcode, body).map_err(corrupt)?;
            }
            Err(e @ (mcap::McapError::RecordTooLarge { .. } | mcap::McapError::ChunkTooLarge(_))) => {
                return Err(corrupt(Corruption::TooLarge(e.to_string())));
            }
            // a cut, or damage a reader reports as it reaches it
            Err(_) => break,
        }
    }
    Ok(())
}

/// Every record inside an uncompressed chunk fits in the chunk's records. mcap 0.26's linear
/// reader subtracts a record's length from the chunk's remainder unchecked
/// (sans_io/linear_reader.rs:745): a record that runs past its chunk panics with overflow checks
/// on (a fuzz find). Walks the top-level records by their length prefixes, a cut one included as
/// far as its bytes go (the reader streams a chunk before it has all of it).
fn check_uncompressed_chunks(data: &[u8]) -> Result<(), Corruption> {
    const CHUNK: u8 = 0x06;
    let mut pos = mcap::MAGIC.len();
    while let (Some(&op), Some(len)) = (data.get(pos), u64_at(data, pos + 1)) {
        let start = pos + 9;
        let full_end = usize::try_from(len).ok().and_then(|l| start.checked_add(l));
        let end = full_end.map_or(data.len(), |e| e.min(data.len()));
        let Some(body) = data.get(start..end) else { return Ok(()) };
        let cut = full_end != Some(end);
        if op == CHUNK {
            match uncompressed_records(body) {
                Some(Some(records)) => check_records(records)?,
                Some(None) if !cut => return Err(Corruption::ChunkOverrun),
                _ => {}
            }
        }
        if cut {
            return Ok(()); // the reader reports the cut
        }
        pos = end;
    }
    Ok(())
}

/// An attachment record holds its header and its checksum. mcap 0.26's record parser slices the
/// body from the header's end to 4 bytes before the body's end without checking that the header
/// ends there first (read.rs:176): an attachment whose body stops inside those 4 bytes panicked
/// (a fuzz find). Checked for every record the reader gives, top-level or inside a chunk,
/// compressed or not. A header cut shorter than its fields is left to the parser, which says so.
fn check_attachment(opcode: u8, body: &[u8]) -> Result<(), Corruption> {
    const ATTACHMENT: u8 = 0x09;
    if opcode != ATTACHMENT {
        return Ok(());
    }
    // log time and create time, then the name and the media type (u32 length and bytes each),
    // then the data's length
    let mut at = 16usize;
    for _ in 0..2 {
        let Some(n) = u32_at(body, at) else { return Ok(()) };
        let Some(next) = (at + 4).checked_add(n as usize) else { return Ok(()) };
        at = next;
    }
    let header_end = at + 8;
    if header_end > body.len() {
        return Ok(());
    }
    if header_end + 4 > body.len() {
        return Err(Corruption::AttachmentCut { bytes: body.len(), header: header_end });
    }
    Ok(())
}

fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    b.get(at..at.checked_add(8)?).and_then(|x| x.try_into().ok()).map(u64::from_le_bytes)
}

fn u32_at(b: &[u8], at: usize) -> Option<u32> {
    b.get(at..at.checked_add(4)?).and_then(|x| x.try_into().ok()).map(u32::from_le_bytes)
}

/// The records of a chunk's body when it is uncompressed: `None` for a compressed chunk (or one
/// too short to say), `Some(None)` when its records run past the body.
fn uncompressed_records(body: &[u8]) -> Option<Option<&[u8]>> {
    // start time, end time, uncompressed size (8 each), crc (4), compression (string)
    let compression_len = u32_at(body, 28)?;
    let after = 32usize.saturating_add(compression_len as usize);
    if !body.get(32..after)?.is_empty() {
        return None;
    }
    let records_len = u64_at(body, after)?;
    let from = after + 8;
    let to = usize::try_from(records_len).ok().and_then(|l| from.checked_add(l));
    Some(to.and_then(|t| body.get(from..t)))
}

/// Walks a chunk's records by their length prefixes; one that runs past the chunk is an error.
fn check_records(records: &[u8]) -> Result<(), Corruption> {
    let mut at = 0usize;
    while at < records.len() {
        let Some(rlen) = u64_at(records, at + 1) else {
            return Err(Corruption::RecordHeaderOverrun);
        };
        if rlen > (records.len() - at).saturating_sub(9) as u64 {
            return Err(Corruption::RecordOverrun(rlen));
        }
        at += 9 + rlen as usize;
    }
    Ok(())
}

/// [`load_recording`] of a recording's bytes; `path` only names them in errors.
pub fn recording_from_bytes(data: &[u8], path: &Path) -> Result<(JointReplay, RecordingReport), RecordingError> {
    let name = path.display().to_string();
    if !data.starts_with(mcap::MAGIC) {
        return Err(RecordingError::NotMcap { path: name });
    }
    check_chunk_sizes(data, path)?;
    let stream = mcap::MessageStream::new_with_options(data, mcap::read::Options::IgnoreEndMagic.into())
        .map_err(|e| RecordingError::Unreadable { path: name.clone(), message: e.to_string() })?;
    let mut report = RecordingReport::default();
    let mut t_ns: Vec<u64> = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut commanded: std::collections::HashMap<u64, [f64; JOINTS]> = std::collections::HashMap::new();
    for m in stream {
        let m = match m {
            Ok(m) => m,
            Err(_) => {
                report.cut = true;
                break;
            }
        };
        let measured = m.channel.topic == JOINTS_TOPIC;
        if !measured && m.channel.topic != COMMANDED_TOPIC {
            continue;
        }
        let Some((ns, q)) = joints_of(&m.data) else {
            report.malformed += 1;
            continue;
        };
        if !measured {
            commanded.insert(ns, q);
            continue;
        }
        if t_ns.last().is_some_and(|last| ns <= *last) {
            report.out_of_order += 1;
            continue;
        }
        report.states += 1;
        t_ns.push(ns);
        let mut row = q.to_vec();
        row.extend([f64::NAN; JOINTS]);
        rows.push(row);
    }
    // the commanded joints are replayed when every measured state has them
    report.commanded = !t_ns.is_empty() && t_ns.iter().all(|t| commanded.contains_key(t));
    if report.commanded {
        for (t, row) in t_ns.iter().zip(rows.iter_mut()) {
            row[JOINTS..].copy_from_slice(&commanded[t]);
        }
    }
    if t_ns.len() < 2 {
        return Err(RecordingError::TooFewStates { path: name, states: t_ns.len(), malformed: report.malformed });
    }
    let t0 = t_ns[0];
    let span_s = (t_ns[t_ns.len() - 1] - t0) as f64 / 1e9;
    if span_s > motion::series::MAX_SPAN_S {
        // replayed at 1 kHz in memory: two states far apart would ask for gigabytes
        return Err(RecordingError::TooLong { path: name, span_s, max_h: motion::series::MAX_SPAN_S / 3600.0 });
    }
    let series = CsvSeries {
        t_ns: t_ns.iter().map(|t| t - t0).collect(),
        rows,
        present: [[true; JOINTS], [report.commanded; JOINTS]].concat(),
        group: None,
        report: ResampleReport {
            rows_read: report.states + report.malformed + report.out_of_order,
            rows_used: report.states,
            backward_timestamps: report.out_of_order,
            ..Default::default()
        },
    };
    let opts = JointReplayOptions { prefer_commanded: true, ..Default::default() };
    Ok((joint_replay_from_series(&series, &opts, &format!("the recording {}", path.display())), report))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_joint_state_reads_by_name_whatever_the_order() {
        let msg = br#"{"timestamp":{"sec":2,"nsec":5},"joints":[
            {"name":"panda_joint7","position":0.7},{"name":"panda_joint1","position":0.1},
            {"name":"panda_joint2","position":0.2},{"name":"panda_joint3","position":0.3},
            {"name":"panda_joint4","position":-1.4},{"name":"panda_joint5","position":0.5},
            {"name":"panda_joint6","position":1.6}]}"#;
        let (ns, q) = joints_of(msg).expect("a joint state");
        assert_eq!(ns, 2_000_000_005);
        assert_eq!(q, [0.1, 0.2, 0.3, -1.4, 0.5, 1.6, 0.7]);
    }

    #[test]
    fn a_joint_state_missing_a_joint_or_not_json_is_malformed() {
        assert!(
            joints_of(br#"{"timestamp":{"sec":0,"nsec":0},"joints":[{"name":"panda_joint1","position":0}]}"#).is_none()
        );
        assert!(joints_of(b"not json").is_none());
        assert!(joints_of(br#"{"joints":[]}"#).is_none());
        // a joint not of the arm, a position that is not a number, a negative time
        let named = |name: &str, pos: &str, sec: &str| {
            let mut s = format!(r#"{{"timestamp":{{"sec":{sec},"nsec":0}},"joints":["#);
            for i in 1..=7 {
                let n = if i == 7 { name.to_string() } else { format!("panda_joint{i}") };
                let p = if i == 7 { pos } else { "0.5" };
                s += &format!(r#"{{"name":"{n}","position":{p},"velocity":1e3}}"#);
                s += if i < 7 { "," } else { "]}" };
            }
            joints_of(s.as_bytes())
        };
        assert_eq!(named("panda_joint7", "1", "3"), Some((3_000_000_000, [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1.0])));
        assert!(named("gripper", "1", "3").is_none());
        assert!(named("panda_joint7", "null", "3").is_none());
        assert!(named("panda_joint7", "1", "-3").is_none());
        // an escaped name is still a name
        assert!(named("panda_joint\\u0037", "1", "3").is_some());
    }

    /// Security review (2026-12-23): two joint states a year apart asked the 1 kHz replay for
    /// 31 billion slots; the span is refused first, with a clear error.
    #[test]
    fn regression_a_recording_spanning_more_than_a_replay_may_is_refused_before_it_is_resampled() {
        let state = |sec: u64| {
            let joints: Vec<String> =
                (1..=7).map(|i| format!(r#"{{"name":"panda_joint{i}","position":0.1}}"#)).collect();
            format!(r#"{{"timestamp":{{"sec":{sec},"nsec":0}},"joints":[{}]}}"#, joints.join(","))
        };
        let file = |secs: &[u64]| {
            let mut buf = std::io::Cursor::new(Vec::new());
            {
                let mut w = mcap::WriteOptions::new().create(&mut buf).expect("writer");
                let ch = w.add_channel(0, JOINTS_TOPIC, "json", &std::collections::BTreeMap::new()).expect("channel");
                for (k, sec) in secs.iter().enumerate() {
                    let t = sec * 1_000_000_000;
                    let h = mcap::records::MessageHeader {
                        channel_id: ch,
                        sequence: k as u32,
                        log_time: t,
                        publish_time: t,
                    };
                    w.write_to_known_channel(&h, state(*sec).as_bytes()).expect("message");
                }
                w.finish().expect("finish");
            }
            buf.into_inner()
        };
        let far = file(&[1, 1 + 365 * 86_400]);
        let e = recording_from_bytes(&far, Path::new("far.mcap")).expect_err("refused").to_string();
        assert!(e.contains("may span at most 1 h") && e.contains("far.mcap"), "{e}");
        let near = file(&[1, 2]);
        let (r, rep) = recording_from_bytes(&near, Path::new("near.mcap")).expect("a second is replayed");
        assert_eq!((rep.states, r.stream.targets.len()), (2, 1001));
    }

    #[test]
    fn a_file_that_is_not_a_recording_is_refused_by_name() {
        let p = std::env::temp_dir().join(format!("rt-core-not-mcap-{}.mcap", std::process::id()));
        std::fs::write(&p, b"t_s,q1\n0,0\n").expect("write");
        let e = load_recording(&p).expect_err("not MCAP");
        assert!(matches!(e, RecordingError::NotMcap { .. }), "{e}");
        assert!(e.to_string().contains("not an MCAP recording"), "{e}");
        let _ = std::fs::remove_file(&p);
    }
}
