//! The bridge device: follows the frames and the agent's plans over iceoryx2, sends each planned
//! reading the moment its frame arrives, keeps the session with the twin, and hands the twin's
//! reports and the link's health to the agent over iceoryx2.
//!
//! With no plans coming (the agent not started, or dead) it sends on its default plan and says
//! so; plans resume when the agent does. The link's health goes out 20 times a second. One thread: iceoryx2's ports are single-threaded, and
//! nothing here waits on anything but a short sleep.

pub mod feedback;
pub mod link;
pub mod loss_watch;
pub mod state;
pub mod timeline;

use crate::crypto::Psk;
use crate::drops::DropCounts;
use crate::probe::PathEstimate;
use crate::wire::traffic::TrafficRates;
use crate::wire::{Close, Sample};
use link::{DeviceLink, LinkConfig, LinkCounters, Phase};
use rt_core::ipc::{self, ServiceNames};
use rt_core::link::{LinkFeedback, LinkState, LinkStats, TwinPrediction};
use state::{Device, DeviceIpcFaults, Ports, RING};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::Duration;
use timeline::TimelineConfig;

/// Validated settings of the bridge device.
#[derive(Debug, Clone)]
pub struct DeviceSettings {
    /// The link.
    pub link: LinkConfig,
    /// The segment timeline.
    pub timeline: TimelineConfig,
    /// No plan for this long: the agent is silent.
    pub agent_silence: Duration,
    /// iceoryx2 service prefix.
    pub service_prefix: String,
    /// Sleep between polls.
    pub poll: Duration,
    /// Stop when no frame came for this long after the first (None: never).
    pub idle_exit: Option<Duration>,
    /// Stop after this long (None: never).
    pub duration: Option<Duration>,
}

/// Why the bridge device could not run.
#[derive(Debug, thiserror::Error)]
pub enum DeviceError {
    /// iceoryx2.
    #[error(transparent)]
    Ipc(#[from] ipc::IpcError),
    /// The socket.
    #[error("cannot open the device's UDP socket on {addr}: {source}")]
    Socket {
        /// Address.
        addr: std::net::SocketAddr,
        /// Cause.
        source: std::io::Error,
    },
}

/// The summary at exit (`--json`).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct DeviceSummary {
    /// Frames seen.
    pub frames_seen: u64,
    /// Segments started, by who chose them.
    pub segments_by_policy: std::collections::BTreeMap<&'static str, u64>,
    /// Segments started on the default plan.
    pub default_segments: u64,
    /// Plans used.
    pub plans_used: u64,
    /// Plans refused as late.
    pub plans_late: u64,
    /// Plans refused as invalid.
    pub plans_invalid: u64,
    /// Readings due whose frame does not exist (a state the robot lost) or was no longer kept.
    pub frames_missing: u64,
    /// Reports whose segment was no longer in the sent log.
    pub reports_unmatched: u64,
    /// Samples the twin reported as arrived.
    pub samples_arrived: u64,
    /// Samples sent in the segments the twin reported on, arrived or not (the rest of those
    /// sent were in flight at the end or in a session that ended before its reports came).
    pub samples_reported: u64,
    /// The twin's predictions received whole (feedback mode `predictions`).
    pub predictions: u64,
    /// Predictions given up with a chunk missing.
    pub predictions_incomplete: u64,
    /// Segments the twin reported closed.
    pub segments_closed: u64,
    /// The link's counters.
    pub link: LinkCounters,
    /// Datagrams from the twin dropped, by reason.
    pub drops: DropCounts,
    /// D_max in use, µs.
    pub d_max_us: u64,
    /// N_min at exit.
    pub n_min: u32,
    /// The samples' loss over the last window reported, and the changes of N_min it made.
    pub loss_watch: loss_watch::LossWatchSummary,
    /// The path estimate at exit.
    pub path: Option<PathEstimate>,
    /// The estimate when the first session came up.
    pub initial_path: Option<PathEstimate>,
    /// Clock drift, ppm.
    pub drift_ppm: f64,
    /// Seconds run.
    pub seconds: f64,
    /// Feedback received, bytes per second of session.
    pub feedback_bytes_per_s: f64,
    /// What the link cost, both ways, by kind, over the whole run.
    pub wire: TrafficRates,
    /// How long each reading sent was held on this host before it was handed to the link, from
    /// its frame's stamp, µs: the hop rt-core → (agent →) device. A sender that decides per
    /// reading adds the agent's decision to it; a sample older than D_max when the twin gets it
    /// is dropped as stale, so this is what D_max's margin must cover.
    pub sample_hold_us: crate::twin::LatencyUs,
    /// Failed hand-offs to and from the agent.
    pub ipc: DeviceIpcFaults,
}

