//! The teleoperation envelope: where the end effector may go and how fast an operator may move
//! it, enforced in the tick on every target whatever path it came by (the operator stream, any
//! other IPC publisher, a replay, the simulated operator), before the rate limiter.
//!
//! - **Workspace**: an axis-aligned box in the base frame, a floor plane under it and a keep-out
//!   cylinder around the base's vertical axis (the arm's own column, where a target would fold
//!   the arm into itself). A Cartesian target outside is *clamped* to the nearest allowed point
//!   (the operator's hand going past a wall should slide the arm along the wall, not stop it);
//!   the straight path from the arm's command to a target that crosses the cylinder is cut where
//!   it enters. A joint target whose end effector is outside is *refused* (joint space has no
//!   nearest point to clamp to that keeps the operator's intent), and the arm holds when no
//!   admissible target follows.
//! - **Jump**: consecutive targets farther apart than `max-jump-m` (or turned by more than
//!   `max-jump-rad`) are refused: at 120 Hz a hand does not move 10 cm between two poses, a
//!   glitching tracker or a wrong frame does.
//! - **Speed**: a teleop speed cap (norm of the translation, and of the rotation) below the
//!   Panda's Cartesian limits, taken by the Cartesian rate limiter.
//!
//! Everything here is a plain function over `Copy` values: no allocation, fit for the tick.
//!
//! # Examples
//! ```
//! use rt_core::envelope::{Admit, Envelope};
//! use franka_facts::kinematics::Pose;
//! let env = Envelope::default();
//! let mut far = Pose::translation(0.5, 0.0, 0.4);
//! let here = far;
//! far.translation.vector.z = 3.0; // through the ceiling
//! match env.admit_pose(&far, Some(&here)) {
//!     Err(why) => assert_eq!(why.name(), "jump"),
//!     Ok(_) => panic!("a 2.6 m jump between two targets is refused"),
//! }
//! let Ok(Admit { pose, clamped }) = env.admit_pose(&far, None) else { panic!("clamped, not refused") };
//! assert!(clamped && (pose.translation.vector.z - env.workspace.max_m[2]).abs() < 1e-12);
//! ```

use franka_facts::kinematics::Pose;
use nalgebra::{Translation3, Vector3};

/// Where the end effector may be, base frame, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    /// Lower corner of the box, x y z.
    pub min_m: [f64; 3],
    /// Upper corner of the box.
    pub max_m: [f64; 3],
    /// Height of the floor plane (the table top, plus a margin): z never below it.
    pub floor_z_m: f64,
    /// Radius of the keep-out cylinder around the base's z axis (0: none).
    pub keepout_radius_m: f64,
    /// Height up to which the cylinder reaches.
    pub keepout_height_m: f64,
}

impl Default for Workspace {
    /// A Panda on a table: 1.7 m by 1.7 m around the base, from 5 cm above the table top to
    /// 1.2 m, and a column of 15 cm radius around the base up to 30 cm (the arm's first two
    /// links). Every committed trajectory (the star, the recordings of testdata/) stays inside.
    fn default() -> Self {
        Self {
            min_m: [-0.85, -0.85, 0.05],
            max_m: [0.85, 0.85, 1.2],
            floor_z_m: 0.05,
            keepout_radius_m: 0.15,
            keepout_height_m: 0.30,
        }
    }
}

/// Why a target was refused (it is counted, and the arm keeps its last admissible target).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refusal {
    /// Farther from the previous target than the jump limit.
    Jump,
    /// A joint target whose end effector is outside the workspace.
    OutsideWorkspace,
}

impl Refusal {
    /// Its name in summaries.
    pub fn name(self) -> &'static str {
        match self {
            Refusal::Jump => "jump",
            Refusal::OutsideWorkspace => "outside-workspace",
        }
    }
}

/// An admitted Cartesian target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Admit {
    /// The target the limiter tracks (inside the workspace).
    pub pose: Pose,
    /// Whether it was moved into the workspace.
    pub clamped: bool,
}

/// The envelope: workspace, jump limits and teleop speed caps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    /// The workspace.
    pub workspace: Workspace,
    /// Largest translation between consecutive targets, m.
    pub max_jump_m: f64,
    /// Largest rotation between consecutive targets, rad.
    pub max_jump_rad: f64,
    /// Teleop speed cap, m/s (norm of the end effector's translation velocity).
    pub max_speed_m_s: f64,
    /// Teleop rotation speed cap, rad/s.
    pub max_rotation_rad_s: f64,
}

