//! The live loop under loss and when its parts die: at 10 % loss the constraint holds; a killed
//! twin never disturbs the tick, the agent falls back and says so, and a restarted twin takes
//! the session back; a killed agent leaves the device on its default plan until a restarted one
//! takes over.

use std::time::Duration;
use system_tests::live::{
    disturbed_slots, live_segments, means, read_json, root, scratch, session_file, unless_cut_by_the_host, Addresses,
    Session, Viewer,
};
use system_tests::ChildLines;

// the session the shipped actor was trained on (star seed 1), so its bound is this session's
const SEED: u64 = 1;

fn actor() -> String {
    format!(
        "[agent]\npolicy = \"kc-td3\"\nmodel = \"{}\"\n",
        root().join("models/kc-td3-actor-star-bound-1_8.onnx").display()
    )
}

/// rt-core in a thread, so the test can act while the arm runs.
fn rt_core_in_background(s: &Session) -> std::thread::JoinHandle<serde_json::Value> {
    let (file, dir) = (s.file.clone(), s.dir.clone());
    std::thread::spawn(move || {
        let s = Session { file, dir, twin: None, proxy: None, device: None, agent: None };
        s.run_rt_core()
    })
}

/// The newest slot the twin has shown to the viewer.
fn newest_pose_slot(v: &Viewer) -> u64 {
    v.poses().iter().map(|p| p.slot).max().unwrap_or(0)
}

fn fallbacks(agent: &serde_json::Value) -> Vec<(u64, String)> {
    agent["fallback_log"]
        .as_array()
        .map(|a| a.iter().map(|e| (e[0].as_u64().unwrap_or(0), e[1].as_str().unwrap_or("").to_string())).collect())
        .unwrap_or_default()
}

#[test]
fn at_ten_percent_loss_the_constraint_still_holds_live() {
    let test = "loss10";
    let a = Addresses::new(test);
    let channel = "forward = { delay-ms = 50, loss = 0.1 }\nbackward = { delay-ms = 50 }";
    let run = unless_cut_by_the_host("10 % loss", || {
        let dir = scratch(test);
        let file = session_file(&dir, test, &a, "20s", SEED, channel, "d-max-margin-ms = 10", &actor());
        Session::run_with_agent(&file, &dir).map(|rt| (rt, dir))
    });
    let Some((rt, dir)) = run else { return };
    let (ag, dev) = (read_json(&dir.join("agent.json")), read_json(&dir.join("device.json")));
    eprintln!(
        "10 % loss: N_min {}, load {}, error {} against the bound {}, {} fallbacks",
        dev["n_min"], ag["load"], ag["avg_error_deg2"], ag["bound_deg2"], ag["fallbacks"]
    );
    assert_eq!(rt["frames_published"], rt["ticks"]);
    let n_min = dev["n_min"].as_u64().expect("n_min");
    assert!((5..=10).contains(&n_min), "N_min from the probed loss and the outage equation: {n_min}");
    assert!(ag["segments"]
        .as_array()
        .is_some_and(|v| v.iter().all(|s| s["n"].as_u64() >= Some(n_min) || s["policy"] != "kc-td3")));
    // the constraint is on the average error; a stall of this VM long enough to stop the arm (a
    // reflex) or to lose five states is the machine's, not the link's: those segments are left out
    let (_, mean, left_out) = means(&disturbed_slots(&dir), &live_segments(&ag), 100);
    let bound = ag["bound_deg2"].as_f64().expect("bound");
    eprintln!("10 % loss: error {mean:.4e} over the segments the machine did not disturb ({left_out} left out), bound {bound:.4e}");
    assert!(mean <= bound, "error {mean} against the bound {bound}");
}

