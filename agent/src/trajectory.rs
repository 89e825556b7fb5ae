//! Trajectories to evaluate on, as joint angles on the 1 ms grid: the star session (the simulated
//! Panda following the star-drawing operator), any joint CSV of DESIGN.md §4, or an end-effector
//! path run through the simulated arm's Cartesian generator.

use codesign::JOINTS;
use motion::targets::{Target, TargetStream};
use rt_core::backend::RobotBackend;
use rt_core::ports::{MemorySink, StreamTargets};
use rt_core::sim::{SimBackend, SimBackendConfig};
use rt_core::stats::TickShared;
use rt_core::tick::{ControlTick, TickConfig};
use sim_backend::world::SimConfig;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// A named trajectory.
#[derive(Debug, Clone)]
pub struct Trajectory {
    /// For tables.
    pub name: String,
    /// Joint angles per 1 ms slot, rad.
    pub q: Arc<[[f64; JOINTS]]>,
    /// What loading did (resampling, filled joints), if anything.
    pub note: Option<String>,
}

impl Trajectory {
    /// The paper's setting: one joint tracked. Every joint of the result carries joint `j`'s
    /// readings (0-based), so every average over joints — the error, the bound, the Baseline —
    /// is that joint's, and the twin and the predictors run unchanged.
    pub fn joint_only(&self, j: usize) -> Trajectory {
        let j = j.min(JOINTS - 1);
        Trajectory {
            name: format!("{} (joint {} only)", self.name, j + 1),
            q: self.q.iter().map(|q| [q[j]; JOINTS]).collect(),
            note: self.note.clone(),
        }
    }
}

/// Why a trajectory could not be made.
#[derive(Debug, thiserror::Error)]
pub enum TrajectoryLoadError {
    /// Reading the file.
    #[error("{0}")]
    File(String),
    /// The simulated arm stopped.
    #[error("the simulated arm stopped while following the source: {0}")]
    Arm(String),
}

/// Runs `stream` through the simulated arm on the virtual clock; returns the measured angles.
pub fn through_the_arm(
    stream: &TargetStream,
    seed: u64,
    duration_ms: u64,
) -> Result<Vec<[f64; JOINTS]>, TrajectoryLoadError> {
    let cfg = TickConfig { duration_ns: duration_ms * 1_000_000, ..TickConfig::default() };
    let mut tick = ControlTick::new(
        cfg,
        MemorySink::with_capacity(duration_ms as usize + 1),
        StreamTargets::new(stream.cursor()),
        TickShared::new(),
        Arc::new(AtomicBool::new(false)),
    );
    let mut backend = SimBackend::new(SimBackendConfig {
        world: SimConfig { seed, start_q_rad: stream.start_q_rad, ..SimConfig::default() },
        ..SimBackendConfig::default()
    });
    backend.run(&mut tick).map_err(|e| TrajectoryLoadError::Arm(e.to_string()))?;
    Ok(tick.into_sink().into_frames().iter().map(|f| f.q_rad).collect())
}

/// The paper's scenario: the arm following a person drawing a star for `duration_s`.
pub fn star(seed: u64, duration_s: f64) -> Result<Trajectory, TrajectoryLoadError> {
    star_with(seed, &motion::operator::StarConfig { duration_s, ..Default::default() })
}

/// The star session `seed` with its strokes and pauses `speed` times as fast, and its motion
/// family as the evaluation names it (`star at 2x speed`); the session's own name is
/// [`at_speed`] of its trajectory's (after any other change of the trajectory, so its name
/// stays what the evaluation's files carry).
pub fn star_at_speed(seed: u64, duration_s: f64, speed: f64) -> Result<(Trajectory, String), TrajectoryLoadError> {
    let base = motion::operator::StarConfig::default();
    let star = motion::operator::StarConfig {
        duration_s,
        stroke_s: base.stroke_s / speed,
        pause_s: (base.pause_s.0 / speed, base.pause_s.1 / speed),
        ..base
    };
    let t = star_with(seed, &star)?;
    Ok((t, at_speed("star", speed)))
}

/// `name` at `speed` times the star's pace, as the evaluation names it (unchanged at 1).
pub fn at_speed(name: &str, speed: f64) -> String {
    if speed == 1.0 {
        name.to_string()
    } else {
        format!("{name} at {speed}x speed")
    }
}

/// A star session by an operator with other habits (size, speed, tremor).
pub fn star_with(seed: u64, cfg: &motion::operator::StarConfig) -> Result<Trajectory, TrajectoryLoadError> {
    let duration_s = cfg.duration_s;
    let stream = motion::operator::star_session(seed, cfg).map_err(|e| TrajectoryLoadError::File(e.to_string()))?;
    let q = through_the_arm(&stream, seed, (duration_s * 1000.0) as u64)?;
    Ok(Trajectory { name: format!("star (seed {seed}, {duration_s} s)"), q: q.into(), note: None })
}

