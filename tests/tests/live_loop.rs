//! The whole live loop across processes — rt-core, agent run, bridge device, the impairment proxy
//! (50 ms each way, 1 % loss device to twin), bridge twin and a reference viewer — against the
//! offline environment on the same trajectory, seed and channel.

use agent::env::{CodesignEnv, EnvConfig};
use agent::live::mirror::read_display_log;
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::predict::KalmanCa;
use codesign::sampling::SegmentPlan;
use codesign::twin::TwinConfig;
use std::sync::Arc;
use system_tests::live::{
    assert_enough_judged, disturbed_slots, live_segments, means, read_json, recorded_frames, root, scratch,
    session_file, unless_cut_by_the_host, Addresses, RtFailure, SegmentOutcome, Session, Viewer, CALM_LINK,
};

const CHANNEL: &str = "forward = { delay-ms = 50, loss = 0.01 }\nbackward = { delay-ms = 50 }";
const SEED: u64 = 5;

struct Live {
    /// Slots the machine disturbed (stalls, reflexes) and the 200 after each.
    disturbed: std::collections::BTreeSet<u64>,
    agent: serde_json::Value,
    device: serde_json::Value,
    twin: serde_json::Value,
    proxy: serde_json::Value,
    display: Vec<agent::live::mirror::DisplayRecord>,
    poses: Vec<bridge::viewer::Pose>,
    rt: serde_json::Value,
    frames: Vec<(u64, [f64; 7], bool)>,
    /// The processes' files, kept while the test runs (and after, when it fails).
    _dir: system_tests::live::Scratch,
}

fn live(test: &str, agent_section: &str, channel: &str) -> Option<Live> {
    live_with(test, agent_section, channel, CALM_LINK)
}

/// The session run live, again when the host cut it short ([`unless_cut_by_the_host`]).
fn live_with(test: &str, agent_section: &str, channel: &str, link: &str) -> Option<Live> {
    // the viewer's socket is bound for the process's life: one for every run
    let viewer = Viewer::listen(Addresses::new(test).viewer);
    unless_cut_by_the_host(test, || live_once(test, agent_section, channel, link, &viewer))
}

fn live_once(test: &str, agent_section: &str, channel: &str, link: &str, viewer: &Viewer) -> Result<Live, RtFailure> {
    let dir = scratch(test);
    let a = Addresses::new(test);
    let file = session_file(&dir, test, &a, "20s", SEED, channel, link, agent_section);
    viewer.poses.lock().unwrap_or_else(std::sync::PoisonError::into_inner).clear();
    let rt = Session::run_with_agent(&file, &dir)?;
    let display = read_display_log(&std::fs::read(dir.join("agent.json.display")).expect("display log"));
    Ok(Live {
        disturbed: disturbed_slots(&dir),
        agent: read_json(&dir.join("agent.json")),
        device: read_json(&dir.join("device.json")),
        twin: read_json(&dir.join("twin.json")),
        proxy: read_json(&dir.join("proxy.json")),
        display,
        poses: viewer.poses(),
        rt,
        frames: recorded_frames(&dir),
        _dir: dir,
    })
}

/// The arm's joint angles (rt-core's recording), slot by slot from `from`, up to `to`
/// (exclusive), and which slots have no reading (states the robot lost).
fn truth(l: &Live, from: u64, to: u64) -> Readings {
    let span: Vec<_> = l.frames.iter().filter(|(s, _, _)| (from..to).contains(s)).collect();
    assert_eq!(span.len() as u64, to - from, "every slot of the span");
    (span.iter().map(|(_, q, _)| *q).collect::<Vec<_>>().into(), span.iter().map(|(_, _, rec)| !rec).collect())
}

fn env_config(l: &Live, loss: f64) -> EnvConfig {
    let d_max = l.device["d_max_us"].as_u64().expect("d_max") / 1000;
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: 50.0 },
        feedback: DelayModel::Constant { ms: 50.0 },
        d_max_slots: d_max as u32,
        loss: LossModel::Bernoulli { p: loss },
        feedback_loss: LossModel::None,
    };
    EnvConfig { start_known: false, ..EnvConfig::new(channel, TwinConfig::default(), SEED) }
}

/// The span of the agent's counted segments.
fn span(l: &Live) -> (u64, u64) {
    let segs = l.agent["segments"].as_array().expect("segments");
    let first = segs.first().and_then(|s| s["first_slot"].as_u64()).expect("a segment");
    let last = segs.last().expect("a segment");
    (first, last["first_slot"].as_u64().unwrap_or(0) + last["w"].as_u64().unwrap_or(0))
}

