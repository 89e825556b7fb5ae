//! Rate limiting: turns any target stream (steps, 120 Hz motion capture, NaN-free garbage) into
//! commands that never break a Panda limit, checked as the robot checks them: by finite
//! differences of consecutive commands.
//!
//! Each axis is a jerk-limited tracker. Its state is the last command and its finite-difference
//! velocity and acceleration; every cycle it picks the next acceleration inside the intersection
//! of what the jerk, acceleration and velocity limits allow, including "can still stop
//! accelerating before the velocity limit". The acceleration it aims for follows a braking curve
//! towards the target. A target that is already reachable within the limits in one cycle is
//! taken exactly, so a feasible 1 kHz stream passes unchanged (like libfranka's `limitRate`).
//!
//! # Examples
//! ```
//! use rt_core::limiter::{Goal, JointRateLimiter};
//! use franka_facts::limits::{Q_HOME_RAD, DQ_MAX_RAD_S};
//! let mut lim = JointRateLimiter::new(Q_HOME_RAD, 1.0);
//! let mut target = Q_HOME_RAD;
//! target[0] += 1.0; // a 1 rad step
//! let mut last = Q_HOME_RAD;
//! for _ in 0..3000 {
//!     let q = lim.step(&Goal::Track(target));
//!     assert!((q[0] - last[0]).abs() / 1e-3 <= DQ_MAX_RAD_S[0]);
//!     last = q;
//! }
//! assert!((last[0] - target[0]).abs() < 1e-9);
//! ```

use franka_facts::limits::*;

/// Cycle time, s.
const DT: f64 = PERIOD_S;
/// Time constant of the velocity loop, s.
const VELOCITY_TIME_CONSTANT_S: f64 = 0.005;
/// Gain of the linear zone near the target, 1/s.
const POSITION_GAIN: f64 = 20.0;
/// Fraction of the acceleration limit the braking curve plans with (the rest is headroom).
const BRAKING_SHARE: f64 = 0.5;

/// Limits of one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisLimits {
    /// Lowest position a target is clamped to.
    pub min: f64,
    /// Highest position a target is clamped to.
    pub max: f64,
    /// Velocity limit (per second).
    pub v: f64,
    /// Acceleration limit.
    pub a: f64,
    /// Jerk limit.
    pub j: f64,
}

/// What an axis should do this cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal<const N: usize> {
    /// Move towards these positions.
    Track([f64; N]),
    /// Come to rest as fast as the limits allow, wherever that is.
    Stop,
}

/// N independent jerk-limited trackers. Allocation-free.
#[derive(Debug, Clone)]
pub struct JerkLimitedTracker<const N: usize> {
    limits: [AxisLimits; N],
    x: [f64; N],
    v: [f64; N],
    a: [f64; N],
    /// The previous cycle's (clamped) target, NaN when there was none.
    last_target: [f64; N],
    /// How far the last command led the robot's command state that answered it (position,
    /// velocity, acceleration): [`JerkLimitedTracker::observe`].
    lead: [[f64; N]; 3],
}

/// The largest lead [`JerkLimitedTracker::observe`] keeps, as time at the axis's velocity limit:
/// libfranka's filter lags ~1.6 ms; a larger gap between the tracker and the robot's command
/// is not a filter's, and the tracker takes the robot's command as it is.
const LEAD_MAX_S: f64 = 0.01;

/// The largest acceleration `a > 0` from velocity `v` that can still be ramped down to zero by
/// the jerk limit before `v` passes `v_max` (discrete: one more cycle at `a`, then the ramp).
fn accel_room(v: f64, v_max: f64, j_max: f64) -> f64 {
    let room = v_max - v;
    if room <= 0.0 {
        return 0.0;
    }
    // a*DT + a^2/(2 j) + a*DT/2 <= room
    let b = 1.5 * DT;
    j_max * (-b + (b * b + 2.0 * room / j_max).sqrt())
}

impl<const N: usize> JerkLimitedTracker<N> {
    /// At rest at `x0`.
    pub fn new(limits: [AxisLimits; N], x0: [f64; N]) -> Self {
        Self { limits, x: x0, v: [0.0; N], a: [0.0; N], last_target: [f64::NAN; N], lead: [[0.0; N]; 3] }
    }

    /// The last command.
    pub fn position(&self) -> &[f64; N] {
        &self.x
    }