/// A joint CSV (`t_s,q1..q7`), resampled to 1 ms; the recorded angles themselves, not re-run.
pub fn joint_csv(path: &Path, group: Option<i64>) -> Result<Trajectory, TrajectoryLoadError> {
    let r = motion::replay::load_joint_replay(
        path,
        &motion::replay::JointReplayOptions { group, prefer_commanded: false, ..Default::default() },
    )
    .map_err(|e| TrajectoryLoadError::File(e.to_string()))?;
    let q: Vec<[f64; JOINTS]> =
        r.stream.targets.iter().filter_map(|t| if let Target::Joint(q) = t.target { Some(q) } else { None }).collect();
    let mut note = r.report.to_string();
    if !r.filled_joints.is_empty() {
        note.push_str(&format!("; joints {:?} absent, held constant", r.filled_joints));
    }
    Ok(Trajectory { name: path.display().to_string(), q: q.into(), note: Some(note) })
}

/// An end-effector path (`t_s`/`t_nominal_s`, `x,y,z`) through the simulated arm.
pub fn ee_path_csv(
    path: &Path,
    group: Option<i64>,
    time_scale: f64,
    seed: u64,
) -> Result<Trajectory, TrajectoryLoadError> {
    let r = motion::replay::load_ee_path_replay(path, &motion::replay::EePathOptions { group, time_scale })
        .map_err(|e| TrajectoryLoadError::File(e.to_string()))?;
    let q = through_the_arm(&r.stream, seed, r.stream.targets.len() as u64)?;
    Ok(Trajectory {
        name: format!("{} (time scale {time_scale})", path.display()),
        q: q.into(),
        note: Some(r.report.to_string()),
    })
}

/// Loads `PATH` or `PATH@SCALE` (a recording with its time stretched by SCALE, as
/// `--held-out-trajectory` takes it) through [`from_csv`].
pub fn from_spec(spec: &str, seed: u64) -> Result<Trajectory, TrajectoryLoadError> {
    let (path, scale) = match spec.rsplit_once('@') {
        Some((p, s)) => (
            p,
            s.parse::<f64>().ok().filter(|s| *s > 0.0 && s.is_finite()).ok_or_else(|| {
                TrajectoryLoadError::File(format!("{spec}: the time scale after @ must be a positive number"))
            })?,
        ),
        None => (spec, 1.0),
    };
    from_csv(Path::new(path), None, scale, seed)
}

/// Loads a CSV by its columns: `x,y,z` means an end-effector path, otherwise joints.
pub fn from_csv(
    path: &Path,
    group: Option<i64>,
    time_scale: f64,
    seed: u64,
) -> Result<Trajectory, TrajectoryLoadError> {
    // the header line only: a session's recording can be a million rows
    let mut first = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(
            std::fs::File::open(path)
                .map_err(|e| TrajectoryLoadError::File(format!("cannot read {}: {e}", path.display())))?,
        ),
        &mut first,
    )
    .map_err(|e| TrajectoryLoadError::File(format!("cannot read {}: {e}", path.display())))?;
    let cols: Vec<&str> = first.split(',').map(str::trim).collect();
    if ["x", "y", "z"].iter().all(|c| cols.contains(c)) && !cols.contains(&"q1") {
        ee_path_csv(path, group, time_scale, seed)
    } else {
        joint_csv(path, group)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::error::tracking_error_deg2;

    #[test]
    fn one_joint_only_makes_every_average_that_joints() {
        let t = Trajectory {
            name: "ramp".into(),
            q: (0..50).map(|i| core::array::from_fn(|j| (i * (j + 1)) as f64 * 1e-3)).collect(),
            note: None,
        };
        let shown: Vec<[f64; JOINTS]> = t.q.iter().map(|q| core::array::from_fn(|j| q[j] + 0.01)).collect();
        let one = t.joint_only(0);
        assert_eq!(one.name, "ramp (joint 1 only)");
        let shown_one: Vec<[f64; JOINTS]> = one.q.iter().map(|q| [q[0] + 0.01; JOINTS]).collect();
        let all = tracking_error_deg2(&t.q, &shown);
        let first = tracking_error_deg2(&one.q, &shown_one);
        assert!((first.overall_deg2 - all.per_joint_deg2[0]).abs() < 1e-12, "{first:?} {all:?}");
        assert!(one.q.iter().zip(t.q.iter()).all(|(a, b)| a.iter().all(|v| *v == b[0])));
    }
}
