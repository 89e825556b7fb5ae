//! The evaluation's figures, each drawn on any plotters backend (the binary renders every one as
//! SVG and as PNG).

use super::data::{ccdf, frontier, mean_std, smooth, PredictorCurve, Run, Table};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A drawing error of backend `DB`.
pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Series colours (colour-blind safe: Okabe-Ito, then a grey).
pub const COLOURS: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(230, 159, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(86, 180, 233),
    RGBColor(213, 94, 0),
    RGBColor(0, 0, 0),
    RGBColor(140, 140, 140),
];

pub(super) const FONT: &str = "sans-serif";

/// A named series of (x, mean, std).
#[derive(Debug, Clone)]
pub struct Band {
    /// Legend.
    pub label: String,
    /// Colour.
    pub colour: RGBColor,
    /// Mean and std per x (x = index).
    pub points: Vec<(f64, f64)>,
}

fn range_of(bands: &[Band], floor_zero: bool, extra: Option<f64>) -> (f64, f64) {
    let lo = bands.iter().flat_map(|b| b.points.iter().map(|p| p.0 - p.1)).fold(f64::INFINITY, f64::min);
    let hi = bands.iter().flat_map(|b| b.points.iter().map(|p| p.0 + p.1)).fold(f64::NEG_INFINITY, f64::max);
    let hi = extra.map_or(hi, |e| hi.max(e * 1.1));
    let lo = if floor_zero { 0.0 } else { lo };
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return (0.0, 1.0);
    }
    (lo, hi + 0.05 * (hi - lo))
}

/// A panel of mean curves with a shaded ±1 std band, optionally a dashed reference line.
pub fn band_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    y_desc: &str,
    bands: &[Band],
    reference: Option<(f64, &str)>,
) -> DrawResult<DB> {
    let len = bands.iter().map(|b| b.points.len()).max().unwrap_or(1).max(1) as f64;
    let (lo, hi) = range_of(bands, true, reference.map(|r| r.0));
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 17))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(0f64..len, lo..hi)?;
    chart.configure_mesh().x_desc("episode").y_desc(y_desc).label_style((FONT, 13)).draw()?;
    for b in bands {
        let upper = b.points.iter().enumerate().map(|(i, p)| (i as f64, (p.0 + p.1).min(hi)));
        let lower = b.points.iter().enumerate().rev().map(|(i, p)| (i as f64, (p.0 - p.1).max(lo)));
        chart.draw_series(std::iter::once(Polygon::new(upper.chain(lower).collect::<Vec<_>>(), b.colour.mix(0.18))))?;
    }
    for b in bands {
        let c = b.colour;
        chart
            .draw_series(LineSeries::new(b.points.iter().enumerate().map(|(i, p)| (i as f64, p.0)), c.stroke_width(2)))?
            .label(b.label.clone())
            .legend(line_key(c));
    }
    if let Some((y, label)) = reference {
        chart
            .draw_series(DashedLineSeries::new(vec![(0.0, y), (len, y)], 6, 4, BLACK.stroke_width(1)))?
            .label(label)
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight, 13)?;
    Ok(())
}

/// Training curves (load, error over the bound, lambda) per constraint, mean ± std over seeds.
pub fn training_curves<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    runs: &[Run],
    window: usize,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let panels = root.split_evenly((3, 1));
    let mut ratios: Vec<f64> = runs.iter().map(|r| r.constraint_ratio).collect();
    ratios.sort_by(f64::total_cmp);
    ratios.dedup();
    let bands = |f: &dyn Fn(&Run, &super::data::Episode) -> f64| -> Vec<Band> {
        ratios
            .iter()
            .enumerate()
            .map(|(i, ratio)| {
                let group: Vec<&Run> = runs.iter().filter(|r| r.constraint_ratio == *ratio).collect();
                Band {
                    label: format!("bound {} x baseline ({})", ratio_label(*ratio), seeds(group.len())),
                    colour: COLOURS[i % COLOURS.len()],
                    points: smooth(&mean_std(&group, f), window),
                }
            })
            .collect()
    };
    band_panel(&panels[0], "KC-TD3 training: load per episode", "load n/W", &bands(&|_, e| e.load), None)?;
    band_panel(
        &panels[1],
        "average segment error over the bound",
        "error / bound",
        &bands(&|r, e| e.error_deg2 / r.bound_deg2),
        Some((1.0, "bound")),
    )?;
    band_panel(&panels[2], "dual variable", "lambda", &bands(&|_, e| e.lambda), None)?;
    root.present()
}