    /// The last command's finite-difference velocity.
    pub fn velocity(&self) -> &[f64; N] {
        &self.v
    }

    /// Notes how far the last command leads the robot's command state that answered it (`x`,
    /// `v`, `a`: the robot's command position, velocity and acceleration a cycle after the
    /// command was sent). On the FCI path libfranka's low-pass filter puts the robot's command
    /// ~1.6 ms of motion behind the tracker's; on the direct path the lead is nil. Called every
    /// cycle whose state followed its predecessor's; [`JerkLimitedTracker::resync`] keeps the
    /// lead across a gap. A lead larger than [`LEAD_MAX_S`] of the axis's velocity limit, or
    /// non-finite input, sets it to nil.
    pub fn observe(&mut self, x: &[f64; N], v: &[f64; N], a: &[f64; N]) {
        let sane = (0..N).all(|i| {
            let dx = self.x[i] - x[i];
            dx.is_finite() && v[i].is_finite() && a[i].is_finite() && dx.abs() <= self.limits[i].v * LEAD_MAX_S
        });
        self.lead = if sane {
            [
                core::array::from_fn(|i| self.x[i] - x[i]),
                core::array::from_fn(|i| self.v[i] - v[i]),
                core::array::from_fn(|i| self.a[i] - a[i]),
            ]
        } else {
            [[0.0; N]; 3]
        };
    }

    /// Continues from the robot's own command state (after lost cycles the robot extrapolated
    /// its generator; the next command must follow on from there), ahead of it by the lead the
    /// tracker had before the gap ([`JerkLimitedTracker::observe`]): the robot's filter, which
    /// starts again from its own command, then takes the next command as it took those before
    /// the gap, instead of the tracker stepping back by the filter's lag at each gap. Measured
    /// on the star through libfranka-rs before this kept the lead: 3.4-3.9 mrad off the direct
    /// path for 100 ms after one lost state, 26 mrad with 26-47 states lost in 4 s (the stall
    /// witness's hog, 2 ms of every 11); with it, 1.5 mrad under 3 ms of every 10 (78 lost).
    /// Non-finite input is ignored.
    pub fn resync(&mut self, x: &[f64; N], v: &[f64; N], a: &[f64; N]) {
        if x.iter().chain(v).chain(a).all(|e| e.is_finite()) {
            let [lx, lv, la] = self.lead;
            self.x = core::array::from_fn(|i| x[i] + lx[i]);
            self.v = core::array::from_fn(|i| v[i] + lv[i]);
            self.a = core::array::from_fn(|i| a[i] + la[i]);
        }
    }

    /// Whether every axis is at rest.
    pub fn at_rest(&self) -> bool {
        self.v.iter().all(|v| *v == 0.0) && self.a.iter().all(|a| *a == 0.0)
    }

    /// The next command.
    pub fn step(&mut self, goal: &Goal<N>) -> [f64; N] {
        for i in 0..N {
            let target = match goal {
                Goal::Track(t) if t[i].is_finite() => Some(t[i].clamp(self.limits[i].min, self.limits[i].max)),
                _ => None,
            };
            self.step_axis(i, target);
            self.last_target[i] = target.unwrap_or(f64::NAN);
        }
        self.x
    }

