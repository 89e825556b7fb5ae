//! What the figures are drawn from: the files `agent eval --out-dir` writes (per run a training log
//! `*.log.csv` and an outcome `*.result.json`; per session a `*.table.json`) and the predictor
//! comparison of `agent train-predictor --json`. Everything here is plain arithmetic on those.

use anyhow::Context;
use std::path::{Path, PathBuf};

/// One training episode's row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Episode {
    /// Mean n/W.
    pub load: f64,
    /// Mean segment error, deg^2.
    pub error_deg2: f64,
    /// The dual variable.
    pub lambda: f64,
}

/// A finished training run.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct Run {
    /// Learner.
    pub variant: String,
    /// Seed.
    pub seed: u64,
    /// Bound over the Baseline's error.
    pub constraint_ratio: f64,
    /// The bound, deg^2.
    pub bound_deg2: f64,
    /// Load of the trained policy.
    pub load: f64,
    /// Its average error, deg^2.
    pub avg_error_deg2: f64,
    /// (W, n, error) per segment.
    pub trace: Vec<(u32, u32, f64)>,
    /// Training wall time, s.
    #[serde(default)]
    pub train_seconds: f64,
    /// Environment steps in training.
    #[serde(default)]
    pub env_steps: usize,
    /// Learning updates in training.
    #[serde(default)]
    pub updates: usize,
    /// The training log.
    #[serde(skip)]
    pub log: Vec<Episode>,
}

/// Every run in `dir` (a run without a readable log keeps an empty one).
pub fn runs(dir: &Path) -> anyhow::Result<Vec<Run>> {
    let mut out = Vec::new();
    for path in files_ending(dir, ".result.json")? {
        let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        let mut run: Run = serde_json::from_str(&text).with_context(|| format!("{} is not a run", path.display()))?;
        let log_path = PathBuf::from(path.to_string_lossy().replace(".result.json", ".log.csv"));
        if let Ok(text) = std::fs::read_to_string(&log_path) {
            run.log = parse_log(&text);
        }
        out.push(run);
    }
    out.sort_by(|a, b| {
        (&a.variant, a.seed).cmp(&(&b.variant, b.seed)).then(a.constraint_ratio.total_cmp(&b.constraint_ratio))
    });
    Ok(out)
}

/// Rows of a training log (`episode,load,avg_error_deg2,lambda,segments`); malformed rows dropped.
pub fn parse_log(text: &str) -> Vec<Episode> {
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<f64> = l.split(',').map(|v| v.trim().parse::<f64>()).collect::<Result<_, _>>().ok()?;
            (f.len() >= 4).then(|| Episode { load: f[1], error_deg2: f[2], lambda: f[3] })
        })
        .collect()
}

fn files_ending(dir: &Path, suffix: &str) -> anyhow::Result<Vec<PathBuf>> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot list {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().ends_with(suffix))
        .collect();
    v.sort();
    Ok(v)
}

/// Mean and standard deviation per episode over runs (episodes all runs have).
pub fn mean_std(runs: &[&Run], f: impl Fn(&Run, &Episode) -> f64) -> Vec<(f64, f64)> {
    let len = runs.iter().map(|r| r.log.len()).min().unwrap_or(0);
    (0..len)
        .map(|e| {
            let v: Vec<f64> = runs.iter().map(|r| f(r, &r.log[e])).collect();
            let m = v.iter().sum::<f64>() / v.len() as f64;
            let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64;
            (m, var.sqrt())
        })
        .collect()
}

/// A centred moving average over `k` points (k odd), shrinking at the ends.
pub fn smooth(v: &[(f64, f64)], k: usize) -> Vec<(f64, f64)> {
    let h = k / 2;
    (0..v.len())
        .map(|i| {
            let w = &v[i.saturating_sub(h)..(i + h + 1).min(v.len())];
            let n = w.len() as f64;
            (w.iter().map(|p| p.0).sum::<f64>() / n, w.iter().map(|p| p.1).sum::<f64>() / n)
        })
        .collect()
}

/// The complementary CDF of `values`: (x, P(X > x)) at each distinct sorted value.
pub fn ccdf(values: &[f64]) -> Vec<(f64, f64)> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    let n = v.len() as f64;
    v.iter().enumerate().map(|(i, x)| (*x, (n - 1.0 - i as f64) / n)).filter(|p| p.1 > 0.0).collect()
}

/// The lower envelope of (error, load) points: for each point, no other has both lower error and
/// lower load. Sorted by error.
pub fn frontier(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut p: Vec<(f64, f64)> = points.iter().copied().filter(|(e, l)| e.is_finite() && l.is_finite()).collect();
    p.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut out: Vec<(f64, f64)> = Vec::new();
    for q in p {
        if out.last().is_none_or(|last| q.1 < last.1) {
            out.push(q);
        }
    }
    out
}

