//! The envelope in the tick, on the virtual clock: a path that leaves the workspace is clamped
//! and the arm stays inside; a jump between consecutive targets is refused and the arm holds;
//! the teleop speed cap holds; a target already older than the watchdog age is refused; the
//! operator's hold stops the motion in the cycle it arrives.

mod common;
use common::*;
use franka_facts::kinematics::pose_to_array;
use franka_facts::kinematics::{forward, Pose};
use franka_facts::limits::Q_HOME_RAD;
use rt_core::envelope::{Envelope, Workspace};
use rt_core::frames::{status, TeleopTarget};
use rt_core::ports::{StampClock, TargetInput};
use rt_core::tick::TickConfig;
use sim_backend::faults::FaultPlan;
use std::sync::atomic::Ordering::Relaxed;

/// Cartesian targets from a function of session time, one every `every_ms`.
struct Path<F: FnMut(u64) -> Option<TeleopTarget>> {
    f: F,
    clock: StampClock,
}

impl<F: FnMut(u64) -> Option<TeleopTarget>> TargetInput for Path<F> {
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget> {
        (self.f)(elapsed_ns)
    }
    fn stamp_clock(&self) -> StampClock {
        self.clock
    }
}

fn home() -> Pose {
    forward(&Q_HOME_RAD)
}

fn shifted(dx: f64, dy: f64, dz: f64) -> Pose {
    let mut p = home();
    p.translation.vector += nalgebra::Vector3::new(dx, dy, dz);
    p
}

fn ee(q: &[f64; 7]) -> nalgebra::Vector3<f64> {
    forward(q).translation.vector
}

#[test]
fn a_path_that_leaves_the_workspace_is_clamped_and_the_arm_stays_inside() {
    let h = home().translation.vector;
    // a box whose +x wall is 5 cm in front of the home pose; the hand goes 20 cm past it
    let envelope = Envelope {
        workspace: Workspace { min_m: [-0.85, -0.85, 0.05], max_m: [h.x + 0.05, 0.85, 1.2], ..Workspace::default() },
        ..Envelope::default()
    };
    let input = Path {
        f: |t: u64| {
            (t.is_multiple_of(8_000_000)).then(|| {
                let s = (t as f64 / 1e9 / 2.0).min(1.0); // 25 cm in 2 s
                TeleopTarget::cartesian(t, t, pose_to_array(&shifted(0.25 * s, 0.0, 0.0)))
            })
        },
        clock: StampClock::Elapsed,
    };
    let run =
        run_virtual(1, Q_HOME_RAD, 4000, input, FaultPlan::none(), TickConfig { envelope, ..TickConfig::default() });
    assert!(run.result.is_ok(), "{:?}", run.result);
    let wall = h.x + 0.05;
    let furthest = run.frames.iter().map(|f| ee(&f.q_rad).x).fold(f64::MIN, f64::max);
    assert!(furthest <= wall + 1e-3, "the arm reached x = {furthest:.4} m, the wall is at {wall:.4} m");
    assert!(furthest >= wall - 5e-3, "it went up to the wall: {furthest:.4}");
    let c = &run.shared.counters;
    let outside = c.targets_outside_workspace.load(Relaxed);
    assert!(outside > 200, "every target past the wall was counted: {outside}");
    assert_eq!(c.targets_refused_by_envelope.load(Relaxed), 0, "clamped, not refused");
    assert!(run.frames.iter().any(|f| f.status & status::ENVELOPE_CLAMPED != 0));
}

#[test]
fn a_jump_between_consecutive_targets_is_refused_and_the_arm_holds() {
    let input = Path {
        f: |t: u64| {
            let k = t / 8_000_000;
            (t.is_multiple_of(8_000_000) && k <= 100).then(|| {
                // 1 mm a target, then one 20 cm away (a tracker's glitch), then on as before
                let p = if k == 50 { shifted(0.2, 0.0, 0.0) } else { shifted(0.001 * k as f64, 0.0, 0.0) };
                TeleopTarget::cartesian(k, t, pose_to_array(&p))
            })
        },
        clock: StampClock::Elapsed,
    };
    let run = run_virtual(1, Q_HOME_RAD, 1500, input, FaultPlan::none(), TickConfig::default());
    let c = &run.shared.counters;
    assert_eq!(c.targets_refused_by_envelope.load(Relaxed), 1, "the glitch alone");
    let h = home().translation.vector;
    let furthest = run.frames.iter().map(|f| ee(&f.q_rad).x - h.x).fold(f64::MIN, f64::max);
    assert!(furthest < 0.11, "the arm never went for the jump: {furthest:.4} m");
    assert_ne!(run.frames[400].status & status::TARGET_STALE_OR_REFUSED, 0, "frame of the glitch");
}

