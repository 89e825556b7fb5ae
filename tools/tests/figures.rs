//! The figures tool on a small synthetic evaluation: every figure is written as SVG and PNG, the
//! files are what they say they are, and a missing font is a clear error.

use std::path::Path;
use tools::figures::{render_all, Inputs};

const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// A folder for one test, removed when dropped.
fn scratch(name: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("figures-{name}-")).tempdir().expect("scratch dir")
}

fn write_run(dir: &Path, variant: &str, ratio: f64, seed: u64) {
    let stem = format!("star_{variant}_c{ratio}_s{seed}");
    let mut log = String::from("episode,load,avg_error_deg2,lambda,segments\n");
    for e in 0..40 {
        let load = 0.5 / (1.0 + e as f64) + 0.02 * seed as f64;
        log.push_str(&format!("{e},{load},{},{},150\n", 0.05 + 0.001 * e as f64, 0.01 * e as f64));
    }
    std::fs::write(dir.join(format!("{stem}.log.csv")), log).expect("log");
    let trace: Vec<(u32, u32, f64)> =
        (0..150).map(|k| (50 + (k % 50) as u32, 2 + (k % 3) as u32, 0.01 * (1 + k % 7) as f64)).collect();
    let result = serde_json::json!({
        "session": "star", "variant": variant, "seed": seed, "constraint_ratio": ratio,
        "baseline_error_deg2": 0.5, "bound_deg2": ratio * 0.5, "episodes": 40, "train_seconds": 2.0,
        "env_steps": 6000, "updates": 5000, "load": 0.03, "avg_error_deg2": 0.04, "trace": trace,
    });
    std::fs::write(dir.join(format!("{stem}.result.json")), result.to_string()).expect("result");
}

fn write_table(dir: &Path, seed: u64, loss: f64) {
    let mut plans = Vec::new();
    for w in (50..=100).step_by(5) {
        for n in 2..=w {
            plans.push(serde_json::json!([w, n, n as f64 / w as f64, 0.5 * (w as f64 / 100.0).powi(3) / n as f64]));
        }
    }
    let errs: Vec<f64> = (0..200).map(|k| 0.001 * (1 + k % 37) as f64).collect();
    let table = serde_json::json!({
        "session": "star", "seed": seed, "delay_ms": 50.0, "loss": loss, "predictor": "kalman-ca",
        "baseline_error_deg2": 0.5, "rows": [],
        "segment_errors": [
            {"policy": "baseline", "constraint_ratio": 1.0, "segment_errors_deg2": errs},
            {"policy": "exhaustive-search", "constraint_ratio": 0.125, "segment_errors_deg2": errs},
            {"policy": "kc-td3", "constraint_ratio": 0.125, "segment_errors_deg2": errs},
        ],
        "static_plans_w_n_load_error": plans,
        "deadband_curve": [
            {"threshold_deg": 0.1, "load": 0.05, "avg_error_deg2": 0.01},
            {"threshold_deg": 1.0, "load": 0.01, "avg_error_deg2": 0.2}
        ],
    });
    std::fs::write(dir.join(format!("star-seed-{seed}.table.json")), table.to_string()).expect("table");
}

