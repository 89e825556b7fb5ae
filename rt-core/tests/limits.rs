//! No command the tick emits breaks a Panda limit, for any targets; the watchdog holds the arm
//! when targets stop; a full star session stays inside the limits with no reflex.

mod common;
use common::*;
use franka_facts::limits::*;
use motion::operator::{star_session, StarConfig};
use proptest::prelude::*;
use rt_core::frames::{status, TeleopTarget};
use rt_core::limiter::{Goal, JointRateLimiter};
use rt_core::ports::{StreamTargets, TargetInput};
use rt_core::tick::TickConfig;
use sim_backend::faults::FaultPlan;

/// Checks commands as the robot does (finite differences); the first broken limit, if any.
fn first_violation(q0: [f64; JOINTS], cmds: impl IntoIterator<Item = [f64; JOINTS]>) -> Option<String> {
    let (mut prev, mut v_prev, mut a_prev) = (q0, [0.0; JOINTS], [0.0; JOINTS]);
    for (k, q) in cmds.into_iter().enumerate() {
        for j in 0..JOINTS {
            let v = (q[j] - prev[j]) / PERIOD_S;
            let a = (v - v_prev[j]) / PERIOD_S;
            let jerk = (a - a_prev[j]) / PERIOD_S;
            let slack = 1.0 + 1e-6;
            let broken = if !q[j].is_finite() || q[j] < Q_MIN_RAD[j] || q[j] > Q_MAX_RAD[j] {
                Some("position")
            } else if v.abs() > DQ_MAX_RAD_S[j] * slack {
                Some("velocity")
            } else if a.abs() > DDQ_MAX_RAD_S2[j] * slack {
                Some("acceleration")
            } else if jerk.abs() > DDDQ_MAX_RAD_S3[j] * slack {
                Some("jerk")
            } else {
                None
            };
            if let Some(what) = broken {
                return Some(format!("cycle {k}, joint {}: {what} (q {} v {v} a {a} j {jerk})", j + 1, q[j]));
            }
            v_prev[j] = v;
            a_prev[j] = a;
        }
        prev = q;
    }
    None
}

/// A target: anywhere in (and beyond) the joint ranges, sometimes NaN or infinite.
fn any_target() -> impl Strategy<Value = [f64; JOINTS]> {
    let coord = prop_oneof![
        8 => -4.0f64..4.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ];
    proptest::array::uniform7(coord)
}

/// Holds each target for a random number of cycles (1 = a new target every cycle).
fn schedule() -> impl Strategy<Value = Vec<([f64; JOINTS], u16)>> {
    proptest::collection::vec((any_target(), 1u16..400), 1..25)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn the_rate_limiter_never_breaks_a_limit(plan in schedule(), scale in 0.2f64..=1.0, stop_at in proptest::option::of(0usize..3000)) {
        let mut lim = JointRateLimiter::new(Q_HOME_RAD, scale);
        let mut cmds = Vec::new();
        for (target, hold) in &plan {
            for _ in 0..*hold {
                let goal = if stop_at.is_some_and(|s| cmds.len() >= s) { Goal::Stop } else { Goal::Track(*target) };
                cmds.push(lim.step(&goal));
            }
        }
        prop_assert_eq!(first_violation(Q_HOME_RAD, cmds), None);
    }

    #[test]
    fn the_tick_never_commands_a_broken_limit(plan in schedule()) {
        // The same targets through the whole tick and the simulated arm: no reflex ever.
        let mut t = 0u64;
        let targets: Vec<(u64, [f64; JOINTS])> = plan.iter().map(|(q, hold)| { let at = t; t += u64::from(*hold) * 1_000_000; (at, *q) }).collect();
        let ticks = (t / 1_000_000).max(1);
        let run = run_virtual(1, Q_HOME_RAD, ticks, Scripted { targets, next: 0 }, FaultPlan::none(), TickConfig::default());
        prop_assert!(run.result.is_ok(), "{:?}", run.result.err());
        prop_assert_eq!(first_violation(Q_HOME_RAD, run.frames.iter().map(|f| f.q_cmd_rad)), None);
        prop_assert!(run.frames.iter().all(|f| f.reflex == 0));
    }
}