fn offline_segments(
    (traj, missing): (Arc<[[f64; 7]]>, Vec<bool>),
    from: u64,
    cfg: EnvConfig,
    mut plan: impl FnMut(f64) -> SegmentPlan,
) -> Vec<SegmentOutcome> {
    let mut env = CodesignEnv::new(traj, cfg, KalmanCa::default()).with_missing(missing);
    let (mut out, mut obs) = (Vec::new(), 0.0);
    while !env.done() {
        let step = env.step(plan(obs));
        obs = step.observation;
        out.push((from + step.segment.start_slot, step.segment.plan.load(), step.cost));
    }
    out
}

fn assert_agrees(what: &str, l: &Live, offline: &[SegmentOutcome]) {
    let w = 100;
    let (load, err, left_out) = means(&l.disturbed, &live_segments(&l.agent), w);
    let (oload, oerr, _) = means(&l.disturbed, offline, w);
    eprintln!(
        "{what}: live load {load:.5} error {err:.5e}; offline load {oload:.5} error {oerr:.5e} ({left_out} segments left out: unknown, or disturbed by the machine)"
    );
    assert!((load - oload).abs() <= 0.02 * oload, "{what}: live load {load} vs offline {oload}");
    assert!((err - oerr).abs() <= 0.10 * oerr, "{what}: live error {err} vs offline {oerr}");
    assert_enough_judged(&format!("{what}: segments"), left_out, live_segments(&l.agent).len(), &l.rt);
}

fn assert_healthy(what: &str, l: &Live) {
    assert_eq!(l.rt["frames_published"], l.rt["ticks"], "{what}: every frame published");
    assert_eq!(l.agent["fallbacks"].as_u64(), Some(0), "{what}: {}", l.agent["fallback_log"]);
    // a stall of the agent past a plan's lead and the bridge's grace lets the bridge run its
    // default plan for a segment: rare, and the comparisons replay what really ran
    let defaults = l.device["default_segments"].as_u64().unwrap_or(0);
    let segments = l.agent["segments"].as_array().map_or(0, Vec::len) as u64;
    assert!(defaults * 100 <= segments.max(1), "{what}: {defaults} default segments of {segments}");
    // a plan refused as late is one whose segment the bridge had already begun on its default
    // (the agent sent it after the bridge's grace): never more of them than default segments
    let late = l.device["plans_late"].as_u64().unwrap_or(u64::MAX);
    eprintln!("{what}: {defaults} default segments, {late} plans late");
    assert!(late <= defaults, "{what}: {late} plans late against {defaults} default segments");
    assert_eq!(l.twin["drops_total"]["bad-tag"].as_u64(), Some(0), "{what}");
    // the device's re-run of the twin never shows a slot a close still to come changes
    assert_eq!(l.agent["closes_late"][0].as_u64(), Some(0), "{what}: closes shown past: {}", l.agent["closes_late"]);
    // every plan the agent made was handed to the device, every hand-off to it was read
    let ipc = &l.agent["ipc"];
    let zero = serde_json::json!({ "plans_unpublished": 0, "receive_errors": 0, "feedback_unknown": 0 });
    assert_eq!(ipc, &zero, "{what}: the agent's iceoryx2 hand-offs");
    assert!(
        l.proxy["forward"]["lost"].as_u64().unwrap_or(0) > 0 || l.proxy["forward"]["data"].as_u64().unwrap_or(0) < 100,
        "{what}: 1 % loss happened"
    );
}