impl Default for Envelope {
    /// 10 cm and 0.5 rad between consecutive targets (a 120 Hz hand at 12 m/s would need it);
    /// 0.5 m/s and 1.0 rad/s, well below the Panda's 1.7 m/s and 2.5 rad/s.
    fn default() -> Self {
        Self {
            workspace: Workspace::default(),
            max_jump_m: 0.10,
            max_jump_rad: 0.5,
            max_speed_m_s: 0.5,
            max_rotation_rad_s: 1.0,
        }
    }
}

/// A workspace or envelope that cannot hold a target.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum EnvelopeError {
    /// A value is not finite, or a limit is not positive.
    #[error("{0} must be a finite, positive number")]
    NotPositive(&'static str),
    /// The box is empty once the floor is taken into account.
    #[error("the workspace box is empty: every min must be below its max, and the floor below the box's top")]
    EmptyBox,
    /// Nothing of the box is outside the keep-out cylinder.
    #[error("the keep-out cylinder covers the whole workspace")]
    NoRoom,
}

impl Envelope {
    /// Checks that the envelope holds targets at all (every session's envelope goes through this
    /// before the tick starts).
    pub fn validate(&self) -> Result<(), EnvelopeError> {
        let w = &self.workspace;
        let finite = w.min_m.iter().chain(&w.max_m).chain([&w.floor_z_m]).all(|v| v.is_finite());
        if !finite {
            return Err(EnvelopeError::NotPositive("the workspace's corners and floor"));
        }
        for (v, name) in [
            (self.max_jump_m, "max-jump-m"),
            (self.max_jump_rad, "max-jump-rad"),
            (self.max_speed_m_s, "max-speed-m-s"),
            (self.max_rotation_rad_s, "max-rotation-rad-s"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(EnvelopeError::NotPositive(name));
            }
        }
        if !(w.keepout_radius_m.is_finite() && w.keepout_radius_m >= 0.0 && w.keepout_height_m.is_finite()) {
            return Err(EnvelopeError::NotPositive("keepout-radius-m"));
        }
        let lo = self.lower();
        if (0..3).any(|i| lo[i] >= w.max_m[i]) {
            return Err(EnvelopeError::EmptyBox);
        }
        let r = w.keepout_radius_m;
        let corner_out =
            [w.min_m[0], w.max_m[0]].iter().flat_map(|x| [w.min_m[1], w.max_m[1]].map(|y| x.hypot(y))).any(|d| d > r);
        if !corner_out && lo[2] < w.keepout_height_m && w.max_m[2] <= w.keepout_height_m {
            return Err(EnvelopeError::NoRoom);
        }
        Ok(())
    }

    fn lower(&self) -> [f64; 3] {
        let w = &self.workspace;
        [w.min_m[0], w.min_m[1], w.min_m[2].max(w.floor_z_m)]
    }

    /// Whether `p` is inside the workspace (box, floor, outside the cylinder), within `tol_m`.
    pub fn contains(&self, p: &Vector3<f64>, tol_m: f64) -> bool {
        let (lo, hi) = (self.lower(), self.workspace.max_m);
        let in_box = (0..3).all(|i| p[i] >= lo[i] - tol_m && p[i] <= hi[i] + tol_m);
        in_box && !self.in_keepout(p, -tol_m)
    }

    fn in_keepout(&self, p: &Vector3<f64>, grow_m: f64) -> bool {
        let w = &self.workspace;
        w.keepout_radius_m > 0.0 && p.z < w.keepout_height_m + grow_m && p.x.hypot(p.y) < w.keepout_radius_m + grow_m
    }

