//! The host's UDP command for one cycle: libfranka's `research_interface::robot::RobotCommand`,
//! echoing the `message_id` of the state it answers.
//!
//! The same doubles on both protocols (the motion generator's command and the torques); protocol
//! 10 adds `torque_command_finished` at the end (370 bytes on 5, 371 on 10).

use super::bytes::{Reader, Writer};
use super::Protocol;

/// The host's UDP command for one cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotCommand {
    /// The `message_id` of the state this answers.
    pub message_id: u64,
    /// Commanded joint angles, rad.
    pub q_c: [f64; 7],
    /// Commanded joint velocities, rad/s.
    pub dq_c: [f64; 7],
    /// Commanded `O_T_EE`, column-major.
    pub o_t_ee_c: [f64; 16],
    /// Whether this is the motion's last command.
    pub motion_finished: bool,
}

impl RobotCommand {
    /// Reads a datagram of protocol `p`; `None` unless it is exactly one command with valid
    /// booleans.
    pub fn parse(b: &[u8], p: Protocol) -> Option<Self> {
        if b.len() != p.command_bytes() {
            return None;
        }
        let mut r = Reader::new(b);
        let message_id = r.u64();
        let q_c = r.f64s::<7>();
        let dq_c = r.f64s::<7>();
        let o_t_ee_c = r.f64s::<16>();
        let _o_dp_ee_c = r.f64s::<6>();
        let _elbow_c = r.f64s::<2>();
        let _valid_elbow = r.bool()?;
        let motion_finished = r.bool()?;
        let _tau_j_d = r.f64s::<7>();
        if p == Protocol::V10 {
            let _torque_command_finished = r.bool()?;
        }
        Some(Self { message_id, q_c, dq_c, o_t_ee_c, motion_finished })
    }

    /// Writes the datagram of protocol `p` into the front of `out`; its length (what a client
    /// sends; used by tests of the server and by `fci-latency`).
    pub fn encode(&self, p: Protocol, out: &mut [u8; super::MAX_COMMAND_BYTES]) -> usize {
        let n = p.command_bytes();
        out[..n].fill(0);
        let mut w = Writer::new(&mut out[..n], true);
        w.u64(self.message_id);
        w.reals(&self.q_c);
        w.reals(&self.dq_c);
        w.reals(&self.o_t_ee_c);
        w.reals(&[0.0; 6 + 2]);
        w.u8(0);
        w.u8(u8::from(self.motion_finished));
        w.reals(&[0.0; 7]); // tau_J_d
        if p == Protocol::V10 {
            w.u8(0); // torque_command_finished
        }
        debug_assert_eq!(w.at, n);
        n
    }
}

#[cfg(test)]
mod tests {
    use super::super::MAX_COMMAND_BYTES;
    use super::*;

    const IDENTITY: [f64; 16] = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];

    #[test]
    fn commands_round_trip_on_both_protocols_and_bad_datagrams_are_refused() {
        let c = RobotCommand {
            message_id: 42,
            q_c: [0.1, 0.2, 0.3, -1.0, 0.5, 1.6, 0.7],
            dq_c: [0.0; 7],
            o_t_ee_c: IDENTITY,
            motion_finished: true,
        };
        for (p, len) in [(Protocol::V5, 370), (Protocol::V10, 371)] {
            let mut b = [0u8; MAX_COMMAND_BYTES];
            assert_eq!(c.encode(p, &mut b), len);
            assert_eq!(RobotCommand::parse(&b[..len], p), Some(c), "{p:?}");
            assert_eq!(RobotCommand::parse(&b[..len - 1], p), None);
            let mut bad = b;
            bad[8 + (7 + 7 + 16 + 6 + 2) * 8 + 1] = 7; // motion_finished is neither 0 nor 1
            assert_eq!(RobotCommand::parse(&bad[..len], p), None);
        }
        // one protocol's command is not the other's
        let mut b = [0u8; MAX_COMMAND_BYTES];
        let n = c.encode(Protocol::V5, &mut b);
        assert_eq!(RobotCommand::parse(&b[..n], Protocol::V10), None);
        let mut bad = b;
        let n = c.encode(Protocol::V10, &mut bad);
        bad[n - 1] = 2; // torque_command_finished
        assert_eq!(RobotCommand::parse(&bad[..n], Protocol::V10), None);
    }
}