    fn step_axis(&mut self, i: usize, target: Option<f64>) {
        let l = self.limits[i];
        let (x, v, a) = (self.x[i], self.v[i], self.a[i]);
        // Bounds on the next acceleration.
        let mut lo = (a - l.j * DT).max(-l.a).max((-l.v - v) / DT);
        let mut hi = (a + l.j * DT).min(l.a).min((l.v - v) / DT);
        hi = hi.min(accel_room(v, l.v, l.j).max(0.0));
        lo = lo.max(-accel_room(-v, l.v, l.j).max(0.0));
        if lo > hi {
            // Only reachable from a state the tracker did not produce; prefer the jerk limit.
            let mid = a.clamp(lo.min(hi), lo.max(hi));
            lo = mid;
            hi = mid;
        }
        // Exact hit if the limits allow it, for a target that moves (a stream): snapping onto a
        // target that stands still would leave the axis moving at the target, and ring.
        let moving = target.is_some_and(|t| t != self.last_target[i]);
        let arrived = target.is_some_and(|t| (t - x).abs() <= 1e-9);
        if let Some(t) = target.filter(|_| moving || arrived) {
            let v1 = (t - x) / DT;
            let a1 = (v1 - v) / DT;
            let can_stop =
                v1 <= braking_speed(l.max - t, &l) + l.a * DT && -v1 <= braking_speed(t - l.min, &l) + l.a * DT;
            // The tolerance only absorbs round-off of re-deriving v and a from positions, so a
            // stream this tracker produced replays through it exactly.
            let tol = 1e-8 * l.a.max(1.0);
            if a1 >= lo - tol && a1 <= hi + tol && v1.abs() <= l.v + tol * DT && can_stop {
                self.x[i] = t;
                self.v[i] = v1;
                self.a[i] = a1;
                return;
            }
        }
        let v_des = match target {
            Some(t) => {
                let e = t - x;
                e.signum() * braking_speed(e.abs(), &l).min(POSITION_GAIN * e.abs()).min(l.v)
            }
            None => 0.0,
        };
        // Never faster towards a position bound than the arm can still stop before it.
        let v_des = v_des.clamp(-braking_speed(x - l.min, &l), braking_speed(l.max - x, &l));
        let a_des = (v_des - v) / VELOCITY_TIME_CONSTANT_S;
        let a_next = a_des.clamp(lo, hi);
        let v_next = v + a_next * DT;
        self.x[i] = x + v_next * DT;
        self.v[i] = v_next;
        self.a[i] = a_next;
    }
}

/// Speed from which the axis can still stop within `distance` (0 when negative), planning with
/// part of its acceleration.
fn braking_speed(distance: f64, l: &AxisLimits) -> f64 {
    (2.0 * BRAKING_SHARE * l.a * distance.max(0.0)).sqrt()
}

/// Default fraction of the Panda's velocity, acceleration and jerk limits the limiter plans with.
/// Commanding at 100 % leaves no room for the joint controllers' following error: the measured
/// velocity then overshoots the limit and the arm stops with `joint_velocity_violation`.
pub const DEFAULT_LIMIT_SCALE: f64 = 0.9;

/// Margin kept from the joint position limits, rad.
pub const JOINT_MARGIN_RAD: f64 = 0.01;

/// The joint limits of the Panda scaled by `scale` (velocity, acceleration, jerk), with target
/// positions kept [`JOINT_MARGIN_RAD`] inside the position limits.
pub fn panda_joint_limits(scale: f64) -> [AxisLimits; JOINTS] {
    joint_limits(&franka_facts::model::PANDA_LIMITS, scale)
}

/// An arm's joint limits scaled by `scale`, as [`panda_joint_limits`]. The FR3's
/// position-based velocity limits are not planned with: its flat limits are (so a target near
/// an FR3 position limit, approached fast, is stopped by the arm; the star and the recordings
/// keep well away).
pub fn joint_limits(l: &franka_facts::model::JointLimits, scale: f64) -> [AxisLimits; JOINTS] {
    core::array::from_fn(|j| AxisLimits {
        min: l.q_min_rad[j] + JOINT_MARGIN_RAD,
        max: l.q_max_rad[j] - JOINT_MARGIN_RAD,
        v: (l.dq_max_rad_s[j] - LIMIT_EPS) * scale,
        a: (l.ddq_max_rad_s2[j] - LIMIT_EPS) * scale,
        j: (l.dddq_max_rad_s3[j] - LIMIT_EPS) * scale,
    })
}

/// Rate limiter for joint-position commands.
#[derive(Debug, Clone)]
pub struct JointRateLimiter {
    tracker: JerkLimitedTracker<JOINTS>,
}

impl JointRateLimiter {
    /// At rest at `q0`, using `scale` (0..=1] of the Panda's limits.
    pub fn new(q0: [f64; JOINTS], scale: f64) -> Self {
        Self { tracker: JerkLimitedTracker::new(panda_joint_limits(scale), q0) }
    }

    /// At rest at `q0`, using `scale` of an arm's limits `l`.
    pub fn with_limits(q0: [f64; JOINTS], scale: f64, l: &franka_facts::model::JointLimits) -> Self {
        Self { tracker: JerkLimitedTracker::new(joint_limits(l, scale), q0) }
    }

    /// The next joint command.
    pub fn step(&mut self, goal: &Goal<JOINTS>) -> [f64; JOINTS] {
        self.tracker.step(goal)
    }

