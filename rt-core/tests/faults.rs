//! Faults end or recover as they would on the arm, with a clear error, never a panic, and every
//! frame published before the fault is kept.

mod common;
use common::*;
use franka_facts::limits::{within_position_limits, Q_HOME_RAD};
use franka_facts::Reflex;
use motion::operator::{star_session, StarConfig};
use motion::replay::{load_ee_path_replay, load_joint_replay, EePathOptions, JointReplayOptions};
use rt_core::backend::BackendError;
use rt_core::frames::{status, TeleopTarget};
use rt_core::ports::{StreamTargets, TargetInput};
use rt_core::tick::TickConfig;
use sim_backend::faults::{Fault, FaultEvent, FaultPlan};
use std::sync::atomic::Ordering::Relaxed;

fn star_with(faults: Vec<FaultEvent>, ticks: u64) -> Run {
    let stream =
        star_session(4, &StarConfig { duration_s: ticks as f64 / 1000.0, ..StarConfig::default() }).expect("star");
    run_virtual(
        4,
        stream.start_q_rad,
        ticks,
        StreamTargets::new(stream.cursor()),
        FaultPlan::new(faults),
        TickConfig::default(),
    )
}

#[test]
fn nan_states_are_flagged_and_the_arm_carries_on() {
    let run = star_with(vec![FaultEvent { at_ms: 1500, fault: Fault::NanState { count: 3 } }], 3000);
    assert!(run.result.is_ok(), "{:?}", run.result);
    let invalid: Vec<u64> =
        run.frames.iter().filter(|f| f.status & status::STATE_INVALID != 0).map(|f| f.seq).collect();
    assert_eq!(invalid.len(), 3);
    assert_eq!(run.shared.counters.invalid_states.load(Relaxed), 3);
    assert!(run.frames.iter().all(|f| f.reflex == 0 && f.q_cmd_rad.iter().all(|v| v.is_finite())));
}

#[test]
fn a_short_stall_is_bridged_and_flagged() {
    let run = star_with(vec![FaultEvent { at_ms: 1000, fault: Fault::Stall { cycles: 5 } }], 3000);
    assert!(run.result.is_ok(), "{:?}", run.result);
    let gaps: Vec<_> = run.frames.iter().filter(|f| f.status & status::GAP != 0).collect();
    assert_eq!(gaps.len(), 1);
    assert_eq!(gaps[0].stamp_ns - run.frames[gaps[0].seq as usize - 1].stamp_ns, 6_000_000);
}

#[test]
fn a_long_stall_stops_the_arm_like_the_panda_and_keeps_every_frame() {
    let run = star_with(vec![FaultEvent { at_ms: 1000, fault: Fault::Stall { cycles: 25 } }], 3000);
    match run.result {
        Err(BackendError::Reflex { code, report, .. }) => {
            assert_eq!(code, Reflex::CommunicationConstraintsViolation.code());
            assert_eq!(report.states_delivered as usize, run.frames.len());
        }
        other => panic!("expected communication_constraints_violation, got {other:?}"),
    }
    let last = run.frames.last().expect("frames");
    assert_eq!(last.reflex, Reflex::CommunicationConstraintsViolation.code());
    assert_ne!(last.status & status::REFLEX, 0);
    assert!(run.frames.len() >= 999, "frames before the stall are kept: {}", run.frames.len());
}

#[test]
fn a_dead_link_is_a_lost_link_error() {
    let run = star_with(vec![FaultEvent { at_ms: 500, fault: Fault::DeadLink }], 3000);
    let e = run.result.expect_err("dead link");
    assert!(matches!(e, BackendError::LinkLost { .. }), "{e:?}");
    assert!(e.to_string().contains("link is lost"), "{e}");
    assert_eq!(run.frames.len(), 499);
}

#[test]
fn an_injected_reflex_ends_the_run_with_its_name() {
    let run = star_with(vec![FaultEvent { at_ms: 700, fault: Fault::Reflex(Reflex::CartesianReflex) }], 3000);
    let e = run.result.expect_err("reflex");
    assert!(e.to_string().contains("cartesian_reflex"), "{e}");
    assert_eq!(run.frames.last().map(|f| f.reflex), Some(Reflex::CartesianReflex.code()));
}

/// A target that goes bad after a while: NaN, an unknown mode, then the other motion generator.
struct BadTargets {
    n: u64,
}

