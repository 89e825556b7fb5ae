//! Loop statistics, kept off the real-time thread. The tick bumps relaxed atomic counters and
//! pushes one timing sample per tick into a lock-free bounded queue; a non-RT thread drains it
//! into HDR histograms, publishes [`RtStats`] about once a second, and returns the summary that
//! becomes the JSON written at exit.

use crate::frames::{Percentiles, RtStats};
use crate::ipc::{self, ServiceNames};
use crossbeam::queue::ArrayQueue;
use hdrhistogram::Histogram;
use iceoryx2::prelude::PortFactory as _;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, Ordering::Relaxed};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Samples the queue holds: about 16 s of ticks, so the stats thread may pause for a while.
pub const SAMPLE_QUEUE_LEN: usize = 16_384;

/// One tick's timing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TickSample {
    /// Wake-up lateness, ns; `u64::MAX` when unknown.
    pub lateness_ns: u64,
    /// Tick duration, ns.
    pub tick_ns: u64,
    /// Publish duration, ns.
    pub publish_ns: u64,
    /// The backend's own work on the thread before this tick, ns; `u64::MAX` when unknown.
    pub backend_ns: u64,
}

/// Counters the tick bumps (relaxed atomics: no locks, no fences needed).
#[derive(Debug, Default)]
pub struct TickCounters {
    /// Ticks run.
    pub ticks: AtomicU64,
    /// Frames published.
    pub frames_published: AtomicU64,
    /// Frames not published.
    pub publish_failures: AtomicU64,
    /// Ticks that ended past the next deadline.
    pub overruns: AtomicU64,
    /// Wake-ups more than a period late.
    pub late_wakeups: AtomicU64,
    /// Of those, the ones whose deadline had passed before the wait began (the previous cycle's
    /// work ran into this one): late through the loop's own work, not a late wake-up.
    pub late_overdue: AtomicU64,
    /// Ticks holding.
    pub holding_ticks: AtomicU64,
    /// Holds started because targets went stale.
    pub watchdog_trips: AtomicU64,
    /// Targets taken.
    pub targets_received: AtomicU64,
    /// Targets refused.
    pub targets_rejected: AtomicU64,
    /// Targets clamped.
    pub targets_clamped: AtomicU64,
    /// Targets already stale on arrival.
    pub targets_stale: AtomicU64,
    /// Targets moved into the workspace.
    pub targets_outside_workspace: AtomicU64,
    /// Targets the envelope refused.
    pub targets_refused_by_envelope: AtomicU64,
    /// Holds the operator asked for.
    pub operator_holds: AtomicU64,
    /// Non-finite states.
    pub invalid_states: AtomicU64,
    /// Samples lost to a full queue.
    pub samples_dropped: AtomicU64,
    /// Last reflex code seen.
    pub reflex: AtomicU32,
}

/// What the tick shares with the stats thread.
#[derive(Debug)]
pub struct TickShared {
    /// Counters.
    pub counters: TickCounters,
    /// Timing samples.
    pub samples: ArrayQueue<TickSample>,
}

impl TickShared {
    /// Fresh counters and an empty queue of [`SAMPLE_QUEUE_LEN`].
    pub fn new() -> Arc<Self> {
        Arc::new(Self { counters: TickCounters::default(), samples: ArrayQueue::new(SAMPLE_QUEUE_LEN) })
    }
}

/// Percentiles in microseconds, for JSON and reports.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct PercentilesUs {
    /// Median.
    pub p50: f64,
    /// 99th percentile.
    pub p99: f64,
    /// 99.9th percentile.
    pub p999: f64,
    /// Largest.
    pub max: f64,
    /// Samples.
    pub count: u64,
}

impl From<Percentiles> for PercentilesUs {
    fn from(p: Percentiles) -> Self {
        let us = |v: u64| v as f64 / 1e3;
        Self { p50: us(p.p50), p99: us(p.p99), p999: us(p.p999), max: us(p.max), count: p.count }
    }
}

/// Aggregates samples into histograms.
#[derive(Debug)]
pub struct Collector {
    lateness: Histogram<u64>,
    tick: Histogram<u64>,
    publish: Histogram<u64>,
    backend: Histogram<u64>,
}

fn histogram() -> Histogram<u64> {
    // 1 ns .. 100 s at 3 significant digits; bounds are constant and valid.
    Histogram::new_with_bounds(1, 100_000_000_000, 3)
        .unwrap_or_else(|_| Histogram::new(3).unwrap_or_else(|_| unreachable!()))
}

/// A histogram of ns values from 1 ns to 100 s at 3 significant digits.
pub fn histogram_ns() -> Histogram<u64> {
    histogram()
}

/// The percentiles of a histogram of ns values, in µs.
pub fn percentiles_us(h: &Histogram<u64>) -> PercentilesUs {
    percentiles(h).into()
}

fn percentiles(h: &Histogram<u64>) -> Percentiles {
    if h.is_empty() {
        return Percentiles::default();
    }
    Percentiles {
        p50: h.value_at_quantile(0.5),
        p99: h.value_at_quantile(0.99),
        p999: h.value_at_quantile(0.999),
        max: h.max(),
        count: h.len(),
    }
}

impl Default for Collector {
    fn default() -> Self {
        Self { lateness: histogram(), tick: histogram(), publish: histogram(), backend: histogram() }
    }
}

