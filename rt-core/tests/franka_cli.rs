//! The `rt-core` process on the franka backend, against the simulated arm's FCI server: a
//! session runs to its end on the Panda's (protocol 5), and a robot that goes away or speaks
//! another version (the simulated FR3's 10) ends the process with a clear message instead of a
//! hang or a panic.
#![cfg(feature = "franka")]

mod common;
use franka_facts::model::RobotModel;
use sim_backend::fci::server::{FciServer, FciServerConfig, LinkFault};
use sim_backend::world::SimConfig;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn server(last: u8, model: RobotModel) -> FciServer {
    FciServer::start(FciServerConfig {
        address: [127, 0, 0, last].into(),
        world: SimConfig { model, ..SimConfig::default() },
        fifo_priority: Some(80),
        ..FciServerConfig::default()
    })
    .expect("server")
}

fn rt_core(last: u8, extra: &[&str]) -> Command {
    let robot = format!("127.0.0.{last}");
    let mut c = Command::new(env!("CARGO_BIN_EXE_rt-core"));
    c.args(["--backend", "franka", "--robot", &robot, "--no-ipc", "--no-mlock"]).args(extra);
    c
}

/// A 2 s star session of `rt-core` on the arm at 127.0.0.`last` (`extra`: more flags), run to its
/// end: its JSON summary. A failure says why: the exit status, both streams and the summary if it
/// was written (CI once saw this exit non-zero in 1.5 s with nothing on stderr; the summary read
/// as empty there only adds nothing to that message).
fn star_session(last: u8, extra: &[&str], dir: &str) -> serde_json::Value {
    let tmp = common::temp_dir(dir);
    let out = tmp.path().join("s.json");
    let mut args = vec!["--source", "star", "--duration", "2s", "--json", out.to_str().expect("utf8")];
    args.extend_from_slice(extra);
    let o = rt_core(last, &args).output().expect("rt-core runs");
    let summary = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(
        o.status.success(),
        "{}\nstderr: {}\nstdout: {}\nsummary: {summary}",
        o.status,
        String::from_utf8_lossy(&o.stderr),
        String::from_utf8_lossy(&o.stdout)
    );
    let v: serde_json::Value = serde_json::from_str(&summary).expect("JSON");
    assert_eq!(v["backend"], "franka");
    assert_eq!(v["end"], "finished");
    let lost = v["states_lost"].as_u64().expect("states_lost");
    assert_eq!(v["frames_published"].as_u64(), Some(v["ticks"].as_u64().expect("ticks")));
    assert!(v["ticks"].as_u64().expect("ticks") + lost >= 1999, "{v}");
    v
}

#[test]
fn a_star_session_runs_through_libfranka_rs_to_its_end() {
    let srv = server(30, RobotModel::Panda);
    let v = star_session(30, &[], "franka-cli");
    assert_eq!(v["robot_model"], "panda");
    let s = srv.stop();
    assert_eq!((s.motions_started, s.motions_finished, s.motions_aborted), (1, 1, 0), "{s:?}");
}

/// The FR3 through franka-rs (protocol 10) against the simulated FR3, as the Panda above.
#[cfg(feature = "fr3")]
#[test]
fn a_star_session_runs_through_franka_rs_on_the_fr3_to_its_end() {
    let srv = server(33, RobotModel::Fr3);
    let v = star_session(33, &["--robot-model", "fr3"], "fr3-cli");
    assert_eq!(v["robot_model"], "fr3");
    let s = srv.stop();
    assert_eq!((s.motions_started, s.motions_finished, s.motions_aborted), (1, 1, 0), "{s:?}");
    assert_eq!(s.bad_datagrams, 0, "franka-rs's commands are protocol 10's");
}

/// The Panda's client told version 10 by an FR3, and the FR3's told 5 by a Panda: each says
/// which arm speaks which version and how to choose the other.
#[cfg(feature = "fr3")]
#[test]
fn a_model_that_is_not_the_arm_is_refused_with_the_way_to_the_right_one() {
    let _srv = server(34, RobotModel::Panda);
    let o =
        rt_core(34, &["--robot-model", "fr3", "--source", "hold", "--duration", "1s"]).output().expect("rt-core runs");
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("FCI protocol version 5") && e.contains("only version 10") && e.contains("model = \"panda\""),
        "{e}"
    );
}

#[test]
fn a_robot_that_goes_away_ends_the_process_with_a_message() {
    let srv = server(31, RobotModel::Panda);
    let mut child = rt_core(31, &["--source", "star", "--duration", "20s"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rt-core starts");
    // wait until the motion runs, then pull the plug
    let end = Instant::now() + Duration::from_secs(30);
    while srv.stats().motions_started == 0 && Instant::now() < end {
        std::thread::sleep(Duration::from_millis(10));
    }
    std::thread::sleep(Duration::from_millis(300));
    srv.inject(LinkFault::CloseConnection);
    let cut = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        assert!(cut.elapsed() < Duration::from_secs(15), "rt-core still running 15 s after the robot went away");
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut stderr).expect("stderr");
    assert_eq!(status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("no answer from the robot at 127.0.0.31"), "{stderr}");
    assert!(stderr.contains("exiting instead of hanging"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn a_robot_speaking_another_version_is_refused_by_name() {
    let _srv = server(32, RobotModel::Fr3);
    let o = rt_core(32, &["--source", "hold", "--duration", "1s"]).output().expect("rt-core runs");
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("FCI protocol version 10") && e.contains("only version 5"), "{e}");
}
