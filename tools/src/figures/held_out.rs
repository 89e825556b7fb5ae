//! The pooled CCDF of the held-out evaluation with its 95 % bootstrap bands, drawn from the JSON
//! `agent eval --json` writes (its `pooled_tails`, each with `ccdf_deg2`: the files
//! docs/data/table2-held-out-*.json), so the figure comes from committed data.

use super::charts::{dashed_key, legend, line_key, ratio_label, sci, DrawResult, COLOURS, FONT};
use anyhow::Context;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::PathBuf;

/// P(error > x) of one policy's 100 ms windows, pooled over the sessions it was scored on.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct Ccdf {
    /// Windows pooled.
    pub count: usize,
    /// Error, deg^2 (a log grid).
    pub x: Vec<f64>,
    /// P(error > x).
    pub p: Vec<f64>,
    /// Lower edge of the 95 % band.
    pub lo: Vec<f64>,
    /// Upper edge of the 95 % band.
    pub hi: Vec<f64>,
}

/// One (policy, bound, split, motion) of a `pooled_tails` list.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct Pooled {
    /// Policy.
    pub policy: String,
    /// Bound, as a fraction of the Baseline's error.
    pub constraint_ratio: f64,
    /// "train" or "held-out".
    pub split: String,
    /// The sessions' motion ("star", "star at 2x speed", "training").
    pub motion: String,
    /// The distribution (absent in files written before it was).
    pub ccdf_deg2: Option<Ccdf>,
}

/// Every pooled distribution of `paths`, the first file's where several have the same
/// (policy, bound, split, motion): the static rows of one evaluation are in each of its files.
pub fn pooled_ccdfs(paths: &[PathBuf]) -> anyhow::Result<Vec<Pooled>> {
    #[derive(serde::Deserialize)]
    struct Doc {
        pooled_tails: Vec<Pooled>,
    }
    let mut out: Vec<Pooled> = Vec::new();
    for path in paths {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        let doc: Doc = serde_json::from_str(&text)
            .with_context(|| format!("{} is not the JSON of agent eval (no pooled_tails)", path.display()))?;
        if doc.pooled_tails.iter().all(|p| p.ccdf_deg2.is_none()) {
            anyhow::bail!("{} has no ccdf_deg2: it was written before agent eval gave one; re-run it", path.display());
        }
        for p in doc.pooled_tails {
            let same = |q: &Pooled| {
                q.policy == p.policy
                    && q.constraint_ratio == p.constraint_ratio
                    && q.split == p.split
                    && q.motion == p.motion
            };
            if p.ccdf_deg2.is_some() && !out.iter().any(same) {
                out.push(p);
            }
        }
    }
    Ok(out)
}

/// The order, name, line and colour (of [`COLOURS`]) of each policy in the figure: tuned static
/// senders dashed, learners solid.
const POLICIES: [(&str, &str, bool, usize); 8] = [
    ("exhaustive-search", "exhaustive search", true, 0),
    ("deadband", "deadband", true, 1),
    ("deadband-guarded", "guarded deadband", true, 2),
    ("kc-td3", "KC-TD3", false, 3),
    ("kc-td3 forgetting the warm-up", "KC-TD3 forgetting the warm-up", false, 5),
    ("ddpg-lag", "DDPG-Lag", false, 4),
    ("event-triggered", "learned event-triggered", false, 6),
    ("event-triggered, best-feasible", "learned event-triggered, best feasible", false, 7),
];

/// The smallest probability drawn: below it a log axis says nothing the table does not.
const P_FLOOR: f64 = 1e-4;

/// One panel per bound (the Baseline's own row left out): the CCDF of each policy on the
/// held-out sessions of `motion`, its band shaded.
pub fn held_out_ccdf<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    all: &[Pooled],
    motion: &str,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let chosen: Vec<&Pooled> =
        all.iter().filter(|p| p.split == "held-out" && p.motion == motion && p.constraint_ratio < 1.0).collect();
    let mut ratios: Vec<f64> = chosen.iter().map(|p| p.constraint_ratio).collect();
    ratios.sort_by(f64::total_cmp);
    ratios.dedup();
    let panels = root.split_evenly((1, ratios.len().max(1)));
    for (area, ratio) in panels.iter().zip(&ratios) {
        let curves: Vec<(usize, &str, bool, &Ccdf)> = POLICIES
            .iter()
            .filter_map(|(key, label, dashed, i)| {
                let c = chosen.iter().find(|p| p.policy == *key && p.constraint_ratio == *ratio)?;
                Some((*i, *label, *dashed, c.ccdf_deg2.as_ref()?))
            })
            .collect();
        let xs = || curves.iter().flat_map(|c| c.3.x.iter().copied()).filter(|v| *v > 0.0);
        // from where the first curve falls below 0.95: the body of the distribution is the
        // table's, the figure is for the tail
        let x_lo = curves
            .iter()
            .filter_map(|c| c.3.x.iter().zip(&c.3.p).find(|(_, p)| **p < 0.95).map(|(x, _)| *x / 2.0))
            .fold(f64::INFINITY, f64::min);
        let x_hi = xs().fold(0.0f64, f64::max);
        let (x_lo, x_hi) = if x_lo.is_finite() && x_hi > x_lo { (x_lo, x_hi) } else { (1e-3, 1.0) };
        let mut chart = ChartBuilder::on(area)
            .caption(format!("bound {} x Baseline", ratio_label(*ratio)), (FONT, 16))
            .margin(8)
            .x_label_area_size(35)
            .y_label_area_size(55)
            .build_cartesian_2d((x_lo..x_hi * 1.1).log_scale(), (P_FLOOR..1.0).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("error over a 100 ms window, deg^2")
            .y_desc("P(error > x)")
            .x_label_formatter(&|v| sci(*v))
            .y_label_formatter(&|v| sci(*v))
            .label_style((FONT, 12))
            .draw()?;
        for (i, _, _, c) in &curves {
            let colour = COLOURS[i % COLOURS.len()];
            let mut band: Vec<(f64, f64)> = c.x.iter().zip(&c.hi).map(|(x, h)| (*x, h.max(P_FLOOR))).collect();
            band.extend(c.x.iter().zip(&c.lo).rev().map(|(x, l)| (*x, l.max(P_FLOOR))));
            chart.draw_series(std::iter::once(Polygon::new(band, colour.mix(0.18).filled())))?;
        }
        for (i, label, dashed, c) in &curves {
            let colour = COLOURS[i % COLOURS.len()];
            let line: Vec<(f64, f64)> =
                c.x.iter().zip(&c.p).filter(|(_, p)| **p >= P_FLOOR).map(|(x, p)| (*x, *p)).collect();
            let name = format!("{label} ({} windows)", c.count);
            let style = colour.stroke_width(2);
            if *dashed {
                chart.draw_series(DashedLineSeries::new(line, 7, 4, style))?.label(name).legend(dashed_key!(colour));
            } else {
                chart.draw_series(LineSeries::new(line, style))?.label(name).legend(line_key(colour));
            }
        }
        legend(&mut chart, SeriesLabelPosition::LowerLeft, 11)?;
    }
    root.present()
}
