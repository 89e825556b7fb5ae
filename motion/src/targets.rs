//! Motion sources produce a [`TargetStream`]: timed targets for the arm, and the pose the arm
//! must be in when the session starts. Streams are computed up front (IK, resampling), so using
//! them in the 1 kHz loop is an index lookup.

use franka_facts::kinematics::Pose;
use franka_facts::limits::JOINTS;

/// Where the operator (or a recording) wants the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// Joint angles, rad.
    Joint([f64; JOINTS]),
    /// End-effector pose, for the Cartesian-pose motion generator.
    Cartesian(Pose),
}

/// A target and when it becomes the newest one, ns since the session start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedTarget {
    /// Time it is issued, ns since start.
    pub t_ns: u64,
    /// The target.
    pub target: Target,
}

/// A whole session's targets, in time order.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetStream {
    /// Targets, strictly increasing in time.
    pub targets: Vec<TimedTarget>,
    /// The joint angles the arm starts at (moved there before the session), rad.
    pub start_q_rad: [f64; JOINTS],
    /// What the stream is, for reports.
    pub description: String,
}

impl TargetStream {
    /// Time of the last target, ns.
    pub fn duration_ns(&self) -> u64 {
        self.targets.last().map_or(0, |t| t.t_ns)
    }

    /// A cursor that yields each target once, when its time has come.
    pub fn cursor(&self) -> TargetCursor<'_> {
        TargetCursor { stream: self, next: 0 }
    }
}

/// Walks a [`TargetStream`] in time. Allocation-free.
#[derive(Debug, Clone)]
pub struct TargetCursor<'a> {
    stream: &'a TargetStream,
    next: usize,
}

impl TargetCursor<'_> {
    /// The newest target issued at or before `now_ns` that was not returned before, skipping
    /// older ones that were never seen.
    pub fn poll(&mut self, now_ns: u64) -> Option<TimedTarget> {
        let ts = &self.stream.targets;
        let mut newest = None;
        while let Some(t) = ts.get(self.next) {
            if t.t_ns > now_ns {
                break;
            }
            newest = Some(*t);
            self.next += 1;
        }
        newest
    }

    /// Whether every target has been issued.
    pub fn finished(&self) -> bool {
        self.next >= self.stream.targets.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cursor_yields_the_newest_due_target_once() {
        let s = TargetStream {
            targets: (0..5).map(|k| TimedTarget { t_ns: k * 10, target: Target::Joint([k as f64; JOINTS]) }).collect(),
            start_q_rad: [0.0; JOINTS],
            description: String::new(),
        };
        let mut c = s.cursor();
        assert_eq!(c.poll(0).map(|t| t.t_ns), Some(0));
        assert_eq!(c.poll(5), None);
        assert_eq!(c.poll(35).map(|t| t.t_ns), Some(30), "20 is skipped: 30 is newer");
        assert!(!c.finished());
        assert_eq!(c.poll(1000).map(|t| t.t_ns), Some(40));
        assert!(c.finished());
    }
}
