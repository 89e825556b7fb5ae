//! Tracking error of a segment: e(k) = MSE(T(k), T^(k)) between what the arm did and what the
//! twin showed, per joint and over all joints, in deg^2 as in the paper.

use crate::JOINTS;

/// Per-joint and overall mean squared error, deg^2.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct TrackingError {
    /// Per joint, deg^2.
    pub per_joint_deg2: [f64; JOINTS],
    /// Mean over the joints, deg^2.
    pub overall_deg2: f64,
}

/// MSE between `truth` and `shown` slot by slot (equal lengths), in deg^2.
pub fn tracking_error_deg2(truth: &[[f64; JOINTS]], shown: &[[f64; JOINTS]]) -> TrackingError {
    let n = truth.len().min(shown.len());
    if n == 0 {
        return TrackingError::default();
    }
    let mut per = [0.0; JOINTS];
    for (t, s) in truth.iter().zip(shown.iter()) {
        for j in 0..JOINTS {
            let d = (t[j] - s[j]).to_degrees();
            per[j] += d * d;
        }
    }
    for p in &mut per {
        *p /= n as f64;
    }
    TrackingError { per_joint_deg2: per, overall_deg2: per.iter().sum::<f64>() / JOINTS as f64 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn by_hand() {
        let one_deg = 1f64.to_radians();
        let truth = vec![[0.0; JOINTS]; 4];
        let mut shown = vec![[0.0; JOINTS]; 4];
        shown[0][0] = one_deg; // (1 deg)^2 in one of four slots on joint 1
        shown[1][2] = 2.0 * one_deg; // (2 deg)^2 in one of four on joint 3
        let e = tracking_error_deg2(&truth, &shown);
        assert!((e.per_joint_deg2[0] - 0.25).abs() < 1e-12);
        assert!((e.per_joint_deg2[2] - 1.0).abs() < 1e-12);
        assert!((e.overall_deg2 - 1.25 / 7.0).abs() < 1e-12);
    }
}
