//! The robot's UDP state, once per 1 ms cycle: libfranka's `research_interface::robot::RobotState`.
//!
//! Both protocols carry the same fields in the same order. Protocol 5 (Panda) writes every real
//! as a double (2373 bytes: two IP fragments a millisecond on a 1500-byte MTU); protocol 10 (FR3)
//! writes them as floats, adds two accelerometer arrays after `dtheta` and sends
//! `control_command_success_rate` as a float too (1377 bytes).

use super::bytes::{Reader, Writer};
use super::{Protocol, ERROR_COUNT};

/// The part of the robot state the simulation fills; the rest goes out as zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WireState {
    /// Robot time, ms.
    pub message_id: u64,
    /// Measured `O_T_EE`.
    pub o_t_ee: [f64; 16],
    /// `O_T_EE` of the desired joint angles.
    pub o_t_ee_d: [f64; 16],
    /// Last commanded `O_T_EE`.
    pub o_t_ee_c: [f64; 16],
    /// Last commanded end-effector twist, and its rate.
    pub o_dp_ee_c: [[f64; 6]; 2],
    /// Measured link-side torques, Nm.
    pub tau_j: [f64; 7],
    /// Measured joint angles, rad.
    pub q: [f64; 7],
    /// Desired joint angles (the last accepted command), rad.
    pub q_d: [f64; 7],
    /// Measured joint velocities, rad/s.
    pub dq: [f64; 7],
    /// Desired joint velocities, rad/s.
    pub dq_d: [f64; 7],
    /// Desired joint accelerations, rad/s^2.
    pub ddq_d: [f64; 7],
    /// Estimated external torques, Nm.
    pub tau_ext: [f64; 7],
    /// Joints whose external torque is above the contact threshold.
    pub joint_contact: [bool; 7],
    /// Joints whose external torque is above the collision threshold.
    pub joint_collision: [bool; 7],
    /// `MotionGeneratorMode`.
    pub generator_mode: u8,
    /// `ControllerMode`.
    pub controller_mode: u8,
    /// Errors active now, by libfranka index.
    pub errors: [bool; ERROR_COUNT],
    /// Errors that stopped the last motion, by libfranka index.
    pub reflex_reason: [bool; ERROR_COUNT],
    /// `RobotMode`.
    pub robot_mode: u8,
    /// Share of the last 100 cycles whose command arrived.
    pub control_command_success_rate: f64,
}

