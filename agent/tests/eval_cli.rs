//! `agent eval` as a user runs it: a recorded trajectory in, the Table II rows out as JSON.

use std::process::Command;

#[test]
fn eval_writes_the_documented_rows_for_a_recorded_trajectory() {
    let dir = std::env::temp_dir().join(format!("agent-eval-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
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
    // baseline, then exhaustive search and deadband at each of the two default constraints
    assert_eq!(rows.len(), 5);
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
        ] {
            assert!(!r[k].is_null(), "row lacks {k}: {r}");
        }
    }
    assert_eq!(rows[0]["policy"], "baseline");
    assert!((rows[0]["load"].as_f64().expect("load") - 1.0).abs() < 1e-12);
    let search: Vec<_> = rows.iter().filter(|r| r["policy"] == "exhaustive-search").collect();
    assert_eq!(search.len(), 2);
    for r in search {
        assert_eq!(r["constraint_met"], true, "{r}");
        assert!(r["load"].as_f64().expect("load") < 1.0);
    }
}

#[test]
fn bad_arguments_are_clear_errors() {
    let o = Command::new(env!("CARGO_BIN_EXE_agent")).args(["eval", "--loss", "1.5"]).output().expect("agent runs");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--loss"));
    let o = Command::new(env!("CARGO_BIN_EXE_agent"))
        .args(["eval", "--trajectory", "/nonexistent.csv"])
        .output()
        .expect("agent runs");
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("nonexistent"));
}

#[test]
fn train_writes_a_log_and_an_actor_and_the_same_seed_repeats_them() {
    let dir = std::env::temp_dir().join(format!("agent-train-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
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