impl TargetInput for BadTargets {
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget> {
        self.n += 1;
        let mut q = Q_HOME_RAD;
        q[0] += 0.3;
        Some(match self.n {
            300 => TeleopTarget::joint(self.n, elapsed_ns, [f64::NAN; 7]),
            301 => TeleopTarget { mode: 9, ..TeleopTarget::joint(self.n, elapsed_ns, q) },
            302 => TeleopTarget::cartesian(
                self.n,
                elapsed_ns,
                franka_facts::kinematics::pose_to_array(&franka_facts::kinematics::forward(&Q_HOME_RAD)),
            ),
            // past joint 1's limit (2.8973 rad): clamped to it
            303 => TeleopTarget::joint(self.n, elapsed_ns, {
                q[0] = 3.2;
                q
            }),
            _ if self.n > 303 => return None,
            _ => TeleopTarget::joint(self.n, elapsed_ns, q),
        })
    }
}

#[test]
fn bad_targets_are_refused_and_counted_and_out_of_range_ones_clamped() {
    // the joint limits here, not the envelope (its jump limit would refuse the 2.9 rad turn of
    // the base; tests/envelope.rs has that)
    let envelope = rt_core::envelope::Envelope { max_jump_m: 10.0, max_jump_rad: 10.0, ..Default::default() };
    let cfg = TickConfig { envelope, ..TickConfig::default() };
    let run = run_virtual(5, Q_HOME_RAD, 1500, BadTargets { n: 0 }, FaultPlan::none(), cfg);
    assert!(run.result.is_ok(), "{:?}", run.result);
    let c = &run.shared.counters;
    assert_eq!(c.targets_rejected.load(Relaxed), 3, "NaN, unknown mode, other generator");
    assert_eq!(c.targets_clamped.load(Relaxed), 1);
    assert_eq!(c.targets_refused_by_envelope.load(Relaxed), 0);
    for k in 299..302 {
        assert_ne!(run.frames[k].status & status::TARGET_REJECTED, 0, "frame {k}");
    }
    assert_ne!(run.frames[302].status & status::TARGET_CLAMPED, 0);
    assert!(run.frames.iter().all(|f| f.reflex == 0 && within_position_limits(&f.q_cmd_rad)));
}

#[test]
fn a_recorded_end_effector_path_runs_through_the_cartesian_generator() {
    for time_scale in [1.0, 1.43] {
        let r =
            load_ee_path_replay(&testdata("unimore-symbol17-rec0-6s.csv"), &EePathOptions { group: None, time_scale })
                .expect("path");
        let ticks = r.stream.targets.len() as u64;
        let run = run_virtual(
            6,
            r.stream.start_q_rad,
            ticks,
            StreamTargets::new(r.stream.cursor()),
            FaultPlan::none(),
            TickConfig::default(),
        );
        assert!(run.result.is_ok(), "time scale {time_scale}: {:?}", run.result);
        assert!(run.frames.iter().all(|f| f.status & status::CARTESIAN != 0 && f.reflex == 0));
        // the tool followed the recorded path closely (the limiter adds a few ms of lag)
        let mut worst: f64 = 0.0;
        for (f, t) in run.frames.iter().zip(r.stream.targets.iter()).skip(200) {
            let motion::targets::Target::Cartesian(p) = t.target else { unreachable!() };
            let at = franka_facts::kinematics::forward(&f.q_rad).translation.vector;
            worst = worst.max((at - p.translation.vector).norm());
        }
        assert!(worst < 0.01, "time scale {time_scale}: worst tracking error {worst} m");
    }
}

#[test]
fn a_six_joint_recording_replays_with_its_gaps_filled_and_reported() {
    let r = load_joint_replay(&testdata("schunk-run1.csv"), &JointReplayOptions::default()).expect("schunk run");
    assert_eq!(r.filled_joints, vec![7]);
    assert!((r.report.median_interval_ms - 4.0).abs() < 1e-9, "{}", r.report);
    assert!(r.report.irregular);
    let ticks = r.stream.targets.len() as u64;
    let run = run_virtual(
        7,
        r.stream.start_q_rad,
        ticks,
        StreamTargets::new(r.stream.cursor()),
        FaultPlan::none(),
        TickConfig::default(),
    );
    assert!(run.result.is_ok(), "{:?}", run.result);
    // the Schunk's joint 4 leaves the Panda's range: those targets are clamped, never followed
    assert!(run.shared.counters.targets_clamped.load(Relaxed) > 0);
    assert!(run.frames.iter().all(|f| within_position_limits(&f.q_cmd_rad) && f.reflex == 0));
}

/// A whole session (as `rt-core` runs it) from a TOML config.
fn session(toml: &str) -> rt_core::session::SessionSummary {
    let file = rt_core::config::FileConfig::parse(toml, std::path::Path::new("t.toml")).expect("toml");
    let s = rt_core::config::Settings::from_file_config(&file).expect("valid");
    rt_core::session::run_session(&s, std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false))).expect("session")
}