    /// Continues from the robot's joint command state (`q_d`, `dq_d`, `ddq_d`), ahead of it by
    /// the lead before the gap ([`JerkLimitedTracker::resync`]).
    pub fn resync(&mut self, q: &[f64; JOINTS], dq: &[f64; JOINTS], ddq: &[f64; JOINTS]) {
        self.tracker.resync(q, dq, ddq);
    }

    /// Notes the lead of the last command over the robot's joint command state that answered it
    /// ([`JerkLimitedTracker::observe`]).
    pub fn observe(&mut self, q: &[f64; JOINTS], dq: &[f64; JOINTS], ddq: &[f64; JOINTS]) {
        self.tracker.observe(q, dq, ddq);
    }

    /// The tracker.
    pub fn tracker(&self) -> &JerkLimitedTracker<JOINTS> {
        &self.tracker
    }
}

/// `q` held inside the joint position limits (less [`JOINT_MARGIN_RAD`]), as the tracker holds a
/// target.
pub fn clamp_joint_target(q: &[f64; JOINTS]) -> [f64; JOINTS] {
    let l = panda_joint_limits(1.0);
    core::array::from_fn(|j| q[j].clamp(l[j].min, l[j].max))
}

/// Whether `q` is inside the joint position limits, for a target (clamping happens in the tracker).
pub fn joint_target_clamped(q: &[f64; JOINTS]) -> bool {
    let l = panda_joint_limits(1.0);
    q.iter().zip(l.iter()).any(|(q, l)| *q < l.min || *q > l.max)
}

/// Rate limiter for Cartesian-pose commands: translation and the rotation vector relative to the
/// start orientation, each axis at 1/sqrt(3) of the Cartesian norm limits so the norm holds.
#[derive(Debug, Clone)]
pub struct CartesianRateLimiter {
    tracker: JerkLimitedTracker<6>,
    origin: nalgebra::UnitQuaternion<f64>,
}

impl CartesianRateLimiter {
    /// At rest at `pose`, using `scale` of the Panda's Cartesian limits, with translation
    /// bounds of +-2 m and no speed cap below the limits.
    pub fn new(pose: &franka_facts::kinematics::Pose, scale: f64) -> Self {
        Self::with_bounds(pose, scale, ([-2.0; 3], [2.0; 3]), f64::INFINITY, f64::INFINITY)
    }

    /// At rest at `pose` inside `envelope`: the translation never leaves the workspace's box
    /// (each axis brakes before its wall, as before a joint limit), and its speed is capped at
    /// the envelope's teleop caps where they are below `scale` of the Panda's limits.
    pub fn in_envelope(
        pose: &franka_facts::kinematics::Pose,
        scale: f64,
        envelope: &crate::envelope::Envelope,
    ) -> Self {
        let w = &envelope.workspace;
        let lo = [w.min_m[0], w.min_m[1], w.min_m[2].max(w.floor_z_m)];
        Self::with_bounds(pose, scale, (lo, w.max_m), envelope.max_speed_m_s, envelope.max_rotation_rad_s)
    }

    fn with_bounds(
        pose: &franka_facts::kinematics::Pose,
        scale: f64,
        (lo, hi): ([f64; 3], [f64; 3]),
        speed_cap_m_s: f64,
        rotation_cap_rad_s: f64,
    ) -> Self {
        let k = scale / 3f64.sqrt();
        let lin = |i: usize| AxisLimits {
            min: lo[i],
            max: hi[i],
            v: ((P_DOT_MAX_M_S - LIMIT_EPS) * k).min(speed_cap_m_s / 3f64.sqrt()),
            a: (P_DDOT_MAX_M_S2 - LIMIT_EPS) * k,
            j: (P_DDDOT_MAX_M_S3 - LIMIT_EPS) * k,
        };
        let rot = AxisLimits {
            min: -core::f64::consts::PI,
            max: core::f64::consts::PI,
            v: ((W_MAX_RAD_S - LIMIT_EPS) * k).min(rotation_cap_rad_s / 3f64.sqrt()),
            a: (W_DOT_MAX_RAD_S2 - LIMIT_EPS) * k,
            j: (W_DDOT_MAX_RAD_S3 - LIMIT_EPS) * k,
        };
        let t = pose.translation.vector;
        Self {
            tracker: JerkLimitedTracker::new([lin(0), lin(1), lin(2), rot, rot, rot], [t.x, t.y, t.z, 0.0, 0.0, 0.0]),
            origin: pose.rotation,
        }
    }