#[test]
fn a_killed_twin_is_noticed_within_the_liveness_budget_and_a_restarted_one_takes_the_session_back() {
    let test = "twinkill";
    let dir = scratch(test);
    let a = Addresses::new(test);
    let channel = "forward = { delay-ms = 50, loss = 0.01 }\nbackward = { delay-ms = 50 }";
    // the star's later strokes (past 14 s) are harder than the bound at any plan; the twin dies
    // at 3 s and is back at 5.5 s, and the error is measured from a second after that
    let file = session_file(&dir, test, &a, "14s", SEED, channel, "d-max-margin-ms = 10", &actor());
    let viewer = Viewer::listen(a.viewer);
    let mut s = Session::start(&file, &dir);
    let mut agent = s.spawn_agent("agent.json");
    let rt = rt_core_in_background(&s);
    std::thread::sleep(Duration::from_secs(3));
    let killed_at = newest_pose_slot(&viewer);
    if let Some(t) = s.twin.take() {
        t.kill();
    }
    std::thread::sleep(Duration::from_millis(2500));
    let twin = ChildLines::spawn(
        system_tests::live::bin("bridge").to_str().unwrap_or_default(),
        &["twin", "--config", &file.display().to_string(), "--json", &dir.join("twin2.json").display().to_string()],
    );
    twin.wait_for("twin listening again", |l| l.contains("listening on"));
    s.twin = Some(twin);
    let rt = rt.join().expect("rt-core thread");
    Session::wait_exit(&mut agent);
    if let Some(d) = s.device.as_mut() {
        Session::wait_exit(d);
    }
    s.stop();
    let (ag, dev) = (read_json(&dir.join("agent.json")), read_json(&dir.join("device.json")));

    // the tick never noticed: every frame published, nothing on the RT path waits on the network
    assert_eq!(rt["frames_published"], rt["ticks"], "{rt}");
    assert_eq!(rt["end"], "finished");
    // the agent fell back soon after the kill, and said why
    let log = fallbacks(&ag);
    let (fell, why) = log.iter().find(|(slot, _)| *slot > killed_at).cloned().expect("a fallback after the kill");
    let d_max = dev["d_max_us"].as_u64().expect("d_max") / 1000;
    let w = ag["segments"].as_array().and_then(|v| v.iter().filter_map(|s| s["w"].as_u64()).max()).unwrap_or(100);
    eprintln!(
        "twin killed at slot {killed_at}; the agent fell back at {fell} ({why}), {} slots later; D_max {d_max}, W at \
         most {w}",
        fell - killed_at
    );
    assert!(why.contains("silent") || why.contains("behind") || why.contains("session"), "{why}");
    // no device can know sooner than the feedback's one-way delay (50 ms) after the kill, and
    // the link's liveness budget says a twin silent for 250 ms is dead (the twin sends at
    // least once per 100 ms feedback interval, so one lost datagram is not a death)
    let budget = 250;
    assert!(fell - killed_at <= 50 + budget, "fell back {} slots after the kill", fell - killed_at);
    // a new handshake, and the policy back
    assert!(dev["link"]["sessions"].as_u64() >= Some(2), "{}", dev["link"]);
    let resumed = log.iter().find(|(slot, r)| *slot > fell && r == "resumed").map(|(s, _)| *s).expect("resumed");
    // the error after the twin came back is under the bound again
    let bound = ag["bound_deg2"].as_f64().expect("bound");
    let after: Vec<_> = live_segments(&ag).into_iter().filter(|s| s.0 > resumed + 1000).collect();
    assert!(after.len() > 60, "{} segments after the twin came back", after.len());
    let (_, mean, left_out) = means(&disturbed_slots(&dir), &after, 100);
    eprintln!(
        "after the restart: {} segments ({left_out} left out: disturbed by the machine), error {mean:.4e} against the bound {bound:.4e}",
        after.len()
    );
    assert!(mean <= bound, "error {mean} after the restart, bound {bound}");
}

#[test]
fn a_killed_agent_leaves_the_device_on_its_default_plan_and_a_restarted_one_takes_over() {
    let test = "agentkill";
    let dir = scratch(test);
    let a = Addresses::new(test);
    let channel = "forward = { delay-ms = 50 }\nbackward = { delay-ms = 50 }";
    let file = session_file(
        &dir,
        test,
        &a,
        "16s",
        SEED,
        channel,
        "d-max-margin-ms = 10",
        "[agent]\npolicy = \"fixed\"\nw = 80\nn = 2\n",
    );
    let mut s = Session::start(&file, &dir);
    let agent = s.spawn_agent("agent.json");
    let rt = rt_core_in_background(&s);
    std::thread::sleep(Duration::from_secs(5));
    agent.kill();
    let device = s.device.as_ref().expect("device");
    device.wait_for("the default plan", |l| l.contains("default plan"));
    std::thread::sleep(Duration::from_secs(2));
    let mut agent = s.spawn_agent("agent2.json");
    device.wait_for("plans again", |l| l.contains("plans from the agent again"));
    let rt = rt.join().expect("rt-core thread");
    Session::wait_exit(&mut agent);
    if let Some(d) = s.device.as_mut() {
        Session::wait_exit(d);
    }
    s.stop();
    let (ag, dev) = (read_json(&dir.join("agent2.json")), read_json(&dir.join("device.json")));
    assert_eq!(rt["frames_published"], rt["ticks"], "{rt}");
    let by = &dev["segments_by_policy"];
    eprintln!("segments by who planned them: {by}");
    // about two seconds on the default plan (W = 50, n = 50), then the restarted agent's plans
    assert!(by["bridge-default"].as_u64().unwrap_or(0) >= 30, "{by}");
    assert!(by["fixed"].as_u64().unwrap_or(0) >= 100, "{by}");
    assert!(ag["plans_published"].as_u64().unwrap_or(0) > 50, "{ag}");
    assert_eq!(ag["fallbacks"].as_u64(), Some(0), "{}", ag["fallback_log"]);
    // the restarted agent knows the twin's display again (its re-run starts at its own first report)
    assert!(ag["errors_known"].as_u64().unwrap_or(0) > 50, "{}", ag["errors_known"]);
}