/// Ablations at one constraint: load and error over the bound per learner, mean ± std over seeds.
pub fn ablations<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, runs: &[Run], window: usize) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 1));
    let mut variants: Vec<String> = runs.iter().map(|r| r.variant.clone()).collect();
    variants.dedup();
    variants.sort();
    variants.dedup();
    // KC-TD3 first, in the first colour
    variants.sort_by_key(|v| v != "kc-td3");
    let ratio = runs.first().map_or(0.0, |r| r.constraint_ratio);
    let bands = |f: &dyn Fn(&Run, &super::data::Episode) -> f64| -> Vec<Band> {
        variants
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let group: Vec<&Run> = runs.iter().filter(|r| &r.variant == v).collect();
                Band {
                    label: format!("{} ({})", variant_label(v), seeds(group.len())),
                    colour: COLOURS[i % COLOURS.len()],
                    points: smooth(&mean_std(&group, f), window),
                }
            })
            .collect()
    };
    let title = format!("ablations at bound {} x baseline: load per episode", ratio_label(ratio));
    band_panel(&panels[0], &title, "load n/W", &bands(&|_, e| e.load), None)?;
    band_panel(
        &panels[1],
        "average segment error over the bound",
        "error / bound",
        &bands(&|r, e| e.error_deg2 / r.bound_deg2),
        Some((1.0, "bound")),
    )?;
    root.present()
}

fn seeds(n: usize) -> String {
    if n == 1 {
        "1 seed".into()
    } else {
        format!("{n} seeds")
    }
}

/// A human name for a learner.
pub fn variant_label(v: &str) -> String {
    match v {
        "kc-td3" => "KC-TD3".into(),
        "ddpg-lag" => "DDPG-Lag".into(),
        "no-double-q" => "without double Q".into(),
        "no-action-norm" => "without action normalisation".into(),
        "full-state" => "without state reduction".into(),
        other => other.into(),
    }
}

/// 0.125 -> "1/8", 0.4375 -> "7/16".
pub fn ratio_label(r: f64) -> String {
    for d in [2u32, 4, 8, 16, 32] {
        let n = r * f64::from(d);
        if (n - n.round()).abs() < 1e-9 && n.round() >= 1.0 {
            let n = n.round() as u32;
            if n % 2 == 1 || d == 2 {
                return format!("{n}/{d}");
            }
        }
    }
    format!("{r}")
}

/// The legend box every chart uses.
pub(super) fn legend<'a, DB: DrawingBackend + 'a, CT: plotters::coord::CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    at: SeriesLabelPosition,
    font_size: u32,
) -> DrawResult<DB> {
    chart
        .configure_series_labels()
        .position(at)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, font_size))
        .draw()
}

/// A legend key: a short thick line in `c`.
pub(super) fn line_key(c: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
}

/// A legend key for a dashed line: two dashes in `c`, as the series is drawn (a macro: the
/// composed element's type is plotters' to name).
macro_rules! dashed_key {
    ($c:expr) => {{
        let c: RGBColor = $c;
        move |(x, y): (i32, i32)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (7, 0)], c.stroke_width(2))
                + PathElement::new(vec![(11, 0), (18, 0)], c.stroke_width(2))
        }
    }};
}
pub(super) use dashed_key;

/// A log-axis label: 1e-3, 0.02, 0.5, 3.
pub(super) fn sci(v: f64) -> String {
    if v == 0.0 || (0.01..100.0).contains(&v.abs()) {
        let s = format!("{v:.2}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.0e}")
    }
}

fn heat(t: f64) -> HSLColor {
    // 0 (low error) blue .. 1 (high) red
    HSLColor(0.66 * (1.0 - t.clamp(0.0, 1.0)), 0.75, 0.5)
}

