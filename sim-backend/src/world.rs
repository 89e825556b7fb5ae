//! The simulated Panda: joint dynamics behind the robot's own motion generators, with the limit
//! checks and reflexes of the real arm.
//!
//! The arm is driven like FCI drives it: once per 1 ms cycle the host sends a command (joint
//! positions or an end-effector pose). The motion generator checks it by finite differences
//! against the Franka limits, exactly as the robot does, then the joint impedance controller
//! makes the (simulated) links follow with a realistic lag. A broken limit raises a
//! [`Reflex`](franka_facts::Reflex): the motion stops and stays stopped until [`SimPanda::recover`].
//!
//! # Examples
//! ```
//! use sim_backend::world::{Command, SimConfig, SimPanda};
//! use franka_facts::limits::Q_HOME_RAD;
//! let mut arm = SimPanda::new(SimConfig::default());
//! let mut q = Q_HOME_RAD;
//! for k in 0..1000 {
//!     // a smooth start on joint 1: 0.2 rad/s^2 at most, far inside every limit
//!     q[0] = Q_HOME_RAD[0] + 0.05 * (1.0 - (k as f64 * 2e-3).cos());
//!     arm.step(Some(&Command::JointPositions(q)));
//! }
//! assert!(arm.state().reflex.is_none());
//! assert!((arm.state().q_rad[0] - q[0]).abs() < 1e-3);
//!
//! // a step is what the real arm refuses, too
//! q[0] += 0.01;
//! assert!(arm.step(Some(&Command::JointPositions(q))).is_some());
//! ```

use crate::gravity::gravity_torque;
use franka_facts::kinematics::{forward, inverse, IkOptions, Pose};
use franka_facts::limits::*;
use franka_facts::model::{JointLimits, RobotModel};
use franka_facts::Reflex;
use motion::noise::gauss;
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

pub use franka_facts::limits::MAX_LOST_COMMANDS;

/// Integrator sub-steps per 1 ms cycle.
const SUBSTEPS: usize = 4;
/// Relative slack on limit checks, for floating-point round-off only.
const CHECK_SLACK: f64 = 1e-6;
/// Largest start-pose mismatch the motion generators accept, rad or m.
const START_POSE_TOLERANCE: f64 = 1e-3;
/// Effective link inertia seen by each joint (kg m^2), for the inertial part of the torque.
const JOINT_INERTIA: [f64; JOINTS] = [0.8, 0.8, 0.4, 0.4, 0.08, 0.08, 0.02];

/// One cycle's command from the host.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Command {
    /// No motion generator running: the arm holds still (read-only monitoring).
    Idle,
    /// Joint-position motion generator: commanded joint angles, rad.
    JointPositions([f64; JOINTS]),
    /// Cartesian-pose motion generator: commanded `O_T_EE`.
    CartesianPose(Pose),
}

/// Which motion generator is running.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionMode {
    /// None.
    Idle,
    /// Joint positions.
    JointPosition,
    /// Cartesian pose.
    CartesianPose,
}

/// Settings of the simulated arm.
#[derive(Debug, Clone)]
pub struct SimConfig {
    /// Seed of the measurement noise.
    pub seed: u64,
    /// Joint angles at start, rad.
    pub start_q_rad: [f64; JOINTS],
    /// Bandwidth of the joint impedance controller, Hz.
    pub tracking_bandwidth_hz: f64,
    /// Standard deviation of the joint angle measurement, rad.
    pub q_noise_rad: f64,
    /// Standard deviation of the joint velocity estimate, rad/s.
    pub dq_noise_rad_s: f64,
    /// Standard deviation of the torque measurement, Nm.
    pub tau_noise_nm: f64,
    /// Which arm: its joint limits (the FR3's velocity limits narrow near its position limits).
    pub model: RobotModel,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            seed: 0,
            start_q_rad: Q_HOME_RAD,
            tracking_bandwidth_hz: 25.0,
            q_noise_rad: 2e-6,
            dq_noise_rad_s: 2e-4,
            tau_noise_nm: 0.02,
            model: RobotModel::Panda,
        }
    }
}