    /// The nearest allowed point to `p`: into the box and above the floor, then out of the
    /// cylinder (sideways, or over its top when that is nearer), then into the box again (a
    /// box corner tight against the cylinder is the one place the second clamp matters).
    pub fn clamp_point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let (lo, hi) = (self.lower(), self.workspace.max_m);
        let into_box =
            |v: Vector3<f64>| Vector3::new(v.x.clamp(lo[0], hi[0]), v.y.clamp(lo[1], hi[1]), v.z.clamp(lo[2], hi[2]));
        let mut q = into_box(*p);
        if self.in_keepout(&q, 0.0) {
            let w = &self.workspace;
            let rho = q.x.hypot(q.y);
            let sideways = w.keepout_radius_m - rho;
            let over = w.keepout_height_m - q.z;
            if over <= sideways && w.keepout_height_m <= hi[2] {
                q.z = w.keepout_height_m;
            } else {
                // straight out from the axis (along +x from the axis itself)
                let (ux, uy) = if rho > 1e-9 { (q.x / rho, q.y / rho) } else { (1.0, 0.0) };
                q.x = ux * w.keepout_radius_m;
                q.y = uy * w.keepout_radius_m;
            }
            q = into_box(q);
        }
        q
    }

    /// The last point of the straight path `from` → `to` before it enters the keep-out
    /// cylinder (`to` itself when it never does). `from` is outside the cylinder.
    fn cut_at_keepout(&self, from: &Vector3<f64>, to: &Vector3<f64>) -> Vector3<f64> {
        if self.workspace.keepout_radius_m <= 0.0 || self.in_keepout(from, 0.0) {
            return *to;
        }
        // the path is short (a target or two): 64 steps of at most a few mm each
        const STEPS: usize = 64;
        let mut last = *from;
        for k in 1..=STEPS {
            let p = from + (to - from) * (k as f64 / STEPS as f64);
            if self.in_keepout(&p, 0.0) {
                return last;
            }
            last = p;
        }
        *to
    }

    /// Admits a Cartesian target: refused if it jumped from `previous` (the last target of this
    /// motion, if any), else clamped into the workspace.
    pub fn admit_pose(&self, target: &Pose, previous: Option<&Pose>) -> Result<Admit, Refusal> {
        if let Some(prev) = previous {
            if self.jumped(target, prev) {
                return Err(Refusal::Jump);
            }
        }
        let p = target.translation.vector;
        let inside = self.clamp_point(&p);
        let clamped = (inside - p).norm() > 0.0;
        Ok(Admit { pose: Pose::from_parts(Translation3::from(inside), target.rotation), clamped })
    }

    /// As [`Envelope::admit_pose`], and the path from the arm's command `from` to the target is
    /// cut where it would enter the keep-out cylinder.
    pub fn admit_pose_from(&self, target: &Pose, previous: Option<&Pose>, from: &Pose) -> Result<Admit, Refusal> {
        let mut a = self.admit_pose(target, previous)?;
        let to = a.pose.translation.vector;
        let cut = self.cut_at_keepout(&from.translation.vector, &to);
        if cut != to {
            a.pose.translation = Translation3::from(cut);
            a.clamped = true;
        }
        Ok(a)
    }

    /// Admits a joint target by its end effector `ee` (forward kinematics of the target).
    pub fn admit_joint_ee(&self, ee: &Pose, previous_ee: Option<&Pose>) -> Result<(), Refusal> {
        if let Some(prev) = previous_ee {
            if self.jumped(ee, prev) {
                return Err(Refusal::Jump);
            }
        }
        if !self.contains(&ee.translation.vector, 0.0) {
            return Err(Refusal::OutsideWorkspace);
        }
        Ok(())
    }

    fn jumped(&self, a: &Pose, b: &Pose) -> bool {
        let d = (a.translation.vector - b.translation.vector).norm();
        let r = a.rotation.angle_to(&b.rotation);
        !(d <= self.max_jump_m && r <= self.max_jump_rad)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, y: f64, z: f64) -> Pose {
        Pose::translation(x, y, z)
    }

    #[test]
    fn points_outside_are_moved_to_the_nearest_allowed_point() {
        let e = Envelope::default();
        let c = |x, y, z| e.clamp_point(&Vector3::new(x, y, z));
        assert_eq!(c(0.5, 0.0, 0.4), Vector3::new(0.5, 0.0, 0.4), "inside stays");
        assert_eq!(c(2.0, 0.0, 0.4), Vector3::new(0.85, 0.0, 0.4), "past a wall: onto it");
        assert_eq!(c(0.5, 0.0, -0.3), Vector3::new(0.5, 0.0, 0.05), "under the floor: onto it");
        // inside the column, near its side: out sideways
        let p = c(0.1, 0.0, 0.1);
        assert!((p - Vector3::new(0.15, 0.0, 0.1)).norm() < 1e-12, "{p}");
        // inside the column, near its top: over it
        let p = c(0.05, 0.05, 0.28);
        assert!((p - Vector3::new(0.05, 0.05, 0.30)).norm() < 1e-12, "{p}");
        // on the axis: out along +x
        let p = c(0.0, 0.0, 0.1);
        assert!((p - Vector3::new(0.15, 0.0, 0.1)).norm() < 1e-12, "{p}");
        for p in [c(0.0, 0.0, 0.1), c(9.0, -9.0, 9.0), c(f64::MAX, 0.0, 0.0)] {
            assert!(e.contains(&p, 1e-12), "{p} is allowed");
        }
    }

    #[test]
    fn clamped_points_are_always_allowed_and_allowed_points_never_move() {
        let e = Envelope::default();
        let mut x = 7u64;
        let mut next = || {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (x >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
        };
        for _ in 0..20_000 {
            let p = Vector3::new(next(), next(), next());
            let q = e.clamp_point(&p);
            assert!(e.contains(&q, 1e-12), "{p} -> {q}");
            if e.contains(&p, 0.0) {
                assert_eq!(p, q);
            }
        }
    }

    #[test]
    fn a_jump_between_consecutive_targets_is_refused_and_a_first_target_is_not() {
        let e = Envelope::default();
        let a = at(0.5, 0.0, 0.4);
        assert!(e.admit_pose(&at(0.55, 0.0, 0.4), Some(&a)).is_ok(), "5 cm");
        assert_eq!(e.admit_pose(&at(0.65, 0.0, 0.4), Some(&a)), Err(Refusal::Jump), "15 cm");
        let mut turned = a;
        turned.rotation = nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.6);
        assert_eq!(e.admit_pose(&turned, Some(&a)), Err(Refusal::Jump), "0.6 rad");
        assert!(e.admit_pose(&at(0.65, 0.0, 0.4), None).is_ok(), "nothing to jump from");
        let mut nan = a;
        nan.translation.vector.x = f64::NAN;
        assert_eq!(e.admit_pose(&nan, Some(&a)), Err(Refusal::Jump), "NaN never passes a limit");
    }

    #[test]
    fn a_path_through_the_column_is_cut_where_it_enters() {
        let e = Envelope::default();
        let from = at(0.3, -0.3, 0.1);
        let a = e.admit_pose_from(&at(-0.3, 0.3, 0.1), None, &from).expect("admitted");
        assert!(a.clamped);
        let p = a.pose.translation.vector;
        assert!(!e.in_keepout(&p, 0.0) && p.x > 0.0, "stops on the near side: {p}");
        let beside = e.admit_pose_from(&at(0.3, 0.3, 0.1), None, &from).expect("admitted");
        assert!(!beside.clamped, "a path that misses the column is taken whole");
    }

    #[test]
    fn joint_targets_outside_are_refused() {
        let e = Envelope::default();
        assert_eq!(e.admit_joint_ee(&at(0.5, 0.0, 0.01), None), Err(Refusal::OutsideWorkspace));
        assert_eq!(e.admit_joint_ee(&at(0.05, 0.0, 0.2), None), Err(Refusal::OutsideWorkspace), "in the column");
        assert_eq!(e.admit_joint_ee(&at(0.5, 0.0, 0.4), None), Ok(()));
    }

    #[test]
    fn an_envelope_that_cannot_hold_a_target_is_an_error() {
        assert_eq!(Envelope::default().validate(), Ok(()));
        let mut e = Envelope::default();
        e.workspace.floor_z_m = 2.0;
        assert_eq!(e.validate(), Err(EnvelopeError::EmptyBox));
        let e = Envelope { max_speed_m_s: 0.0, ..Default::default() };
        assert_eq!(e.validate(), Err(EnvelopeError::NotPositive("max-speed-m-s")));
        let mut e = Envelope::default();
        e.workspace.keepout_radius_m = 5.0;
        e.workspace.keepout_height_m = 5.0;
        assert_eq!(e.validate(), Err(EnvelopeError::NoRoom));
        let mut e = Envelope::default();
        e.workspace.min_m[0] = f64::NAN;
        assert!(e.validate().is_err());
    }
}
