//! The reference run: `cyclictest` (Debian rt-tests) at the loop's period and priority, its
//! histogram parsed into the same percentiles the loop reports.

use crate::latency::{histogram, summarise_ns, Summary};
use std::process::{Child, Command, Stdio};

/// Histogram range asked of cyclictest, µs; later samples count as overflows.
pub const HISTOGRAM_US: u32 = 20_000;

/// Why the reference run failed.
#[derive(Debug, thiserror::Error)]
pub enum CyclictestError {
    /// Not installed.
    #[error("cannot run {program} ({source}); install it with `apt-get install rt-tests`")]
    Missing {
        /// Program.
        program: String,
        /// Cause.
        source: std::io::Error,
    },
    /// It ran but failed.
    #[error("cyclictest failed: {0}")]
    Failed(String),
}

/// cyclictest's result.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct CyclictestResult {
    /// Wake-up latency percentiles, µs (1 µs resolution).
    pub latency_us: Summary,
    /// Wake-ups later than one period.
    pub overruns: u64,
}

/// Starts `cyclictest` for `loops` wake-ups of `interval_us` at SCHED_FIFO `priority`.
pub fn start(
    program: &str,
    priority: u8,
    interval_us: u32,
    loops: u64,
    cpu: Option<usize>,
) -> Result<Child, CyclictestError> {
    let mut cmd = Command::new(program);
    cmd.args([
        "-m",
        "-q",
        "-p",
        &priority.to_string(),
        "-i",
        &interval_us.to_string(),
        "-l",
        &loops.to_string(),
        "-h",
        &HISTOGRAM_US.to_string(),
    ]);
    if let Some(c) = cpu {
        cmd.arg(format!("-a{c}"));
    }
    cmd.stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|source| CyclictestError::Missing { program: program.to_string(), source })
}

/// Waits for a run started by [`start`] and parses it.
pub fn finish(child: Child, interval_us: u32) -> Result<CyclictestResult, CyclictestError> {
    let out = child.wait_with_output().map_err(|e| CyclictestError::Failed(e.to_string()))?;
    if !out.status.success() {
        return Err(CyclictestError::Failed(String::from_utf8_lossy(&out.stderr).into_owned()));
    }
    parse(&String::from_utf8_lossy(&out.stdout), interval_us)
}

/// Parses cyclictest's `-h` output: `BUCKET_US COUNT` lines, then `# Max Latencies`,
/// `# Histogram Overflows`.
pub fn parse(text: &str, interval_us: u32) -> Result<CyclictestResult, CyclictestError> {
    let mut h = histogram();
    let mut overruns = 0u64;
    let (mut max_us, mut overflows) = (None, 0u64);
    for line in text.lines() {
        let l = line.trim();
        if let Some(rest) = l.strip_prefix("# Max Latencies:") {
            max_us = rest.split_whitespace().filter_map(|v| v.parse::<u64>().ok()).max();
        } else if let Some(rest) = l.strip_prefix("# Histogram Overflows:") {
            overflows = rest.split_whitespace().filter_map(|v| v.parse::<u64>().ok()).sum();
        } else if !l.starts_with('#') {
            let mut it = l.split_whitespace();
            if let (Some(b), Some(c)) =
                (it.next().and_then(|v| v.parse::<u64>().ok()), it.next().and_then(|v| v.parse::<u64>().ok()))
            {
                if c > 0 {
                    h.saturating_record_n((b * 1000).max(1), c);
                    if b > u64::from(interval_us) {
                        overruns += c;
                    }
                }
            }
        }
    }
    let max_us = max_us.ok_or_else(|| CyclictestError::Failed("no `# Max Latencies` line in its output".into()))?;
    // Overflows are later than the histogram's range (far beyond one period): record them at the
    // maximum so the tail percentiles are not understated.
    if overflows > 0 {
        h.saturating_record_n(max_us * 1000, overflows);
        overruns += overflows;
    }
    let mut latency_us = summarise_ns(&h);
    latency_us.max = max_us as f64;
    Ok(CyclictestResult { latency_us, overruns })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_histogram_with_overflows_parses() {
        let text = "# /dev/cpu_dma_latency set to 0us\n000010 000090\n000020 000009\n001500 000000\n# Histogram\n# Total: 000000100\n# Min Latencies: 00010\n# Max Latencies: 25000\n# Histogram Overflows: 00001\n";
        let r = parse(text, 1000).expect("parses");
        assert_eq!(r.latency_us.count, 100);
        assert!((r.latency_us.p50 - 10.0).abs() < 0.1);
        assert_eq!(r.latency_us.max, 25000.0);
        assert_eq!(r.overruns, 1);
        assert!(parse("garbage", 1000).is_err());
    }
}
