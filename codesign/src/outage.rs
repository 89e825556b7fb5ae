//! Minimum samples per segment from the outage target (the paper's Eq. for N_min).
//!
//! A segment is an outage when fewer than two of its samples arrive (linear interpolation needs
//! two). With independent loss p, P(outage) = p^N + N p^(N-1) (1 - p); N_min is the smallest N
//! with P(outage) <= o. Compared in the log domain so tiny probabilities do not underflow.

/// ln P(outage) for N samples and loss probability p: `(N-1) ln p + ln(p + N (1 - p))`.
pub fn log_outage_probability(n: u32, p: f64) -> f64 {
    if n == 0 {
        return 0.0;
    }
    if p <= 0.0 {
        return if n >= 2 { f64::NEG_INFINITY } else { 0.0 };
    }
    if p >= 1.0 {
        return 0.0;
    }
    f64::from(n - 1) * p.ln() + (p + f64::from(n) * (1.0 - p)).ln()
}

/// The smallest N (>= 2) with outage probability at most `outage`, or `None` when no N up to
/// `n_max` reaches it (p = 1, or a target of 0 with p > 0).
pub fn min_samples(p: f64, outage: f64, n_max: u32) -> Option<u32> {
    if !(0.0..=1.0).contains(&p) || outage.is_nan() || outage <= 0.0 {
        return None;
    }
    let target = outage.ln();
    (2..=n_max).find(|&n| log_outage_probability(n, p) <= target)
}

/// Wilson's score interval for a loss probability from `lost` of `n` trials, at `z` standard
/// normal deviations (3.29: two-sided 99.9 %); `(0, 1)` without trials. Unlike the normal
/// approximation it stays inside [0, 1] and is not zero wide when nothing or everything was lost,
/// which is when a small window says most (one loss where N_min assumed none).
pub fn loss_interval(lost: u64, n: u64, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (n, p) = (n as f64, lost.min(n) as f64 / n as f64);
    let z2 = z * z;
    let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
    let half = z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_papers_example_gives_seven() {
        // p = 0.1, o = 1e-5: N = 6 gives 5.5e-5, N = 7 gives 6.4e-6
        assert_eq!(min_samples(0.1, 1e-5, 100), Some(7));
        let p6 = log_outage_probability(6, 0.1).exp();
        let p7 = log_outage_probability(7, 0.1).exp();
        assert!((p6 - (1e-6 + 6.0 * 1e-5 * 0.9)).abs() < 1e-15);
        assert!((p7 - (1e-7 + 7.0 * 1e-6 * 0.9)).abs() < 1e-16);
    }

    #[test]
    fn edge_cases() {
        assert_eq!(min_samples(0.0, 1e-9, 100), Some(2), "no loss: two samples suffice");
        assert_eq!(min_samples(1.0, 1e-5, 100), None, "everything lost");
        assert_eq!(min_samples(0.1, 0.0, 100), None);
        // tiny targets do not underflow in the log domain
        assert!(min_samples(0.5, 1e-300, 2000).is_some_and(|n| n > 900));
    }

    #[test]
    fn the_loss_interval_is_wilsons() {
        // 10 of 100 at z = 1.96: Wilson's 95 % interval is [0.0552, 0.1744]
        let (lo, hi) = loss_interval(10, 100, 1.96);
        assert!((lo - 0.0552).abs() < 5e-4 && (hi - 0.1744).abs() < 5e-4, "{lo} {hi}");
        // nothing lost still bounds the loss above, everything lost below
        let (lo, hi) = loss_interval(0, 64, 3.29);
        assert!(lo == 0.0 && hi > 0.1 && hi < 0.2, "{hi}");
        let (lo, hi) = loss_interval(64, 64, 3.29);
        assert!(hi > 1.0 - 1e-12 && lo > 0.8, "{lo}");
        assert_eq!(loss_interval(0, 0, 3.29), (0.0, 1.0));
        // a count past the trials is held to them
        assert_eq!(loss_interval(9, 4, 3.29), loss_interval(4, 4, 3.29));
    }
}
