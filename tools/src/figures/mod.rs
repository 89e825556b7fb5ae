//! The figures of docs/results.md, drawn with plotters from the files `agent eval --out-dir` and
//! `agent train-predictor --json` write. Each figure is written as SVG and as PNG.

pub mod charts;
pub mod data;
pub mod held_out;

use anyhow::Context;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Where the inputs are and where the figures go.
#[derive(Debug, Clone)]
pub struct Inputs {
    /// Runs and tables of the main evaluation (KC-TD3 at both constraints over the seeds; absent:
    /// none of the figures drawn from them).
    pub runs: Option<PathBuf>,
    /// Runs of the ablations (absent: no ablation figure).
    pub ablations: Option<PathBuf>,
    /// Folders with the tables of the trade-off figure, one per loss setting.
    pub tradeoff: Vec<PathBuf>,
    /// The predictor comparison (absent: no predictor figure).
    pub predictors: Option<PathBuf>,
    /// JSON files of `agent eval --json` with held-out rows (none: no held-out CCDF figure).
    pub held_out: Vec<PathBuf>,
    /// A TrueType font for the labels.
    pub font: PathBuf,
    /// Episodes in the moving average of the training curves.
    pub smooth: usize,
    /// Output folder.
    pub out: PathBuf,
}

/// Loads `path` as the "sans-serif" font of every figure.
pub fn register_font(path: &Path) -> anyhow::Result<()> {
    let bytes = std::fs::read(path).with_context(|| {
        format!("cannot read the font {} (Debian: apt-get install fonts-dejavu-core, or pass --font)", path.display())
    })?;
    // plotters keeps fonts for the life of the process
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
        .map_err(|_| anyhow::anyhow!("{} is not a TrueType font", path.display()))
}

macro_rules! render {
    ($out:expr, $written:expr, $name:expr, $size:expr, |$root:ident| $body:expr) => {{
        let svg = $out.join(format!("{}.svg", $name));
        {
            let $root = SVGBackend::new(&svg, $size).into_drawing_area();
            $body.map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
        }
        let png = $out.join(format!("{}.png", $name));
        {
            let $root = BitMapBackend::new(&png, $size).into_drawing_area();
            $body.map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
        }
        $written.push(svg);
        $written.push(png);
    }};
}

/// Draws every figure whose inputs exist; returns the files written.
pub fn render_all(inp: &Inputs) -> anyhow::Result<Vec<PathBuf>> {
    register_font(&inp.font)?;
    std::fs::create_dir_all(&inp.out).with_context(|| format!("cannot create {}", inp.out.display()))?;
    let out = &inp.out;
    let mut written = Vec::new();
    let runs = match &inp.runs {
        Some(dir) => data::runs(dir)?,
        None => Vec::new(),
    };
    let main: Vec<data::Run> = runs.iter().filter(|r| r.variant == "kc-td3").cloned().collect();
    if !main.is_empty() {
        render!(out, written, "training-curves", (900, 1000), |root| charts::training_curves(&root, &main, inp.smooth));
        let mut ratios: Vec<f64> = main.iter().map(|r| r.constraint_ratio).collect();
        ratios.sort_by(f64::total_cmp);
        ratios.dedup();
        let first_seed = main.iter().map(|r| r.seed).min().unwrap_or(1);
        let traces: Vec<&data::Run> = ratios
            .iter()
            .filter_map(|c| main.iter().find(|r| r.seed == first_seed && r.constraint_ratio == *c))
            .collect();
        render!(out, written, "action-trace", (900, 320 * traces.len().max(1) as u32), |root| charts::action_traces(
            &root, &traces
        ));
    }
    let tables = match &inp.runs {
        Some(dir) => data::tables(dir)?,
        None => Vec::new(),
    };
    if let Some(t) = tables.first() {
        let mut ratios: Vec<f64> = t.segment_errors.iter().map(|s| s.constraint_ratio).filter(|r| *r < 1.0).collect();
        ratios.sort_by(f64::total_cmp);
        ratios.dedup();
        render!(out, written, "fixed-policies", (1200, 520), |root| charts::fixed_policies(&root, t, &ratios));
        // CCDF pooled over seeds: exhaustive search's static plan against KC-TD3
        let mut samples = Vec::new();
        for (i, ratio) in ratios.iter().enumerate() {
            for (policy, label, dashed) in
                [("exhaustive-search", "exhaustive search", true), ("kc-td3", "KC-TD3", false)]
            {
                let values: Vec<f64> = tables
                    .iter()
                    .flat_map(|t| t.segment_errors.iter())
                    .filter(|s| s.policy == policy && s.constraint_ratio == *ratio)
                    .flat_map(|s| s.segment_errors_deg2.iter().copied())
                    .collect();
                if !values.is_empty() {
                    samples.push(charts::Sample {
                        label: format!("{label}, bound {} x baseline", charts::ratio_label(*ratio)),
                        colour: charts::COLOURS[i % charts::COLOURS.len()],
                        dashed,
                        values,
                    });
                }
            }
        }
        let title = format!("per-segment error, {} seeds pooled", tables.len());
        render!(out, written, "ccdf", (900, 600), |root| charts::ccdf_chart(&root, &title, &samples));
    }
    let mut settings = Vec::new();
    for dir in &inp.tradeoff {
        if let Some(t) = data::tables(dir)?.into_iter().next() {
            settings.push(charts::TradeOff { loss: t.loss, table: t });
        }
    }
    if !settings.is_empty() {
        settings.sort_by(|a, b| a.loss.total_cmp(&b.loss));
        let seed = settings[0].table.seed;
        let reference = settings[0].table.baseline_error_deg2;
        let mut learned = Vec::new();
        let mut ratios: Vec<f64> = main.iter().map(|r| r.constraint_ratio).collect();
        ratios.sort_by(f64::total_cmp);
        ratios.dedup();
        for r in ratios {
            let pts: Vec<(f64, f64)> = main
                .iter()
                .filter(|x| x.seed == seed && x.constraint_ratio == r)
                .map(|x| (x.avg_error_deg2 / reference, x.load))
                .collect();
            learned.push((format!("KC-TD3, loss 0, bound {} x baseline", charts::ratio_label(r)), pts));
        }
        render!(out, written, "tradeoff", (1000, 650), |root| charts::tradeoff(&root, &settings, &learned));
    }
    if let Some(dir) = &inp.ablations {
        let ab = data::runs(dir)?;
        if !ab.is_empty() {
            render!(out, written, "ablations", (900, 760), |root| charts::ablations(&root, &ab, inp.smooth));
        }
    }
    if !inp.held_out.is_empty() {
        let pooled = held_out::pooled_ccdfs(&inp.held_out)?;
        for (name, motion) in [("ccdf-held-out", "star"), ("ccdf-held-out-2x", "star at 2x speed")] {
            if pooled.iter().any(|p| p.split == "held-out" && p.motion == motion) {
                render!(out, written, name, (1500, 520), |root| held_out::held_out_ccdf(&root, &pooled, motion));
            }
        }
    }
    if let Some(p) = &inp.predictors {
        let curves = data::predictor_curves(p)?;
        render!(out, written, "predictors", (1200, 480), |root| charts::predictors(&root, &curves, 35));
    }
    Ok(written)
}
