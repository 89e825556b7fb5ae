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

/// The q-quantile of `v` by nearest rank (`v` need not be sorted; NaNs are left out).
pub fn quantile(v: &[f64], q: f64) -> f64 {
    let mut v: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((q * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1]
}

/// A quantile with its 95 % bootstrap interval.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Estimate {
    /// The quantile of the pooled values.
    pub value: f64,
    /// 2.5th percentile of the bootstrap replicates.
    pub lo: f64,
    /// 97.5th percentile of the bootstrap replicates.
    pub hi: f64,
}

/// The tail of values pooled over sessions (seeds): p99 and p99.9 with 95 % intervals, and the
/// maximum. p99.9 is given only from at least [`MIN_FOR_P999`] values; below that the largest
/// values are all there is, and the maximum is what to quote.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PooledTail {
    /// Values pooled.
    pub count: usize,
    /// Sessions (groups) pooled.
    pub groups: usize,
    /// 99th percentile.
    pub p99: Estimate,
    /// 99.9th percentile, when there are enough values.
    pub p999: Option<Estimate>,
    /// The largest value.
    pub max: f64,
    /// How the intervals were drawn.
    pub bootstrap: &'static str,
}

/// Values needed before a p99.9 is quoted: with fewer, the top rank is within the few largest.
pub const MIN_FOR_P999: usize = 1000;

/// Bootstrap replicates.
pub const BOOTSTRAP_REPLICATES: usize = 1000;

/// The pooled tail of `groups` (one group per session). With several groups the bootstrap
/// resamples whole groups (sessions are the independent units; segments of one session are
/// not); with one, it resamples values. Seeded: the same input and seed give the same interval.
pub fn pooled_tail(groups: &[Vec<f64>], seed: u64) -> PooledTail {
    use rand::{Rng, SeedableRng};
    let groups: Vec<Vec<f64>> = groups
        .iter()
        .map(|g| g.iter().copied().filter(|x| x.is_finite()).collect::<Vec<_>>())
        .filter(|g: &Vec<f64>| !g.is_empty())
        .collect();
    let pooled: Vec<f64> = groups.iter().flatten().copied().collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut reps99 = Vec::with_capacity(BOOTSTRAP_REPLICATES);
    let mut reps999 = Vec::with_capacity(BOOTSTRAP_REPLICATES);
    let mut sample = Vec::with_capacity(pooled.len());
    if !pooled.is_empty() {
        for _ in 0..BOOTSTRAP_REPLICATES {
            sample.clear();
            if groups.len() > 1 {
                for _ in 0..groups.len() {
                    sample.extend_from_slice(&groups[rng.gen_range(0..groups.len())]);
                }
            } else {
                sample.extend((0..pooled.len()).map(|_| pooled[rng.gen_range(0..pooled.len())]));
            }
            reps99.push(quantile(&sample, 0.99));
            reps999.push(quantile(&sample, 0.999));
        }
    }
    let estimate = |q: f64, reps: &[f64]| Estimate {
        value: quantile(&pooled, q),
        lo: quantile(reps, 0.025),
        hi: quantile(reps, 0.975),
    };
    PooledTail {
        count: pooled.len(),
        groups: groups.len(),
        p99: estimate(0.99, &reps99),
        p999: (pooled.len() >= MIN_FOR_P999).then(|| estimate(0.999, &reps999)),
        max: pooled.iter().copied().fold(f64::NAN, f64::max),
        bootstrap: if groups.len() > 1 { "sessions resampled" } else { "values resampled" },
    }
}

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

    #[test]
    fn the_pooled_tail_brackets_its_quantile_and_calls_a_short_tail_a_maximum() {
        // 10 sessions of 150 values 0..1 in even steps, one session with a spike
        let mut groups: Vec<Vec<f64>> =
            (0..10).map(|g| (0..150).map(|i| (i * 10 + g) as f64 / 1500.0).collect()).collect();
        groups[3][7] = 50.0;
        let t = pooled_tail(&groups, 7);
        assert_eq!((t.count, t.groups), (1500, 10));
        assert_eq!(t.max, 50.0);
        let p999 = t.p999.expect("1500 values");
        assert!(p999.lo <= p999.value && p999.value <= p999.hi, "{p999:?}");
        assert!(t.p99.lo <= t.p99.value && t.p99.value <= t.p99.hi && t.p99.hi < 1.0, "{:?}", t.p99);
        // the spike's session is drawn in some replicates and not in others
        assert!(p999.hi == 50.0 && p999.lo < 1.0, "{p999:?}");
        assert_eq!(pooled_tail(&groups, 7), t, "seeded");
        // 150 values: no p99.9
        assert!(pooled_tail(&groups[..1], 7).p999.is_none());
        assert_eq!(quantile(&[3.0, f64::NAN, 1.0, 2.0], 0.5), 2.0);
    }
}
