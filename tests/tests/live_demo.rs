//! `twinsync demo` as a user runs it (the workspace's own binaries): the whole system on the sim
//! backend, its JSON summary, its recording and the profile of that recording. CI also runs the
//! README's release command and reads the recording with the Python `mcap` package.
//! The demo here also serves the twin's page and Foxglove live, and none of what it writes or
//! prints holds its key.

use system_tests::live::{bin, read_json, scratch};

#[test]
fn the_demo_records_the_whole_session_and_its_profile_counts_every_packet() {
    let dir = scratch("demo");
    let out = dir.join("session");
    let summary = dir.join("demo.json");
    let ip = system_tests::live::loopback("demo");
    let witness = system_tests::witness::global();
    let started = franka_facts::clock::monotonic_ns();
    let run = std::process::Command::new(bin("twinsync"))
        .args(["demo", "--duration", "8s", "--seed", "3"])
        .args(["--http", &format!("{ip}:47110"), "--foxglove", &format!("{ip}:47111")])
        .args(["--out-dir", &out.display().to_string(), "--json", &summary.display().to_string()])
        .current_dir(system_tests::live::root())
        .output()
        .expect("the demo runs");
    let text = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "the demo failed: {text}{}", String::from_utf8_lossy(&run.stderr));
    assert!(text.contains("every sample, no prediction"), "no summary table:\n{text}");
    assert!(text.contains("load") && text.contains("sent") && text.contains("lateness"), "no status line:\n{text}");
    assert!(text.contains(&format!("the twin's page: http://{ip}:47110/")), "the page's address is not said:\n{text}");
    assert!(text.contains(&format!("foxglove live: ws://{ip}:47111")), "Foxglove's address is not said:\n{text}");
    the_key_is_in_none_of(&out, &[&run.stdout, &run.stderr]);
    let s = read_json(&summary);
    for key in [
        "load",
        "avg_error_deg2",
        "baseline_avg_error_deg2",
        "bound_deg2",
        "constraint_met",
        "machine_stalls",
        "segments_disturbed",
        "undisturbed_avg_error_deg2",
        "frames_published",
        "packets_sent",
        "packets_lost",
        "recording",
    ] {
        assert!(!s[key].is_null(), "{key} missing from the demo's JSON: {s}");
    }
    let ended = franka_facts::clock::monotonic_ns();
    assert!(s["load"].as_f64().unwrap_or(1.0) < 0.5, "the co-design sends far less than every sample: {}", s["load"]);
    // the segments the host disturbed are a part of those counted; the rest have their own mean
    let (counted, disturbed) = (s["segments_disturbed"][0].as_u64(), s["segments_disturbed"][1].as_u64());
    assert!(counted.is_some_and(|c| c > 0) && disturbed <= counted, "segments disturbed: {}", s["segments_disturbed"]);
    assert!(
        s["undisturbed_errors_known"].as_u64() <= counted.map(|c| c - disturbed.unwrap_or(0)),
        "more undisturbed errors known than undisturbed segments: {s}"
    );
    // the bound, beside the load: over the whole session, or over the segments the host did not
    // disturb when the independent witness saw the stalls that disturbed the rest
    let (counted, disturbed) = (counted.unwrap_or(0), disturbed.unwrap_or(0));
    let (bound, whole, clean) =
        (s["bound_deg2"].as_f64(), s["avg_error_deg2"].as_f64(), s["undisturbed_avg_error_deg2"].as_f64());
    let bound = bound.expect("the demo's bound");
    if s["constraint_met"] != true {
        let seen = witness.seen(started, ended);
        let lost = s["machine_stalls"][1].as_u64().unwrap_or(0);
        let said = format!(
            "the demo's error {whole:?} deg² over the whole session against its bound {bound} deg²; {disturbed} of \
             {counted} segments disturbed ({lost} states lost); over the demo, {seen}"
        );
        assert!(disturbed > 0 && 2 * seen.missed >= lost.max(1), "{said}: not the host's doing");
        if 2 * disturbed >= counted {
            system_tests::not_judged(&format!("the demo's bound: too few segments left to judge; {said}"));
        } else {
            assert!(clean.is_some_and(|c| c <= bound), "undisturbed error {clean:?} deg² over the bound; {said}");
        }
    }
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
    let stage_json = |name: &str| {
        let st = p["stages"].as_array().and_then(|v| v.iter().find(|x| x["name"] == name)).cloned();
        st.unwrap_or_else(|| panic!("no stage {name} in {p}"))
    };
    let stage = |name: &str| {
        let st = stage_json(name);
        st["count"].as_u64().unwrap_or(0) + st["negative"].as_u64().unwrap_or(0)
    };
    let frames = s["frames_published"].as_u64().unwrap_or(0);
    let accepted = s["packets_sent"].as_u64().unwrap_or(0) - s["packets_lost"].as_u64().unwrap_or(0);
    assert_eq!(stage("rt.deadline_to_handoff"), frames);
    assert_eq!(stage("ipc.handoff_to_recorder"), frames);
    assert_eq!(stage("link.reading_to_twin"), accepted, "one value per sample the twin accepted");
    assert!(stage("link.feedback_return") > 0);
    // every pose the twin showed is either a value or counted as shown after the arm's last frame
    let after_arm = stage_json("twin.display_lag")["after_arm"].as_u64().expect("display_lag's after_arm");
    assert_eq!(
        stage("twin.display_lag") + after_arm,
        s["recorded_messages"]["/twin/joint_states"].as_u64().unwrap_or(0)
    );
    for f in ["ccdf.svg", "ccdf.png", "histograms.svg", "histograms.png", "profile.md"] {
        assert!(dir.join("profile").join(f).is_file(), "{f} not written");
    }
}

/// The session's key (its key file) appears in none of the demo's outputs: every file it wrote
/// (summaries, logs, the recording, the frames) and what it printed, as hex of either case or as
/// its 32 bytes.
fn the_key_is_in_none_of(out: &std::path::Path, printed: &[&[u8]]) {
    let key_file = out.join("twinsync.key");
    let hex = std::fs::read_to_string(&key_file).expect("the demo's key file").trim().to_string();
    assert_eq!(hex.len(), 64, "a key of 64 hex digits");
    let raw: Vec<u8> = (0..32).map(|i| u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).expect("hex")).collect();
    let needles = [hex.to_lowercase().into_bytes(), hex.to_uppercase().into_bytes(), raw];
    let leaks = |what: &str, bytes: &[u8]| {
        for n in &needles {
            assert!(!bytes.windows(n.len()).any(|w| w == n.as_slice()), "the key appears in {what}");
        }
    };
    for (i, p) in printed.iter().enumerate() {
        leaks(if i == 0 { "the demo's stdout" } else { "the demo's stderr" }, p);
    }
    let mut dirs = vec![out.to_path_buf()];
    let mut files = 0;
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).expect("the session's folder").flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p != key_file {
                leaks(&p.display().to_string(), &std::fs::read(&p).expect("a file of the session"));
                files += 1;
            }
        }
    }
    assert!(files >= 8, "only {files} files to look in");
}