    /// The last command.
    pub fn pose(&self) -> franka_facts::kinematics::Pose {
        let x = self.tracker.position();
        let rot = nalgebra::UnitQuaternion::from_scaled_axis(nalgebra::Vector3::new(x[3], x[4], x[5])) * self.origin;
        franka_facts::kinematics::Pose::from_parts(nalgebra::Translation3::new(x[0], x[1], x[2]), rot)
    }

    /// Continues from the robot's Cartesian command state: pose, twist and its rate (translation
    /// first, base frame). The rotation is tracked as a rotation vector from the start
    /// orientation, whose rate is taken as the angular velocity (exact for rotations about one
    /// axis, close for the small ones teleoperation makes).
    pub fn resync(&mut self, pose: &franka_facts::kinematics::Pose, twist: &[f64; 6], rate: &[f64; 6]) {
        let x = self.coordinates(pose);
        self.tracker.resync(&x, twist, rate);
    }

    /// Notes the lead of the last pose over the robot's Cartesian command state that answered it
    /// ([`JerkLimitedTracker::observe`]), in the coordinates of [`CartesianRateLimiter::resync`].
    pub fn observe(&mut self, pose: &franka_facts::kinematics::Pose, twist: &[f64; 6], rate: &[f64; 6]) {
        let x = self.coordinates(pose);
        self.tracker.observe(&x, twist, rate);
    }

    /// Translation and the rotation vector from the start orientation.
    fn coordinates(&self, pose: &franka_facts::kinematics::Pose) -> [f64; 6] {
        let t = pose.translation.vector;
        let r = (pose.rotation * self.origin.inverse()).scaled_axis();
        [t.x, t.y, t.z, r.x, r.y, r.z]
    }

