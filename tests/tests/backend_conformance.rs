//! The backend conformance suite on three paths: the simulated Panda directly;
//! FrankaBackend -> libfranka-rs -> FCI protocol 5 server -> simulated Panda; and
//! Fr3Backend -> franka-rs -> FCI protocol 10 server -> simulated FR3, over loopback.

use rt_core::config::Source;
use rt_core::franka::Motion;
use system_tests::conformance::{
    follows_the_path, follows_the_star, holds_still, largest_difference, reflex_then_recovery, star, star_run,
    stream_run, try_stream_run_with, StarRun,
};
use system_tests::fci::{cut_by_the_host, run_again, FciRig, RobotModel, SimRig, RUNS};
use system_tests::replayed_losses::{commands_lost_unseen, losses_of};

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
fn fr3_holds_still() {
    holds_still(&mut FciRig::start_fr3(28, |_| {}));
}

#[test]
fn fr3_reflex_then_recovery() {
    reflex_then_recovery(&mut FciRig::start_fr3(29, |_| {}));
}

#[test]
fn sim_reflex_then_recovery() {
    reflex_then_recovery(&mut SimRig::new());
}

#[test]
fn fci_reflex_then_recovery() {
    reflex_then_recovery(&mut FciRig::start(2, |_| {}));
}

/// Both paths follow the star within the same tolerance, and each other closely: the FCI run
/// against the direct path's run on the virtual clock that lost the same states, every frame.
#[test]
fn both_paths_follow_the_star_operator_within_the_limits() {
    let sim_worst = follows_the_star(&star_run(&mut SimRig::new(), 4.0), 0, 0.1);
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start(3, |_| {});
        let fci = match try_stream_run_with(&mut rig, star(4.0), 4.0, Vec::new()) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the star", attempt, &rig, e, 0) => continue,
            Err(_) => return,
        };
        let fci_worst = follows_the_star(&fci, 0, 0.1);
        eprintln!("run {attempt}: worst distance from the operator: sim {sim_worst:.4} rad, FCI {fci_worst:.4} rad");
        let stats = rig.server.stats();
        assert_eq!(
            (stats.motions_started, stats.motions_finished),
            (1, 1),
            "the motion ended as the tick asked: {stats:?}"
        );
        let reference = star_run(&mut SimRig::losing(franka_facts::limits::Q_HOME_RAD, losses_of(&fci)), 4.0);
        if judged("the star's", attempt, &rig, &reference, &fci) {
            return;
        }
    }
}

/// The FR3's path follows the star as the Panda's does, and the direct path on the simulated FR3
/// (the tick planning within the FR3's limits on both) within 5 mrad on every frame (franka-rs
/// filters the commands as libfranka does).
#[test]
fn the_fr3_path_follows_the_star_operator_within_the_limits() {
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start_fr3(33, |_| {});
        let fr3 = match try_stream_run_with(&mut rig, star(4.0), 4.0, Vec::new()) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the star on the FR3", attempt, &rig, e, 0) => continue,
            Err(_) => return,
        };
        let worst = follows_the_star(&fr3, 0, 0.1);
        eprintln!("run {attempt}: worst distance from the operator on the FR3 path: {worst:.4} rad");
        let stats = rig.server.stats();
        assert_eq!((stats.motions_started, stats.motions_finished), (1, 1), "{stats:?}");
        assert_eq!(stats.bad_datagrams, 0, "every command parsed as protocol 10's");
        let q0 = franka_facts::limits::Q_HOME_RAD;
        let reference = star_run(&mut SimRig::model_losing(RobotModel::Fr3, q0, losses_of(&fr3)), 4.0);
        if judged("the star's (FR3)", attempt, &rig, &reference, &fr3) {
            return;
        }
    }
}

/// Judges run `attempt`'s distance from the direct path (`reference`: the same session on the
/// virtual clock, losing the states `run` lost): within 5 mrad on every frame (libfranka's
/// 100 Hz command filter delays the arm by ~1.6 ms, 1.6 mrad at 1 rad/s). Farther, with the
/// host's stalls accounting for the losses, another run is made (the last said not judged:
/// false then); else the test fails.
fn judged<B>(what: &str, attempt: usize, rig: &FciRig<B>, reference: &StarRun, run: &StarRun) -> bool {
    let (apart, compared) = largest_difference(reference, run);
    let unseen = commands_lost_unseen(run, &rig.server.lost_commands_ms()).len();
    let (host, seen) = rig.host_stalled(run.report.states_lost);
    eprintln!(
        "run {attempt}: {what} joints {apart:.4} rad apart over {compared} of {} frames ({} states lost and replayed, {unseen} commands lost unseen; {seen})",
        run.frames.len(),
        run.report.states_lost
    );
    assert_eq!(compared, run.frames.len(), "the reference lost the same states");
    if apart < 5e-3 {
        return true;
    }
    let said = format!("{what} FCI path strayed {apart:.4} rad from the direct path in run {attempt}; {seen}");
    !run_again(&said, host, attempt)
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
    let sim_worst = follows_the_path(&stream_run(&mut SimRig::at(start), stream(), 4.0), 0, 0.01);
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start_at(14, start, |c| c.motion = Motion::CartesianPose);
        let fci = match try_stream_run_with(&mut rig, stream(), 4.0, Vec::new()) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the Cartesian path", attempt, &rig, e, 0) => continue,
            Err(_) => return,
        };
        let stats = rig.server.stats();
        assert_eq!((stats.motions_started, stats.motions_finished), (1, 1), "{stats:?}");
        let reference = stream_run(&mut SimRig::losing(start, losses_of(&fci)), stream(), 4.0);
        if judged("the Cartesian path's", attempt, &rig, &reference, &fci) {
            let fci_worst = follows_the_path(&fci, 0, 0.01);
            eprintln!("worst distance from the path: sim {sim_worst:.4} m, FCI {fci_worst:.4} m");
            return;
        }
    }
}
