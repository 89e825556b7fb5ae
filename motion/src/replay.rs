//! Replay sources: a recorded joint trajectory, and a recorded end-effector path through the
//! Cartesian-pose motion generator. Both accept the CSV of DESIGN.md §4 (`t_s,q1..q7`, more
//! columns allowed, irregular timestamps) and put it on the 1 ms grid (see [`crate::series`]).
//!
//! A twinsync recording also holds the commanded angles `qc1..qc7`; replaying those (rather than
//! the measured `q`) re-runs the session exactly: with the same seed the frames come out
//! bit-for-bit the same.

use crate::series::{read_csv, read_csv_from, resample, CsvSelection, CsvSeries, ResampleReport, TrajectoryError};
use crate::targets::{Target, TargetStream, TimedTarget};
use franka_facts::kinematics::{forward, inverse, IkError, IkOptions, Pose};
use franka_facts::limits::{JOINTS, Q_HOME_RAD};
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use std::path::Path;

const PERIOD_NS: u64 = 1_000_000;
const GAP_NS: u64 = 10_000_000;
const Q_COLUMNS: [&str; JOINTS] = ["q1", "q2", "q3", "q4", "q5", "q6", "q7"];
const QC_COLUMNS: [&str; JOINTS] = ["qc1", "qc2", "qc3", "qc4", "qc5", "qc6", "qc7"];

/// Which columns a joint replay used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReplayedColumns {
    /// The measured angles `q1..q7`.
    Measured,
    /// The commanded angles `qc1..qc7` of a twinsync recording.
    Commanded,
}

/// Options of [`load_joint_replay`].
#[derive(Debug, Clone)]
pub struct JointReplayOptions {
    /// Recording to keep in a file of several (`run` or `rec` column); `None`: the first.
    pub group: Option<i64>,
    /// Replay `qc1..qc7` when the file has them all.
    pub prefer_commanded: bool,
    /// Angles for joints the file does not have (a six-joint arm's data), rad.
    pub fill_rad: [f64; JOINTS],
}

impl Default for JointReplayOptions {
    fn default() -> Self {
        Self { group: None, prefer_commanded: true, fill_rad: Q_HOME_RAD }
    }
}

/// A joint trajectory on the 1 ms grid, and what loading it did.
#[derive(Debug, Clone)]
pub struct JointReplay {
    /// Targets and start pose.
    pub stream: TargetStream,
    /// Resampling report.
    pub report: ResampleReport,
    /// Columns replayed.
    pub columns: ReplayedColumns,
    /// Joints (1-based) missing from the file, held at the fill value.
    pub filled_joints: Vec<usize>,
}

/// Loads a joint trajectory CSV as a 1 kHz target stream.
pub fn load_joint_replay(path: &Path, opts: &JointReplayOptions) -> Result<JointReplay, TrajectoryError> {
    let file = std::fs::File::open(path).map_err(|source| TrajectoryError::Io { path: path.to_path_buf(), source })?;
    joint_replay_from_reader(std::io::BufReader::new(file), path, opts)
}

/// [`load_joint_replay`] of CSV bytes from `input`; `path` only names them.
pub fn joint_replay_from_reader(
    input: impl std::io::Read,
    path: &Path,
    opts: &JointReplayOptions,
) -> Result<JointReplay, TrajectoryError> {
    let mut columns: Vec<&str> = Q_COLUMNS.to_vec();
    columns.extend_from_slice(&QC_COLUMNS);
    let sel = CsvSelection {
        time_columns: &["t_s"],
        time_scale: 1.0,
        columns: &columns,
        group_columns: &["run", "rec"],
        group: opts.group,
    };
    let series = read_csv_from(input, path, &sel)?;
    if !series.present[0] {
        return Err(TrajectoryError::MissingColumn {
            path: path.to_path_buf(),
            column: "q1".into(),
            available: "a joint trajectory needs t_s and q1 (up to q7)".into(),
        });
    }
    Ok(joint_replay_from_series(&series, opts, &path.display().to_string()))
}

