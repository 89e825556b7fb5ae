//! The payloads that cross process boundaries over iceoryx2: `#[repr(C)]`, `Copy`,
//! [`ZeroCopySend`], with versioned type names so every process agrees on the layout. Enums cross
//! as integers and are read back with `TryFrom`.

use iceoryx2::prelude::ZeroCopySend;

/// Joints of the Panda.
pub const JOINTS: usize = franka_facts::limits::JOINTS;

/// Bits of [`JointFrame::status`].
pub mod status {
    /// The arm is held: no target yet, or the newest target is older than the watchdog age.
    pub const HOLDING: u32 = 1 << 0;
    /// The measured state was not finite (NaN or infinite); `q_rad`, `dq_rad_s`,
    /// `tau_measured_nm` carry what arrived.
    pub const STATE_INVALID: u32 = 1 << 1;
    /// A target arrived in this tick and was refused (not finite, unknown mode, other mode).
    pub const TARGET_REJECTED: u32 = 1 << 2;
    /// The target in use was outside the joint limits and was clamped.
    pub const TARGET_CLAMPED: u32 = 1 << 3;
    /// The arm stopped with a reflex; see [`super::JointFrame::reflex`].
    pub const REFLEX: u32 = 1 << 4;
    /// The tick woke up more than one period late.
    pub const LATE: u32 = 1 << 5;
    /// A motion generator is running (joint or Cartesian).
    pub const MOTION: u32 = 1 << 6;
    /// The running motion generator is the Cartesian-pose one.
    pub const CARTESIAN: u32 = 1 << 7;
    /// The tick's wake-up came after a gap (lost or stalled states): `period` > 1 ms.
    pub const GAP: u32 = 1 << 8;
    /// The target in use was outside the workspace and was moved into it
    /// ([`crate::envelope`]).
    pub const ENVELOPE_CLAMPED: u32 = 1 << 9;
    /// A target arrived in this tick already older than the watchdog age (its sender's time
    /// against rt-core's clock), or refused by the envelope (a jump, a joint target outside the
    /// workspace): not taken.
    pub const TARGET_STALE_OR_REFUSED: u32 = 1 << 10;
    /// The operator asked the arm to hold (its enable switch released): the motion stops.
    pub const OPERATOR_HOLD: u32 = 1 << 11;
}

/// One reading of the arm, published every tick (1 kHz).
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::JointFrame/v1")]
pub struct JointFrame {
    /// Tick counter, from 0, one per delivered state.
    pub seq: u64,
    /// Robot time of the state, ns (real time: `CLOCK_MONOTONIC` at the cycle's deadline;
    /// virtual clock: since the start).
    pub stamp_ns: u64,
    /// When the frame was handed to iceoryx2, ns on the same clock as `stamp_ns`.
    pub sent_ns: u64,
    /// Measured joint angles, rad.
    pub q_rad: [f64; JOINTS],
    /// Measured joint velocities, rad/s.
    pub dq_rad_s: [f64; JOINTS],
    /// Measured link-side joint torques, Nm.
    pub tau_measured_nm: [f64; JOINTS],
    /// Joint angles commanded for this cycle (Cartesian mode: the robot's IK result), rad.
    pub q_cmd_rad: [f64; JOINTS],
    /// [`status`] bits.
    pub status: u32,
    /// Reflex code (`franka_facts::Reflex` as integer), 0 when none.
    pub reflex: u32,
}

impl JointFrame {
    /// An all-zero frame.
    pub const ZERO: JointFrame = JointFrame {
        seq: 0,
        stamp_ns: 0,
        sent_ns: 0,
        q_rad: [0.0; JOINTS],
        dq_rad_s: [0.0; JOINTS],
        tau_measured_nm: [0.0; JOINTS],
        q_cmd_rad: [0.0; JOINTS],
        status: 0,
        reflex: 0,
    };