#[test]
fn the_teleop_speed_cap_holds_on_a_far_target() {
    let envelope = Envelope { max_jump_m: 1.0, ..Envelope::default() };
    let input = Path {
        f: |t: u64| {
            (t.is_multiple_of(8_000_000)).then(|| TeleopTarget::cartesian(t, t, pose_to_array(&shifted(0.0, 0.3, 0.0))))
        },
        clock: StampClock::Elapsed,
    };
    let run =
        run_virtual(1, Q_HOME_RAD, 2000, input, FaultPlan::none(), TickConfig { envelope, ..TickConfig::default() });
    let fastest =
        run.frames.windows(2).map(|w| (ee(&w[1].q_cmd_rad) - ee(&w[0].q_cmd_rad)).norm() / 1e-3).fold(0.0, f64::max);
    assert!(
        fastest <= envelope.max_speed_m_s * (1.0 + 1e-3),
        "{fastest:.3} m/s against a cap of {}",
        envelope.max_speed_m_s
    );
    assert!(fastest > 0.5 * envelope.max_speed_m_s / 3f64.sqrt(), "it moved: {fastest:.3} m/s");
    let moved = ee(&run.frames[run.frames.len() - 1].q_rad).y - home().translation.vector.y;
    assert!((moved - 0.3).abs() < 2e-3, "and got there: {moved:.4} m");
}

#[test]
fn a_target_already_older_than_the_watchdog_age_is_refused_as_stale() {
    // stamps on the monotonic clock, 80 ms old when they arrive (the watchdog's age is 50 ms)
    let input = Path {
        f: |t: u64| {
            (t.is_multiple_of(8_000_000)).then(|| {
                let now = franka_facts::clock::monotonic_ns();
                TeleopTarget::cartesian(t, now - 80_000_000, pose_to_array(&shifted(0.05, 0.0, 0.0)))
            })
        },
        clock: StampClock::Monotonic,
    };
    let run = run_virtual(1, Q_HOME_RAD, 500, input, FaultPlan::none(), TickConfig::default());
    let c = &run.shared.counters;
    assert_eq!(c.targets_stale.load(Relaxed), c.targets_received.load(Relaxed));
    assert!(c.targets_stale.load(Relaxed) > 50);
    assert!(run.frames.iter().all(|f| f.status & status::HOLDING != 0), "never followed");
    let moved = run.frames.iter().map(|f| (ee(&f.q_rad) - home().translation.vector).norm()).fold(0.0, f64::max);
    assert!(moved < 1e-3, "the arm did not move: {moved:.2e} m");
}

#[test]
fn the_operators_hold_stops_the_motion_in_the_cycle_it_arrives() {
    let input = Path {
        f: |t: u64| {
            let ms = t / 1_000_000;
            match ms {
                0..=599 if ms.is_multiple_of(8) => {
                    Some(TeleopTarget::cartesian(ms, t, pose_to_array(&shifted(0.0, 0.3, 0.0))))
                }
                600..=1199 if ms.is_multiple_of(8) => Some(TeleopTarget::hold(ms, t)),
                _ => None,
            }
        },
        clock: StampClock::Elapsed,
    };
    let envelope = Envelope { max_jump_m: 1.0, ..Envelope::default() };
    let run =
        run_virtual(1, Q_HOME_RAD, 1200, input, FaultPlan::none(), TickConfig { envelope, ..TickConfig::default() });
    let speed = |k: usize| (ee(&run.frames[k + 1].q_cmd_rad) - ee(&run.frames[k].q_cmd_rad)).norm() / 1e-3;
    assert!(speed(598) > 0.2, "moving before the hold: {:.3} m/s", speed(598));
    assert_ne!(run.frames[600].status & status::OPERATOR_HOLD, 0, "held in the cycle the hold arrived");
    assert_eq!(run.frames[599].status & status::OPERATOR_HOLD, 0);
    // from there it brakes (never faster than at the hold; the jerk-limited stop settles with a
    // few micrometres a cycle of ringing), and comes to rest
    let at_hold = speed(600);
    for k in 600..1150 {
        assert!(speed(k) <= at_hold + 1e-9, "cycle {k}: {:.4} m/s, at the hold {at_hold:.4}", speed(k));
    }
    assert!(speed(700) < 0.5 * at_hold, "braking: {:.4} m/s 100 ms on", speed(700));
    assert!(speed(1150) < 1e-6);
    assert_eq!(run.shared.counters.operator_holds.load(Relaxed), 75);
}
