//! Faults on the real-arm path (FrankaBackend -> libfranka-rs -> FCI v5 server -> simulated
//! Panda): each ends or recovers as it would on the arm, with a clear error, and nothing hangs.

use franka_facts::Reflex;
use rt_core::backend::{AbortCause, BackendError, Command, RobotBackend, RobotState, Tick, TickOutput, TickTiming};
use rt_core::franka::watchdog::Call;
use rt_core::franka::{FrankaBackend, FrankaError};
use sim_backend::fci::server::LinkFault;
use std::sync::mpsc::channel;
use std::time::{Duration, Instant};
use system_tests::conformance::{distance_from_the_path, follows_the_star, star, try_stream_run_with, Hold};
use system_tests::fci::{
    backend_config, cut_by_the_host, real_time_thread, run_again, server, FciRig, Hangs, RobotModel, RUNS,
};

fn at(k: usize, rig: &FciRig, fault: LinkFault) -> Hold {
    let f = rig.faults();
    Hold::new(400).with_event(k, Box::new(move || f.inject(fault)))
}

fn reflex_code(e: &BackendError) -> Option<u32> {
    match e {
        BackendError::Reflex { code, .. } => Some(*code),
        _ => None,
    }
}

#[test]
fn fewer_than_twenty_lost_commands_are_bridged_and_twenty_stop_the_arm() {
    let mut rig = FciRig::start(4, |_| {});
    let mut tick = at(100, &rig, LinkFault::DropCommands(15));
    let r = rig.backend.run(&mut tick).expect("15 lost commands in a row are bridged");
    assert_eq!(r.states_delivered, 400);
    let s = rig.server.stats();
    assert!((15..20).contains(&s.max_lost_in_a_row), "{s:?}");

    let mut tick = at(100, &rig, LinkFault::DropCommands(20));
    let e = rig.backend.run(&mut tick).expect_err("20 lost commands stop the arm");
    assert_eq!(reflex_code(&e), Some(Reflex::CommunicationConstraintsViolation.code()), "{e}");
    assert!(e.to_string().contains("communication_constraints_violation"), "{e}");
    // the conformance runs excuse such a stop only when the host's stalls account for it
    // (fci::stalls_account_for, whose unit test judges the rule on every machine); here the
    // witnesses' count is the machine's, and the stop is excused exactly when the rule says so
    let excused = |e: BackendError| {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| cut_by_the_host("the drop", 1, &rig, e, 0))).is_ok()
    };
    let (stalled, seen) = rig.host_stalled(e.report().states_lost);
    assert_eq!(excused(e), stalled, "the stop is put on the host exactly when its stalls account for it: {seen}");
    eprintln!("the 20 dropped commands put on the host: {stalled} ({seen})");
    let other = BackendError::Reflex { code: Reflex::CartesianReflex.code(), at_ns: 0, report: *e.report() };
    assert!(!excused(other), "only the communication reflex is put on the host");
    assert!(rig.backend.recover(), "the arm recovers");
    rig.backend.run(&mut Hold::new(100)).expect("and moves again");
}

/// A tick that sleeps once, as an overloaded controller would.
struct SlowOnce {
    hold: Hold,
    at: usize,
    sleep: Duration,
}

impl Tick for SlowOnce {
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
        if self.hold.seen.len() + 1 == self.at {
            std::thread::sleep(self.sleep);
        }
        self.hold.on_state(state, timing)
    }
}

#[test]
fn a_tick_that_overruns_by_30_cycles_stops_the_arm_as_the_panda_would() {
    let mut rig = FciRig::start(5, |_| {});
    let mut tick = SlowOnce { hold: Hold::new(400), at: 100, sleep: Duration::from_millis(30) };
    let e = rig.backend.run(&mut tick).expect_err("the arm stops");
    assert_eq!(reflex_code(&e), Some(Reflex::CommunicationConstraintsViolation.code()), "{e}");
    assert!(e.report().states_delivered >= 100);
    assert!(rig.server.stats().max_lost_in_a_row >= 20);
}

#[test]
fn a_push_above_the_collision_threshold_is_a_joint_reflex_and_below_it_a_contact() {
    let mut rig = FciRig::start(6, |c| {
        c.collision.lower_torque_nm = [4.0; 7];
        c.collision.upper_torque_nm = [8.0; 7];
    });
    let settings = rig.server.stats().settings.expect("settings");
    assert_eq!(settings.upper_torque_nm, [8.0; 7], "the collision behaviour reached the robot");
    let contact = LinkFault::Push { joint: 1, torque_nm: 6.0, cycles: 30 };
    rig.backend.run(&mut at(50, &rig, contact)).expect("a contact is no collision");
    let collision = LinkFault::Push { joint: 1, torque_nm: 12.0, cycles: 30 };
    let e = rig.backend.run(&mut at(50, &rig, collision)).expect_err("a collision");
    assert_eq!(reflex_code(&e), Some(Reflex::JointReflex.code()), "{e}");
    assert!(e.to_string().contains("joint_reflex"), "{e}");
    assert!(rig.backend.recover());
}