/// The fixed-policy map of one session: error of every static (W, n) as a heat map, and every
/// plan's load against its error with the two bounds.
pub fn fixed_policies<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, t: &Table, ratios: &[f64]) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(root.dim_in_pixel().0 / 2);
    let plans = &t.static_plans_w_n_load_error;
    let base = t.baseline_error_deg2;
    let w_max = plans.iter().map(|p| p.0).max().unwrap_or(100);
    let w_min = plans.iter().map(|p| p.0).min().unwrap_or(50);
    let mut ws: Vec<u32> = plans.iter().map(|p| p.0).collect();
    ws.dedup();
    let step = ws.windows(2).map(|w| w[1] - w[0]).min().unwrap_or(5).max(1);
    // colour: log10(error / baseline) over the plans' own range, blue (low) to red (high)
    let logs = plans.iter().map(|p| (p.3 / base).max(1e-12).log10());
    let (lo, hi) = logs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let (lo, hi) = if hi > lo { (lo, hi) } else { (lo - 1.0, lo + 1.0) };
    // the map, and its colour bar at its right (the bar on the left third of its area, its
    // labels beside it: plotters' own axis labels are clipped by a bar this narrow)
    let (left, bar) = left.split_horizontally(left.dim_in_pixel().0.saturating_sub(110));
    let mut scale = ChartBuilder::on(&bar)
        .margin_top(40)
        .margin_bottom(40)
        .margin_left(10)
        .caption("error / baseline", (FONT, 12))
        .build_cartesian_2d(0f64..1f64, lo..hi)?;
    let bands = 64;
    scale.draw_series((0..bands).map(|i| {
        let (a, b) = (f64::from(i) / f64::from(bands), f64::from(i + 1) / f64::from(bands));
        Rectangle::new([(0.0, lo + a * (hi - lo)), (0.3, lo + b * (hi - lo))], heat((a + b) / 2.0).filled())
    }))?;
    let label = TextStyle::from((FONT, 12).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    scale.draw_series((0..=4).map(|k| {
        let v = lo + (hi - lo) * f64::from(k) / 4.0;
        Text::new(sci(10f64.powf(v)), (0.38, v), label.clone())
    }))?;
    let mut chart = ChartBuilder::on(&left)
        .caption(
            format!(
                "{}: error / baseline of static plans, {:.3} (blue) .. {:.3} (red)",
                t.session,
                10f64.powf(lo),
                10f64.powf(hi)
            ),
            (FONT, 15),
        )
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(45)
        .build_cartesian_2d(f64::from(w_min)..f64::from(w_max + step), 0f64..f64::from(w_max + 1))?;
    chart.configure_mesh().disable_mesh().x_desc("W (slots of 1 ms)").y_desc("n").label_style((FONT, 13)).draw()?;
    chart.draw_series(plans.iter().map(|&(w, n, _, e)| {
        let v = ((e / base).max(1e-12).log10() - lo) / (hi - lo);
        Rectangle::new([(f64::from(w), f64::from(n)), (f64::from(w + step), f64::from(n + 1))], heat(v).filled())
    }))?;
    let pts: Vec<(f64, f64)> = plans.iter().map(|p| (p.2.max(1e-4), (p.3 / base).max(1e-4))).collect();
    let y_hi = pts.iter().map(|p| p.1).fold(1.0f64, f64::max) * 1.5;
    let y_lo = pts.iter().map(|p| p.1).fold(1.0f64, f64::min) / 1.5;
    let mut chart = ChartBuilder::on(&right)
        .caption(
            format!(
                "every static plan: load against error ({})",
                ratios
                    .iter()
                    .map(|r| format!(
                        "{} of {} meet {}",
                        plans.iter().filter(|p| p.3 <= r * base).count(),
                        plans.len(),
                        ratio_label(*r)
                    ))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            (FONT, 15),
        )
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(55)
        .build_cartesian_2d((0.01f64..1.05f64).log_scale(), (y_lo..y_hi).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("load n/W")
        .y_desc("error / baseline")
        .x_label_formatter(&|v| sci(*v))
        .y_label_formatter(&|v| sci(*v))
        .label_style((FONT, 13))
        .draw()?;
    chart.draw_series(pts.iter().map(|p| Circle::new(*p, 2, COLOURS[0].mix(0.5).filled())))?;
    for (i, r) in ratios.iter().enumerate() {
        let c = COLOURS[(i + 1) % COLOURS.len()];
        chart
            .draw_series(DashedLineSeries::new(vec![(0.01, *r), (1.05, *r)], 6, 4, c.stroke_width(2)))?
            .label(format!("bound {} x baseline", ratio_label(*r)))
            .legend(dashed_key!(c));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight, 13)?;
    root.present()
}

/// KC-TD3's chosen (W, n) per segment over the session, one panel per constraint.
pub fn action_traces<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, runs: &[&Run]) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let panels = root.split_evenly((runs.len().max(1), 1));
    for (panel, run) in panels.iter().zip(runs) {
        let mut t = 0.0;
        let mut w_pts = Vec::new();
        let mut n_pts = Vec::new();
        for &(w, n, _) in &run.trace {
            w_pts.push((t / 1000.0, f64::from(w)));
            n_pts.push((t / 1000.0, f64::from(n)));
            t += f64::from(w);
        }
        let y_hi = w_pts.iter().map(|p| p.1).fold(10.0f64, f64::max) * 1.1;
        // n on an axis of its own (right): on the W axis its 2..10 would be a line along the floor
        let n_hi = n_pts.iter().map(|p| p.1).fold(4.0f64, f64::max) * 1.25;
        let mut chart = ChartBuilder::on(panel)
            .caption(
                format!(
                    "KC-TD3, seed {}, bound {} x baseline: load {:.2} %, error {:.2} x bound",
                    run.seed,
                    ratio_label(run.constraint_ratio),
                    100.0 * run.load,
                    run.avg_error_deg2 / run.bound_deg2
                ),
                (FONT, 15),
            )
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(45)
            .right_y_label_area_size(45)
            .build_cartesian_2d(0f64..(t / 1000.0).max(0.1), 0f64..y_hi)?
            .set_secondary_coord(0f64..(t / 1000.0).max(0.1), 0f64..n_hi);
        chart
            .configure_mesh()
            .x_desc("session time (s)")
            .y_desc("segment length W, slots")
            .label_style((FONT, 13))
            .draw()?;
        chart.configure_secondary_axes().y_desc("samples sent n").label_style((FONT, 13)).draw()?;
        let (wc, nc) = (COLOURS[0], COLOURS[5]);
        chart
            .draw_series(LineSeries::new(w_pts.iter().copied(), wc.stroke_width(2)))?
            .label("segment length W (left axis)")
            .legend(line_key(wc));
        chart.draw_series(w_pts.iter().map(|p| Circle::new(*p, 2, wc.filled())))?;
        chart
            .draw_secondary_series(LineSeries::new(n_pts.iter().copied(), nc.stroke_width(2)))?
            .label("samples sent n (right axis)")
            .legend(line_key(nc));
        chart.draw_secondary_series(n_pts.iter().map(|p| Circle::new(*p, 2, nc.filled())))?;
        legend(&mut chart, SeriesLabelPosition::LowerRight, 13)?;
    }
    root.present()
}

