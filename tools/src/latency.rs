//! Latency summaries shared by the benchmark and the probe: the same histogram and percentiles
//! as the loop's own statistics (`rt_core::stats`).

pub use rt_core::stats::{histogram_ns as histogram, percentiles_us as summarise_ns, PercentilesUs as Summary};

/// `a / b`, or NaN when `b` is 0.
pub fn ratio(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        f64::NAN
    } else {
        a / b
    }
}