#[test]
fn every_figure_is_written_as_svg_and_png() {
    let runs_tmp = scratch("runs");
    let runs = runs_tmp.path();
    let ablations_tmp = scratch("ablations");
    let ablations = ablations_tmp.path();
    let lossy_tmp = scratch("lossy");
    let lossy = lossy_tmp.path();
    for seed in 1..=2 {
        for ratio in [0.125, 0.4375] {
            write_run(runs, "kc-td3", ratio, seed);
        }
        write_table(runs, seed, 0.0);
        for v in ["kc-td3", "ddpg-lag", "full-state"] {
            write_run(ablations, v, 0.125, seed);
        }
    }
    write_table(lossy, 1, 0.1);
    let predictors = runs.join("predictors.json");
    let curve = r#"{"rows":[{"session":"s","spacing_ms":35,"predictor":"hold","mse_deg2_by_horizon_ms":[[10,0.01],[100,1.0]]}]}"#;
    std::fs::write(&predictors, curve).expect("predictors");
    let held_out = runs.join("held-out.json");
    write_held_out(&held_out);
    let out_tmp = scratch("out");
    let out = out_tmp.path();
    let written = render_all(&Inputs {
        runs: Some(runs.to_path_buf()),
        ablations: Some(ablations.to_path_buf()),
        tradeoff: vec![runs.to_path_buf(), lossy.to_path_buf()],
        predictors: Some(predictors),
        held_out: vec![held_out],
        font: FONT.into(),
        smooth: 5,
        out: out.to_path_buf(),
    })
    .expect("figures render");
    let names: Vec<String> =
        written.iter().map(|p| p.file_name().expect("name").to_string_lossy().into_owned()).collect();
    for fig in [
        "training-curves",
        "action-trace",
        "fixed-policies",
        "ccdf",
        "tradeoff",
        "ablations",
        "predictors",
        "ccdf-held-out",
    ] {
        for ext in ["svg", "png"] {
            assert!(names.contains(&format!("{fig}.{ext}")), "{fig}.{ext} missing from {names:?}");
        }
        let png = std::fs::read(out.join(format!("{fig}.png"))).expect("png");
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{fig}.png is a PNG");
        assert!(png.len() > 10_000, "{fig}.png has content ({} bytes)", png.len());
        let svg = std::fs::read_to_string(out.join(format!("{fig}.svg"))).expect("svg");
        assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{fig}.svg is an SVG");
    }
    let training = std::fs::read_to_string(out.join("training-curves.svg")).expect("svg");
    assert!(training.contains("episode") && training.contains("bound 1/8 x baseline (2 seeds)"));
    let ablation = std::fs::read_to_string(out.join("ablations.svg")).expect("svg");
    assert!(ablation.contains("DDPG-Lag") && ablation.contains("without state reduction"));
    // one panel per bound, the learner beside the static sender, each with its windows counted;
    // the Baseline's row and the training split are not drawn, nor a motion no row has
    let ccdf = std::fs::read_to_string(out.join("ccdf-held-out.svg")).expect("svg");
    assert!(ccdf.contains("bound 1/16 x Baseline") && ccdf.contains("bound 1/8 x Baseline"), "panels");
    assert!(ccdf.contains("deadband (1500 windows)") && ccdf.contains("learned event-triggered (1500 windows)"));
    assert!(ccdf.contains("KC-TD3 forgetting the warm-up (1500 windows)"), "the winning variant drawn");
    assert!(ccdf.contains("learned event-triggered, best feasible (1500 windows)"));
    assert_eq!(ccdf.matches(" x Baseline").count(), 2, "no panel for the Baseline's own row");
    assert!(!ccdf.contains("(150 windows)"), "only held-out rows");
    assert!(!names.iter().any(|n| n.starts_with("ccdf-held-out-2x")), "no 2x rows, no 2x figure");
}

/// A `pooled_tails` list as `agent eval --json` writes it, from agent's own statistics: two
/// policies at two bounds on 10 held-out sessions, and a training row of one session.
fn write_held_out(path: &Path) {
    let session =
        |g: usize, scale: f64| -> Vec<f64> { (0..150).map(|i| scale * (1 + i * 10 + g) as f64 / 1500.0).collect() };
    let mut tails = Vec::new();
    for ratio in [0.0625, 0.125] {
        for (policy, scale) in [
            ("deadband", 0.1),
            ("event-triggered", 0.2),
            ("kc-td3 forgetting the warm-up", 0.15),
            ("event-triggered, best-feasible", 0.12),
        ] {
            let groups: Vec<Vec<f64>> = (0..10).map(|g| session(g, scale * ratio)).collect();
            tails.push(serde_json::json!({ "policy": policy, "constraint_ratio": ratio, "split": "held-out",
                "motion": "star", "ccdf_deg2": agent::stats::pooled_ccdf(&groups, 1) }));
        }
        tails.push(serde_json::json!({ "policy": "deadband", "constraint_ratio": ratio, "split": "train",
            "motion": "training", "ccdf_deg2": agent::stats::pooled_ccdf(&[session(0, 1.0)], 1) }));
    }
    tails.push(serde_json::json!({ "policy": "baseline", "constraint_ratio": 1.0, "split": "held-out",
        "motion": "star", "ccdf_deg2": agent::stats::pooled_ccdf(&[session(0, 1.0)], 1) }));
    std::fs::write(path, serde_json::json!({ "rows": [], "pooled_tails": tails }).to_string()).expect("held-out");
}

#[test]
fn a_held_out_file_written_before_its_distributions_is_a_clear_error() {
    let dir_tmp = scratch("old-held-out");
    let dir = dir_tmp.path();
    let path = dir.join("old.json");
    let old = r#"{"rows":[],"pooled_tails":[{"policy":"deadband","constraint_ratio":0.125,"split":"held-out","motion":"star"}]}"#;
    std::fs::write(&path, old).expect("old");
    let err = tools::figures::held_out::pooled_ccdfs(&[path]).expect_err("no distributions");
    assert!(format!("{err:#}").contains("re-run"), "{err:#}");
}

#[test]
fn a_missing_font_is_a_clear_error() {
    let out_tmp = scratch("nofont");
    let out = out_tmp.path();
    let err = render_all(&Inputs {
        runs: Some(out.to_path_buf()),
        ablations: None,
        tradeoff: Vec::new(),
        predictors: None,
        held_out: Vec::new(),
        font: out.join("no-such-font.ttf"),
        smooth: 1,
        out: out.join("figs"),
    })
    .expect_err("no font");
    assert!(format!("{err:#}").contains("fonts-dejavu-core"), "{err:#}");
}