/// A named sample of per-segment errors for a CCDF.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Legend.
    pub label: String,
    /// Colour.
    pub colour: RGBColor,
    /// Dashed line.
    pub dashed: bool,
    /// deg^2 per segment.
    pub values: Vec<f64>,
}

/// CCDF of the per-segment error, log-log.
pub fn ccdf_chart<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    samples: &[Sample],
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let curves: Vec<Vec<(f64, f64)>> =
        samples.iter().map(|s| ccdf(&s.values).into_iter().filter(|p| p.0 > 0.0).collect()).collect();
    let x_lo = curves.iter().flatten().map(|p| p.0).fold(f64::INFINITY, f64::min).max(1e-6);
    let x_hi = curves.iter().flatten().map(|p| p.0).fold(0.0f64, f64::max).max(x_lo * 10.0);
    let y_lo = curves.iter().flatten().map(|p| p.1).fold(1.0f64, f64::min).max(1e-5);
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 17))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d((x_lo..x_hi * 1.2).log_scale(), (y_lo / 1.5..1.0).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("per-segment error e(k), deg^2")
        .y_desc("P(e > x)")
        .x_label_formatter(&|v| sci(*v))
        .y_label_formatter(&|v| sci(*v))
        .label_style((FONT, 13))
        .draw()?;
    for (s, pts) in samples.iter().zip(&curves) {
        let c = s.colour;
        // a step function: each distinct value holds its probability until the next
        let mut step = Vec::with_capacity(2 * pts.len());
        for w in pts.windows(2) {
            step.push(w[0]);
            step.push((w[1].0, w[0].1));
        }
        if let Some(last) = pts.last() {
            step.push(*last);
        }
        let style = c.stroke_width(2);
        if s.dashed {
            chart.draw_series(DashedLineSeries::new(step, 7, 4, style))?.label(s.label.clone()).legend(dashed_key!(c));
        } else {
            chart.draw_series(LineSeries::new(step, style))?.label(s.label.clone()).legend(line_key(c));
        }
    }
    legend(&mut chart, SeriesLabelPosition::LowerLeft, 13)?;
    root.present()
}

/// One loss setting of the trade-off figure.
#[derive(Debug, Clone)]
pub struct TradeOff {
    /// Bernoulli loss.
    pub loss: f64,
    /// The session's table at that loss.
    pub table: Table,
}

