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

#[test]
fn a_star_session_runs_through_libfranka_rs_to_its_end() {
    let srv = server(30, RobotModel::Panda);
    let tmp = common::temp_dir("franka-cli");
    let dir = tmp.path();
    let out = dir.join("s.json");
    let o = rt_core(30, &["--source", "star", "--duration", "2s", "--json", out.to_str().expect("utf8")])
        .output()
        .expect("rt-core runs");
    // the exit status, both streams and the summary if it was written: a failure says why (CI
    // once saw this exit non-zero in 1.5 s with nothing on stderr)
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
    let s = srv.stop();
    assert_eq!((s.motions_started, s.motions_finished, s.motions_aborted), (1, 1, 0), "{s:?}");
}

/// The FR3 through franka-rs (protocol 10) against the simulated FR3, as the Panda above.
#[cfg(feature = "fr3")]
#[test]
fn a_star_session_runs_through_franka_rs_on_the_fr3_to_its_end() {
    let srv = server(33, RobotModel::Fr3);
    let tmp = common::temp_dir("fr3-cli");
    let out = tmp.path().join("s.json");
    let o = rt_core(
        33,
        &["--robot-model", "fr3", "--source", "star", "--duration", "2s", "--json", out.to_str().expect("utf8")],
    )
    .output()
    .expect("rt-core runs");
    let summary = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(
        o.status.success(),
        "{}\nstderr: {}\nstdout: {}\nsummary: {summary}",
        o.status,
        String::from_utf8_lossy(&o.stderr),
        String::from_utf8_lossy(&o.stdout)
    );
    let v: serde_json::Value = serde_json::from_str(&summary).expect("JSON");
    assert_eq!((&v["end"], &v["robot_model"]), (&serde_json::json!("finished"), &serde_json::json!("fr3")));
    let lost = v["states_lost"].as_u64().expect("states_lost");
    assert!(v["ticks"].as_u64().expect("ticks") + lost >= 1999, "{v}");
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
