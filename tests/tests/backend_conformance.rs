//! The backend conformance suite on both paths: the simulated Panda directly, and
//! FrankaBackend -> libfranka-rs -> FCI v5 server -> simulated Panda over loopback.

use rt_core::config::Source;
use rt_core::franka::Motion;
use system_tests::conformance::{
    follows_the_path, follows_the_star, follows_the_star_unless_stalled, holds_still, largest_difference,
    reflex_then_recovery, star, star_run, stream_run, try_stream_run_with, CATCH_UP_MS, RESYNC_MS,
};
use system_tests::fci::{cut_by_the_host, FciRig, SimRig, RUNS};

#[test]
fn sim_holds_still() {
    holds_still(&mut SimRig::new());
}

#[test]
fn fci_holds_still() {
    holds_still(&mut FciRig::start(1, |_| {}));
}

/// Read-only monitoring (`Robot::read`): the same contract, and the robot never starts a motion.
#[test]
fn fci_monitoring_holds_still_without_a_motion() {
    let mut rig = FciRig::start(15, |c| c.motion = Motion::Monitor);
    holds_still(&mut rig);
    assert_eq!(rig.server.stats().motions_started, 0);
}

#[test]
fn sim_reflex_then_recovery() {
    reflex_then_recovery(&mut SimRig::new());
}

#[test]
fn fci_reflex_then_recovery() {
    reflex_then_recovery(&mut FciRig::start(2, |_| {}));
}

/// Both paths follow the star within the same tolerance, and each other closely.
#[test]
fn both_paths_follow_the_star_operator_within_the_limits() {
    let sim = star_run(&mut SimRig::new(), 4.0);
    let sim_worst = follows_the_star(&sim, 0, 0.1, &[]);
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start(3, |_| {});
        let fci = match try_stream_run_with(&mut rig, star(4.0), 4.0, Vec::new()) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the star", attempt, &rig, e, 0) => continue,
            Err(_) => return,
        };
        let lost = rig.server.lost_commands_ms();
        let host = rig.host_stalled(fci.report.states_lost);
        let fci_worst = follows_the_star_unless_stalled(&fci, 0, 0.1, (&lost, RESYNC_MS), Some(host.clone()));
        let (apart, compared) = largest_difference(&sim, &fci, &lost, RESYNC_MS);
        eprintln!("run {attempt}: worst distance from the operator: sim {sim_worst:.4} rad, FCI {fci_worst:.4?} rad");
        let stats = rig.server.stats();
        assert_eq!(
            (stats.motions_started, stats.motions_finished),
            (1, 1),
            "the motion ended as the tick asked: {stats:?}"
        );
        // The same session on both paths: libfranka's 100 Hz command filter delays the arm by ~1.6 ms
        // (1.6 mrad at 1 rad/s). Where the real-time run lost a state or a command (a stalled VM does
        // that), the arm held its last command, as the Panda does: the catch-up after it is left out.
        if judged("the star's", attempt, apart, (compared, fci.frames.len()), &host) {
            return;
        }
    }
}

/// Judges run `attempt`'s distance from the direct path (`apart` over `compared` of `frames`):
/// within 5 mrad; false when too few frames were comparable and another run may be made; when
/// the last run has too few, the machine's stalls (`host`) must account for it, and it is said
/// not judged.
fn judged(what: &str, attempt: usize, apart: f64, (compared, frames): (usize, usize), host: &(bool, String)) -> bool {
    eprintln!("run {attempt}: {what} joints {apart:.4} rad apart over {compared} of {frames} frames ({})", host.1);
    if compared >= frames / 2 {
        assert!(apart < 5e-3, "the FCI path strayed {apart:.4} rad from the direct path");
        return true;
    }
    if attempt < RUNS {
        eprintln!("run {attempt} lost too many commands to be judged: running again");
        return false;
    }
    // a path that lost them by its own doing fails; the machine's stalls leave it unjudged
    assert!(host.0, "only {compared} frames compared in each of {RUNS} runs, and not the machine's doing: {}", host.1);
    system_tests::not_judged(&format!(
        "{what} distance from the direct path: only {compared} of {frames} frames compared in each of {RUNS} runs; {}",
        host.1
    ));
    true
}

/// A recorded end-effector path (a person guiding a Panda) through the Cartesian-pose generator,
/// on both paths.
#[test]
fn both_paths_follow_a_recorded_end_effector_path_through_the_cartesian_generator() {
    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../testdata/unimore-symbol17-rec0-6s.csv");
    let source = Source::EePath { path, group: None, time_scale: 1.43 };
    let stream = || {
        rt_core::session::build_stream(&source, 0, std::time::Duration::from_secs(4))
            .expect("the recording loads")
            .expect("a stream")
            .0
    };
    let start = stream().start_q_rad;
    let sim = stream_run(&mut SimRig::at(start), stream(), 4.0);
    let sim_worst = follows_the_path(&sim, 0, 0.01);
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start_at(14, start, |c| c.motion = Motion::CartesianPose);
        let fci = match try_stream_run_with(&mut rig, stream(), 4.0, Vec::new()) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the Cartesian path", attempt, &rig, e, 0) => continue,
            Err(_) => return,
        };
        let lost = rig.server.lost_commands_ms();
        let (apart, compared) = largest_difference(&sim, &fci, &lost, CATCH_UP_MS);
        let host = rig.host_stalled(fci.report.states_lost);
        let stats = rig.server.stats();
        assert_eq!((stats.motions_started, stats.motions_finished), (1, 1), "{stats:?}");
        if judged("the Cartesian path's", attempt, apart, (compared, fci.frames.len()), &host) {
            let fci_worst = follows_the_path(&fci, 0, 0.01);
            eprintln!("worst distance from the path: sim {sim_worst:.4} m, FCI {fci_worst:.4} m");
            return;
        }
    }
}
