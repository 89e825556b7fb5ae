//! `agent eval` as a user runs it: a recorded trajectory in, the Table II rows out as JSON.

use std::process::Command;

#[test]
fn eval_writes_the_documented_rows_for_a_recorded_trajectory() {
    let tmp = tempfile::Builder::new().prefix("agent-eval-").tempdir().expect("temp dir");
    let dir = tmp.path();
    let out = dir.join("t.json");
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../testdata/schunk-run1.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args([
            "eval",
            "--trajectory",
            data,
            "--delay-ms",
            "20",
            "--w-max",
            "60",
            "--w-step",
            "10",
            "--json",
            out.to_str().expect("utf8"),
        ])
        .output()
        .expect("agent runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("json written")).expect("valid JSON");
    let rows = v["rows"].as_array().expect("rows");
    // baseline, then exhaustive search, deadband, the guarded deadband and the resynchronised
    // deadband at each of the three default constraints
    assert_eq!(rows.len(), 13);
    assert_eq!(rows.iter().filter(|r| r["policy"] == "deadband-resynced").count(), 3);
    for r in rows {
        for k in [
            "session",
            "policy",
            "constraint_ratio",
            "load",
            "avg_error_deg2",
            "p99_error_deg2",
            "p999_error_deg2",
            "constraint_met",
            "wire_bytes_per_s",
            "time_avg_error_deg2",
            "split",
            "motion",
        ] {
            assert!(!r[k].is_null(), "row lacks {k}: {r}");
        }
    }
    assert_eq!(rows[0]["policy"], "baseline");
    assert!((rows[0]["load"].as_f64().expect("load") - 1.0).abs() < 1e-12);
    let search: Vec<_> = rows.iter().filter(|r| r["policy"] == "exhaustive-search").collect();
    assert_eq!(search.len(), 3);
    // every row was tuned and scored on this session
    assert!(rows.iter().all(|r| r["split"] == "train"));
    // one load for every policy (packets per slot) and the bytes it costs on the wire: every
    // sample 122 bytes with IP and UDP headers, a report (15) per closed segment, riding on the
    // ten feedback datagrams a second (73 bytes each, and one report repeated), a probe and its
    // answer (228) every 2 s: the Baseline's 1,000 samples and closes a second cost 137,994
    // bytes a second (the session's last part-interval aside)
    let bytes = |r: &serde_json::Value| r["wire_bytes_per_s"].as_f64().expect("bytes");
    let baseline = 122_000.0 + 1_010.0 * 15.0 + 10.0 * 73.0 + 228.0 / 2.0;
    assert!((bytes(&rows[0]) - baseline).abs() < 1e-3 * baseline, "the Baseline: {}", rows[0]);
    for r in &rows[1..] {
        let samples = r["load"].as_f64().expect("load") * 122_000.0;
        assert!(bytes(r) > samples + 10.0 * 73.0 && bytes(r) < bytes(&rows[0]), "{r}");
    }
    for r in search {
        assert_eq!(r["constraint_met"], true, "{r}");
        assert!(r["load"].as_f64().expect("load") < 1.0);
    }
    // the guarded deadband: tuned like the bare one, and its heartbeat (a reading at least every
    // W_max = 60 slots) is a floor under its load
    let guarded: Vec<_> = rows.iter().filter(|r| r["policy"] == "deadband-guarded").collect();
    assert_eq!(guarded.len(), 3);
    for r in guarded {
        assert!(r["threshold_deg"].as_f64().is_some(), "{r}");
        assert!(r["load"].as_f64().expect("load") >= 0.9 / 60.0, "{r}");
    }
}

#[test]
fn bad_arguments_are_clear_errors() {
    let o = Command::new(env!("CARGO_BIN_EXE_agent")).args(["eval", "--loss", "1.5"]).output().expect("agent runs");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--loss"));
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args(["eval", "--loss", "0.1", "--burst", "0.5"])
        .output()
        .expect("agent runs");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--burst"));
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args(["eval", "--trajectory", "/nonexistent.csv"])
        .output()
        .expect("agent runs");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("nonexistent"));
}

