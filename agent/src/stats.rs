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

/// Groups with their non-finite values dropped, and empty groups left out.
fn finite_groups(groups: &[Vec<f64>]) -> Vec<Vec<f64>> {
    groups
        .iter()
        .map(|g| g.iter().copied().filter(|x| x.is_finite()).collect::<Vec<_>>())
        .filter(|g: &Vec<f64>| !g.is_empty())
        .collect()
}

/// Calls `each` with [`BOOTSTRAP_REPLICATES`] resamples of `groups` (finite, non-empty): with
/// several groups whole groups are drawn (sessions are the independent units; segments of one
/// session are not), with one, values. Seeded: the same groups and seed give the same resamples.
fn resamples(groups: &[Vec<f64>], seed: u64, mut each: impl FnMut(&[f64])) {
    use rand::{Rng, SeedableRng};
    let pooled: Vec<f64> = groups.iter().flatten().copied().collect();
    if pooled.is_empty() {
        return;
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut sample = Vec::with_capacity(pooled.len());
    for _ in 0..BOOTSTRAP_REPLICATES {
        sample.clear();
        if groups.len() > 1 {
            for _ in 0..groups.len() {
                sample.extend_from_slice(&groups[rng.gen_range(0..groups.len())]);
            }
        } else {
            sample.extend((0..pooled.len()).map(|_| pooled[rng.gen_range(0..pooled.len())]));
        }
        each(&sample);
    }
}

fn bootstrap_name(groups: &[Vec<f64>]) -> &'static str {
    if groups.len() > 1 {
        "sessions resampled"
    } else {
        "values resampled"
    }
}

/// The pooled tail of `groups` (one group per session), with intervals from [`resamples`].
pub fn pooled_tail(groups: &[Vec<f64>], seed: u64) -> PooledTail {
    let groups = finite_groups(groups);
    let pooled: Vec<f64> = groups.iter().flatten().copied().collect();
    let mut reps99 = Vec::with_capacity(BOOTSTRAP_REPLICATES);
    let mut reps999 = Vec::with_capacity(BOOTSTRAP_REPLICATES);
    resamples(&groups, seed, |sample| {
        reps99.push(quantile(sample, 0.99));
        reps999.push(quantile(sample, 0.999));
    });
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
        bootstrap: bootstrap_name(&groups),
    }
}

/// The complementary distribution of values pooled over sessions: P(value > x) at `x`, with the
/// 95 % band of the same resamples as [`pooled_tail`]'s intervals (the same seed draws the same
/// sessions), so a figure of it and the table's p99.9 agree.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PooledCcdf {
    /// Values pooled.
    pub count: usize,
    /// Where the distribution is given, from the smallest positive value to the largest (see
    /// `ccdf_grid`).
    pub x: Vec<f64>,
    /// P(value > x) of the pooled values.
    pub p: Vec<f64>,
    /// 2.5th percentile of the resamples' P(value > x).
    pub lo: Vec<f64>,
    /// 97.5th percentile of the resamples' P(value > x).
    pub hi: Vec<f64>,
    /// How the band was drawn.
    pub bootstrap: &'static str,
}

/// Points of [`PooledCcdf`]'s grid, at most.
pub const CCDF_POINTS: usize = 64;

/// The share of `sorted` (ascending) above `x`.
fn share_above(sorted: &[f64], x: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    (sorted.len() - sorted.partition_point(|v| *v <= x)) as f64 / sorted.len() as f64
}

/// Where a CCDF of `sorted` (ascending) is given, from its smallest positive value to its largest:
/// half the points log-spaced in x, half at the values where P falls through a log grid from 1 to
/// 1/count, so that a light tail, which drops steeply over a small range of x, is resolved too.
fn ccdf_grid(sorted: &[f64]) -> Vec<f64> {
    let lo = sorted.iter().copied().find(|v| *v > 0.0);
    let hi = sorted.last().copied().filter(|v| *v > 0.0);
    let (Some(a), Some(b)) = (lo, hi) else { return Vec::new() };
    if b <= a {
        return vec![a];
    }
    let half = CCDF_POINTS / 2;
    let (la, lb) = (a.ln(), b.ln());
    let mut x: Vec<f64> = (1..half - 1).map(|i| (la + (lb - la) * i as f64 / (half - 1) as f64).exp()).collect();
    let n = sorted.len() as f64;
    x.extend(
        (0..half).map(|i| quantile(sorted, 1.0 - n.powf(-(i as f64) / (half - 1) as f64))).filter(|v| *v > a && *v < b),
    );
    x.push(a); // the ends exactly, not through ln and exp
    x.push(b);
    x.sort_by(f64::total_cmp);
    x.dedup();
    x
}