/// The live ports: the device's link to the twin and its publishers to the agent.
struct LivePorts<'a, F: FnMut(&str)> {
    link: &'a mut DeviceLink,
    feedback: &'a ipc::IpcPublisher<LinkFeedback>,
    predictions: &'a ipc::IpcPublisher<TwinPrediction>,
    log: F,
}

impl<F: FnMut(&str)> Ports for LivePorts<'_, F> {
    fn epoch(&self) -> u64 {
        self.link.epoch()
    }
    fn set_slot_ref(&mut self, slot: u64, stamp_ns: u64) {
        self.link.set_slot_ref(slot, stamp_ns);
    }
    fn send_sample(&mut self, sample: Sample) -> bool {
        self.link.send_sample(sample)
    }
    fn publish_feedback(&mut self, fb: &LinkFeedback) -> bool {
        ipc::send_copy(self.feedback, *fb).is_ok()
    }
    fn publish_prediction(&mut self, p: &TwinPrediction) -> bool {
        ipc::send_copy(self.predictions, *p).is_ok()
    }
    fn log(&mut self, line: &str) {
        (self.log)(line)
    }
}

/// Runs the bridge device until `stop`, the duration, or frames stop for `idle_exit`. `log`
/// gets one line per thing an operator should know.
pub fn run(
    s: &DeviceSettings,
    psk: Psk,
    stop: &AtomicBool,
    log: &mut dyn FnMut(&str),
) -> Result<DeviceSummary, DeviceError> {
    let names = ServiceNames::new(&s.service_prefix);
    let node = ipc::create_node("twinsync-bridge-device")?;
    let frames = ipc::frame_subscriber(&node, &names, ipc::FRAME_BUFFER_MAX)?;
    let plan_service = ipc::sampling_plan_service(&node, &names)?;
    let plans = ipc::subscriber(&plan_service, &names.sampling_plans(), 256)?;
    let feedback_service = ipc::link_feedback_service(&node, &names)?;
    let feedback = ipc::publisher(&feedback_service, &names.link_feedback())?;
    let prediction_service = ipc::twin_prediction_service(&node, &names)?;
    let predictions = ipc::publisher(&prediction_service, &names.twin_predictions())?;
    let stats_service = ipc::link_stats_service(&node, &names)?;
    let stats = ipc::publisher(&stats_service, &names.link_stats())?;
    let mut link =
        DeviceLink::new(s.link.clone(), psk).map_err(|source| DeviceError::Socket { addr: s.link.bind, source })?;
    if let Ok(a) = link.local_addr() {
        log(&format!("sending from {a} to the twin at {}", s.link.twin));
    }

    let mut device = Device::new(s);
    let start = link::now_ns();
    let mut frames_stopped = false;
    let mut stats_seq = 0u64;
    let mut next_stats = start;
    let mut events = Vec::new();
    loop {
        let now = link::now_ns();
        if stop.load(Relaxed) || s.duration.is_some_and(|d| now - start > d.as_nanos() as u64) {
            break;
        }
        if let Some(idle) = s.idle_exit {
            if device.last_frame_ns() > 0 && now - device.last_frame_ns() > idle.as_nanos() as u64 {
                log("the arm's frames stopped (rt-core ended or died): closing the session and exiting");
                frames_stopped = true;
                break;
            }
        }
        let mut io = LivePorts { link: &mut link, feedback: &feedback, predictions: &predictions, log: &mut *log };
        // the agent's plans first: a plan that arrived with this frame is used for it
        if ipc::drain(&plans, 1024, |p| device.on_plan(p, now)).failed {
            device.ipc_faults().receive_errors += 1;
        }
        device.plans_done(&mut io);
        if ipc::drain(&frames, RING, |f| device.on_frame(*f, now, &mut io)).failed {
            device.ipc_faults().receive_errors += 1;
        }
        device.act(&mut io);
        io.link.poll(now, &mut events);
        for e in events.drain(..) {
            device.on_link_event(e, now, &mut io);
        }
        if now >= next_stats {
            next_stats = now + 50_000_000;
            let sum = device.summary();
            if let Some(c) = link.watch_loss(sum.samples_reported, sum.samples_arrived) {
                log(&format!(
                    "N_min {} -> {}: {} of the last {} samples reported were lost ({:.1} %)",
                    c.from,
                    c.to,
                    c.lost,
                    c.reported,
                    100.0 * c.loss()
                ));
            }
            stats_seq += 1;
            let st = link_stats(&link, stats_seq, now, &device);
            if ipc::send_copy(&stats, st).is_err() {
                device.ipc_faults().stats_unpublished += 1;
            }
        }
        std::thread::sleep(s.poll);
    }
    Ok(wind_down(link, device, start, frames_stopped))
}