/// What the arm reports every cycle (a subset of libfranka's `RobotState`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimState {
    /// Robot time since start, ns.
    pub time_ns: u64,
    /// Measured joint angles, rad.
    pub q_rad: [f64; JOINTS],
    /// Measured joint velocities, rad/s.
    pub dq_rad_s: [f64; JOINTS],
    /// Measured link-side joint torques, Nm.
    pub tau_j_nm: [f64; JOINTS],
    /// Joint angles the controller is tracking (the last accepted command), rad.
    pub q_d_rad: [f64; JOINTS],
    /// Measured end-effector pose.
    pub o_t_ee: Pose,
    /// Running motion generator.
    pub mode: MotionMode,
    /// The reflex that stopped the arm, if any.
    pub reflex: Option<Reflex>,
    /// Commands lost in a row so far.
    pub lost_commands: u32,
}

/// Finite-difference history of a commanded signal, as the motion generator keeps it.
#[derive(Debug, Clone, Copy)]
struct Differences<const N: usize> {
    x: [f64; N],
    v: [f64; N],
    a: [f64; N],
}

impl<const N: usize> Differences<N> {
    fn at_rest(x: [f64; N]) -> Self {
        Self { x, v: [0.0; N], a: [0.0; N] }
    }
}

/// The simulated Panda world.
#[derive(Debug, Clone)]
pub struct SimPanda {
    cfg: SimConfig,
    /// The model's joint limits (its reflexes, the generator's checks, the controller's torque).
    lim: &'static JointLimits,
    rng: ChaCha8Rng,
    state: SimState,
    /// True (noise-free) joint angles and velocities.
    q: [f64; JOINTS],
    dq: [f64; JOINTS],
    /// Joint command history (also the IK output in Cartesian mode).
    joint_cmd: Differences<JOINTS>,
    /// Cartesian command history: translation (m) and rotation vector relative to `cart_origin`.
    cart_cmd: Differences<6>,
    cart_origin: Pose,
    cart_last: Pose,
}

impl SimPanda {
    /// A resting arm at `cfg.start_q_rad` (clamped into the limits).
    pub fn new(cfg: SimConfig) -> Self {
        let lim = cfg.model.limits();
        let mut q = cfg.start_q_rad;
        for j in 0..JOINTS {
            q[j] = q[j].clamp(lim.q_min_rad[j], lim.q_max_rad[j]);
        }
        let pose = forward(&q);
        let state = SimState {
            time_ns: 0,
            q_rad: q,
            dq_rad_s: [0.0; JOINTS],
            tau_j_nm: gravity_torque(&q),
            q_d_rad: q,
            o_t_ee: pose,
            mode: MotionMode::Idle,
            reflex: None,
            lost_commands: 0,
        };
        Self {
            lim,
            rng: ChaCha8Rng::seed_from_u64(cfg.seed),
            cfg,
            state,
            q,
            dq: [0.0; JOINTS],
            joint_cmd: Differences::at_rest(q),
            cart_cmd: Differences::at_rest([0.0; 6]),
            cart_origin: pose,
            cart_last: pose,
        }
    }