#[test]
fn a_fixed_plan_live_agrees_with_offline_and_the_device_knows_the_twins_display_bit_for_bit() {
    let Some(l) = live("fixed", "[agent]\npolicy = \"fixed\"\nw = 70\nn = 2\n", CHANNEL) else { return };
    assert_healthy("fixed", &l);
    let (from, to) = span(&l);
    assert_agrees("fixed", &l, &offline_segments(truth(&l, from, to), from, env_config(&l, 0.01), replay(&l)));

    // every pose the twin streamed equals the device's reconstruction of that slot, bit for bit
    let by_slot: std::collections::HashMap<u64, [f64; 7]> =
        l.display.iter().filter_map(|(s, shown, _)| shown.map(|q| (*s, q))).collect();
    // poses of slots the arm ran (the twin goes on predicting after the frames stop, until the
    // device closes the session)
    let last = l.agent["slots"][1].as_u64().expect("last slot");
    let shown: Vec<_> =
        l.poses.iter().filter(|p| p.slot <= last).filter_map(|p| p.shown.map(|q| (p.slot, q))).collect();
    assert!(shown.len() > 1000, "poses at 100 Hz for 20 s: {}", shown.len());
    let mut compared = 0;
    let mut differ = Vec::new();
    for (slot, q) in &shown {
        if let Some(d) = by_slot.get(slot) {
            if d.map(f64::to_bits) != q.map(f64::to_bits) {
                differ.push((*slot, *d, *q));
            }
            compared += 1;
        }
    }
    if let (Some(first), Some(last)) = (differ.first(), differ.last()) {
        // what a failure needs to be understood: the span, and the segments around it
        let near = |s: &&serde_json::Value| {
            let f = s["first_slot"].as_u64().unwrap_or(0);
            f + 300 >= first.0 && f <= last.0 + 100
        };
        // a diagnostic only: `span` above has already required the segments
        let segs: Vec<_> = l.agent["segments"].as_array().map(|a| a.iter().filter(near).collect()).unwrap_or_default();
        eprintln!(
            "{} of {compared} poses differ, slots {}..={}; segments near: {segs:?}",
            differ.len(),
            first.0,
            last.0
        );
        eprintln!("device: {}\ntwin: {}", l.device, l.twin);
    }
    assert!(differ.is_empty(), "slot {}: device {:?} twin {:?}", differ[0].0, differ[0].1, differ[0].2);
    assert!(compared + 5 >= shown.len(), "compared {compared} of {}", shown.len());
    // the compact feedback: a report per segment, about a hundred bytes each
    let fb = l.device["feedback_bytes_per_s"].as_f64().expect("feedback");
    eprintln!("receive reports fed back: {fb:.0} B/s");
    assert!(fb > 0.0 && fb < 5_000.0, "feedback {fb} B/s");
}

/// The segments as the live session ran them (the agent's plans, and any the bridge ran on its
/// default), one per call.
fn replay(l: &Live) -> impl FnMut(f64) -> SegmentPlan {
    let plans: Vec<SegmentPlan> = l.agent["segments"]
        .as_array()
        .expect("segments")
        .iter()
        .map(|s| SegmentPlan {
            segment_len_slots: s["w"].as_u64().unwrap_or(0) as u32,
            samples_per_segment: s["n"].as_u64().unwrap_or(0) as u32,
        })
        .collect();
    let mut k = 0;
    move |_| {
        k += 1;
        plans[(k - 1).min(plans.len() - 1)]
    }
}

/// The segments the agent's policy planned, without those the bridge ran on its default plan.
fn planned_segments(agent: &serde_json::Value) -> Vec<SegmentOutcome> {
    let segs = agent["segments"].as_array().expect("segments");
    live_segments(agent)
        .into_iter()
        .zip(segs)
        .filter(|(_, s)| s["policy"].as_str() != Some("bridge-default"))
        .map(|(o, _)| o)
        .collect()
}

/// The trained actor's plan for a state, n kept at N_min or above (as the live agent does).
fn actor_plan(actor: &mut agent::policy::onnx_actor::OnnxActor, state: f64, n_min: u32) -> SegmentPlan {
    let p = actor.plan(state);
    SegmentPlan { samples_per_segment: p.samples_per_segment.max(n_min).min(p.segment_len_slots), ..p }
}