/// Targets at scripted session times.
struct Scripted {
    targets: Vec<(u64, [f64; JOINTS])>,
    next: usize,
}

impl TargetInput for Scripted {
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget> {
        let mut newest = None;
        while let Some((at, q)) = self.targets.get(self.next) {
            if *at > elapsed_ns {
                break;
            }
            newest = Some(TeleopTarget::joint(self.next as u64, *at, *q));
            self.next += 1;
        }
        newest
    }
}

#[test]
fn the_watchdog_holds_the_arm_when_targets_stop() {
    // Targets move joint 1 fast for 600 ms, then stop coming.
    let targets: Vec<(u64, [f64; JOINTS])> = (0..600)
        .map(|k| {
            let mut q = Q_HOME_RAD;
            q[0] += 2.0; // far away: the arm is still accelerating when targets stop
            (k * 1_000_000, q)
        })
        .collect();
    let age_ms = 50;
    let cfg = TickConfig { max_target_age_ns: age_ms * 1_000_000, ..TickConfig::default() };
    let run = run_virtual(3, Q_HOME_RAD, 2000, Scripted { targets, next: 0 }, FaultPlan::none(), cfg);
    assert!(run.result.is_ok(), "{:?}", run.result);
    let f = &run.frames;
    let hold_from = 599 + age_ms as usize + 1;
    assert!(f[..hold_from].iter().all(|fr| fr.status & status::HOLDING == 0), "not holding while targets are fresh");
    assert!(
        f[hold_from..].iter().all(|fr| fr.status & status::HOLDING != 0),
        "holding once the newest target is stale"
    );
    let speed = |k: usize| (f[k].q_cmd_rad[0] - f[k - 1].q_cmd_rad[0]) / PERIOD_S;
    assert!(speed(hold_from) > 1.0, "moving fast when the hold starts: {}", speed(hold_from));
    assert_eq!(
        first_violation(Q_HOME_RAD, f.iter().map(|fr| fr.q_cmd_rad)),
        None,
        "the hold decelerates within the limits"
    );
    assert!(speed(1999).abs() < 1e-9, "at rest at the end: {}", speed(1999));
    assert!(f[1999].q_cmd_rad[0] < Q_HOME_RAD[0] + 2.0, "stopped short of the abandoned target");
    assert_eq!(run.shared.counters.watchdog_trips.load(std::sync::atomic::Ordering::Relaxed), 1);
}

#[test]
fn a_full_star_session_stays_inside_the_limits_with_no_reflex() {
    let stream = star_session(42, &StarConfig::default()).expect("reachable star");
    let run = run_virtual(
        42,
        stream.start_q_rad,
        20_000,
        StreamTargets::new(stream.cursor()),
        FaultPlan::none(),
        TickConfig { limit_scale: 0.9, ..TickConfig::default() },
    );
    assert!(run.result.is_ok(), "{:?}", run.result);
    assert_eq!(run.frames.len(), 20_000);
    assert_eq!(first_violation(stream.start_q_rad, run.frames.iter().map(|f| f.q_cmd_rad)), None);
    for f in &run.frames {
        assert_eq!(f.reflex, 0);
        assert!(within_position_limits(&f.q_rad), "measured q outside the limits at seq {}", f.seq);
        assert_eq!(
            f.status & (status::HOLDING | status::TARGET_CLAMPED | status::TARGET_REJECTED),
            0,
            "seq {}: status {:#x}",
            f.seq,
            f.status
        );
    }
    // the arm followed the operator: the end effector swept the star's width
    let ys: Vec<f64> =
        run.frames.iter().map(|f| franka_facts::kinematics::forward(&f.q_rad).translation.vector.y).collect();
    let span = ys.iter().cloned().fold(f64::MIN, f64::max) - ys.iter().cloned().fold(f64::MAX, f64::min);
    assert!(span > 0.18, "the end effector swept {span} m");
}