/// A joint trajectory read from elsewhere (a recording) as a 1 kHz target stream: `series` holds
/// `q1..q7` and, optionally, `qc1..qc7` (14 columns, `present` saying which), timestamps from 0;
/// `what` names it in the stream's description.
pub fn joint_replay_from_series(series: &CsvSeries, opts: &JointReplayOptions, what: &str) -> JointReplay {
    let commanded =
        opts.prefer_commanded && series.present.len() >= 2 * JOINTS && series.present[JOINTS..].iter().all(|p| *p);
    let offset = if commanded { JOINTS } else { 0 };
    let filled_joints: Vec<usize> =
        (0..JOINTS).filter(|j| !series.present.get(offset + j).copied().unwrap_or(false)).map(|j| j + 1).collect();
    let (rows, report) = resample(series, PERIOD_NS, GAP_NS);
    let to_q = |row: &[f64]| {
        let mut q = opts.fill_rad;
        for j in 0..JOINTS {
            if series.present.get(offset + j).copied().unwrap_or(false) {
                q[j] = row[offset + j];
            }
        }
        q
    };
    let targets: Vec<TimedTarget> = rows
        .iter()
        .enumerate()
        .map(|(k, r)| TimedTarget { t_ns: k as u64 * PERIOD_NS, target: Target::Joint(to_q(r)) })
        .collect();
    // The arm starts where it was measured to be (the q columns), whichever columns it replays.
    let mut start_q_rad = opts.fill_rad;
    for j in 0..JOINTS {
        if series.present.get(j).copied().unwrap_or(false) {
            start_q_rad[j] = rows[0][j];
        }
    }
    let group = series.group.map(|g| format!(", recording {g}")).unwrap_or_default();
    let which = if commanded { "commanded qc1..qc7" } else { "measured q" };
    JointReplay {
        stream: TargetStream { targets, start_q_rad, description: format!("joint replay of {what}{group} ({which})") },
        report,
        columns: if commanded { ReplayedColumns::Commanded } else { ReplayedColumns::Measured },
        filled_joints,
    }
}

/// Options of [`load_ee_path_replay`].
#[derive(Debug, Clone)]
pub struct EePathOptions {
    /// Recording to keep (`rec` or `run` column); `None`: the first.
    pub group: Option<i64>,
    /// Seconds per nominal second of the file (the UNIMORE data: nominal 1 kHz, likely ~1.43 ms).
    pub time_scale: f64,
}

impl Default for EePathOptions {
    fn default() -> Self {
        Self { group: None, time_scale: 1.0 }
    }
}

/// An end-effector path on the 1 ms grid as Cartesian targets.
#[derive(Debug, Clone)]
pub struct EePathReplay {
    /// Targets and start pose.
    pub stream: TargetStream,
    /// Resampling report.
    pub report: ResampleReport,
}

/// Why an end-effector path cannot be replayed.
#[derive(Debug, thiserror::Error)]
pub enum EePathError {
    /// The file.
    #[error(transparent)]
    File(#[from] TrajectoryError),
    /// The start of the path is out of the arm's reach.
    #[error("the path's first point ({x:.3}, {y:.3}, {z:.3}) m is out of reach: {source}")]
    Unreachable {
        /// Point, m.
        x: f64,
        /// Point, m.
        y: f64,
        /// Point, m.
        z: f64,
        /// IK failure.
        source: IkError,
    },
}

/// The tool-down orientation of the home pose, turned about the base's z axis by `yaw`.
pub fn tool_down(yaw_rad: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw_rad) * forward(&Q_HOME_RAD).rotation
}

/// Joint angles that put the tool at `p` pointing down, starting IK from the home pose turned
/// towards `p`.
pub fn reach(p: &Vector3<f64>) -> Result<([f64; JOINTS], Pose), IkError> {
    let yaw = p.y.atan2(p.x);
    let mut seed = Q_HOME_RAD;
    seed[0] = yaw.clamp(-2.8, 2.8);
    let pose = Pose::from_parts(Translation3::from(*p), tool_down(seed[0]));
    let q = inverse(&pose, &seed, &IkOptions { max_iterations: 500, ..IkOptions::default() })?;
    Ok((q, pose))
}