    /// The state measured at the end of the last cycle.
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// The settings the arm was built with.
    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }

    /// The motion generator's command history: the commanded joint angles, velocities and
    /// accelerations by finite differences (libfranka's `q_d`, `dq_d`, `ddq_d`; zeros at rest).
    pub fn commanded(&self) -> ([f64; JOINTS], [f64; JOINTS], [f64; JOINTS]) {
        (self.joint_cmd.x, self.joint_cmd.v, self.joint_cmd.a)
    }

    /// The Cartesian generator's commanded pose (libfranka's `O_T_EE_c`), while it runs.
    pub fn commanded_pose(&self) -> Option<Pose> {
        (self.state.mode == MotionMode::CartesianPose).then_some(self.cart_last)
    }

    /// The Cartesian generator's command history: commanded end-effector twist and its rate,
    /// base frame, translation first (libfranka's `O_dP_EE_c`, `O_ddP_EE_c`).
    pub fn commanded_cartesian(&self) -> ([f64; 6], [f64; 6]) {
        (self.cart_cmd.v, self.cart_cmd.a)
    }

    /// Stops the arm with `reflex`, as an external event (a collision, say) would.
    pub fn inject_reflex(&mut self, reflex: Reflex) {
        self.stop_with(reflex);
    }

    /// Clears a reflex (libfranka's `automatic_error_recovery`). Refused, returning the reflex,
    /// while the arm is outside its joint limits.
    pub fn recover(&mut self) -> Result<(), Reflex> {
        if let Some(r) = self.state.reflex {
            if !within_position_limits(&self.q) {
                return Err(r);
            }
        }
        self.state.reflex = None;
        self.state.lost_commands = 0;
        Ok(())
    }

    /// Advances the world by one 1 ms cycle. `command` is what arrived from the host this cycle,
    /// `None` when it was lost. Returns the reflex raised in this cycle, if any.
    pub fn step(&mut self, command: Option<&Command>) -> Option<Reflex> {
        let raised = match command {
            None => self.lose_command(),
            Some(c) if self.state.reflex.is_none() => {
                let r = self.accept(c);
                self.state.lost_commands = 0;
                r
            }
            Some(_) => None,
        };
        if let Some(r) = raised {
            self.stop_with(r);
        }
        self.integrate();
        let measured = self.measure();
        if let (None, Some(r)) = (self.state.reflex, measured) {
            self.stop_with(r);
            return Some(r);
        }
        raised
    }

    fn lose_command(&mut self) -> Option<Reflex> {
        self.state.lost_commands += 1;
        if self.state.mode != MotionMode::Idle && self.state.lost_commands >= MAX_LOST_COMMANDS {
            return Some(Reflex::CommunicationConstraintsViolation);
        }
        match self.state.mode {
            MotionMode::JointPosition => self.extrapolate_joints(),
            MotionMode::CartesianPose => self.extrapolate_cartesian(),
            MotionMode::Idle => {}
        }
        None
    }

    /// A lost Cartesian command: the pose goes on at constant acceleration of its twist (FCI's
    /// model, as for joints), and the joint history behind it likewise.
    fn extrapolate_cartesian(&mut self) {
        let mut c = self.cart_cmd;
        for i in 0..6 {
            c.v[i] += c.a[i] * PERIOD_S;
        }
        let step = Vector3::new(c.v[0], c.v[1], c.v[2]) * PERIOD_S;
        let turn = nalgebra::UnitQuaternion::from_scaled_axis(Vector3::new(c.v[3], c.v[4], c.v[5]) * PERIOD_S);
        let last = self.cart_last;
        self.cart_last = Pose::from_parts((last.translation.vector + step).into(), turn * last.rotation);
        self.cart_cmd = c;
        self.extrapolate_joints();
    }

    /// A lost joint command: the generator goes on from its history at constant acceleration, as
    /// FCI does ("when a packet is lost, FCI assumes a constant acceleration model", libfranka's
    /// `rate_limiting.h`), velocities saturated at the limits. The next command is checked against
    /// the extrapolated history one cycle on, and the state reports it (`q_d`, `dq_d`, `ddq_d`),
    /// which is what libfranka's rate limiter and rt-core's tick continue from.
    fn extrapolate_joints(&mut self) {
        let mut h = self.joint_cmd;
        for j in 0..JOINTS {
            h.v[j] = (h.v[j] + h.a[j] * PERIOD_S).clamp(-self.lim.dq_max_rad_s[j], self.lim.dq_max_rad_s[j]);
            h.x[j] = (h.x[j] + h.v[j] * PERIOD_S).clamp(self.lim.q_min_rad[j], self.lim.q_max_rad[j]);
            h.v[j] = self.as_reported(h.v[j]);
            h.x[j] = self.as_reported(h.x[j]);
        }
        self.joint_cmd = h;
        self.state.q_d_rad = h.x;
    }

    /// The joint generator's history as the state reports it: the FR3's protocol 10 sends it in
    /// floats, and a client plans its next command from what it read. Checked against the
    /// doubles instead, a command its rate limiter holds at the jerk limit would be seen ~100
    /// rad/s³ past it (a float's 1.2e-7 rad at 2.4 rad, differenced three times over 1 ms) and
    /// stopped; so the simulated FR3 keeps the history it reports (docs/franka.md, findings).
    fn as_reported(&self, v: f64) -> f64 {
        if self.cfg.model.protocol() == franka_facts::fci_wire::Protocol::V10 {
            f64::from(v as f32)
        } else {
            v
        }
    }

    fn stop_with(&mut self, reflex: Reflex) {
        self.state.reflex.get_or_insert(reflex);
        self.state.mode = MotionMode::Idle;
        // The brakes hold the arm where it is.
        self.dq = [0.0; JOINTS];
        self.joint_cmd = Differences::at_rest(self.q);
        self.state.q_d_rad = self.q;
    }

    fn accept(&mut self, command: &Command) -> Option<Reflex> {
        match command {
            Command::Idle => {
                self.state.mode = MotionMode::Idle;
                self.joint_cmd = Differences::at_rest(self.q);
                self.state.q_d_rad = self.q;
                None
            }
            Command::JointPositions(qc) => {
                if qc.iter().any(|v| !v.is_finite()) {
                    return Some(Reflex::CommandNotFinite);
                }
                if self.state.mode != MotionMode::JointPosition {
                    if max_abs_diff(qc, &self.q) > START_POSE_TOLERANCE {
                        return Some(Reflex::JointPositionMotionGeneratorStartPoseInvalid);
                    }
                    self.joint_cmd = Differences::at_rest(self.q);
                    self.state.mode = MotionMode::JointPosition;
                }
                self.check_joint_command(qc)
            }
            Command::CartesianPose(pose) => {
                let t = pose.translation.vector;
                if !(t.iter().all(|v| v.is_finite()) && pose.rotation.coords.iter().all(|v| v.is_finite())) {
                    return Some(Reflex::CommandNotFinite);
                }
                if self.state.mode != MotionMode::CartesianPose {
                    let current = forward(&self.q);
                    if franka_facts::kinematics::pose_error(&current, pose).norm() > START_POSE_TOLERANCE {
                        return Some(Reflex::CartesianPositionMotionGeneratorStartPoseInvalid);
                    }
                    self.cart_origin = current;
                    self.cart_last = current;
                    self.cart_cmd = Differences::at_rest([0.0; 6]);
                    self.joint_cmd = Differences::at_rest(self.q);
                    self.state.mode = MotionMode::CartesianPose;
                }
                self.check_cartesian_command(pose)
            }
        }
    }

    /// The joint motion generator's checks, by finite differences of consecutive commands (after
    /// lost commands, against the history it extrapolated: [`Self::extrapolate_joints`]). Twenty
    /// lost commands in a row still stop the arm ([`MAX_LOST_COMMANDS`]).
    fn check_joint_command(&mut self, qc: &[f64; JOINTS]) -> Option<Reflex> {
        let dt = PERIOD_S;
        let h = self.joint_cmd;
        let mut next = h;
        // the velocity each joint may have where the last command left it (the FR3's narrows
        // near its position limits; the Panda's is flat)
        let (v_lo, v_hi) = self.lim.velocity_range(&h.x);
        for j in 0..JOINTS {
            if qc[j] < self.lim.q_min_rad[j] - slack(self.lim.q_min_rad[j])
                || qc[j] > self.lim.q_max_rad[j] + slack(self.lim.q_max_rad[j])
            {
                return Some(Reflex::JointMotionGeneratorPositionLimitsViolation);
            }
            let v = (qc[j] - h.x[j]) / dt;
            let a = (v - h.v[j]) / dt;
            let jerk = (a - h.a[j]) / dt;
            if v > v_hi[j] + slack(self.lim.dq_max_rad_s[j]) || v < v_lo[j] - slack(self.lim.dq_max_rad_s[j]) {
                return Some(Reflex::JointMotionGeneratorVelocityLimitsViolation);
            }
            if a.abs() > self.lim.ddq_max_rad_s2[j] + slack(self.lim.ddq_max_rad_s2[j]) {
                return Some(Reflex::JointMotionGeneratorVelocityDiscontinuity);
            }
            if jerk.abs() > self.lim.dddq_max_rad_s3[j] + slack(self.lim.dddq_max_rad_s3[j]) {
                return Some(Reflex::JointMotionGeneratorAccelerationDiscontinuity);
            }
            next.x[j] = self.as_reported(qc[j]);
            next.v[j] = self.as_reported(v);
            next.a[j] = self.as_reported(a);
        }
        self.joint_cmd = next;
        self.state.q_d_rad = next.x;
        None
    }

    /// The Cartesian generator's checks (after lost commands, against the history it extrapolated:
    /// [`Self::extrapolate_cartesian`]).
    fn check_cartesian_command(&mut self, pose: &Pose) -> Option<Reflex> {
        let dt = PERIOD_S;
        let h = self.cart_cmd;
        // translation, then the rotation increment from the last command
        let dp = pose.translation.vector - self.cart_last.translation.vector;
        let dr = (pose.rotation * self.cart_last.rotation.inverse()).scaled_axis();
        let v = [dp.x / dt, dp.y / dt, dp.z / dt, dr.x / dt, dr.y / dt, dr.z / dt];
        let mut a = [0.0; 6];
        let mut jerk = [0.0; 6];
        for i in 0..6 {
            a[i] = (v[i] - h.v[i]) / dt;
            jerk[i] = (a[i] - h.a[i]) / dt;
        }
        let norm3 = |x: &[f64; 6], o: usize| Vector3::new(x[o], x[o + 1], x[o + 2]).norm();
        let checks = [
            (
                norm3(&v, 0),
                P_DOT_MAX_M_S,
                norm3(&v, 3),
                W_MAX_RAD_S,
                Reflex::CartesianMotionGeneratorVelocityLimitsViolation,
            ),
            (
                norm3(&a, 0),
                P_DDOT_MAX_M_S2,
                norm3(&a, 3),
                W_DOT_MAX_RAD_S2,
                Reflex::CartesianMotionGeneratorVelocityDiscontinuity,
            ),
            (
                norm3(&jerk, 0),
                P_DDDOT_MAX_M_S3,
                norm3(&jerk, 3),
                W_DDOT_MAX_RAD_S3,
                Reflex::CartesianMotionGeneratorAccelerationDiscontinuity,
            ),
        ];
        for (lin, lin_max, rot, rot_max, reflex) in checks {
            if lin > lin_max + slack(lin_max) || rot > rot_max + slack(rot_max) {
                return Some(reflex);
            }
        }
        let ik = IkOptions { max_iterations: 20, tolerance_m: 1e-6, ..IkOptions::default() };
        let Ok(qc) = inverse(pose, &self.joint_cmd.x, &ik) else {
            return Some(Reflex::CartesianMotionGeneratorJointPositionLimitsViolation);
        };
        for j in 0..JOINTS {
            let near_limit = qc[j] <= self.lim.q_min_rad[j] + 1e-9 || qc[j] >= self.lim.q_max_rad[j] - 1e-9;
            if near_limit {
                return Some(Reflex::CartesianMotionGeneratorJointPositionLimitsViolation);
            }
            let vj = (qc[j] - self.joint_cmd.x[j]) / dt;
            if vj.abs() > self.lim.dq_max_rad_s[j] + slack(self.lim.dq_max_rad_s[j]) {
                return Some(Reflex::CartesianMotionGeneratorJointVelocityLimitsViolation);
            }
        }
        let mut next = h;
        next.v = v;
        next.a = a;
        self.cart_cmd = next;
        self.cart_last = *pose;
        let mut jn = self.joint_cmd;
        for j in 0..JOINTS {
            let vj = (qc[j] - jn.x[j]) / dt;
            jn.a[j] = (vj - jn.v[j]) / dt;
            jn.v[j] = vj;
            jn.x[j] = qc[j];
        }
        self.joint_cmd = jn;
        self.state.q_d_rad = qc;
        None
    }

    /// The joint impedance controller and link dynamics: each joint follows the command as a
    /// critically damped second-order system, with the command velocity as feed-forward. The
    /// controller's torque is saturated at 95 % of the joint's limit (minus what gravity takes), as
    /// a real joint controller's is, so the arm can lag a violent command but its own effort never
    /// trips `tau_j_range_violation`.
    fn integrate(&mut self) {
        let wn = 2.0 * core::f64::consts::PI * self.cfg.tracking_bandwidth_hz;
        let h = PERIOD_S / SUBSTEPS as f64;
        let moving = self.state.mode != MotionMode::Idle;
        let (q_d, v_d) = if moving { (self.joint_cmd.x, self.joint_cmd.v) } else { (self.q, [0.0; JOINTS]) };
        let g = gravity_torque(&self.q);
        let mut ddq_last = [0.0; JOINTS];
        if moving || self.dq.iter().any(|v| *v != 0.0) {
            for _ in 0..SUBSTEPS {
                for j in 0..JOINTS {
                    let wanted = wn * wn * (q_d[j] - self.q[j]) + 2.0 * wn * (v_d[j] - self.dq[j]);
                    let room = (0.95 * self.lim.tau_max_nm[j] - g[j].abs()).max(0.0) / JOINT_INERTIA[j];
                    let ddq = wanted.clamp(-room, room);
                    self.dq[j] += ddq * h;
                    self.q[j] += self.dq[j] * h;
                    ddq_last[j] = ddq;
                }
            }
        }
        self.state.time_ns += 1_000_000;
        let g = gravity_torque(&self.q);
        for j in 0..JOINTS {
            self.state.tau_j_nm[j] = g[j] + JOINT_INERTIA[j] * ddq_last[j];
        }
    }

    /// Fills the measured state (with noise) and returns the reflex the measurement raises.
    fn measure(&mut self) -> Option<Reflex> {
        let mut raised = None;
        for j in 0..JOINTS {
            let nq = gauss(&mut self.rng) * self.cfg.q_noise_rad;
            let ndq = gauss(&mut self.rng) * self.cfg.dq_noise_rad_s;
            let ntau = gauss(&mut self.rng) * self.cfg.tau_noise_nm;
            self.state.q_rad[j] = self.q[j] + nq;
            self.state.dq_rad_s[j] = self.dq[j] + ndq;
            self.state.tau_j_nm[j] += ntau;
            if self.q[j] < self.lim.q_min_rad[j] || self.q[j] > self.lim.q_max_rad[j] {
                raised = raised.or(Some(Reflex::JointPositionLimitsViolation));
            }
            if self.dq[j].abs() > self.lim.dq_max_rad_s[j] {
                raised = raised.or(Some(Reflex::JointVelocityViolation));
            }
            if self.state.tau_j_nm[j].abs() > self.lim.tau_max_nm[j] {
                raised = raised.or(Some(Reflex::TauJRangeViolation));
            }
        }
        self.state.o_t_ee = forward(&self.q);
        raised
    }
}