#[test]
fn an_fr3_refuses_the_panda_client_and_both_versions_are_named() {
    // the simulated FR3 answers libfranka-rs's Connect (version 5) as an FR3 does: with
    // kIncompatibleLibraryVersion and its own version, 10
    let server = server(7, RobotModel::Fr3);
    let hangs = Hangs::default();
    let e = FrankaBackend::connect(backend_config(7, &hangs)).expect_err("an FR3 refuses version 5");
    assert!(matches!(e, FrankaError::VersionMismatch { server: 10, library: 5, .. }), "{e:?}");
    let msg = e.to_string();
    for part in ["version 10", "version 5", "4.2.1", "FR3"] {
        assert!(msg.contains(part), "`{part}` missing from: {msg}");
    }
    assert_eq!(server.stats().version_refusals, 1);
}

#[test]
fn no_robot_at_the_address_is_a_clear_error() {
    let hangs = Hangs::default();
    let e = FrankaBackend::connect(backend_config(8, &hangs)).expect_err("nothing listens there");
    assert!(matches!(e, FrankaError::Unreachable { .. }), "{e:?}");
    assert!(e.to_string().contains("127.0.0.18:1337"), "{e}");
}

#[test]
fn no_state_after_connecting_is_a_clear_error_not_a_panic() {
    let server = server(9, RobotModel::Panda);
    server.inject_now(LinkFault::Silence);
    let hangs = Hangs::default();
    let e = FrankaBackend::connect(backend_config(9, &hangs)).expect_err("no UDP state");
    assert!(matches!(e, FrankaError::NoState { .. }), "{e:?}");
    assert!(e.to_string().contains("UDP"), "{e}");
}

#[test]
fn a_malformed_response_is_caught_and_the_connection_is_dropped() {
    let mut rig = FciRig::start(10, |_| {});
    rig.server.inject_now(LinkFault::MalformedResponse);
    assert!(!rig.backend.recover(), "libfranka-rs cannot parse the response");
    assert!(!rig.backend.is_connected());
    assert!(rig.backend.last_error().is_some_and(|e| e.contains("panicked")));
    let e = rig.backend.run(&mut Hold::new(10)).expect_err("the connection is gone");
    assert!(matches!(e, BackendError::Aborted { cause: AbortCause::Disconnected, .. }), "{e}");
}

#[test]
fn a_non_finite_command_is_not_sent_and_the_arm_holds() {
    struct Nan(usize);
    impl Tick for Nan {
        fn on_state(&mut self, _: &RobotState, _: &TickTiming) -> TickOutput {
            self.0 += 1;
            let command = if self.0 == 20 { Command::JointPositions([f64::NAN; 7]) } else { Command::Idle };
            TickOutput { command, finished: false }
        }
    }
    let mut rig = FciRig::start(11, |_| {});
    let e = rig.backend.run(&mut Nan(0)).expect_err("aborted");
    assert!(matches!(e, BackendError::Aborted { cause: AbortCause::CommandNotFinite, .. }), "{e}");
    let s = rig.server.stats();
    assert_eq!((s.motions_finished, s.motions_aborted), (1, 0), "the motion was finished, not stopped: {s:?}");
    rig.backend.run(&mut Hold::new(50)).expect("the backend goes on");
}

/// Runs `f` on a thread of its own and waits for the watchdog's report, or for `f` to return.
fn hang_or_return<R: Send + 'static>(
    rig: FciRig,
    f: impl FnOnce(&mut FciRig) -> R + Send + 'static,
) -> (Hangs, Option<R>) {
    let hangs = rig.hangs.clone();
    let (tx, rx) = channel();
    std::thread::spawn(move || {
        real_time_thread();
        let mut rig = rig;
        let r = f(&mut rig);
        let _ = tx.send(r);
        // the rig (and its server) goes away with this thread, or never if libfranka-rs hangs
    });
    let end = Instant::now() + Duration::from_secs(20);
    while Instant::now() < end {
        if let Ok(r) = rx.recv_timeout(Duration::from_millis(50)) {
            return (hangs, Some(r));
        }
        if !hangs.lock().expect("not poisoned").is_empty() {
            return (hangs, None);
        }
    }
    panic!("neither a result nor a hang report within 20 s");
}

#[test]
fn a_dropped_connection_mid_motion_is_reported_instead_of_hanging() {
    let rig = FciRig::start(12, |c| c.hang_timeout = Duration::from_millis(2500));
    let close = rig.faults();
    let started = Instant::now();
    let (hangs, returned) = hang_or_return(rig, move |rig| {
        let mut tick =
            Hold::new(usize::MAX).with_event(100, Box::new(move || close.inject(LinkFault::CloseConnection)));
        rig.backend.run(&mut tick).map(|r| r.states_delivered).map_err(|e| e.to_string())
    });
    // libfranka-rs times out on UDP after 1 s, then spins on the closed TCP connection for the
    // StopMove response: the watchdog reports it
    assert!(returned.is_none(), "expected the hang to be reported, got {returned:?}");
    let hangs = hangs.lock().expect("not poisoned");
    assert_eq!(hangs[0].call, Call::Loop);
    assert!(hangs[0].to_string().contains("127.0.0.22"), "{}", hangs[0]);
    assert!(started.elapsed() < Duration::from_secs(10));
}