/// Load against error: the lower envelope of all static plans and the deadband sender's curve for
/// each loss setting, and learned policies as points.
pub fn tradeoff<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    settings: &[TradeOff],
    learned: &[(String, Vec<(f64, f64)>)],
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(root)
        .caption("load-error trade-off (star session; error over the no-loss Baseline's)", (FONT, 17))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d((0.01f64..3.0f64).log_scale(), (0.003f64..1.05f64).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("average error / Baseline's average error")
        .y_desc("load (samples per reading)")
        .label_style((FONT, 13))
        .draw()?;
    let reference = settings.iter().find(|s| s.loss == 0.0).map_or(1.0, |s| s.table.baseline_error_deg2);
    for (i, s) in settings.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let pts: Vec<(f64, f64)> = s.table.static_plans_w_n_load_error.iter().map(|p| (p.3 / reference, p.2)).collect();
        let env: Vec<(f64, f64)> = frontier(&pts).into_iter().filter(|p| p.0 >= 0.01 && p.0 <= 3.0).collect();
        chart
            .draw_series(LineSeries::new(env, c.stroke_width(2)))?
            .label(format!("best static (W, n), loss {} %", 100.0 * s.loss))
            .legend(line_key(c));
        let db: Vec<(f64, f64)> = s
            .table
            .deadband_curve
            .iter()
            .map(|d| (d.avg_error_deg2 / reference, d.load.max(0.003)))
            .filter(|p| p.0 >= 0.01 && p.0 <= 3.0)
            .collect();
        chart
            .draw_series(DashedLineSeries::new(db.clone(), 6, 4, c.stroke_width(2)))?
            .label(format!("deadband sender, loss {} %", 100.0 * s.loss))
            .legend(dashed_key!(c));
        chart.draw_series(db.iter().map(|p| TriangleMarker::new(*p, 4, c.filled())))?;
    }
    for (i, (label, pts)) in learned.iter().enumerate() {
        let c = COLOURS[(settings.len() + i) % COLOURS.len()];
        chart
            .draw_series(pts.iter().map(|p| Cross::new(*p, 5, c.stroke_width(2))))?
            .label(label.clone())
            .legend(move |(x, y)| Cross::new((x + 8, y), 5, c.stroke_width(2)));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight, 12)?;
    root.present()
}

/// Each predictor's error against the prediction horizon, one panel per session.
pub fn predictors<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    curves: &[PredictorCurve],
    spacing_ms: u32,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let mut sessions: Vec<&str> = curves.iter().map(|c| c.session.as_str()).collect();
    sessions.dedup();
    let panels = root.split_evenly((1, sessions.len().max(1)));
    for (panel, session) in panels.iter().zip(&sessions) {
        let group: Vec<&PredictorCurve> =
            curves.iter().filter(|c| c.session == *session && c.spacing_ms == spacing_ms).collect();
        let ys = group.iter().flat_map(|c| c.mse_deg2_by_horizon_ms.iter().map(|p| p.1)).filter(|v| *v > 0.0);
        let (lo, hi) = ys.fold((f64::INFINITY, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let x_hi = group.iter().flat_map(|c| c.mse_deg2_by_horizon_ms.iter().map(|p| p.0)).fold(10.0f64, f64::max);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{session}, samples {spacing_ms} ms apart"), (FONT, 15))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d(0f64..x_hi * 1.05, (lo.min(1.0) / 2.0..hi.max(lo) * 2.0).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("horizon (ms)")
            .y_desc("prediction MSE, deg^2")
            .y_label_formatter(&|v| sci(*v))
            .label_style((FONT, 13))
            .draw()?;
        for (i, c) in group.iter().enumerate() {
            let col = COLOURS[i % COLOURS.len()];
            let pts: Vec<(f64, f64)> = c.mse_deg2_by_horizon_ms.iter().copied().filter(|p| p.1 > 0.0).collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), col.stroke_width(2)))?
                .label(c.predictor.clone())
                .legend(line_key(col));
            chart.draw_series(pts.iter().map(|p| Circle::new(*p, 3, col.filled())))?;
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight, 13)?;
    }
    root.present()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratios_read_as_fractions() {
        assert_eq!(ratio_label(0.125), "1/8");
        assert_eq!(ratio_label(0.4375), "7/16");
        assert_eq!(ratio_label(0.5), "1/2");
        assert_eq!(ratio_label(0.3), "0.3");
    }
}