impl Collector {
    /// Takes everything queued.
    pub fn drain(&mut self, shared: &TickShared) {
        while let Some(s) = shared.samples.pop() {
            if s.lateness_ns != u64::MAX {
                self.lateness.saturating_record(s.lateness_ns.max(1));
            }
            self.tick.saturating_record(s.tick_ns.max(1));
            self.publish.saturating_record(s.publish_ns.max(1));
            if s.backend_ns != u64::MAX {
                self.backend.saturating_record(s.backend_ns.max(1));
            }
        }
    }

    /// The backend's own work per cycle (empty when the backend cannot time it).
    pub fn backend(&self) -> Percentiles {
        percentiles(&self.backend)
    }

    /// The current statistics.
    pub fn snapshot(&self, shared: &TickShared, seq: u64, uptime: Duration, subscribers: u64) -> RtStats {
        let c = &shared.counters;
        RtStats {
            seq,
            uptime_ns: uptime.as_nanos() as u64,
            ticks: c.ticks.load(Relaxed),
            frames_published: c.frames_published.load(Relaxed),
            publish_failures: c.publish_failures.load(Relaxed),
            overruns: c.overruns.load(Relaxed),
            late_wakeups: c.late_wakeups.load(Relaxed),
            lateness_ns: percentiles(&self.lateness),
            tick_ns: percentiles(&self.tick),
            publish_ns: percentiles(&self.publish),
            subscribers,
            holding_ticks: c.holding_ticks.load(Relaxed),
            watchdog_trips: c.watchdog_trips.load(Relaxed),
            targets_received: c.targets_received.load(Relaxed),
            targets_rejected: c.targets_rejected.load(Relaxed),
            targets_clamped: c.targets_clamped.load(Relaxed),
            targets_stale: c.targets_stale.load(Relaxed),
            targets_outside_workspace: c.targets_outside_workspace.load(Relaxed),
            targets_refused_by_envelope: c.targets_refused_by_envelope.load(Relaxed),
            operator_holds: c.operator_holds.load(Relaxed),
            invalid_states: c.invalid_states.load(Relaxed),
            samples_dropped: c.samples_dropped.load(Relaxed),
            reflex: c.reflex.load(Relaxed),
            reserved: 0,
        }
    }
}

/// What the stats thread hands back at the end.
#[derive(Debug, Clone, Copy)]
pub struct StatsOutcome {
    /// Final statistics.
    pub stats: RtStats,
    /// Most subscribers seen on the frame service at once.
    pub subscribers_max: u64,
    /// Whether publishing `RtStats` over iceoryx2 worked.
    pub published: bool,
    /// The backend's own work per cycle (not in [`RtStats`], whose layout is a contract).
    pub backend_ns: Percentiles,
    /// Late wake-ups whose deadline passed while the loop was still working.
    pub late_overdue: u64,
    /// Snapshots the publish refused.
    pub unpublished: u64,
}

/// Runs the stats thread until `done` is set. With `names`, publishes [`RtStats`] every
/// `interval` and watches the frame service's subscriber count.
pub fn spawn(
    shared: Arc<TickShared>,
    done: Arc<AtomicBool>,
    names: Option<ServiceNames>,
    interval: Duration,
) -> std::thread::JoinHandle<StatsOutcome> {
    std::thread::Builder::new()
        .name("twinsync-stats".into())
        .spawn(move || run(&shared, &done, names.as_ref(), interval))
        .unwrap_or_else(|e| panic!("cannot start the stats thread: {e}"))
}

fn run(shared: &TickShared, done: &AtomicBool, names: Option<&ServiceNames>, interval: Duration) -> StatsOutcome {
    let start = Instant::now();
    let mut collector = Collector::default();
    // iceoryx2 ports live on this thread (ipc::Service is single-threaded).
    let ports = names.and_then(|n| {
        let node = ipc::create_node("twinsync-rt-stats").ok()?;
        let frames = ipc::joint_frame_service(&node, n).ok()?;
        let stats = ipc::rt_stats_service(&node, n).ok()?;
        let publisher = stats
            .publisher_builder()
            .backpressure_strategy(iceoryx2::prelude::BackpressureStrategy::DiscardData)
            .create()
            .ok()?;
        Some((node, frames, publisher))
    });
    let subscribers = || ports.as_ref().map_or(0, |(_, f, _)| f.dynamic_config().number_of_subscribers() as u64);
    let (mut seq, mut subscribers_max, mut last_publish) = (0u64, 0u64, Instant::now());
    let mut unpublished = 0u64;
    loop {
        let finishing = done.load(Relaxed);
        collector.drain(shared);
        subscribers_max = subscribers_max.max(subscribers());
        if finishing || last_publish.elapsed() >= interval {
            let snap = collector.snapshot(shared, seq, start.elapsed(), subscribers());
            if let Some((_, _, p)) = &ports {
                unpublished += u64::from(p.send_copy(snap).is_err());
            }
            seq += 1;
            last_publish = Instant::now();
            if finishing {
                return StatsOutcome {
                    stats: snap,
                    subscribers_max,
                    published: ports.is_some(),
                    backend_ns: collector.backend(),
                    late_overdue: shared.counters.late_overdue.load(Relaxed),
                    unpublished,
                };
            }
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}
