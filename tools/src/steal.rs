//! The host's steal time: per-CPU time the hypervisor ran something else while the vCPU wanted
//! to run (the `steal` column of /proc/stat). On a VM it says how much of a timing run the host
//! took; on bare metal it stays zero.

/// Steal so far per CPU, ms; empty where the kernel does not say.
pub fn steal_ms() -> Vec<f64> {
    // USER_HZ is 100 on Linux for /proc/stat's counters
    std::fs::read_to_string("/proc/stat")
        .unwrap_or_default()
        .lines()
        .filter(|l| l.starts_with("cpu") && l.as_bytes().get(3).is_some_and(u8::is_ascii_digit))
        .filter_map(|l| l.split_whitespace().nth(8)?.parse::<f64>().ok())
        .map(|ticks| ticks * 10.0)
        .collect()
}

/// Steal per CPU between two readings of [`steal_ms`], ms.
pub fn steal_during(before: &[f64], after: &[f64]) -> Vec<f64> {
    before.iter().zip(after).map(|(b, a)| a - b).collect()
}
