//! The profile's plots: the CCDF of every stage on one log-log chart, and a histogram per stage
//! (log-spaced bins), each as SVG and PNG.

use super::Stage;
use crate::figures::charts::{DrawResult, COLOURS};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

const FONT: &str = "sans-serif";

/// (x µs, P(X > x)) at each recorded value of the histogram.
pub fn ccdf_points(s: &Stage) -> Vec<(f64, f64)> {
    let n = s.hist.len() as f64;
    let mut above = n;
    let mut out = Vec::new();
    for v in s.hist.iter_recorded() {
        above -= v.count_at_value() as f64;
        if above > 0.0 {
            out.push((v.value_iterated_to() as f64 / 1e3, above / n));
        }
    }
    out
}

/// Counts in `n` bins spaced evenly in log scale from the smallest value to the largest:
/// (bin low µs, bin high µs, count). Fine for a narrow spread (50..53 ms) and a wide one alike.
pub fn log_bins(s: &Stage, n: usize) -> Vec<(f64, f64, u64)> {
    if s.hist.is_empty() {
        return Vec::new();
    }
    let n = n.max(1);
    let lo = (s.hist.min().max(1) as f64 / 1e3).log10();
    let hi = (s.hist.max().max(1) as f64 / 1e3).log10().max(lo + 1e-3) + 1e-9;
    let width = (hi - lo) / n as f64;
    let edge = |i: usize| 10f64.powf(lo + i as f64 * width);
    let mut counts = vec![0u64; n];
    for v in s.hist.iter_recorded() {
        let us = (v.value_iterated_to().max(1) as f64 / 1e3).log10();
        let i = ((us - lo) / width).floor().max(0.0) as usize;
        counts[i.min(n - 1)] += v.count_at_value();
    }
    counts.iter().enumerate().map(|(i, c)| (edge(i), edge(i + 1), *c)).collect()
}

fn ccdf_chart<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, stages: &[Stage]) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let curves: Vec<Vec<(f64, f64)>> = stages.iter().map(ccdf_points).collect();
    let x_lo = curves.iter().flatten().map(|p| p.0).fold(f64::INFINITY, f64::min).clamp(0.1, 1e9);
    let x_hi = curves.iter().flatten().map(|p| p.0).fold(0.0f64, f64::max).max(x_lo * 10.0);
    let y_lo = curves.iter().flatten().map(|p| p.1).fold(1.0f64, f64::min).max(1e-6);
    let mut chart = ChartBuilder::on(root)
        .caption("latency per stage: P(latency > x)", (FONT, 17))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d((x_lo / 1.5..x_hi * 1.5).log_scale(), (y_lo / 1.5..1.0).log_scale())?;
    chart.configure_mesh().x_desc("latency, µs").y_desc("P(latency > x)").label_style((FONT, 13)).draw()?;
    for (i, (s, pts)) in stages.iter().zip(&curves).enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?
            .label(format!("{} ({} {}s)", s.name, s.hist.len(), s.per))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font((FONT, 13))
        .draw()?;
    root.present()
}

/// Counts in `n` bins of equal width from the smallest value to the largest.
pub fn linear_bins(s: &Stage, n: usize) -> Vec<(f64, f64, u64)> {
    if s.hist.is_empty() {
        return Vec::new();
    }
    let n = n.max(1);
    let (lo, hi) = (s.hist.min() as f64 / 1e3, (s.hist.max() as f64 / 1e3).max(s.hist.min() as f64 / 1e3 + 1e-3));
    let width = (hi - lo) / n as f64 * (1.0 + 1e-9);
    let mut counts = vec![0u64; n];
    for v in s.hist.iter_recorded() {
        let i = ((v.value_iterated_to() as f64 / 1e3 - lo) / width).floor().max(0.0) as usize;
        counts[i.min(n - 1)] += v.count_at_value();
    }
    counts.iter().enumerate().map(|(i, c)| (lo + i as f64 * width, lo + (i + 1) as f64 * width, *c)).collect()
}

