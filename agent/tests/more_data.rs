//! The twin never loses from more data: with the shipped MLP predictor, on a star session it was
//! not trained on (seed 1; it was trained on seeds 101 and up), at each fixed W the error at any
//! n is not larger than at a smaller n beyond noise (3 standard errors of the paired,
//! segment-by-segment change). `n-sweep` shows the same for every predictor; the constant-
//! acceleration Kalman fails it (docs/results.md, "The twin and more data").

use agent::codesign::channel::ChannelConfig;
use agent::codesign::onnx_predictor::OnnxPredictor;
use agent::codesign::twin::TwinConfig;
use agent::env::EnvConfig;
use agent::more_data::sweep_n;
use std::path::Path;

#[test]
fn the_mlp_twin_does_not_get_worse_with_more_samples_per_segment() {
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("../models/mlp-predictor.onnx");
    let mlp = OnnxPredictor::load(&model).expect("the shipped predictor loads");
    let session = agent::trajectory::star(1, 10.0).expect("star session").q;
    let channel = ChannelConfig::table2();
    let env = EnvConfig::new(channel, TwinConfig::default(), 1);
    for w in [50, 75, 100] {
        let points = sweep_n(std::slice::from_ref(&session), &env, &mlp, w, &[2, 3, 5, 10, 25, w]);
        assert!(points.iter().all(|p| p.segments >= 100), "W = {w}: {} segments", points[0].segments);
        for p in &points {
            for (smaller, change) in &p.against_smaller {
                assert!(
                    !change.grows(agent::stats::GROWTH_Z),
                    "W = {w}: n = {} is worse than n = {smaller} by {:.3e} deg² (standard error {:.3e}); \
                     errors {:?}",
                    p.n,
                    change.mean,
                    change.se,
                    points.iter().map(|q| (q.n, q.avg_error_deg2)).collect::<Vec<_>>()
                );
            }
        }
    }
}
