//! The twin never loses from more data: with the shipped MLP predictor, on a star session it was
//! not trained on (seed 1; it was trained on seeds 101 and up), at each fixed W the error at any
//! n is not larger than at a smaller n beyond noise (3 standard errors of the paired,
//! segment-by-segment change). The same holds for the twin's default, the constant-acceleration
//! Kalman filter fed only the readings (`KalmanCa::default`, tuned on seeds 101-110), on star
//! seeds 1-3; the filter fed every rebuilt slot (`KalmanCa::every_slot`, the default before
//! 2026-12-21) fails it (docs/results.md, "The twin and more data"). `n-sweep` shows every
//! predictor.

use agent::codesign::channel::ChannelConfig;
use agent::codesign::onnx_predictor::OnnxPredictor;
use agent::codesign::predict::{KalmanCa, Predictor};
use agent::codesign::twin::TwinConfig;
use agent::env::EnvConfig;
use agent::more_data::sweep_n;
use agent::more_data::NPoint;
use std::path::Path;

/// At W = 50, 75 and 100, no n is worse than a smaller one beyond noise on `seeds`.
fn assert_no_loss_from_more_data<P: Predictor + Clone>(predictor: &P, seeds: &[u64]) {
    let sessions: Vec<_> = seeds.iter().map(|&s| agent::trajectory::star(s, 10.0).expect("star session").q).collect();
    let channel = ChannelConfig::table2();
    let env = EnvConfig::new(channel, TwinConfig::default(), seeds[0]);
    for w in [50, 75, 100] {
        let points: Vec<NPoint> = sweep_n(&sessions, &env, predictor, w, &[2, 3, 5, 10, 25, w]);
        assert!(points.iter().all(|p| p.segments >= 100), "W = {w}: {} segments", points[0].segments);
        for p in &points {
            for (smaller, change) in &p.against_smaller {
                assert!(
                    !change.grows(agent::stats::GROWTH_Z),
                    "{}, W = {w}: n = {} is worse than n = {smaller} by {:.3e} deg² (standard error {:.3e}); \
                     errors {:?}",
                    predictor.name(),
                    p.n,
                    change.mean,
                    change.se,
                    points.iter().map(|q| (q.n, q.avg_error_deg2)).collect::<Vec<_>>()
                );
            }
        }
    }
}

#[test]
fn the_mlp_twin_does_not_get_worse_with_more_samples_per_segment() {
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/mlp-predictor.onnx");
    let mlp = OnnxPredictor::load(&model).expect("the shipped predictor loads");
    assert_no_loss_from_more_data(&mlp, &[1]);
}

#[test]
fn the_default_kalman_twin_does_not_get_worse_with_more_samples_per_segment() {
    assert_no_loss_from_more_data(&KalmanCa::default(), &[1, 2, 3]);
}

/// The check can fail: the filter fed every rebuilt slot (60 slots, the acceleration fading at
/// 10/s; the twin's default before 2026-12-21) gets worse with more data on the same sessions.
#[test]
#[should_panic(expected = "is worse than")]
fn the_every_slot_kalman_twin_gets_worse_with_more_samples() {
    assert_no_loss_from_more_data(&KalmanCa::every_slot(), &[1, 2, 3]);
}