#[test]
fn a_dead_udp_link_mid_motion_is_reported_instead_of_hanging() {
    let rig = FciRig::start(17, |c| c.hang_timeout = Duration::from_millis(2500));
    let silence = rig.faults();
    let (hangs, returned) = hang_or_return(rig, move |rig| {
        let mut tick = Hold::new(usize::MAX).with_event(100, Box::new(move || silence.inject(LinkFault::Silence)));
        rig.backend.run(&mut tick).map(|r| r.states_delivered).map_err(|e| e.to_string())
    });
    // libfranka-rs times out after 1 s, stops the motion over TCP, then waits for a state saying
    // the motion has stopped, one 1 s timeout after another: the watchdog reports it
    assert!(returned.is_none(), "expected the hang to be reported, got {returned:?}");
    assert_eq!(hangs.lock().expect("not poisoned")[0].call, Call::Loop);
}

#[test]
fn an_unanswered_request_is_reported_instead_of_hanging() {
    let rig = FciRig::start(13, |c| c.hang_timeout = Duration::from_millis(1000));
    rig.server.inject_now(LinkFault::IgnoreRequests);
    let (hangs, returned) = hang_or_return(rig, |rig| rig.backend.recover());
    assert!(returned.is_none(), "libfranka-rs waits for the response without a timeout: {returned:?}");
    let hangs = hangs.lock().expect("not poisoned");
    assert_eq!(hangs[0].call, Call::Recovery);
    assert!(hangs[0].to_string().contains("automatic error recovery"), "{}", hangs[0]);
}

#[test]
fn enforced_real_time_without_a_real_time_kernel_says_what_to_do() {
    let _server = server(16, RobotModel::Panda);
    let hangs = Hangs::default();
    let mut cfg = backend_config(16, &hangs);
    cfg.realtime = rt_core::franka::Realtime::Enforce;
    let r = FrankaBackend::connect(cfg);
    if std::path::Path::new("/sys/kernel/realtime").exists() {
        // a real-time kernel: libfranka-rs's Enforce mode is satisfied and the connection stands
        r.expect("connects on a real-time kernel");
        return;
    }
    let e = r.expect_err("refused before connecting");
    assert!(matches!(e, FrankaError::NoRealtimeKernel), "{e:?}");
    let msg = e.to_string();
    assert!(msg.contains("/sys/kernel/realtime") && msg.contains("realtime = \"ignore\""), "{msg}");
}

/// Commands and states lost in the middle of a motion, on both generators: the robot goes on at
/// constant acceleration (FCI's model), libfranka's rate limiter and the tick continue from the
/// robot's reported command state, and the session runs to its end.
#[test]
fn losses_mid_motion_are_bridged_on_both_generators() {
    const INJECTED: u64 = 8 + 6;
    let losses = |rig: &FciRig| -> Vec<(usize, Box<dyn FnMut()>)> {
        let (a, b) = (rig.faults(), rig.faults());
        vec![
            (1200, Box::new(move || a.inject(LinkFault::DropCommands(8)))),
            (2200, Box::new(move || b.inject(LinkFault::DropStates(6)))),
        ]
    };
    for attempt in 1..=RUNS {
        let mut rig = FciRig::start(18, |_| {});
        let events = losses(&rig);
        let run = match try_stream_run_with(&mut rig, star(3.0), 3.0, events) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the star with losses", attempt, &rig, e, INJECTED) => continue,
            Err(_) => break,
        };
        follows_the_star(&run, 0, 0.1);
        assert!(rig.server.stats().max_lost_in_a_row >= 8);
        break;
    }

    let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../testdata/unimore-symbol17-rec0-6s.csv");
    let source = rt_core::config::Source::EePath { path, group: None, time_scale: 1.43 };
    let stream = || {
        rt_core::session::build_stream(&source, 0, Duration::from_secs(3))
            .expect("the recording loads")
            .expect("a stream")
            .0
    };
    for attempt in 1..=RUNS {
        let start = stream().start_q_rad;
        let mut rig = FciRig::start_at(19, start, |c| c.motion = rt_core::franka::Motion::CartesianPose);
        let events = losses(&rig);
        let run = match try_stream_run_with(&mut rig, stream(), 3.0, events) {
            Ok(run) => run,
            Err(e) if cut_by_the_host("the Cartesian path with losses", attempt, &rig, e, INJECTED) => continue,
            Err(_) => return,
        };
        assert!(rig.server.stats().max_lost_in_a_row >= 8);
        let worst = distance_from_the_path(&run, 0);
        if worst < 0.01 {
            return;
        }
        // more lost than the test took: the host's stalls, when its witnesses account for them
        let (host, seen) = rig.host_stalled_besides(run.report.states_lost, INJECTED);
        let said = format!("the end effector strayed {worst:.4} m from the path in run {attempt}; {seen}");
        if !run_again(&said, host, attempt) {
            return;
        }
    }
}