/// [`PooledCcdf`] of `groups` (one group per session) at up to [`CCDF_POINTS`] values.
pub fn pooled_ccdf(groups: &[Vec<f64>], seed: u64) -> PooledCcdf {
    let groups = finite_groups(groups);
    let mut pooled: Vec<f64> = groups.iter().flatten().copied().collect();
    pooled.sort_by(f64::total_cmp);
    let x = ccdf_grid(&pooled);
    let mut reps: Vec<Vec<f64>> = vec![Vec::with_capacity(BOOTSTRAP_REPLICATES); x.len()];
    let mut sorted = Vec::with_capacity(pooled.len());
    resamples(&groups, seed, |sample| {
        sorted.clear();
        sorted.extend_from_slice(sample);
        sorted.sort_by(f64::total_cmp);
        for (r, xi) in reps.iter_mut().zip(&x) {
            r.push(share_above(&sorted, *xi));
        }
    });
    PooledCcdf {
        count: pooled.len(),
        p: x.iter().map(|xi| share_above(&pooled, *xi)).collect(),
        lo: reps.iter().map(|r| quantile(r, 0.025)).collect(),
        hi: reps.iter().map(|r| quantile(r, 0.975)).collect(),
        x,
        bootstrap: bootstrap_name(&groups),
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

    #[test]
    fn the_pooled_ccdf_falls_from_near_one_to_its_top_value_and_its_band_holds_it() {
        let mut groups: Vec<Vec<f64>> =
            (0..10).map(|g| (0..150).map(|i| (i * 10 + g + 1) as f64 / 1500.0).collect()).collect();
        groups[3][7] = 50.0;
        let c = pooled_ccdf(&groups, 7);
        let last = c.x.len() - 1;
        assert_eq!((c.count, c.bootstrap), (1500, "sessions resampled"));
        assert!(c.x.len() > CCDF_POINTS / 2 && c.x.len() <= CCDF_POINTS, "{} points", c.x.len());
        assert_eq!((c.x[0], c.x[last]), (1.0 / 1500.0, 50.0));
        assert!(c.x.windows(2).all(|w| w[0] < w[1]), "ascending");
        assert!((c.p[0] - 1499.0 / 1500.0).abs() < 1e-12, "all but the smallest value lie above it");
        assert_eq!(c.p[last], 0.0, "nothing above the largest");
        assert!(c.p.windows(2).all(|w| w[1] <= w[0]), "falls");
        // the tail is resolved: points where P is between 1 % and 0.1 %, though the values there
        // span less than 1 % of the log range of x
        assert!(c.p.iter().filter(|p| (0.001..0.01).contains(*p)).count() >= 3, "{:?}", c.p);
        for i in 0..=last {
            assert!(c.lo[i] <= c.p[i] && c.p[i] <= c.hi[i], "band at {}: {} {} {}", c.x[i], c.lo[i], c.p[i], c.hi[i]);
        }
        // just below the spike only its session lies above: drawn in some resamples, not others
        let i = last - 1;
        assert!(c.x[i] >= 1.0 && c.p[i] == 1.0 / 1500.0 && c.lo[i] == 0.0 && c.hi[i] > 0.0, "{:?}", (c.lo[i], c.hi[i]));
        // the same resamples as the tail's: where the p99 interval lies, P(e > x) crosses 1 %
        let t = pooled_tail(&groups, 7);
        let at = |x: f64| {
            share_above(
                &{
                    let mut v: Vec<f64> = groups.concat();
                    v.sort_by(f64::total_cmp);
                    v
                },
                x,
            )
        };
        assert!(at(t.p99.value) <= 0.01 && at(t.p99.value - 1e-9) > 0.01);
        assert_eq!(pooled_ccdf(&groups, 7), c, "seeded");
        assert!(pooled_ccdf(&[], 7).x.is_empty());
    }
}