const IDENTITY: [f64; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

/// Reals before `q_d`: six 4x4 frames, 26 of end effector and load, 4 of elbow, `tau_J`,
/// `tau_J_d`, `dtau_J` and `q`.
const REALS_BEFORE_Q_D: usize = 6 * 16 + 26 + 4 + 4 * 7;
/// Accelerometer readings per array on protocol 10: six links (joint 7 has none), x, y, z.
pub const ACCELEROMETER_REALS: usize = 6 * 3;

impl WireState {
    /// Writes the datagram of protocol `p` into the front of `out`; its length.
    pub fn encode(&self, p: Protocol, out: &mut [u8; super::MAX_STATE_BYTES]) -> usize {
        let wide = p == Protocol::V5;
        let mut w = Writer::new(&mut out[..p.state_bytes()], wide);
        w.u64(self.message_id);
        w.reals(&self.o_t_ee);
        w.reals(&self.o_t_ee_d);
        for _ in 0..4 {
            w.reals(&IDENTITY); // F_T_EE, EE_T_K, F_T_NE, NE_T_EE
        }
        w.reals(&[0.0; 1 + 9 + 3 + 1 + 9 + 3]); // end effector and load: none
        w.reals(&[self.q[2], -1.0]); // elbow: joint 3 and the sign of joint 4
        w.reals(&[self.q_d[2], -1.0]);
        w.reals(&self.tau_j);
        w.reals(&self.tau_j); // tau_J_d: gravity-compensated, the controller tracks the measurement
        w.reals(&[0.0; 7]); // dtau_J
        w.reals(&self.q);
        w.reals(&self.q_d);
        w.reals(&self.dq);
        w.reals(&self.dq_d);
        w.reals(&self.ddq_d);
        w.flags(&self.joint_contact);
        w.reals(&[0.0; 6]);
        w.flags(&self.joint_collision);
        w.reals(&[0.0; 6]);
        w.reals(&self.tau_ext);
        w.reals(&[0.0; 6 + 6 + 6 + 3]); // O_F_ext_hat_K, K_F_ext_hat_K, O_dP_EE_d, O_ddP_O
        w.reals(&[self.q_d[2], -1.0, 0.0, 0.0, 0.0, 0.0]); // elbow_c, delbow_c, ddelbow_c
        w.reals(&self.o_t_ee_c);
        w.reals(&self.o_dp_ee_c[0]);
        w.reals(&self.o_dp_ee_c[1]);
        w.reals(&self.q); // theta: motor side = link side (rigid joints)
        w.reals(&self.dq);
        if p == Protocol::V10 {
            // accelerometer_top, accelerometer_bottom: the simulation has no link accelerometers
            w.reals(&[0.0; 2 * ACCELEROMETER_REALS]);
        }
        w.u8(self.generator_mode);
        w.u8(self.controller_mode);
        for b in self.errors.iter().chain(self.reflex_reason.iter()) {
            w.u8(u8::from(*b));
        }
        w.u8(self.robot_mode);
        w.real(self.control_command_success_rate);
        debug_assert_eq!(w.at, p.state_bytes());
        w.at
    }
}

/// The protocol, `message_id` and desired joint angles `q_d` of a state datagram (what a minimal
/// client needs to answer it); `None` for a datagram of neither protocol's size.
pub fn peek_state(b: &[u8]) -> Option<(Protocol, u64, [f64; 7])> {
    let p = Protocol::ALL.into_iter().find(|p| p.state_bytes() == b.len())?;
    let wide = p == Protocol::V5;
    let message_id = u64::from_le_bytes(b.get(..8)?.try_into().ok()?);
    let at = 8 + REALS_BEFORE_Q_D * if wide { 8 } else { 4 };
    Some((p, message_id, Reader::new(b.get(at..)?).reals::<7>(wide)))
}

#[cfg(test)]
mod tests {
    use super::super::{controller_mode, generator_mode, robot_mode, MAX_STATE_BYTES};
    use super::*;

    fn state() -> WireState {
        WireState {
            message_id: 0x0102_0304_0506_0708,
            o_t_ee: [0.0; 16],
            o_t_ee_d: [0.0; 16],
            o_t_ee_c: [0.0; 16],
            o_dp_ee_c: [[0.0; 6]; 2],
            tau_j: [0.0; 7],
            q: [0.0; 7],
            q_d: [0.0; 7],
            dq: [0.0; 7],
            dq_d: [0.0; 7],
            ddq_d: [0.0; 7],
            tau_ext: [0.0; 7],
            joint_contact: [false; 7],
            joint_collision: [false; 7],
            generator_mode: generator_mode::JOINT_POSITION,
            controller_mode: controller_mode::JOINT_IMPEDANCE,
            errors: [false; ERROR_COUNT],
            reflex_reason: [false; ERROR_COUNT],
            robot_mode: robot_mode::MOVE,
            control_command_success_rate: 0.5,
        }
    }

    #[test]
    fn the_panda_state_is_laid_out_as_libfranka_0_9_reads_it() {
        let mut s = state();
        s.q[0] = 1.5;
        s.reflex_reason[25] = true;
        let mut b = [0u8; MAX_STATE_BYTES];
        assert_eq!(s.encode(Protocol::V5, &mut b), 2373);
        assert_eq!(&b[..8], &0x0102_0304_0506_0708u64.to_le_bytes());
        // q right after dtau_J: 8 + 147 doubles
        let q_at = 8 + (REALS_BEFORE_Q_D - 7) * 8;
        assert_eq!(f64::from_le_bytes(b[q_at..q_at + 8].try_into().expect("8 bytes")), 1.5);
        let modes_at = 2373 - 8 - 1 - 2 * ERROR_COUNT - 2;
        assert_eq!(b[modes_at], generator_mode::JOINT_POSITION);
        assert_eq!(b[modes_at + 2 + ERROR_COUNT + 25], 1);
        assert_eq!(b[2373 - 9], robot_mode::MOVE);
        assert_eq!(f64::from_le_bytes(b[2373 - 8..2373].try_into().expect("8 bytes")), 0.5);
        s.q_d[6] = -0.25;
        let n = s.encode(Protocol::V5, &mut b);
        assert_eq!(
            peek_state(&b[..n]).map(|(p, id, q_d)| (p, id, q_d[6])),
            Some((Protocol::V5, 0x0102_0304_0506_0708, -0.25))
        );
        assert_eq!(peek_state(&b[1..n]), None);
    }

    #[test]
    fn the_fr3_state_is_in_floats_with_its_accelerometers_as_libfranka_0_21_reads_it() {
        let mut s = state();
        s.q[0] = 1.5;
        s.dq[6] = -0.125;
        s.reflex_reason[25] = true;
        let mut b = [0u8; MAX_STATE_BYTES];
        assert_eq!(s.encode(Protocol::V10, &mut b), 1377);
        assert_eq!(&b[..8], &0x0102_0304_0506_0708u64.to_le_bytes());
        let f32_at = |at: usize| f32::from_le_bytes(b[at..at + 4].try_into().expect("4 bytes"));
        let q_at = 8 + (REALS_BEFORE_Q_D - 7) * 4;
        assert_eq!(f32_at(q_at), 1.5);
        // dtheta (= dq) ends right before the 36 accelerometer floats
        let tail = 2 + 2 * ERROR_COUNT + 1 + 4;
        let dtheta_end = 1377 - tail - 2 * ACCELEROMETER_REALS * 4;
        assert_eq!(f32_at(dtheta_end - 4), -0.125);
        let modes_at = 1377 - tail;
        assert_eq!(b[modes_at], generator_mode::JOINT_POSITION);
        assert_eq!(b[modes_at + 2 + ERROR_COUNT + 25], 1);
        assert_eq!(b[1377 - 5], robot_mode::MOVE);
        assert_eq!(f32_at(1377 - 4), 0.5);
        s.q_d[6] = -0.25;
        let n = s.encode(Protocol::V10, &mut b);
        assert_eq!(
            peek_state(&b[..n]).map(|(p, id, q_d)| (p, id, q_d[6])),
            Some((Protocol::V10, 0x0102_0304_0506_0708, -0.25))
        );
    }
}