    /// The co-design's slot of this reading: robot time in whole milliseconds (`stamp_ns / 1e6`).
    /// Every process derives it the same way, and a state the robot lost (a late cycle) leaves
    /// its slot empty instead of squeezing time: consecutive frames can be more than one slot
    /// apart, never less.
    pub fn slot(&self) -> u64 {
        self.stamp_ns / 1_000_000
    }

    /// The frame's bytes, for byte-for-byte comparisons of streams.
    pub fn to_bytes(&self) -> [u8; core::mem::size_of::<JointFrame>()] {
        // SAFETY: JointFrame is repr(C), Copy, made of u64/f64/u32 fields with no padding
        // (3*8 + 4*56 + 2*4 = 256 bytes, a multiple of its 8-byte alignment).
        unsafe { core::mem::transmute_copy(self) }
    }
}

/// Which motion generator a [`TeleopTarget`] is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum TargetMode {
    /// Joint angles in `q_rad`.
    Joint = 0,
    /// End-effector pose in `o_t_ee`.
    Cartesian = 1,
    /// Stop where the motion is, as fast as the limits allow (the operator released the enable
    /// switch): neither `q_rad` nor `o_t_ee` is read.
    Hold = 2,
}

impl TryFrom<u32> for TargetMode {
    type Error = u32;
    fn try_from(v: u32) -> Result<Self, u32> {
        match v {
            0 => Ok(TargetMode::Joint),
            1 => Ok(TargetMode::Cartesian),
            2 => Ok(TargetMode::Hold),
            other => Err(other),
        }
    }
}

/// Where an operator wants the arm; the tick takes the newest one, passes it through the
/// envelope and rate-limits it.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::TeleopTarget/v2")]
pub struct TeleopTarget {
    /// Sender's counter.
    pub seq: u64,
    /// When the operator's pose was made, ns, on rt-core's clock: `CLOCK_MONOTONIC` for a target
    /// over IPC (the teleop input turns the operator's own clock into it with the offset its
    /// handshake measured), robot time since the start for an in-process source. The watchdog
    /// judges the target's age from it: a target already older than `max-target-age-ms` when it
    /// arrives is refused as stale, and the arm holds once the newest is.
    pub stamp_ns: u64,
    /// [`TargetMode`] as integer.
    pub mode: u32,
    /// Reserved, zero.
    pub reserved: u32,
    /// Joint target, rad (mode `Joint`).
    pub q_rad: [f64; JOINTS],
    /// End-effector target `O_T_EE`, column-major 4x4 (mode `Cartesian`).
    pub o_t_ee: [f64; 16],
}

impl TeleopTarget {
    /// A joint-space target.
    pub fn joint(seq: u64, stamp_ns: u64, q_rad: [f64; JOINTS]) -> Self {
        Self { seq, stamp_ns, mode: TargetMode::Joint as u32, reserved: 0, q_rad, o_t_ee: [0.0; 16] }
    }

    /// A Cartesian target.
    pub fn cartesian(seq: u64, stamp_ns: u64, o_t_ee: [f64; 16]) -> Self {
        Self { seq, stamp_ns, mode: TargetMode::Cartesian as u32, reserved: 0, q_rad: [0.0; JOINTS], o_t_ee }
    }

    /// Hold: stop the motion where it is.
    pub fn hold(seq: u64, stamp_ns: u64) -> Self {
        Self { seq, stamp_ns, mode: TargetMode::Hold as u32, reserved: 0, q_rad: [0.0; JOINTS], o_t_ee: [0.0; 16] }
    }
}

/// Percentiles of a latency histogram, ns.
#[derive(Debug, Clone, Copy, PartialEq, Default, ZeroCopySend, serde::Serialize)]
#[repr(C)]
#[type_name("twinsync::Percentiles/v1")]
pub struct Percentiles {
    /// Median.
    pub p50: u64,
    /// 99th percentile.
    pub p99: u64,
    /// 99.9th percentile.
    pub p999: u64,
    /// Largest.
    pub max: u64,
    /// Samples.
    pub count: u64,
}

