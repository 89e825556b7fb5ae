//! What more data does for the twin, stated only as it holds on every committed star seed
//! (1–10; the predictors were tuned or trained on seeds 101 and up): at each fixed W (50, 75,
//! 100), sending more of the arm's readings per segment never costs more than
//! [`TOLERATED_GROWTH`] (10 %) of the error at a smaller n, beyond noise (the paired,
//! segment-by-segment change less [`GROWTH_Z`] standard errors). The stronger claim, no growth
//! at all beyond noise, held on seeds 1–3 and fails on seeds 4–10 for both the default Kalman
//! twin and the shipped MLP (+7–9 % past n = 5 or 10, marked; `docs/data/n-sweep-seeds-4-10.json`,
//! docs/results.md "The twin and more data"), so it is not claimed. The filter fed every rebuilt
//! slot (`KalmanCa::every_slot`, the default before 2026-12-21) fails even the weaker claim:
//! the check can fail. `n-sweep` shows every predictor.

use agent::env::EnvConfig;
use agent::more_data::sweep_n;
use agent::more_data::NPoint;
use agent::stats::GROWTH_Z;
use codesign::channel::ChannelConfig;
use codesign::onnx_predictor::OnnxPredictor;
use codesign::predict::{KalmanCa, Predictor};
use codesign::twin::TwinConfig;
use std::path::Path;

/// The growth more data may cost at most, as a fraction of the error at the smaller n.
const TOLERATED_GROWTH: f64 = 0.10;

/// Every committed star seed of the evaluation.
const SEEDS: [u64; 10] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10];

/// At W = 50, 75 and 100, on `seeds` pooled, no n is worse than a smaller one by more than
/// [`TOLERATED_GROWTH`] of the smaller one's error beyond noise.
fn assert_more_data_costs_little<P: Predictor + Clone>(predictor: &P, seeds: &[u64]) {
    let sessions: Vec<_> = seeds.iter().map(|&s| agent::trajectory::star(s, 10.0).expect("star session").q).collect();
    let channel = ChannelConfig::table2();
    let env = EnvConfig::new(channel, TwinConfig::default(), seeds[0]);
    for w in [50, 75, 100] {
        let points: Vec<NPoint> = sweep_n(&sessions, &env, predictor, w, &[2, 3, 5, 10, 25, w]);
        assert!(points.iter().all(|p| p.segments >= 100 * seeds.len()), "W = {w}: {} segments", points[0].segments);
        let error_at = |n: u32| points.iter().find(|p| p.n == n).map_or(f64::NAN, |p| p.avg_error_deg2);
        // the largest growth beyond noise, as a fraction of the smaller n's error (said, for the record)
        let worst = points
            .iter()
            .flat_map(|p| {
                p.against_smaller.iter().map(move |(m, c)| (p.n, *m, (c.mean - GROWTH_Z * c.se) / error_at(*m)))
            })
            .fold((0, 0, f64::NEG_INFINITY), |a, b| if b.2 > a.2 { b } else { a });
        eprintln!(
            "{}, W = {w}: the largest growth beyond noise is n = {} against n = {}: {:+.1} % of its error",
            predictor.name(),
            worst.0,
            worst.1,
            worst.2 * 100.0
        );
        for p in &points {
            for (smaller, change) in &p.against_smaller {
                let allowed = TOLERATED_GROWTH * error_at(*smaller);
                assert!(
                    change.mean - GROWTH_Z * change.se <= allowed,
                    "{}, W = {w}: n = {} is worse than n = {smaller} by {:.3e} deg² (standard error {:.3e}), more \
                     than {:.0} % of its error ({allowed:.3e}) beyond noise; errors {:?}",
                    predictor.name(),
                    p.n,
                    change.mean,
                    change.se,
                    TOLERATED_GROWTH * 100.0,
                    points.iter().map(|q| (q.n, q.avg_error_deg2)).collect::<Vec<_>>()
                );
            }
        }
    }
}

#[test]
fn more_samples_per_segment_cost_the_mlp_twin_little_on_every_seed() {
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/mlp-predictor.onnx");
    let mlp = OnnxPredictor::load(&model).expect("the shipped predictor loads");
    assert_more_data_costs_little(&mlp, &SEEDS);
}

#[test]
fn more_samples_per_segment_cost_the_default_kalman_twin_little_on_every_seed() {
    assert_more_data_costs_little(&KalmanCa::default(), &SEEDS);
}

/// The check can fail: the filter fed every rebuilt slot (60 slots, the acceleration fading at
/// 10/s; the twin's default before 2026-12-21) gets worse with more data by more than a tenth.
#[test]
#[should_panic(expected = "is worse than")]
fn the_every_slot_kalman_twin_gets_much_worse_with_more_samples() {
    assert_more_data_costs_little(&KalmanCa::every_slot(), &SEEDS);
}