/// A session's table file.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct Table {
    /// Session.
    pub session: String,
    /// Seed.
    pub seed: u64,
    /// Bernoulli loss.
    pub loss: f64,
    /// The Baseline's error, deg^2.
    pub baseline_error_deg2: f64,
    /// (W, n, load, error) of every static plan.
    pub static_plans_w_n_load_error: Vec<(u32, u32, f64, f64)>,
    /// Per row, the per-segment errors.
    pub segment_errors: Vec<SegmentErrors>,
    /// The deadband sender over thresholds.
    pub deadband_curve: Vec<DeadbandPoint>,
}

/// One row's per-segment errors.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct SegmentErrors {
    /// Policy.
    pub policy: String,
    /// Bound ratio.
    pub constraint_ratio: f64,
    /// deg^2 per segment.
    pub segment_errors_deg2: Vec<f64>,
}

/// A point of the deadband curve.
#[derive(Debug, Clone, Copy, serde::Deserialize)]
pub struct DeadbandPoint {
    /// Threshold, deg.
    pub threshold_deg: f64,
    /// Samples sent per reading.
    pub load: f64,
    /// deg^2.
    pub avg_error_deg2: f64,
}

/// Every `*.table.json` in `dir`, by seed.
pub fn tables(dir: &Path) -> anyhow::Result<Vec<Table>> {
    let mut out = Vec::new();
    for path in files_ending(dir, ".table.json")? {
        let text = std::fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        out.push(serde_json::from_str(&text).with_context(|| format!("{} is not a table", path.display()))?);
    }
    out.sort_by_key(|t: &Table| t.seed);
    Ok(out)
}

/// One predictor's error against horizon on one session.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct PredictorCurve {
    /// Session.
    pub session: String,
    /// Spacing of the samples, ms.
    pub spacing_ms: u32,
    /// Predictor.
    pub predictor: String,
    /// (horizon ms, MSE deg^2).
    pub mse_deg2_by_horizon_ms: Vec<(f64, f64)>,
}

/// The rows of `agent train-predictor --json`.
pub fn predictor_curves(path: &Path) -> anyhow::Result<Vec<PredictorCurve>> {
    #[derive(serde::Deserialize)]
    struct Doc {
        rows: Vec<PredictorCurve>,
    }
    let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(serde_json::from_str::<Doc>(&text).with_context(|| format!("{} is not a predictor table", path.display()))?.rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logs_parse_and_bad_rows_are_dropped() {
        let log = parse_log("episode,load,avg_error_deg2,lambda,segments\n0,0.5,0.1,0,10\nbroken\n1,0.25,0.2,0.5,12\n");
        assert_eq!(
            log,
            vec![
                Episode { load: 0.5, error_deg2: 0.1, lambda: 0.0 },
                Episode { load: 0.25, error_deg2: 0.2, lambda: 0.5 }
            ]
        );
    }

    #[test]
    fn ccdf_and_frontier_by_hand() {
        assert_eq!(ccdf(&[3.0, 1.0, 2.0, 4.0]), vec![(1.0, 0.75), (2.0, 0.5), (3.0, 0.25)]);
        // (error, load): (2, 0.5) is beaten by (1, 0.4)
        let f = frontier(&[(1.0, 0.4), (2.0, 0.5), (3.0, 0.1), (0.5, 0.9)]);
        assert_eq!(f, vec![(0.5, 0.9), (1.0, 0.4), (3.0, 0.1)]);
    }

    #[test]
    fn mean_and_std_over_runs() {
        let mk = |loads: &[f64]| Run {
            variant: "kc-td3".into(),
            seed: 1,
            constraint_ratio: 0.125,
            bound_deg2: 1.0,
            load: 0.0,
            avg_error_deg2: 0.0,
            trace: Vec::new(),
            train_seconds: 0.0,
            env_steps: 0,
            updates: 0,
            log: loads.iter().map(|l| Episode { load: *l, error_deg2: 0.0, lambda: 0.0 }).collect(),
        };
        let (a, b) = (mk(&[1.0, 2.0, 5.0]), mk(&[3.0, 2.0]));
        let ms = mean_std(&[&a, &b], |_, e| e.load);
        assert_eq!(ms, vec![(2.0, 1.0), (2.0, 0.0)], "only the episodes both runs have");
        assert_eq!(smooth(&[(1.0, 0.0), (2.0, 0.0), (6.0, 0.0)], 3)[1], (3.0, 0.0));
    }
}