/// Loads an end-effector path (`x,y,z` in m, base frame) as 1 kHz Cartesian targets, tool down.
pub fn load_ee_path_replay(path: &Path, opts: &EePathOptions) -> Result<EePathReplay, EePathError> {
    let sel = CsvSelection {
        time_columns: &["t_s", "t_nominal_s"],
        time_scale: opts.time_scale,
        columns: &["x", "y", "z"],
        group_columns: &["rec", "run"],
        group: opts.group,
    };
    let series = read_csv(path, &sel)?;
    if let Some(missing) = ["x", "y", "z"].iter().zip(series.present.iter()).find(|(_, p)| !**p) {
        return Err(TrajectoryError::MissingColumn {
            path: path.to_path_buf(),
            column: missing.0.to_string(),
            available: "an end-effector path needs t_s, x, y, z".into(),
        }
        .into());
    }
    let (rows, report) = resample(&series, PERIOD_NS, GAP_NS);
    let p0 = Vector3::new(rows[0][0], rows[0][1], rows[0][2]);
    let (start_q_rad, start_pose) =
        reach(&p0).map_err(|source| EePathError::Unreachable { x: p0.x, y: p0.y, z: p0.z, source })?;
    let targets = rows
        .iter()
        .enumerate()
        .map(|(k, r)| TimedTarget {
            t_ns: k as u64 * PERIOD_NS,
            target: Target::Cartesian(Pose::from_parts(Translation3::new(r[0], r[1], r[2]), start_pose.rotation)),
        })
        .collect();
    let group = series.group.map(|g| format!(", recording {g}")).unwrap_or_default();
    Ok(EePathReplay {
        stream: TargetStream {
            targets,
            start_q_rad,
            description: format!(
                "end-effector path replay of {}{group} (time scale {})",
                path.display(),
                opts.time_scale
            ),
        },
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// A file holding `text`, removed when the returned path is dropped.
    fn write(name: &str, text: &str) -> tempfile::TempPath {
        let mut f = tempfile::Builder::new().prefix(name).suffix(".csv").tempfile().expect("temp file");
        f.write_all(text.as_bytes()).expect("write");
        f.into_temp_path()
    }

    /// Fuzz find (`trajectory_csv`, 2026-12-18): a row 6.7e28 s after the first saturated to
    /// u64::MAX ns and the 1 kHz resampling asked for 4.4e14 bytes (an abort, not a panic); the
    /// input is `fuzz/seeds/trajectory_csv/regression-time-of-7e28-s`.
    #[test]
    fn regression_a_time_far_past_the_first_row_is_refused_not_resampled() {
        let find = std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fuzz/seeds/trajectory_csv/regression-time-of-7e28-s"
        ))
        .expect("the fuzz find");
        let e = joint_replay_from_reader(&find[..], Path::new("find.csv"), &JointReplayOptions::default())
            .expect_err("refused");
        assert!(matches!(e, TrajectoryError::TooLong { line: 3, .. }), "{e}");
        assert!(e.to_string().contains("may span at most 1 h"), "{e}");
        // just inside the limit is read (not resampled here: an hour of slots is half a GB)
        let ok = format!("t_s,q1\n0,0\n{},1\n", crate::series::MAX_SPAN_S);
        let sel = crate::series::CsvSelection {
            time_columns: &["t_s"],
            time_scale: 1.0,
            columns: &["q1"],
            group_columns: &[],
            group: None,
        };
        let series = crate::series::read_csv_from(ok.as_bytes(), Path::new("ok.csv"), &sel).expect("inside the limit");
        assert_eq!(series.t_ns.last().copied(), Some(3_600_000_000_000));
        let over = format!("t_s,q1\n0,0\n{},1\n", crate::series::MAX_SPAN_S + 1.0);
        assert!(crate::series::read_csv_from(over.as_bytes(), Path::new("over.csv"), &sel).is_err());
    }

    #[test]
    fn six_joint_data_fills_the_seventh_joint_and_says_so() {
        let p = write("six.csv", "run,t_s,q1,q2,q3,q4,q5,q6\n1,0,0.1,0.2,0.3,-1,0.5,1\n1,0.004,0.1,0.2,0.3,-1,0.5,1\n");
        let r = load_joint_replay(&p, &JointReplayOptions::default()).expect("loads");
        assert_eq!(r.filled_joints, vec![7]);
        assert_eq!(r.stream.targets.len(), 5, "4 ms at 1 ms is 5 grid points");
        assert_eq!(r.columns, ReplayedColumns::Measured);
        assert_eq!(r.stream.start_q_rad[6], Q_HOME_RAD[6]);
    }

    #[test]
    fn commanded_columns_are_preferred_when_all_present() {
        let p = write("rec.csv", "t_s,q1,q2,q3,q4,q5,q6,q7,qc1,qc2,qc3,qc4,qc5,qc6,qc7\n0,1,1,1,-1,1,1,1,2,2,2,-2,2,2,2\n0.001,1,1,1,-1,1,1,1,2,2,2,-2,2,2,2\n");
        let r = load_joint_replay(&p, &JointReplayOptions::default()).expect("loads");
        assert_eq!(r.columns, ReplayedColumns::Commanded);
        assert_eq!(r.stream.targets[0].target, Target::Joint([2.0, 2.0, 2.0, -2.0, 2.0, 2.0, 2.0]));
        assert_eq!(r.stream.start_q_rad[0], 1.0, "the arm starts at the measured pose");
        let r = load_joint_replay(&p, &JointReplayOptions { prefer_commanded: false, ..Default::default() })
            .expect("loads");
        assert_eq!(r.stream.targets[0].target, Target::Joint([1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0]));
    }

    #[test]
    fn a_file_without_joints_is_refused() {
        let p = write("nojoints.csv", "t_s,x\n0,1\n0.001,2\n");
        let e = load_joint_replay(&p, &JointReplayOptions::default()).expect_err("no q1");
        assert!(e.to_string().contains("q1"), "{e}");
    }

    #[test]
    fn an_ee_path_starts_at_an_ik_solution_of_its_first_point() {
        let p = write("path.csv", "rec,t_nominal_s,x,y,z\n0,0,-0.52,-0.25,0.26\n0,0.001,-0.52,-0.25,0.26\n");
        let r = load_ee_path_replay(&p, &EePathOptions::default()).expect("reachable");
        let at = forward(&r.stream.start_q_rad).translation.vector;
        assert!((at - Vector3::new(-0.52, -0.25, 0.26)).norm() < 1e-5, "{at:?}");
        let far = write("far.csv", "t_s,x,y,z\n0,2,0,0.3\n0.001,2,0,0.3\n");
        assert!(matches!(load_ee_path_replay(&far, &EePathOptions::default()), Err(EePathError::Unreachable { .. })));
    }
}