fn slack(limit: f64) -> f64 {
    limit.abs() * CHECK_SLACK + 1e-12
}

fn max_abs_diff(a: &[f64; JOINTS], b: &[f64; JOINTS]) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn arm() -> SimPanda {
        SimPanda::new(SimConfig::default())
    }

    #[test]
    fn a_still_arm_stays_still_and_inside_limits() {
        let mut a = arm();
        for _ in 0..1000 {
            assert_eq!(a.step(Some(&Command::Idle)), None);
        }
        assert!(max_abs_diff(&a.state().q_rad, &Q_HOME_RAD) < 1e-4);
        assert_eq!(a.state().time_ns, 1_000_000_000);
    }

    #[test]
    fn a_step_command_is_a_velocity_limit_reflex() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        a.step(Some(&Command::JointPositions(q)));
        q[0] += 0.01; // 10 rad/s in one cycle
        assert_eq!(
            a.step(Some(&Command::JointPositions(q))),
            Some(Reflex::JointMotionGeneratorVelocityLimitsViolation)
        );
        assert_eq!(a.state().mode, MotionMode::Idle);
        // commands are ignored until recovery
        assert_eq!(a.step(Some(&Command::JointPositions(Q_HOME_RAD))), None);
        assert_eq!(a.state().reflex, Some(Reflex::JointMotionGeneratorVelocityLimitsViolation));
        a.recover().expect("inside limits");
        assert_eq!(a.state().reflex, None);
    }

    #[test]
    fn an_acceleration_jump_is_a_velocity_discontinuity() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        a.step(Some(&Command::JointPositions(q)));
        // 1 rad/s in one cycle from rest: 1000 rad/s^2 on joint 2 (limit 7.5)
        q[1] += 1e-3;
        assert_eq!(a.step(Some(&Command::JointPositions(q))), Some(Reflex::JointMotionGeneratorVelocityDiscontinuity));
    }

    #[test]
    fn a_jerk_jump_is_an_acceleration_discontinuity() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        a.step(Some(&Command::JointPositions(q)));
        // 5 rad/s^2 in one cycle from rest: 5000 rad/s^3 on joint 2 (limit 3750)
        q[1] += 5.0 * 1e-6;
        assert_eq!(
            a.step(Some(&Command::JointPositions(q))),
            Some(Reflex::JointMotionGeneratorAccelerationDiscontinuity)
        );
    }

    #[test]
    fn the_first_command_must_be_the_current_pose() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        q[3] += 0.1;
        assert_eq!(
            a.step(Some(&Command::JointPositions(q))),
            Some(Reflex::JointPositionMotionGeneratorStartPoseInvalid)
        );
    }

    #[test]
    fn commands_outside_the_position_limits_are_refused() {
        let mut a =
            SimPanda::new(SimConfig { start_q_rad: [0.0, 0.0, 0.0, -0.0698, 0.0, 1.0, 0.0], ..SimConfig::default() });
        let mut q = a.state().q_rad;
        q[3] = -0.0698;
        a.step(Some(&Command::JointPositions(q)));
        q[3] = -0.0698 + 1e-7;
        assert_eq!(
            a.step(Some(&Command::JointPositions(q))),
            Some(Reflex::JointMotionGeneratorPositionLimitsViolation)
        );
    }

    #[test]
    fn nan_commands_stop_the_arm() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        q[2] = f64::NAN;
        assert_eq!(a.step(Some(&Command::JointPositions(q))), Some(Reflex::CommandNotFinite));
    }

    #[test]
    fn twenty_lost_commands_in_a_row_stop_the_arm() {
        let mut a = arm();
        a.step(Some(&Command::JointPositions(Q_HOME_RAD)));
        for i in 1..MAX_LOST_COMMANDS {
            assert_eq!(a.step(None), None, "lost command {i}");
        }
        assert_eq!(a.step(None), Some(Reflex::CommunicationConstraintsViolation));
    }

    #[test]
    fn a_few_lost_commands_are_bridged() {
        let mut a = arm();
        let mut q = Q_HOME_RAD;
        for k in 0..200 {
            q[0] = Q_HOME_RAD[0] + 0.2 * (1.0 - (k as f64 * 0.002).cos());
            let lost = k % 50 == 25;
            let c = Command::JointPositions(q);
            assert_eq!(a.step(if lost { None } else { Some(&c) }), None, "cycle {k}");
        }
    }

    #[test]
    fn lost_joint_commands_are_extrapolated_at_constant_acceleration() {
        let traj = |k: u32| {
            let t = f64::from(k) * 1e-3;
            let mut q = Q_HOME_RAD;
            q[1] += 0.5 * t * t; // 1 rad/s^2 on joint 2
            q
        };
        let mut a = arm();
        for k in 0..500 {
            a.step(Some(&Command::JointPositions(traj(k))));
        }
        for k in 500..505 {
            assert_eq!(a.step(None), None);
            // the generator went on along the parabola: its desired angle is the trajectory's
            assert!((a.state().q_d_rad[1] - traj(k)[1]).abs() < 1e-12, "cycle {k}");
        }
        for k in 505..520 {
            assert_eq!(a.step(Some(&Command::JointPositions(traj(k)))), None, "cycle {k}");
        }
        // a command held through the gap is a stop from 0.5 rad/s within 1 ms: refused
        let mut c = arm();
        for k in 0..500 {
            c.step(Some(&Command::JointPositions(traj(k))));
        }
        c.step(None);
        assert_eq!(
            c.step(Some(&Command::JointPositions(traj(499)))),
            Some(Reflex::JointMotionGeneratorVelocityDiscontinuity)
        );
        // a jump over a gap is still a velocity violation
        let mut b = arm();
        b.step(Some(&Command::JointPositions(Q_HOME_RAD)));
        b.step(None);
        let mut far = Q_HOME_RAD;
        far[1] += 0.01; // 5 rad/s over 2 ms
        assert_eq!(
            b.step(Some(&Command::JointPositions(far))),
            Some(Reflex::JointMotionGeneratorVelocityLimitsViolation)
        );
    }

    #[test]
    fn the_arm_follows_a_smooth_joint_motion_with_small_lag() {
        let mut a = arm();
        let mut worst: f64 = 0.0;
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            let mut q = Q_HOME_RAD;
            q[1] += 0.2 * (1.0 - (2.0 * t).cos()); // peak 0.4 rad/s, 0.8 rad/s^2
            assert_eq!(a.step(Some(&Command::JointPositions(q))), None);
            worst = worst.max((a.state().q_rad[1] - q[1]).abs());
        }
        assert!(worst < 5e-3, "tracking error {worst}");
        assert!(worst > 1e-6, "the arm should lag its command a little: {worst}");
    }

    #[test]
    fn cartesian_mode_moves_the_end_effector() {
        let mut a = arm();
        let start = a.state().o_t_ee;
        for k in 0..=1000 {
            let s = k as f64 / 1000.0;
            let blend = 10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5); // minimum jerk
            let mut p = start;
            p.translation.vector.y += 0.05 * blend;
            assert_eq!(a.step(Some(&Command::CartesianPose(p))), None, "cycle {k}");
        }
        for _ in 0..200 {
            let mut p = start;
            p.translation.vector.y += 0.05;
            a.step(Some(&Command::CartesianPose(p)));
        }
        let moved = a.state().o_t_ee.translation.vector - start.translation.vector;
        assert!((moved.y - 0.05).abs() < 1e-3, "moved {moved:?}");
    }

    #[test]
    fn a_cartesian_motion_goes_on_at_constant_acceleration_across_lost_commands() {
        // 8 m/s^2 along y after a 1.6 ms jerk ramp; three commands lost at 40 ms. Differenced
        // naively across the gap, the next command would read as 20 m/s^2 (> 13).
        let mut a = arm();
        let start = a.state().o_t_ee;
        let (mut x, mut v, mut acc) = (0.0, 0.0, 0.0);
        for k in 0..80 {
            acc = f64::min(acc + 5000.0 * 1e-3, 8.0);
            v += acc * 1e-3;
            x += v * 1e-3;
            if (40..43).contains(&k) {
                assert_eq!(a.step(None), None);
                continue;
            }
            let mut p = start;
            p.translation.vector.y += x;
            assert_eq!(a.step(Some(&Command::CartesianPose(p))), None, "cycle {k}");
        }
    }

    #[test]
    fn a_cartesian_jump_is_refused() {
        let mut a = arm();
        let mut p = a.state().o_t_ee;
        a.step(Some(&Command::CartesianPose(p)));
        p.translation.vector.x += 0.01; // 10 m/s
        assert_eq!(
            a.step(Some(&Command::CartesianPose(p))),
            Some(Reflex::CartesianMotionGeneratorVelocityLimitsViolation)
        );
    }

    #[test]
    fn the_same_seed_gives_the_same_measurements() {
        let run = |seed| {
            let mut a = SimPanda::new(SimConfig { seed, ..SimConfig::default() });
            (0..50)
                .map(|_| {
                    a.step(Some(&Command::Idle));
                    a.state().q_rad
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(7), run(7));
        assert_ne!(run(7), run(8));
    }
}