#[test]
fn train_writes_a_log_and_an_actor_and_the_same_seed_repeats_them() {
    let tmp = tempfile::Builder::new().prefix("agent-train-").tempdir().expect("temp dir");
    let dir = tmp.path();
    let run = |name: &str, seed: &str| {
        let (log, ckpt) = (dir.join(format!("{name}.csv")), dir.join(format!("{name}.json")));
        let o = Command::new(env!("CARGO_BIN_EXE_agent"))
            .args(["train", "--duration-s", "4", "--episodes", "6", "--seed", seed])
            .args(["--log", log.to_str().expect("utf8"), "--checkpoint", ckpt.to_str().expect("utf8")])
            .output()
            .expect("agent runs");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (std::fs::read_to_string(log).expect("log"), std::fs::read_to_string(&ckpt).expect("checkpoint"), ckpt)
    };
    let (log_a, ckpt_a, path) = run("a", "2");
    assert_eq!(log_a.lines().count(), 7, "a header and one row per episode:\n{log_a}");
    assert!(log_a.starts_with("episode,load,avg_error_deg2,lambda,segments"));
    agent::rl::checkpoint::Checkpoint::load(&path).expect("the checkpoint loads");
    let (log_b, ckpt_b, _) = run("b", "2");
    assert_eq!(log_a, log_b);
    assert_eq!(ckpt_a, ckpt_b, "same seed, same actor");
}

#[test]
fn an_evaluation_with_out_dir_keeps_every_run_and_resumes_from_them() {
    let tmp = tempfile::Builder::new().prefix("agent-eval-out-").tempdir().expect("temp dir");
    let dir = tmp.path();
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/../testdata/schunk-run1.csv");
    let eval = |json: &str| {
        Command::new(env!("CARGO_BIN_EXE_agent"))
            .args(["eval", "--trajectory", data, "--delay-ms", "20", "--w-max", "60", "--w-step", "10"])
            .args(["--constraint-ratio", "0.5", "--episodes", "2", "--seeds", "2", "--jobs", "2"])
            .args(["--also", "ddpg-lag", "--out-dir", dir.to_str().expect("utf8"), "--json"])
            .arg(dir.join(json))
            .output()
            .expect("agent runs")
    };
    let run = |json: &str| {
        let o = eval(json);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let printed = run("first.json");
    assert!(printed.contains("over 2 seeds"), "a summary over seeds: {printed}");
    let names: Vec<String> = std::fs::read_dir(dir)
        .expect("out dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    // two seeds x two learners, each with log, checkpoint, ONNX actor and outcome
    for ext in [".log.csv", ".actor.json", ".actor.onnx", ".result.json"] {
        assert_eq!(names.iter().filter(|n| n.ends_with(ext)).count(), 4, "{ext} in {names:?}");
    }
    let table = names.iter().find(|n| n.ends_with(".table.json")).expect("a session table");
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join(table)).expect("read")).expect("json");
    // W from 20 to 60 in steps of 10, every n from 2 to W
    let plans: usize = [20usize, 30, 40, 50, 60].iter().map(|w| w - 1).sum();
    assert_eq!(t["static_plans_w_n_load_error"].as_array().expect("plans").len(), plans);
    assert_eq!(t["segment_errors"].as_array().expect("tails").len(), t["rows"].as_array().expect("rows").len());
    assert!(!t["deadband_curve"].as_array().expect("curve").is_empty());
    // the second time every run is read back: the same rows, and the outcome files untouched
    let stamp = |n: &str| std::fs::metadata(dir.join(n)).expect("meta").modified().expect("mtime");
    let results: Vec<&String> = names.iter().filter(|n| n.ends_with(".result.json")).collect();
    let before: Vec<_> = results.iter().map(|n| stamp(n)).collect();
    run("second.json");
    let after: Vec<_> = results.iter().map(|n| stamp(n)).collect();
    assert_eq!(before, after, "finished runs are not trained again");
    let rows = |f: &str| -> serde_json::Value {
        serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(dir.join(f)).expect("read")).expect("json")
            ["rows"]
            .clone()
    };
    assert_eq!(rows("first.json"), rows("second.json"));

    // an actor that training wrote and that no longer loads: its row is not made (nor scored
    // another way), every other row is, the failure is written beside them and said, and the
    // evaluation ends in an error
    let actor = names.iter().find(|n| n.ends_with(".actor.onnx")).expect("an actor");
    std::fs::write(dir.join(actor), b"not an ONNX model").expect("spoil the actor");
    let o = eval("third.json");
    let said = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "a row that could not be made passed: {said}");
    assert!(said.contains("no row:") && said.contains("does not load"), "{said}");
    let third: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("third.json")).expect("read")).expect("json");
    let failures = third["failures"].as_array().expect("the failures written");
    assert_eq!(failures.len(), 1, "{failures:?}");
    let lost = &failures[0];
    let kept = third["rows"].as_array().expect("rows").len();
    assert_eq!(kept + 1, rows("first.json").as_array().expect("rows").len(), "every other row made");
    let of_it = |rows: &serde_json::Value| {
        let same = |r: &&serde_json::Value| r["policy"] == lost["policy"] && r["session"] == lost["session"];
        rows.as_array().expect("rows").iter().filter(same).count()
    };
    assert_eq!(
        of_it(&third["rows"]) + 1,
        of_it(&rows("first.json")),
        "the spoilt actor's row is the one missing: {lost}"
    );
}

