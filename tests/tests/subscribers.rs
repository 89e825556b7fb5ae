//! A subscriber that stops reading, or is killed with SIGKILL, never stalls the publisher; a
//! restarted subscriber re-attaches (dead-node cleanup at start).

use iceoryx2::prelude::PortFactory as _;
use rt_core::config::{FileConfig, Settings};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::Arc;
use system_tests::{prefix, ChildLines};

const LISTENER: &str = env!("CARGO_BIN_EXE_frame-listener");

/// Real-time runs hold the arm still: on this VM a 20 ms stall can happen, and the moving arm
/// would then stop with communication_constraints_violation, as the real one does. That is the
/// fault tests' business, not this one's.
fn settings(prefix: &str, clock: &str, duration: &str) -> Settings {
    let source = if clock == "real-time" { "hold" } else { "star" };
    let toml = format!(
        "[session]\nduration = \"{duration}\"\nclock = \"{clock}\"\nseed = 5\nsource = \"{source}\"\n[rt]\npriority = 0\nlock-memory = false\n[ipc]\nservice-prefix = \"{prefix}\"\n"
    );
    Settings::from_file_config(&FileConfig::parse(&toml, std::path::Path::new("test.toml")).expect("toml"))
        .expect("valid")
}

#[test]
fn stalled_and_killed_subscribers_never_stall_the_publisher_and_a_restart_reattaches() {
    let prefix = prefix("kill");
    let s = settings(&prefix, "real-time", "120s");
    let stop = Arc::new(AtomicBool::new(false));
    let session = {
        let stop = stop.clone();
        std::thread::spawn(move || rt_core::session::run_session(&s, stop))
    };

    let stalled = ChildLines::spawn(LISTENER, &["--prefix", &prefix, "--stop-reading-after", "50"]);
    stalled.wait_for("stalled", |l| l == "stalled");
    let victim = ChildLines::spawn(LISTENER, &["--prefix", &prefix]);
    let last_seen = victim.wait_for_seq_above(0);
    victim.kill();

    let restarted = ChildLines::spawn(LISTENER, &["--prefix", &prefix]);
    restarted.wait_for("ready", |l| l == "ready");
    // Fresh frames reach the restarted subscriber: the publisher went on through the kill.
    let fresh = restarted.wait_for_seq_above(last_seen + 200);
    assert!(fresh > last_seen);

    // The killed subscriber's port was cleaned up: only the stalled and the restarted remain.
    let node = rt_core::ipc::create_node("subscribers-test").expect("node");
    let service = rt_core::ipc::joint_frame_service(&node, &rt_core::ipc::ServiceNames::new(&prefix)).expect("service");
    assert_eq!(service.dynamic_config().number_of_subscribers(), 2);

    stop.store(true, Relaxed);
    let summary = session.join().expect("session thread").expect("session ran");
    assert_eq!(summary.end, "finished");
    assert_eq!(summary.publish_failures, 0);
    assert_eq!(summary.frames_published, summary.ticks);
    assert!(summary.subscribers_max >= 2, "{}", summary.subscribers_max);
    // the stalled subscriber is still attached, never read again, and held the publisher up in no way
    drop(stalled);
}

#[test]
fn a_publisher_outrunning_a_stalled_subscriber_publishes_every_frame() {
    // The virtual clock publishes as fast as the CPU allows: far faster than any subscriber.
    let prefix = prefix("outrun");
    let stalled = ChildLines::spawn(LISTENER, &["--prefix", &prefix, "--stop-reading-after", "1"]);
    stalled.wait_for("ready", |l| l == "ready");
    let s = settings(&prefix, "virtual", "60s");
    let summary = rt_core::session::run_session(&s, Arc::new(AtomicBool::new(false))).expect("session ran");
    assert_eq!(summary.frames_published, 60_000);
    assert_eq!(summary.publish_failures, 0);
    assert!(summary.subscribers_max >= 1);
}
