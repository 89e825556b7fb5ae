//! `predictor-bench`: inference latency of an ONNX predictor through tract, as the twin calls it
//! (one row per joint, `[7, L_in]` in, `[7, H]` out), and of the whole `Predictor::predict` call
//! around it (building the input, converting the output), with the Kalman predictor's call as
//! a reference in the same run. `tools/bench/predictor-latency.sh` runs it beside onnxruntime on
//! the same file.

use clap::Parser;
use codesign::onnx_predictor::OnnxPredictor;
use codesign::predict::{KalmanCa, Predictor};
use codesign::JOINTS;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Times a predictor model through tract.
#[derive(Debug, Parser)]
#[command(name = "predictor-bench", version, about)]
struct Cli {
    /// The ONNX model.
    #[arg(long, default_value = "models/mlp-predictor.onnx")]
    model: PathBuf,
    /// Timed calls.
    #[arg(long, default_value_t = 20_000)]
    calls: usize,
    /// Untimed calls first.
    #[arg(long, default_value_t = 1_000)]
    warmup: usize,
    /// Write the percentiles as JSON here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// A model of the same input width whose time, run as the predictor is, is one call's
    /// overhead (`tools/bench/call_overhead_model.py`); its figure is `call_overhead`.
    #[arg(long)]
    overhead_model: Option<PathBuf>,
}

/// p50, p90, p99, p99.9 and max of `ns`, in microseconds.
fn percentiles(mut ns: Vec<u64>) -> serde_json::Value {
    ns.sort_unstable();
    let q = |p: f64| ns[((p * ns.len() as f64).ceil() as usize).clamp(1, ns.len()) - 1] as f64 / 1000.0;
    serde_json::json!({ "p50_us": q(0.5), "p90_us": q(0.9), "p99_us": q(0.99), "p999_us": q(0.999), "max_us": q(1.0), "calls": ns.len() })
}

fn time(calls: usize, warmup: usize, mut f: impl FnMut(usize)) -> Vec<u64> {
    for i in 0..warmup {
        f(i);
    }
    (0..calls)
        .map(|i| {
            let t = Instant::now();
            f(i);
            t.elapsed().as_nanos() as u64
        })
        .collect()
}

fn main() -> anyhow::Result<()> {
    agent::pipe::end_quietly_when_the_reader_goes();
    let c = Cli::parse();
    anyhow::ensure!(c.calls > 0, "--calls must be positive");
    let iface = codesign::onnx::interface(&c.model)?;
    let (l_in, h) = (iface.input_width, iface.output_width);
    let plan = codesign::onnx::load(&c.model, JOINTS, l_in)?;
    // inputs as the twin builds them: a smooth history relative to its newest sample, scaled
    let inputs: Vec<Vec<f32>> = (0..64)
        .map(|k| {
            (0..JOINTS * l_in)
                .map(|i| (0.3 * ((i % l_in) as f32 * 0.05 + k as f32).sin()) - 0.3 * (k as f32).sin())
                .collect()
        })
        .collect();
    // the first outputs for the first input, to compare with the other runtime
    let first: Vec<f32> = codesign::onnx::run(&plan, inputs[0].clone(), JOINTS, l_in)
        .map_err(|e| anyhow::anyhow!(e))?
        .into_iter()
        .take(4)
        .collect();
    let mut sink = 0f32;
    // a run that failed is counted, never timed as if it had run: the bench refuses to report
    let mut failed = 0u64;
    let mut keep = |r: Result<f32, codesign::onnx::RunError>| match r {
        Ok(v) => sink += v,
        Err(_) => failed += 1,
    };
    // as the twin runs it: one runner per session, its state and input tensor kept, the plan made
    // for the joints' rows padded to tract's tile
    let rows = codesign::onnx::padded_rows(JOINTS);
    let padded_plan = codesign::onnx::load(&c.model, rows, l_in)?;
    let mut runner =
        codesign::onnx::Runner::padded(&padded_plan, JOINTS, rows, l_in).map_err(|e| anyhow::anyhow!(e))?;
    let tract_run = time(c.calls, c.warmup, |i| {
        let x = &inputs[i % inputs.len()];
        keep(runner.run(|b| b.copy_from_slice(x), |y| y.first().copied().unwrap_or(0.0)));
    });
    // the same with the plan made for exactly the joints' rows (the twin's way until 2026-12-21)
    let mut exact = codesign::onnx::Runner::new(&plan, JOINTS, l_in).map_err(|e| anyhow::anyhow!(e))?;
    let tract_exact = time(c.calls, c.warmup, |i| {
        let x = &inputs[i % inputs.len()];
        keep(exact.run(|b| b.copy_from_slice(x), |y| y.first().copied().unwrap_or(0.0)));
    });
    // the reference: tract's own SimplePlan::run, a new state and input tensor per call
    let tract_fresh = time(c.calls, c.warmup, |i| {
        keep(
            codesign::onnx::run(&plan, inputs[i % inputs.len()].clone(), JOINTS, l_in)
                .map(|y| y.first().copied().unwrap_or(0.0)),
        );
    });
    let history: Vec<[f64; JOINTS]> =
        (0..l_in).map(|i| core::array::from_fn(|j| 0.2 * ((i as f64) * 0.004 + j as f64).sin())).collect();
    let mut out = Vec::with_capacity(h);
    let mut mlp = OnnxPredictor::load(&c.model)?;
    let predict_mlp = time(c.calls, c.warmup, |_| mlp.predict(&history, h, &mut out));
    anyhow::ensure!(mlp.failures() == 0, "tract failed {} times", mlp.failures());
    let mut kalman = KalmanCa::default();
    let predict_kalman = time(c.calls, c.warmup, |_| kalman.predict(&history, h, &mut out));
    // the same runner on a model with next to nothing to compute: what one call costs tract
    let overhead = match &c.overhead_model {
        Some(path) => {
            let plan = codesign::onnx::load(path, rows, l_in)?;
            let mut runner =
                codesign::onnx::Runner::padded(&plan, JOINTS, rows, l_in).map_err(|e| anyhow::anyhow!(e))?;
            let ns = time(c.calls, c.warmup, |i| {
                let x = &inputs[i % inputs.len()];
                keep(runner.run(|b| b.copy_from_slice(x), |y| y.first().copied().unwrap_or(0.0)));
            });
            Some(percentiles(ns))
        }
        None => None,
    };
    anyhow::ensure!(failed == 0, "tract failed {failed} of the timed runs: no figure from them");
    let mut report = serde_json::json!({
        "runtime": "tract",
        "model": c.model.display().to_string(),
        "input": [JOINTS, l_in],
        "output": [JOINTS, h],
        "inference": percentiles(tract_run),
        "plan_rows": rows,
        "inference_exact_rows": percentiles(tract_exact),
        "inference_new_state_per_call": percentiles(tract_fresh),
        "predict_call_mlp": percentiles(predict_mlp),
        "predict_call_kalman": percentiles(predict_kalman),
        "first_outputs": first,
        "checksum": sink,
    });
    if let (Some(o), Some(path)) = (overhead, &c.overhead_model) {
        report["call_overhead"] = o;
        report["overhead_model"] = path.display().to_string().into();
    }
    // a closed stdout (piped into `head`) is not an error worth a panic
    let _ = writeln!(std::io::stdout(), "{}", serde_json::to_string_pretty(&report)?);
    if let Some(p) = c.json {
        std::fs::write(p, serde_json::to_string_pretty(&report)?)?;
    }
    Ok(())
}