#[test]
fn auto_recovery_clears_a_reflex_and_the_session_goes_on() {
    let toml = "[session]\nduration = \"3s\"\nclock = \"virtual\"\nseed = 8\n[control]\nauto-recover = 1\n[ipc]\nenabled = false\n\
                [[faults]]\nkind = \"reflex\"\nat-ms = 1000\nreflex = \"cartesian_reflex\"\n[[faults]]\nkind = \"reflex\"\nat-ms = 2000\nreflex = \"cartesian_reflex\"\n";
    let summary = session(toml);
    // the first reflex is recovered from, the second (past the budget of one) ends the session
    assert_eq!(summary.reflexes_recovered, vec!["cartesian_reflex"]);
    assert_eq!(summary.end, "reflex");
    assert!(summary.ticks > 1990 && summary.ticks < 2010, "ran on after the first reflex: {} ticks", summary.ticks);
}

#[test]
fn after_recovering_from_a_long_stall_the_motion_restarts_cleanly() {
    // regression: rt-bench on this VM saw joint_position_motion_generator_start_pose_invalid
    // right after recovering from communication_constraints_violation
    let toml = "[session]\nduration = \"4s\"\nclock = \"virtual\"\nseed = 8\n[control]\nauto-recover = 5\n[ipc]\nenabled = false\n\
                [[faults]]\nkind = \"stall\"\nat-ms = 1500\ncycles = 30\n";
    let summary = session(toml);
    assert_eq!(summary.reflexes_recovered, vec!["communication_constraints_violation"]);
    assert_eq!(summary.end, "finished", "{:?}", summary.error);
}

#[test]
fn states_lost_before_a_recovered_reflex_are_still_counted() {
    // regression: the session's summary took the counts of its last run only, so a stall that
    // ended in a recovered reflex vanished from states_lost (found by
    // tools/bench/demo_under_stalls.py: the agent saw 410 states lost, rt-core said 42)
    let toml = "[session]\nduration = \"4s\"\nclock = \"virtual\"\nseed = 8\n[control]\nauto-recover = 5\n[ipc]\nenabled = false\n\
                [[faults]]\nkind = \"stall\"\nat-ms = 1000\ncycles = 30\n[[faults]]\nkind = \"stall\"\nat-ms = 2500\ncycles = 25\n\
                [[faults]]\nkind = \"drop-states\"\nat-ms = 3500\ncount = 3\n";
    let summary = session(toml);
    assert_eq!(summary.reflexes_recovered.len(), 2, "{:?}", summary.reflexes_recovered);
    assert_eq!(summary.end, "finished", "{:?}", summary.error);
    assert_eq!(summary.states_lost, 30 + 25 + 3, "both stalls and the dropped states");
}

/// One far joint target from 500 ms on.
struct LateTarget;

impl TargetInput for LateTarget {
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget> {
        let mut q = Q_HOME_RAD;
        q[0] += 1.0;
        (elapsed_ns >= 500_000_000).then(|| TeleopTarget::joint(1, elapsed_ns, q))
    }
}

#[test]
fn a_motion_that_starts_right_after_a_gap_starts_at_the_current_pose() {
    // regression: the limiter was advanced over the gap at motion start, and the first command
    // was 10 ms of motion away from the arm: joint_position_motion_generator_start_pose_invalid
    let faults = FaultPlan::new(vec![FaultEvent { at_ms: 495, fault: Fault::DropStates { count: 12 } }]);
    let run = run_virtual(9, Q_HOME_RAD, 2000, LateTarget, faults, TickConfig::default());
    assert!(run.result.is_ok(), "{:?}", run.result);
    let moved = run.frames.last().map(|f| f.q_cmd_rad[0] - Q_HOME_RAD[0]).unwrap_or_default();
    assert!(moved > 0.5, "the arm moved towards the target: {moved}");
}

/// The simulated FR3 (its limits, and the tick planning within them): the star runs to its end
/// without a reflex. Planned within the Panda's limits instead, it stopped: the FR3's jerk limit
/// is 5000 rad/s³ on every joint, the Panda's joint 1 is 7500.
#[test]
fn the_star_runs_on_the_simulated_fr3_within_its_limits() {
    let toml = "[session]\nduration = \"5s\"\nclock = \"virtual\"\nseed = 3\nsource = \"star\"\n[robot]\nmodel = \"fr3\"\n[ipc]\nenabled = false\n";
    let summary = session(toml);
    assert_eq!((summary.end, summary.robot_model), ("finished", "fr3"), "{summary:?}");
    assert!(summary.ticks >= 4999, "{} ticks", summary.ticks);
}