#[test]
fn the_shipped_kc_td3_actor_live_agrees_with_offline() {
    let model = root().join("models/kc-td3-actor-star-bound-1_8.onnx");
    // the actor itself, without the live constraint guard (the offline environment has none)
    let Some(l) = live(
        "kctd3",
        &format!("[agent]\npolicy = \"kc-td3\"\nguard = false\nmodel = \"{}\"\n", model.display()),
        CHANNEL,
    ) else {
        return;
    };
    assert_healthy("kc-td3", &l);
    let (from, to) = span(&l);
    let traj = truth(&l, from, to);
    let n_min = l.device["n_min"].as_u64().expect("n_min") as u32;
    let cfg = env_config(&l, 0.01);

    // the live plans on the same fates: the loop itself (transport, twin, reports, the device's
    // re-run) against the offline environment
    assert_agrees("kc-td3, the live plans", &l, &offline_segments(traj.clone(), from, cfg, replay(&l)));

    // the actor in the loop: its plans follow the state, and a state a slot early or late flips
    // W, so single sessions differ as much as two channel seeds do. The live session must fall
    // where the offline ones do: within the 2 % (load) and 10 % (error) of the mean of
    // 8 offline seeds, or three of their standard deviations where those are wider.
    let mut actor = agent::policy::onnx_actor::OnnxActor::load(&model).expect("actor");
    let runs: Vec<(f64, f64)> = (0..8u64)
        .map(|i| {
            let c = EnvConfig { seed: SEED + i, ..cfg };
            let (load, err, _) = means(
                &l.disturbed,
                &offline_segments(traj.clone(), from, c, |e| actor_plan(&mut actor, e, n_min)),
                100,
            );
            (load, err)
        })
        .collect();
    let same_seed = runs[0];
    let stats = |f: fn(&(f64, f64)) -> f64| {
        let v: Vec<f64> = runs.iter().map(f).collect();
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (m, (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt())
    };
    let ((lm, ls), (em, es)) = (stats(|r| r.0), stats(|r| r.1));
    // the actor's own segments: those the bridge ran on its default plan (n = W, when the agent
    // stalled past a plan's lead and the grace; at most 1 %, assert_healthy) are not the actor's,
    // and the offline runs have none. Each such segment weighs 1.0 in a mean load of ~0.075:
    // one or two of them were the whole of the 4-9 % the live load ran above offline.
    let planned = planned_segments(&l.agent);
    let (load, err, _) = means(&l.disturbed, &planned, 100);
    eprintln!(
        "kc-td3 in the loop: live load {load:.5} error {err:.4e} over the {} segments it planned ({} the bridge's); offline, same seed: load {:.5} error {:.4e}; 8 seeds: load {lm:.5} sd {ls:.5}, error {em:.4e} sd {es:.4e}",
        planned.len(),
        live_segments(&l.agent).len() - planned.len(),
        same_seed.0,
        same_seed.1
    );
    assert!((load - lm).abs() <= (3.0 * ls).max(0.02 * lm), "live load {load} vs offline {lm} sd {ls}");
    assert!((err - em).abs() <= (3.0 * es).max(0.10 * em), "live error {err} vs offline {em} sd {es}");
}

/// Joint angles slot by slot, and which slots have no reading.
type Readings = (Arc<[[f64; 7]]>, Vec<bool>);

/// The first slot of the event-triggered sender's live session and its readings (from its
/// first frame to its last).
fn event_truth(l: &Live) -> (u64, Readings) {
    let first = l.agent["slots"][0].as_u64().expect("first slot");
    let last = l.agent["slots"][1].as_u64().expect("last slot");
    (first, truth(l, first, last + 1))
}

/// An event-triggered sender's live load and 100-slot window errors against the offline run
/// `o` of the same sender on the same readings: within 2 % (load) and 10 % (error).
fn assert_windows_agree(what: &str, l: &Live, first: u64, o: &agent::baselines::Outcome) {
    // windows of 100 slots from the first frame, on both sides; the load is readings per slot
    let windows = |errors: &[f64]| -> Vec<SegmentOutcome> {
        errors.iter().enumerate().map(|(i, e)| (first + 100 * i as u64, 0.0, *e)).collect()
    };
    let live: Vec<f64> = l.agent["window_errors_deg2"]
        .as_array()
        .expect("windows")
        .iter()
        .map(|e| e.as_f64().unwrap_or(f64::NAN))
        .collect();
    let (_, err, left_out) = means(&l.disturbed, &windows(&live), 100);
    let (_, oerr, _) = means(&l.disturbed, &windows(o.window_errors_deg2.as_deref().unwrap_or(&[])), 100);
    let load = l.agent["load"].as_f64().expect("load");
    eprintln!(
        "{what}: live load {load:.5} error {err:.5e}; offline load {:.5} error {oerr:.5e} ({left_out} windows left out)",
        o.load
    );
    assert!((load - o.load).abs() <= 0.02 * o.load, "{what}: live load {load} vs offline {}", o.load);
    assert!((err - oerr).abs() <= 0.10 * oerr, "{what}: live error {err} vs offline {oerr}");
    assert_enough_judged(&format!("{what}: windows"), left_out, live.len(), &l.rt);
}

/// The slots (from `first`) of the deadband sender's readings the twin's reports said never
/// arrived, checked against what the proxy dropped and the twin refused as older than D_max (a
/// stall of a process on the way makes a reading late). A live session and its offline run
/// are held together on the same losses: with a handful of readings lost in 20 s, which ones
/// are lost moves the error by more than the 10 % the loop is held to (each lost trigger
/// leaves the twin off until the next), so separate draws would compare the dice, not the loop.
fn lost_readings(what: &str, l: &Live, first: u64) -> Vec<u64> {
    let lost: Vec<u64> = l.agent["deadband_lost_slots"]
        .as_array()
        .expect("the summary's lost readings")
        .iter()
        .map(|s| s[0].as_u64().expect("a slot") - first)
        .collect();
    let lags: Vec<u64> = l.agent["deadband_lost_slots"]
        .as_array()
        .expect("the summary's lost readings")
        .iter()
        .map(|s| s[1].as_u64().expect("a slot") - s[0].as_u64().expect("a slot"))
        .collect();
    eprintln!("{what}: reported lost after {lags:?} slots");
    let dropped = l.proxy["forward"]["data_lost"].as_u64().expect("the proxy's data lost");
    let late = l.twin["drops_total"]["stale"].as_u64().expect("the twin's stale drops");
    eprintln!(
        "{what}: {} readings reported lost; {dropped} dropped by the proxy, {late} late at the twin: {lost:?}",
        lost.len()
    );
    assert_eq!(
        lost.len() as u64,
        dropped + late,
        "{what}: every reading the proxy dropped or the twin found late, and no other, reported lost"
    );
    lost
}

#[test]
fn the_deadband_sender_live_agrees_with_offline() {
    let Some(l) = live("deadband", "[agent]\npolicy = \"deadband\"\nthreshold-deg = 0.3\n", CHANNEL) else { return };
    assert_healthy("deadband", &l);
    let (first, (traj, missing)) = event_truth(&l);
    let lost = lost_readings("deadband", &l, first);
    let o = agent::baselines::deadband_as_live(
        &traj,
        &env_config(&l, 0.01),
        &KalmanCa::default(),
        0.3,
        agent::policy::deadband::DeadbandGuard::NONE,
        100,
        &missing,
        &lost,
    );
    assert_windows_agree("deadband", &l, first, &o);
}

#[test]
fn the_resynchronised_deadband_sender_live_agrees_with_offline() {
    // its mirror drops the readings the twin's reports say were lost: live, those reports come
    // over the real link; offline, when the twin's close rule makes them (a lost reading's
    // when the next one arrives), one feedback delay later
    let section = "[agent]\npolicy = \"deadband-resynced\"\nthreshold-deg = 0.3\n";
    let Some(l) = live("resynced", section, CHANNEL) else { return };
    assert_healthy("deadband-resynced", &l);
    let (first, (traj, missing)) = event_truth(&l);
    let lost = lost_readings("deadband-resynced", &l, first);
    let guard = agent::policy::deadband::DeadbandGuard::resynced(100);
    let o = agent::baselines::deadband_as_live(
        &traj,
        &env_config(&l, 0.01),
        &KalmanCa::default(),
        0.3,
        guard,
        100,
        &missing,
        &lost,
    );
    eprintln!("deadband-resynced: {} readings reported lost let go of", l.agent["deadband_resyncs"]);
    assert!(l.agent["deadband_resyncs"].as_u64().is_some(), "the summary counts the resyncs");
    assert_windows_agree("deadband-resynced", &l, first, &o);
}

#[test]
fn the_learned_event_triggered_sender_live_agrees_with_offline() {
    let model = root().join("models/event-triggered-actor-star-bound-1_8.onnx");
    let section = format!("[agent]\npolicy = \"event-triggered\"\nmodel = \"{}\"\n", model.display());
    let Some(l) = live("event", &section, CHANNEL) else { return };
    assert_healthy("event-triggered", &l);
    assert_eq!(l.agent["policy"].as_str(), Some("event-triggered"));
    assert_eq!(l.agent["actor_failures"].as_u64(), Some(0));
    let periods = l.agent["event_periods"][0].as_u64().expect("periods");
    assert!(periods >= 150, "a period every 100 ms of a 20 s session: {periods}");
    let (first, (traj, missing)) = event_truth(&l);
    // the same actor offline on the same readings. Its state is the device's own view and the
    // loss its receive reports show, so which samples the channel loses moves its knobs (the
    // heartbeat, the loss it sees): the live session must fall where offline sessions on other
    // channel seeds do, within 2 % (load) and 10 % (error) of the mean of 8, or three of their
    // standard deviations where those are wider (as the KC-TD3 actor's test)
    let mut actor = agent::policy::event_actor::EventActor::load(&model).expect("actor");
    let task = agent::event_env::EventTask { space: actor.space(), bound_deg2: actor.bound_deg2(), window: 100 };
    let cfg = env_config(&l, 0.01);
    let mut thresholds = std::collections::BTreeSet::new();
    let runs: Vec<(f64, f64)> = (0..8u64)
        .map(|i| {
            let c = EnvConfig { seed: SEED + i, ..cfg };
            let (o, periods) =
                agent::event_env::run_event_policy(&traj, &c, &KalmanCa::default(), task, &missing, |s| {
                    actor.output(s)
                });
            thresholds.extend(periods.iter().map(|p| p.threshold_deg.to_bits()));
            let windows: Vec<SegmentOutcome> = o
                .window_errors_deg2
                .as_deref()
                .unwrap_or(&[])
                .iter()
                .enumerate()
                .map(|(k, e)| (first + 100 * k as u64, 0.0, *e))
                .collect();
            (o.load, means(&l.disturbed, &windows, 100).1)
        })
        .collect();
    assert!(thresholds.len() > 5, "the actor sets the threshold by the period: {} distinct", thresholds.len());
    let stats = |f: fn(&(f64, f64)) -> f64| {
        let v: Vec<f64> = runs.iter().map(f).collect();
        let m = v.iter().sum::<f64>() / v.len() as f64;
        (m, (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt())
    };
    let ((lm, ls), (em, es)) = (stats(|r| r.0), stats(|r| r.1));
    let live: Vec<SegmentOutcome> = l.agent["window_errors_deg2"]
        .as_array()
        .expect("windows")
        .iter()
        .enumerate()
        .map(|(k, e)| (first + 100 * k as u64, 0.0, e.as_f64().unwrap_or(f64::NAN)))
        .collect();
    let (_, err, left_out) = means(&l.disturbed, &live, 100);
    let load = l.agent["load"].as_f64().expect("load");
    eprintln!(
        "event-triggered: live load {load:.5} error {err:.4e}; offline, same seed: load {:.5} error {:.4e}; 8 seeds: load {lm:.5} sd {ls:.5}, error {em:.4e} sd {es:.4e}",
        runs[0].0, runs[0].1
    );
    assert!((load - lm).abs() <= (3.0 * ls).max(0.02 * lm), "live load {load} vs offline {lm} sd {ls}");
    assert!((err - em).abs() <= (3.0 * es).max(0.10 * em), "live error {err} vs offline {em} sd {es}");
    assert_enough_judged("event-triggered: windows", left_out, live.len(), &l.rt);
}

#[test]
fn with_the_predictions_fed_back_the_device_knows_what_the_twin_showed_to_f32_precision() {
    let link = format!("{CALM_LINK}\nfeedback = \"predictions\"");
    let Some(l) = live_with("predictions", "[agent]\npolicy = \"fixed\"\nw = 70\nn = 2\n", CHANNEL, &link) else {
        return;
    };
    assert_healthy("predictions", &l);
    // the device's display from the twin's own predictions against the poses it streamed: the
    // predictions cross the wire as f32
    let last = l.agent["slots"][1].as_u64().expect("last slot");
    let by_slot: std::collections::HashMap<u64, [f64; 7]> =
        l.display.iter().filter_map(|(s, shown, _)| shown.map(|q| (*s, q))).collect();
    let mut compared = 0;
    for p in l.poses.iter().filter(|p| p.slot <= last) {
        if let (Some(q), Some(d)) = (p.shown, by_slot.get(&p.slot)) {
            for j in 0..7 {
                assert!((q[j] - d[j]).abs() <= 1e-6 * q[j].abs().max(1.0), "slot {}: twin {q:?} device {d:?}", p.slot);
            }
            compared += 1;
        }
    }
    assert!(compared > 1000, "compared {compared}");
    assert_eq!(l.agent["predictions_missing"].as_u64(), Some(0));
    // the same session's error as the offline environment's
    let (from, to) = span(&l);
    assert_agrees("predictions", &l, &offline_segments(truth(&l, from, to), from, env_config(&l, 0.01), replay(&l)));
    // the paper's feedback costs: 250 predicted slots x 7 joints x 4 bytes a segment
    let fb = l.device["feedback_bytes_per_s"].as_f64().expect("feedback");
    eprintln!("predictions fed back: {fb:.0} B/s");
    assert!(fb > 50_000.0, "feedback {fb} B/s");
}
