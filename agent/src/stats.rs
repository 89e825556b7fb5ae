//! Small statistics shared by the evaluation, its tests and its benchmarks, so every method
//! compared is judged by one definition.

/// A paired comparison: the mean of `b[i] - a[i]` and its standard error (sample standard
/// deviation over sqrt(len)). `a` and `b` are the same units measured two ways (for example one
/// segment's error under two plans of the same W); only the common length is used.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Paired {
    /// Mean difference, b − a.
    pub mean: f64,
    /// Its standard error.
    pub se: f64,
    /// Pairs used.
    pub pairs: usize,
}

impl Paired {
    /// Compares `b` against `a`.
    pub fn of(a: &[f64], b: &[f64]) -> Self {
        let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| y - x).filter(|v| v.is_finite()).collect();
        let n = d.len();
        if n == 0 {
            return Self { mean: 0.0, se: 0.0, pairs: 0 };
        }
        let mean = d.iter().sum::<f64>() / n as f64;
        let var = if n > 1 { d.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64 } else { 0.0 };
        Self { mean, se: (var / n as f64).sqrt(), pairs: n }
    }

    /// Whether `b` is larger than `a` by more than `z` standard errors (a one-sided test; the
    /// evaluation uses [`GROWTH_Z`]).
    pub fn grows(&self, z: f64) -> bool {
        self.mean > z * self.se
    }
}

/// Standard errors beyond which an increase counts as real: 3 (one-sided p ≈ 0.001 for a normal
/// mean), so that a sweep of a few dozen comparisons does not flag noise.
pub const GROWTH_Z: f64 = 3.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_shift_is_found_and_noise_is_not() {
        let a: Vec<f64> = (0..200).map(|i| ((i * 7919) % 101) as f64 / 100.0).collect();
        let shifted: Vec<f64> = a.iter().map(|v| v + 0.01).collect();
        let p = Paired::of(&a, &shifted);
        assert!((p.mean - 0.01).abs() < 1e-12 && p.se < 1e-12 && p.grows(GROWTH_Z));
        // b is a permutation-like reshuffle of a: no systematic change
        let mut b = a.clone();
        b.rotate_left(37);
        let q = Paired::of(&a, &b);
        assert!(q.mean.abs() < 1e-12, "{q:?}");
        assert!(!q.grows(GROWTH_Z));
        assert_eq!(Paired::of(&[], &[]).pairs, 0);
    }
}
