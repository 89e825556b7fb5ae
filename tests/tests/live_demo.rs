//! `twinsync demo` as a user runs it (the workspace's own binaries): the whole system on the sim
//! backend, its JSON summary, its recording and the profile of that recording. CI also runs the
//! README's release command and reads the recording with the Python `mcap` package.

use system_tests::live::{bin, read_json, scratch};

#[test]
fn the_demo_records_the_whole_session_and_its_profile_counts_every_packet() {
    let dir = scratch("demo");
    let out = dir.join("session");
    let summary = dir.join("demo.json");
    let run = std::process::Command::new(bin("twinsync"))
        .args(["demo", "--duration", "8s", "--seed", "3"])
        .args(["--out-dir", &out.display().to_string(), "--json", &summary.display().to_string()])
        .current_dir(system_tests::live::root())
        .output()
        .expect("the demo runs");
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "the demo failed: {text}{}", String::from_utf8_lossy(&run.stderr));
    assert!(text.contains("every sample, no prediction"), "no summary table:\n{text}");
    assert!(text.contains("load") && text.contains("sent") && text.contains("lateness"), "no status line:\n{text}");
    let s = read_json(&summary);
    for key in [
        "load",
        "avg_error_deg2",
        "baseline_avg_error_deg2",
        "bound_deg2",
        "constraint_met",
        "frames_published",
        "packets_sent",
        "packets_lost",
        "recording",
    ] {
        assert!(!s[key].is_null(), "{key} missing from the demo's JSON: {s}");
    }
    assert!(s["load"].as_f64().unwrap_or(1.0) < 0.5, "the co-design sends far less than every sample: {}", s["load"]);
    assert_eq!(s["recording_finished"], true);
    assert_eq!(s["frames_recorded"], s["frames_published"], "the recording holds every frame");

    let profile = dir.join("profile.json");
    let p = std::process::Command::new(bin("twinsync"))
        .args(["profile", s["recording"].as_str().unwrap_or_default()])
        .args(["--out", &dir.join("profile").display().to_string(), "--json", &profile.display().to_string()])
        .output()
        .expect("the profiler runs");
    assert!(p.status.success(), "profile failed: {}", String::from_utf8_lossy(&p.stderr));
    let p = read_json(&profile);
    let stage = |name: &str| {
        let st = p["stages"].as_array().and_then(|v| v.iter().find(|x| x["name"] == name)).cloned();
        let st = st.unwrap_or_else(|| panic!("no stage {name} in {p}"));
        st["count"].as_u64().unwrap_or(0) + st["negative"].as_u64().unwrap_or(0)
    };
    let frames = s["frames_published"].as_u64().unwrap_or(0);
    let accepted = s["packets_sent"].as_u64().unwrap_or(0) - s["packets_lost"].as_u64().unwrap_or(0);
    assert_eq!(stage("rt.deadline_to_handoff"), frames);
    assert_eq!(stage("ipc.handoff_to_recorder"), frames);
    assert_eq!(stage("link.reading_to_twin"), accepted, "one value per sample the twin accepted");
    assert!(stage("link.feedback_return") > 0);
    assert_eq!(stage("twin.display_lag"), s["recorded_messages"]["/twin/joint_states"].as_u64().unwrap_or(0));
    for f in ["ccdf.svg", "ccdf.png", "histograms.svg", "histograms.png", "profile.md"] {
        assert!(dir.join("profile").join(f).is_file(), "{f} not written");
    }
}