/// Health of the real-time loop, published about once a second by a non-RT thread.
#[derive(Debug, Clone, Copy, PartialEq, Default, ZeroCopySend, serde::Serialize)]
#[repr(C)]
#[type_name("twinsync::RtStats/v2")]
pub struct RtStats {
    /// Publication counter.
    pub seq: u64,
    /// Time since the loop started, ns.
    pub uptime_ns: u64,
    /// Ticks run.
    pub ticks: u64,
    /// Frames handed to iceoryx2.
    pub frames_published: u64,
    /// Frames that could not be loaned or sent.
    pub publish_failures: u64,
    /// Ticks that ended after the next tick's deadline.
    pub overruns: u64,
    /// Ticks that woke more than one period late.
    pub late_wakeups: u64,
    /// Wake-up lateness against the absolute deadline.
    pub lateness_ns: Percentiles,
    /// Tick duration, wake-up to command.
    pub tick_ns: Percentiles,
    /// Publish cost per frame (loan, write, send).
    pub publish_ns: Percentiles,
    /// Subscribers attached to the frame service now.
    pub subscribers: u64,
    /// Ticks spent holding (no target or a stale one).
    pub holding_ticks: u64,
    /// Times the watchdog started a hold because targets stopped.
    pub watchdog_trips: u64,
    /// Targets taken.
    pub targets_received: u64,
    /// Targets refused.
    pub targets_rejected: u64,
    /// Targets clamped into the joint limits.
    pub targets_clamped: u64,
    /// Targets refused because they were already older than the watchdog age on arrival.
    pub targets_stale: u64,
    /// Targets moved into the workspace.
    pub targets_outside_workspace: u64,
    /// Targets the envelope refused (a jump, a joint target outside the workspace).
    pub targets_refused_by_envelope: u64,
    /// Holds the operator asked for (enable released).
    pub operator_holds: u64,
    /// States that were not finite.
    pub invalid_states: u64,
    /// Timing samples the stats thread missed (its queue was full).
    pub samples_dropped: u64,
    /// Reflex code, 0 when none.
    pub reflex: u32,
    /// Reserved, zero.
    pub reserved: u32,
}

/// 64-bit FNV-1a over frames' bytes, a frame at a time ([`crate::session::frames_digest`] of a
/// slice): equal digests mean identical streams.
#[derive(Debug, Clone, Copy)]
pub struct FramesDigest(u64);

impl FramesDigest {
    /// The digest of no frames.
    pub fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }

    /// Adds the next frame.
    pub fn add(&mut self, f: &JointFrame) {
        for b in f.to_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// The digest so far.
    pub fn value(&self) -> u64 {
        self.0
    }
}

impl Default for FramesDigest {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_layout_is_fixed() {
        assert_eq!(core::mem::size_of::<JointFrame>(), 256);
        assert_eq!(core::mem::align_of::<JointFrame>(), 8);
        assert_eq!(core::mem::size_of::<TeleopTarget>(), 8 * 2 + 4 * 2 + 8 * 7 + 8 * 16);
    }

    #[test]
    fn modes_cross_as_integers() {
        assert_eq!(TargetMode::try_from(0), Ok(TargetMode::Joint));
        assert_eq!(TargetMode::try_from(1), Ok(TargetMode::Cartesian));
        assert_eq!(TargetMode::try_from(7), Err(7));
    }

    #[test]
    fn frame_bytes_reflect_every_field() {
        let a = JointFrame::ZERO;
        let mut b = a;
        b.reflex = 1;
        assert_ne!(a.to_bytes(), b.to_bytes());
    }

    #[test]
    fn type_names_are_versioned() {
        // SAFETY: type_name is safe to call; it is unsafe only to implement.
        let name = unsafe { <JointFrame as ZeroCopySend>::type_name() };
        assert_eq!(name, "twinsync::JointFrame/v1");
    }
}
