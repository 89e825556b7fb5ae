//! The `rt-core` binary as a user runs it: JSON summary, clear errors for bad input, and a
//! recording that replays to the same stream.

mod common;
use std::process::Command;

fn rt_core(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_rt-core")).args(args).output().expect("rt-core runs")
}

fn json(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("summary written")).expect("valid JSON")
}

const FAST: [&str; 6] = ["--clock", "virtual", "--priority", "0", "--no-mlock", "--no-ipc"];

#[test]
fn the_summary_json_has_the_documented_fields() {
    let tmp = common::temp_dir("cli-json");
    let dir = tmp.path();
    let out = dir.join("s.json");
    let o = rt_core(&[&FAST[..], &["--duration", "2s", "--seed", "3", "--json", out.to_str().expect("utf8")]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&out);
    assert_eq!(v["frames_published"], 2000);
    assert_eq!(v["overruns"], 0);
    assert_eq!(v["end"], "finished");
    for k in ["p50", "p99", "p999", "max"] {
        assert!(v["lateness_us"][k].is_number(), "lateness_us.{k}");
        assert!(v["tick_us"][k].as_f64().is_some_and(|x| x > 0.0), "tick_us.{k}");
    }
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("2000 frames published"), "{text}");
}

#[test]
fn a_real_time_session_publishes_every_frame_over_iceoryx2() {
    let tmp = common::temp_dir("cli-rt");
    let dir = tmp.path();
    let out = dir.join("s.json");
    let prefix = format!("test-cli-{}", std::process::id());
    // at the normal scheduler, beside a parallel test run, a VM stall can lose enough commands
    // for the arm's communication reflex; the session then recovers as deployed sessions do
    // (`[control] auto-recover`) and still has to publish every frame
    let o = rt_core(&[
        "--duration",
        "1s",
        "--priority",
        "0",
        "--no-mlock",
        "--auto-recover",
        "5",
        "--service-prefix",
        &prefix,
        "--json",
        out.to_str().expect("utf8"),
    ]);
    // how it ended, if not well (a CI run once saw it exit 1 with nothing on stderr after 0.9 s)
    let ended = std::fs::read_to_string(&out).ok().and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok());
    assert!(
        o.status.success(),
        "{} ({}); stdout: {}; stderr: {}; summary: {:?}",
        "rt-core failed",
        o.status,
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
        ended.as_ref().map(|v| (&v["end"], &v["states_lost"], &v["lateness_us"]["max"]))
    );
    let v = json(&out);
    assert_eq!(v["clock"], "real-time");
    // a VM stall longer than a period drops those cycles' states, as the robot's stream would;
    // every state delivered is published, and delivered plus lost cover the second (a stall at
    // the very end can carry the last state past it, by at most the longest lateness)
    let lost = v["states_lost"].as_u64().expect("states_lost");
    let ticks = v["ticks"].as_u64().expect("ticks");
    assert_eq!(v["frames_published"].as_u64(), Some(ticks));
    assert_eq!(v["publish_failures"], 0);
    assert_eq!(v["lateness_us"]["count"].as_u64(), Some(ticks));
    let late_ms = (v["lateness_us"]["max"].as_f64().expect("max") / 1e3).ceil() as u64;
    assert!((1000..=1001 + late_ms).contains(&(ticks + lost)), "{ticks} delivered + {lost} lost, latest {late_ms} ms");
}

#[test]
fn an_unknown_config_key_is_refused_by_name() {
    let tmp = common::temp_dir("cli-config");
    let dir = tmp.path();
    let cfg = dir.join("bad.toml");
    std::fs::write(&cfg, "[session]\nduration = \"1s\"\n[rt]\npriorty = 80\n").expect("write");
    let o = rt_core(&["--config", cfg.to_str().expect("utf8")]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("priorty") && err.contains("bad.toml"), "{err}");
}

#[test]
fn a_broken_trajectory_is_a_clear_error() {
    let tmp = common::temp_dir("cli-broken");
    let dir = tmp.path();
    let csv = dir.join("broken.csv");
    std::fs::write(&csv, "t_s,q1,q2\n0,0.1,0.2\n0.001,oops,0.2\n").expect("write");
    let o = rt_core(&[&FAST[..], &["--source", "replay", csv.to_str().expect("utf8")]].concat());
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("line 3") && err.contains("oops"), "{err}");
}

#[test]
fn a_recording_replays_to_the_same_digest() {
    let tmp = common::temp_dir("cli-replay");
    let dir = tmp.path();
    let rec = dir.join("star.csv");
    let (a, b) = (dir.join("a.json"), dir.join("b.json"));
    let o = rt_core(
        &[
            &FAST[..],
            &[
                "--duration",
                "3s",
                "--seed",
                "9",
                "--record",
                rec.to_str().expect("utf8"),
                "--json",
                a.to_str().expect("utf8"),
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = rt_core(
        &[
            &FAST[..],
            &[
                "--duration",
                "3s",
                "--seed",
                "9",
                "--source",
                "replay",
                rec.to_str().expect("utf8"),
                "--json",
                b.to_str().expect("utf8"),
            ],
        ]
        .concat(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (a, b) = (json(&a), json(&b));
    assert_eq!(a["recorded_frames"], 3000);
    assert!(a["frames_digest"].is_string());
    assert_eq!(a["frames_digest"], b["frames_digest"]);
    assert!(b["source"].as_str().is_some_and(|s| s.contains("commanded")), "{}", b["source"]);
}