#[test]
fn tuned_policies_are_also_scored_on_sessions_they_never_saw() {
    let tmp = tempfile::Builder::new().prefix("agent-eval-held-").tempdir().expect("temp dir");
    let dir = tmp.path();
    let out = dir.join("t.json");
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args(["eval", "--duration-s", "3", "--w-step", "25", "--constraint-ratio", "0.125"])
        .args(["--held-out-seeds", "1", "--held-out-first-seed", "500", "--held-out-speed", "1,2"])
        .args(["--held-out-trajectory", &format!("{}/../testdata/schunk-run1.csv", env!("CARGO_MANIFEST_DIR"))])
        .args(["--json", out.to_str().expect("utf8")])
        .output()
        .expect("agent runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("json written")).expect("valid JSON");
    let rows = v["rows"].as_array().expect("rows");
    let of = |policy: &str, split: &str| -> Vec<&serde_json::Value> {
        rows.iter().filter(|r| r["policy"] == policy && r["split"] == split).collect()
    };
    for policy in ["exhaustive-search", "deadband"] {
        let train = of(policy, "train");
        let held = of(policy, "held-out");
        assert_eq!((train.len(), held.len()), (1, 3), "{policy}: one training row, three held-out sessions");
        for h in &held {
            // the same plan or threshold, unchanged, on another session with its own bound
            assert_eq!(h["plan"], train[0]["plan"], "{h}");
            assert_eq!(h["threshold_deg"], train[0]["threshold_deg"], "{h}");
            assert_eq!(h["tuned_on"], train[0]["session"]);
            assert_ne!(h["session"], train[0]["session"]);
            assert_ne!(h["baseline_error_deg2"], train[0]["baseline_error_deg2"]);
        }
        let motions: Vec<&str> = held.iter().map(|h| h["motion"].as_str().expect("motion")).collect();
        assert_eq!(motions, ["star", "star at 2x speed", "recording schunk-run1"]);
        assert!(held[2]["session"].as_str().is_some_and(|s| s.contains("schunk")), "{}", held[2]);
    }
    // the faster operator is harder for the twin: the same plan misses by more
    let held = of("exhaustive-search", "held-out");
    assert!(held[1]["avg_error_deg2"].as_f64() > held[0]["avg_error_deg2"].as_f64(), "{held:?}");
    // tails pooled per policy, bound, split and motion
    let pooled = v["pooled_tails"].as_array().expect("pooled tails");
    let fast = pooled
        .iter()
        .find(|p| p["policy"] == "deadband" && p["motion"] == "star at 2x speed")
        .expect("the fast held-out deadband's tail");
    let t = &fast["tail_deg2"];
    assert_eq!(t["count"], 30, "3 s in 100 ms windows");
    assert!(t["p999"].is_null(), "30 windows give a maximum, not a p99.9");
    assert!(t["p99"]["lo"].as_f64() <= t["p99"]["value"].as_f64() && t["max"].as_f64() >= t["p99"]["value"].as_f64());
    // beside the tail, its distribution from the same windows: ending at the largest
    let c = &fast["ccdf_deg2"];
    assert_eq!(c["count"], 30);
    let x = c["x"].as_array().expect("x");
    assert_eq!(x.last().and_then(|v| v.as_f64()), t["max"].as_f64());
    assert_eq!(c["p"].as_array().map(Vec::len), Some(x.len()));
    // the recording: its 3.74 s in windows of its own (the last 40 ms one too)
    let rec = pooled
        .iter()
        .find(|p| p["policy"] == "deadband" && p["motion"] == "recording schunk-run1")
        .expect("the recording's tail");
    assert_eq!(rec["tail_deg2"]["count"], 38, "{rec}");
    // a time scale that is not a number is named
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args(["eval", "--duration-s", "3", "--held-out-trajectory", "x.csv@fast"])
        .output()
        .expect("agent runs");
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("time scale after @"));
}