    /// The next pose command.
    pub fn step(&mut self, target: Option<&franka_facts::kinematics::Pose>) -> franka_facts::kinematics::Pose {
        let goal = match target {
            Some(p) => {
                let t = p.translation.vector;
                let r = (p.rotation * self.origin.inverse()).scaled_axis();
                Goal::Track([t.x, t.y, t.z, r.x, r.y, r.z])
            }
            None => Goal::Stop,
        };
        self.tracker.step(&goal);
        self.pose()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// After a gap the tracker continues ahead of the robot's command by the lead it had over it
    /// before (libfranka's filter lag on the FCI path), instead of stepping back onto it; a lead
    /// no filter makes, or a non-finite command state, is not kept.
    #[test]
    fn a_resync_keeps_the_lead_the_commands_had_over_the_robots() {
        let mut l = JointRateLimiter::new(Q_HOME_RAD, 1.0);
        let goal = Goal::Track(core::array::from_fn(|j| Q_HOME_RAD[j] + 0.3));
        for _ in 0..200 {
            l.step(&goal);
        }
        let (x, v, a) = (*l.tracker().position(), *l.tracker().velocity(), l.tracker().a);
        // the robot's command state a cycle later, 1.5 ms of motion behind (a filter's lag)
        let behind: [f64; JOINTS] = core::array::from_fn(|j| x[j] - 1.5e-3 * v[j]);
        l.observe(&behind, &v, &a);
        // three cycles lost: the robot extrapolated its own command at constant velocity
        let moved: [f64; JOINTS] = core::array::from_fn(|j| behind[j] + 3e-3 * v[j]);
        l.resync(&moved, &v, &a);
        for j in 0..JOINTS {
            assert!((l.tracker().position()[j] - (moved[j] + 1.5e-3 * v[j])).abs() < 1e-12, "joint {j}");
        }
        // a gap of 50 ms of motion between them is no filter's: taken as the robot's
        let far: [f64; JOINTS] = core::array::from_fn(|j| l.tracker().position()[j] - 0.05 * DQ_MAX_RAD_S[j]);
        l.observe(&far, &v, &a);
        l.resync(&moved, &v, &a);
        assert_eq!(*l.tracker().position(), moved);
        l.observe(&[f64::NAN; JOINTS], &v, &a);
        l.resync(&behind, &v, &a);
        assert_eq!(*l.tracker().position(), behind);
    }

    /// Checks a command sequence as the robot does; returns the first broken limit.
    pub(crate) fn first_violation(q0: [f64; JOINTS], cmds: &[[f64; JOINTS]]) -> Option<String> {
        let (mut prev, mut v_prev, mut a_prev) = (q0, [0.0; JOINTS], [0.0; JOINTS]);
        for (k, q) in cmds.iter().enumerate() {
            for j in 0..JOINTS {
                let v = (q[j] - prev[j]) / DT;
                let a = (v - v_prev[j]) / DT;
                let jerk = (a - a_prev[j]) / DT;
                let tol = 1e-6;
                if !q[j].is_finite() || q[j] < Q_MIN_RAD[j] || q[j] > Q_MAX_RAD[j] {
                    return Some(format!("cycle {k} joint {j}: position {}", q[j]));
                }
                if v.abs() > DQ_MAX_RAD_S[j] * (1.0 + tol) {
                    return Some(format!("cycle {k} joint {j}: velocity {v}"));
                }
                if a.abs() > DDQ_MAX_RAD_S2[j] * (1.0 + tol) {
                    return Some(format!("cycle {k} joint {j}: acceleration {a}"));
                }
                if jerk.abs() > DDDQ_MAX_RAD_S3[j] * (1.0 + tol) {
                    return Some(format!("cycle {k} joint {j}: jerk {jerk}"));
                }
                v_prev[j] = v;
                a_prev[j] = a;
            }
            prev = *q;
        }
        None
    }

    #[test]
    fn a_far_step_is_reached_without_breaking_a_limit() {
        let mut lim = JointRateLimiter::new(Q_HOME_RAD, 1.0);
        let target = [2.8, 1.7, -2.8, -0.1, 2.8, 3.7, -2.8];
        let cmds: Vec<_> = (0..6000).map(|_| lim.step(&Goal::Track(target))).collect();
        assert_eq!(first_violation(Q_HOME_RAD, &cmds), None);
        let last = cmds[cmds.len() - 1];
        for j in 0..JOINTS {
            let clamped = target[j].clamp(Q_MIN_RAD[j] + JOINT_MARGIN_RAD, Q_MAX_RAD[j] - JOINT_MARGIN_RAD);
            assert!((last[j] - clamped).abs() < 1e-9, "joint {j}: {} vs {clamped}", last[j]);
        }
    }

    #[test]
    fn a_feasible_stream_passes_unchanged() {
        let mut lim = JointRateLimiter::new(Q_HOME_RAD, 1.0);
        for k in 0..2000 {
            let mut t = Q_HOME_RAD;
            t[1] += 0.1 * (1.0 - (k as f64 * 1e-3 * 3.0).cos());
            assert_eq!(lim.step(&Goal::Track(t)), t, "cycle {k}");
        }
    }

    #[test]
    fn stop_decelerates_and_comes_to_rest() {
        let mut lim = JointRateLimiter::new(Q_HOME_RAD, 1.0);
        let mut target = Q_HOME_RAD;
        target[0] += 2.0;
        let mut cmds: Vec<_> = (0..400).map(|_| lim.step(&Goal::Track(target))).collect();
        assert!(lim.tracker().velocity()[0] > 1.0, "moving fast before the stop");
        cmds.extend((0..2000).map(|_| lim.step(&Goal::Stop)));
        assert_eq!(first_violation(Q_HOME_RAD, &cmds), None);
        assert!(lim.tracker().velocity()[0].abs() < 1e-6);
        assert!(cmds[cmds.len() - 1][0] < target[0], "stopped short of the target");
    }

    #[test]
    fn cartesian_steps_stay_inside_the_cartesian_limits() {
        let start = franka_facts::kinematics::forward(&Q_HOME_RAD);
        let mut lim = CartesianRateLimiter::new(&start, 1.0);
        let mut target = start;
        target.translation.vector.y += 0.2;
        let (mut p_prev, mut v_prev, mut a_prev) =
            (start.translation.vector, nalgebra::Vector3::zeros(), nalgebra::Vector3::zeros());
        for k in 0..3000 {
            let p = lim.step(Some(&target)).translation.vector;
            let v = (p - p_prev) / DT;
            let a = (v - v_prev) / DT;
            let j = (a - a_prev) / DT;
            assert!(
                v.norm() <= P_DOT_MAX_M_S && a.norm() <= P_DDOT_MAX_M_S2 && j.norm() <= P_DDDOT_MAX_M_S3 * (1.0 + 1e-6),
                "cycle {k}: {v:?} {a:?} {j:?}"
            );
            (p_prev, v_prev, a_prev) = (p, v, a);
        }
        assert!((p_prev - target.translation.vector).norm() < 1e-9);
    }
}