fn us_label(v: &f64) -> String {
    if *v >= 100_000.0 {
        format!("{:.0} ms", v / 1e3)
    } else if *v >= 1_000.0 {
        format!("{:.1} ms", v / 1e3)
    } else {
        format!("{v:.0} µs")
    }
}

fn histograms<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, stages: &[Stage]) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let panels = root.split_evenly((stages.len().max(1), 1));
    for (i, (s, area)) in stages.iter().zip(panels.iter()).enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let caption = if s.hist.is_empty() {
            format!("{}: no values in this recording", s.name)
        } else {
            format!("{}: {} ({} {}s)", s.name, s.what, s.hist.len(), s.per)
        };
        // a narrow spread reads best on a linear axis, a wide one on a log axis
        let wide = !s.hist.is_empty() && s.hist.max() as f64 > 20.0 * s.hist.min().max(1) as f64;
        let bins = if wide { log_bins(s, 40) } else { linear_bins(s, 40) };
        let (lo, hi) = match (bins.first(), bins.last()) {
            (Some(a), Some(b)) => (a.0, b.1),
            _ => (1.0, 10.0),
        };
        let top = bins.iter().map(|b| b.2).max().unwrap_or(1).max(1) as f64 * 1.1;
        let bars = bins.iter().map(|(a, b, n)| Rectangle::new([(*a, 0.0), (*b, *n as f64)], c.mix(0.7).filled()));
        let mut builder = ChartBuilder::on(area);
        builder.caption(caption, (FONT, 14)).margin(6).x_label_area_size(28).y_label_area_size(55);
        if wide {
            let mut chart = builder.build_cartesian_2d((lo..hi).log_scale(), 0.0..top)?;
            chart
                .configure_mesh()
                .x_labels(8)
                .x_label_formatter(&us_label)
                .y_desc("count")
                .label_style((FONT, 11))
                .draw()?;
            chart.draw_series(bars)?;
        } else {
            let mut chart = builder.build_cartesian_2d(lo..hi, 0.0..top)?;
            chart
                .configure_mesh()
                .x_labels(8)
                .x_label_formatter(&us_label)
                .y_desc("count")
                .label_style((FONT, 11))
                .draw()?;
            chart.draw_series(bars)?;
        }
    }
    root.present()
}

/// Draws both plots into `out` (SVG and PNG); the files written.
pub fn draw(stages: &[Stage], out: &Path, font: &Path) -> anyhow::Result<Vec<PathBuf>> {
    crate::figures::register_font(font)?;
    let mut written = Vec::new();
    let h = 180 * stages.len().max(1) as u32;
    for (name, size) in [("ccdf", (900u32, 600u32)), ("histograms", (900, h))] {
        let svg = out.join(format!("{name}.svg"));
        let png = out.join(format!("{name}.png"));
        {
            let root = SVGBackend::new(&svg, size).into_drawing_area();
            let r = if name == "ccdf" { ccdf_chart(&root, stages) } else { histograms(&root, stages) };
            r.map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
        }
        {
            let root = BitMapBackend::new(&png, size).into_drawing_area();
            let r = if name == "ccdf" { ccdf_chart(&root, stages) } else { histograms(&root, stages) };
            r.map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
        }
        written.push(svg);
        written.push(png);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ccdf_falls_from_one_and_the_bins_hold_every_value() {
        let mut s = Stage::new("t", "frame", "test");
        for v in [1_000i64, 2_000, 2_000, 50_000, 1_000_000] {
            s.record(v);
        }
        s.record(-5);
        assert_eq!(s.negative, 1);
        let c = ccdf_points(&s);
        assert!((c[0].1 - 0.8).abs() < 1e-12, "{c:?}");
        assert!(c.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 > w[1].1));
        let bins = log_bins(&s, 40);
        assert_eq!(bins.iter().map(|b| b.2).sum::<u64>(), 5);
        assert!(bins.iter().all(|b| b.0 < b.1));
        let sum = s.summary();
        assert_eq!(sum.count, 5);
        assert!((sum.max_us - 1000.0).abs() / 1000.0 < 1e-3);
    }
}