/// Says goodbye, then takes in what is still on the way (answers to the last probes), so every
/// datagram the twin sent is counted; the summary of the device and its link.
fn wind_down(mut link: DeviceLink, device: Device, start: u64, frames_stopped: bool) -> DeviceSummary {
    link.close(if frames_stopped { Close::FRAMES_STOPPED } else { Close::SHUTTING_DOWN });
    let mut events = Vec::new();
    let drain_until = link::now_ns() + 250_000_000;
    while link::now_ns() < drain_until {
        link.drain(&mut events);
        events.clear();
        std::thread::sleep(Duration::from_millis(2));
    }
    let end = link::now_ns();
    let mut sum = device.finish(start, end, link.counters().feedback_bytes);
    sum.link = link.counters();
    sum.wire = TrafficRates::new(sum.link.sent, sum.link.received, sum.seconds);
    sum.drops = link.drops();
    sum.d_max_us = link.d_max_us();
    sum.n_min = link.n_min();
    sum.loss_watch = link.loss_watch();
    sum.path = link.estimate();
    sum.drift_ppm = link.drift_ppm();
    sum
}

fn session_line(epoch: u64, d_max_us: u64, n_min: u32, e: Option<&PathEstimate>) -> String {
    let path = e.map_or(String::new(), |e| {
        format!(
            ": {} of {} probes answered, round trip min {:.2} ms, one-way p50 {:.2} ms, clock offset {:.3} ms, loss {:.1} %",
            e.probes_answered,
            e.probes_sent,
            e.rtt_min_us / 1e3,
            e.one_way_p50_us / 1e3,
            e.clock_offset_ns as f64 / 1e6,
            100.0 * e.loss
        )
    });
    format!("session {epoch:016x} with the twin is up; D_max {} ms, N_min {n_min}{path}", d_max_us as f64 / 1e3)
}

fn link_stats(link: &DeviceLink, seq: u64, now: u64, device: &Device) -> LinkStats {
    let sum = device.summary();
    let state = match link.phase() {
        Phase::Connecting => LinkState::Connecting,
        Phase::Probing => LinkState::Probing,
        Phase::Up if link.twin_is_silent(now) => LinkState::TwinSilent,
        Phase::Up => LinkState::Up,
    };
    let e = link.estimate();
    let c = link.counters();
    LinkStats {
        seq,
        stamp_ns: now,
        state: state as u32,
        on_default_plan: u32::from(device.on_default()),
        epoch: link.epoch(),
        d_max_us: link.d_max_us(),
        n_min: link.n_min(),
        rtt_min_us: e.map_or(0, |e| e.rtt_min_us as u64),
        one_way_us: e.map_or(0, |e| e.one_way_p50_us.max(0.0) as u64),
        clock_offset_ns: e.map_or(0, |e| e.clock_offset_ns),
        drift_ppm: link.drift_ppm(),
        loss: e.map_or(0.0, |e| e.loss),
        samples_sent: c.samples_sent,
        samples_arrived: sum.samples_arrived,
        samples_reported: sum.samples_reported,
        segments_closed: sum.segments_closed,
        datagrams_sent: c.datagrams_sent,
        bytes_sent: c.bytes_sent,
        bytes_received: c.bytes_received,
        drops: link.drops().0,
        twin_silent_us: link.twin_silent_ns(now) / 1000,
        agent_silent_us: now.saturating_sub(device.last_plan_ns()) / 1000,
        sessions: c.sessions,
        feedback_interval_ms: link.feedback_interval_ms(),
        sent_datagrams_by_kind: c.sent.datagrams,
        sent_bytes_by_kind: c.sent.bytes,
        received_datagrams_by_kind: c.received.datagrams,
        received_bytes_by_kind: c.received.bytes,
    }
}
