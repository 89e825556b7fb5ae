//! Whether the twin gains from more data: at a fixed segment length W, the error of every n
//! against every smaller n, segment by segment (the segments are the same for every n of one W,
//! so the comparison is paired). A twin that gets worse when it is sent more of the arm's
//! readings is mis-tuned; `n-sweep` reports it and a test holds the shipped predictor to it.

use crate::baselines::fixed;
use crate::env::EnvConfig;
use crate::stats::{Paired, GROWTH_Z};
use codesign::predict::Predictor;
use codesign::sampling::SegmentPlan;
use codesign::JOINTS;
use std::sync::Arc;

/// One plan of the sweep.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NPoint {
    /// W.
    pub w: u32,
    /// n.
    pub n: u32,
    /// Mean per-segment error over every session's segments, deg^2.
    pub avg_error_deg2: f64,
    /// Segments (over all sessions).
    pub segments: usize,
    /// Against each smaller n of the sweep: (that n, the paired change of the error).
    pub against_smaller: Vec<(u32, Paired)>,
    /// Whether the error is larger than at some smaller n by more than [`GROWTH_Z`] standard
    /// errors.
    pub grows: bool,
}

/// Runs every n of `ns` (those ≤ W) at segment length `w` on every session, each with its own
/// channel seed (`env.seed + i`).
pub fn sweep_n<P: Predictor + Clone>(
    sessions: &[Arc<[[f64; JOINTS]]>],
    env: &EnvConfig,
    predictor: &P,
    w: u32,
    ns: &[u32],
) -> Vec<NPoint> {
    let mut ns: Vec<u32> = ns.iter().copied().filter(|&n| n >= 1 && n <= w).collect();
    ns.sort_unstable();
    ns.dedup();
    let errors: Vec<Vec<f64>> = ns
        .iter()
        .map(|&n| {
            let plan = SegmentPlan { segment_len_slots: w, samples_per_segment: n };
            sessions
                .iter()
                .enumerate()
                .flat_map(|(i, q)| {
                    let cfg = EnvConfig { seed: env.seed + i as u64, ..*env };
                    fixed(q, &cfg, predictor.clone(), plan).segment_errors_deg2
                })
                .collect()
        })
        .collect();
    ns.iter()
        .enumerate()
        .map(|(i, &n)| {
            let e = &errors[i];
            let against_smaller: Vec<(u32, Paired)> = (0..i).map(|j| (ns[j], Paired::of(&errors[j], e))).collect();
            NPoint {
                w,
                n,
                avg_error_deg2: e.iter().sum::<f64>() / e.len().max(1) as f64,
                segments: e.len(),
                grows: against_smaller.iter().any(|(_, p)| p.grows(GROWTH_Z)),
                against_smaller,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::channel::{ChannelConfig, DelayModel, LossModel};
    use codesign::predict::Hold;
    use codesign::twin::TwinConfig;

    #[test]
    fn hold_neither_gains_nor_loses_from_more_samples() {
        // hold shows the newest reading: its age, not the number of readings, sets the error
        let q: Arc<[[f64; JOINTS]]> =
            (0..3000).map(|i| [0.3 * (i as f64 * 1e-3 * core::f64::consts::TAU).sin(); JOINTS]).collect();
        let channel = ChannelConfig {
            forward: DelayModel::Constant { ms: 20.0 },
            feedback: DelayModel::Constant { ms: 20.0 },
            d_max_slots: 20,
            loss: LossModel::None,
            feedback_loss: LossModel::None,
        };
        let env = EnvConfig::new(channel, TwinConfig::default(), 1);
        let points = sweep_n(&[q], &env, &Hold, 50, &[2, 5, 50, 80]);
        assert_eq!(points.iter().map(|p| p.n).collect::<Vec<_>>(), vec![2, 5, 50], "n above W is left out");
        assert!(points.iter().all(|p| !p.grows), "{points:?}");
        assert_eq!(points[2].against_smaller.len(), 2);
        assert_eq!(points[0].segments, 60);
    }
}
