//! The bridge device: follows the frames and the agent's plans over iceoryx2, sends each planned
//! reading the moment its frame arrives, keeps the session with the twin, and hands the twin's
//! reports and the link's health to the agent over iceoryx2.
//!
//! With no plans coming (the agent not started, or dead) it sends on its default plan and says
//! so; plans resume when the agent does. The link's health goes out 20 times a second. One thread: iceoryx2's ports are single-threaded, and
//! nothing here waits on anything but a short sleep.

pub mod feedback;
pub mod link;
pub mod timeline;

use crate::crypto::Psk;
use crate::drops::DropCounts;
use crate::probe::PathEstimate;
use crate::wire::{Close, Sample};
use feedback::{ChunkOutcome, Predictions, SentLog};
use link::{DeviceLink, LinkConfig, LinkCounters, LinkEvent, Phase};
use rt_core::frames::JointFrame;
use rt_core::ipc::{self, ServiceNames};
use rt_core::link::{FeedbackKind, LinkFeedback, LinkState, LinkStats, PolicyId};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::Duration;
use timeline::{Action, Timeline, TimelineConfig};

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
#[derive(Debug, Clone, serde::Serialize)]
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
    /// N_min.
    pub n_min: u32,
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
}

const RING: usize = 8192;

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
    let mut assembly = Predictions::default();
    let stats_service = ipc::link_stats_service(&node, &names)?;
    let stats = ipc::publisher(&stats_service, &names.link_stats())?;
    let mut link =
        DeviceLink::new(s.link.clone(), psk).map_err(|source| DeviceError::Socket { addr: s.link.bind, source })?;
    if let Ok(a) = link.local_addr() {
        log(&format!("sending from {a} to the twin at {}", s.link.twin));
    }

    let mut ring = vec![JointFrame::ZERO; RING];
    let mut ring_valid = vec![false; RING];
    let mut sent = SentLog::new(RING);
    let mut timeline = Timeline::new(s.timeline, 0);
    let mut sum = DeviceSummary {
        frames_seen: 0,
        segments_by_policy: Default::default(),
        default_segments: 0,
        plans_used: 0,
        plans_late: 0,
        plans_invalid: 0,
        frames_missing: 0,
        reports_unmatched: 0,
        samples_arrived: 0,
        samples_reported: 0,
        predictions: 0,
        predictions_incomplete: 0,
        segments_closed: 0,
        link: LinkCounters::default(),
        drops: DropCounts::default(),
        d_max_us: 0,
        n_min: 0,
        path: None,
        initial_path: None,
        drift_ppm: 0.0,
        seconds: 0.0,
        feedback_bytes_per_s: 0.0,
    };
    let start = link::now_ns();
    let mut last_plan_ns = 0u64;
    let mut last_frame_ns = 0u64;
    let mut frames_stopped = false;
    let mut on_default = false;
    let mut feedback_seq = 0u64;
    let mut stats_seq = 0u64;
    let mut next_stats = start;
    let mut last_as_of_sent = (0u64, 0u64);
    let mut session_up_ns = 0u64;
    let mut actions = Vec::new();
    let mut events = Vec::new();
    let publish = |fb: &mut LinkFeedback, seq: &mut u64| {
        *seq += 1;
        fb.seq = *seq;
        fb.stamp_ns = link::now_ns();
        let _ = ipc::send_copy(&feedback, *fb);
    };

    loop {
        let now = link::now_ns();
        if stop.load(Relaxed) || s.duration.is_some_and(|d| now - start > d.as_nanos() as u64) {
            break;
        }
        if let Some(idle) = s.idle_exit {
            if last_frame_ns > 0 && now - last_frame_ns > idle.as_nanos() as u64 {
                log("the arm's frames stopped (rt-core ended or died): closing the session and exiting");
                frames_stopped = true;
                break;
            }
        }
        // the agent's plans first: a plan that arrived with this frame is used for it
        let mut got_plan = false;
        for _ in 0..1024 {
            let Ok(Some(p)) = plans.receive() else { break };
            got_plan = true;
            last_plan_ns = now;
            match timeline.on_plan(&p, &mut actions) {
                Ok(()) => sum.plans_used += 1,
                Err(timeline::PlanRefused::Late) => sum.plans_late += 1,
                Err(timeline::PlanRefused::Invalid) => sum.plans_invalid += 1,
            }
        }
        if got_plan && on_default {
            on_default = false;
            log("plans from the agent again");
        }
        for _ in 0..RING {
            let Ok(Some(f)) = frames.receive() else { break };
            let f = *f.payload();
            let slot = f.slot();
            let i = slot as usize % RING;
            ring[i] = f;
            ring_valid[i] = true;
            sum.frames_seen += 1;
            link.set_slot_ref(slot, f.stamp_ns);
            if last_frame_ns == 0 {
                last_plan_ns = last_plan_ns.max(now); // the agent gets its silence limit from the first frame
            }
            last_frame_ns = now;
            let agent_alive = now.saturating_sub(last_plan_ns) < s.agent_silence.as_nanos() as u64;
            if !agent_alive && !on_default {
                on_default = true;
                log(&format!(
                    "no plan from the agent for {} ms: sending on the default plan (W = {}, n = {})",
                    now.saturating_sub(last_plan_ns) / 1_000_000,
                    s.timeline.default_plan.segment_len_slots,
                    s.timeline.default_plan.samples_per_segment
                ));
            }
            timeline.on_frame(slot, agent_alive, &mut actions);
            handle_actions(&mut actions, &mut link, &ring, &ring_valid, &mut sent, &mut sum, &mut |fb| {
                publish(fb, &mut feedback_seq)
            });
        }
        handle_actions(&mut actions, &mut link, &ring, &ring_valid, &mut sent, &mut sum, &mut |fb| {
            publish(fb, &mut feedback_seq)
        });

        link.poll(now, &mut events);
        for e in events.drain(..) {
            match e {
                LinkEvent::SessionUp { epoch, d_max_us, n_min, estimate, host_stall_us, attempts } => {
                    session_up_ns = session_up_ns.max(link::now_ns());
                    if sum.initial_path.is_none() {
                        sum.initial_path = estimate;
                    }
                    log(&session_line(epoch, d_max_us, n_min, estimate.as_ref()));
                    if host_stall_us > 0 {
                        log(&format!(
                            "this host stalled the device in each of {attempts} measurements of the path ({} ms in \
                             the last): D_max may hold the host's delay besides the path's",
                            host_stall_us / 1000
                        ));
                    }
                    let mut fb = LinkFeedback::new(FeedbackKind::TwinSession);
                    fb.epoch = epoch;
                    publish(&mut fb, &mut feedback_seq);
                }
                LinkEvent::Reports { reports, as_of_slot } => {
                    for r in reports {
                        let Some(seg) = sent.get(r.segment_id) else {
                            sum.reports_unmatched += 1;
                            continue;
                        };
                        let mut fb = feedback::segment_closed(&seg, &r, as_of_slot, link.epoch());
                        let arrived = fb.arrived_count();
                        sum.samples_arrived += u64::from(arrived);
                        // a report says arrived what was sent; a count that says less (the
                        // segment's log entry reused) is held to what arrived
                        sum.samples_reported += u64::from(sent.sent_count(r.segment_id).unwrap_or(0).max(arrived));
                        sum.segments_closed += 1;
                        publish(&mut fb, &mut feedback_seq);
                    }
                }
                LinkEvent::AsOf(a) => {
                    // at most one every 10 ms
                    if a > last_as_of_sent.0 && now.saturating_sub(last_as_of_sent.1) > 10_000_000 {
                        last_as_of_sent = (a, now);
                        let mut fb = LinkFeedback::new(FeedbackKind::AsOf);
                        fb.epoch = link.epoch();
                        fb.as_of_slot = a;
                        publish(&mut fb, &mut feedback_seq);
                    }
                }
                LinkEvent::Prediction(chunk) => {
                    match assembly.on_chunk(&chunk, sent.get(chunk.segment_id), link.epoch()) {
                        ChunkOutcome::Unmatched => sum.reports_unmatched += 1,
                        ChunkOutcome::Partial => {}
                        ChunkOutcome::Whole(p) => {
                            let _ = ipc::send_copy(&predictions, *p);
                        }
                    }
                }
                LinkEvent::TwinSilent { silent_us } => {
                    log(&format!("the twin has been silent for {} ms", silent_us / 1000));
                    let mut fb = LinkFeedback::new(FeedbackKind::TwinSilent);
                    fb.epoch = link.epoch();
                    publish(&mut fb, &mut feedback_seq);
                }
                LinkEvent::Reconnecting => log("the twin is gone or ended the session: opening a new session"),
                LinkEvent::ProbeDisturbed { stalled_us, attempt } => log(&format!(
                    "this host stalled the device for {} ms while it measured the path (a delay the path did not \
                     add): measuring again ({attempt} of {})",
                    stalled_us / 1000,
                    link::PROBE_ATTEMPTS
                )),
            }
        }

        if now >= next_stats {
            next_stats = now + 50_000_000;
            stats_seq += 1;
            let st = link_stats(&link, stats_seq, now, on_default, last_plan_ns, &sum);
            let _ = ipc::send_copy(&stats, st);
        }
        std::thread::sleep(s.poll);
    }
    // goodbye, then take in what is still on the way (answers to the last probes), so every
    // datagram the twin sent is counted
    link.close(if frames_stopped { Close::FRAMES_STOPPED } else { Close::SHUTTING_DOWN });
    let drain_until = link::now_ns() + 250_000_000;
    while link::now_ns() < drain_until {
        link.drain(&mut events);
        events.clear();
        std::thread::sleep(Duration::from_millis(2));
    }
    let end = link::now_ns();
    sum.link = link.counters();
    (sum.predictions, sum.predictions_incomplete) = (assembly.whole, assembly.incomplete);
    sum.drops = link.drops();
    sum.d_max_us = link.d_max_us();
    sum.n_min = link.n_min();
    sum.path = link.estimate();
    sum.drift_ppm = link.drift_ppm();
    sum.seconds = (end - start) as f64 / 1e9;
    if session_up_ns > 0 {
        sum.feedback_bytes_per_s = sum.link.feedback_bytes as f64 / ((end - session_up_ns) as f64 / 1e9).max(1e-3);
    }
    Ok(sum)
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

fn link_stats(
    link: &DeviceLink,
    seq: u64,
    now: u64,
    on_default: bool,
    last_plan_ns: u64,
    sum: &DeviceSummary,
) -> LinkStats {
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
        on_default_plan: u32::from(on_default),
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
        agent_silent_us: now.saturating_sub(last_plan_ns) / 1000,
        sessions: c.sessions,
        ..LinkStats::default()
    }
}

fn handle_actions(
    actions: &mut Vec<Action>,
    link: &mut DeviceLink,
    ring: &[JointFrame],
    ring_valid: &[bool],
    sent: &mut SentLog,
    sum: &mut DeviceSummary,
    publish: &mut dyn FnMut(&mut LinkFeedback),
) {
    for a in actions.drain(..) {
        match a {
            Action::Start(seg) => {
                sent.insert(seg);
                *sum.segments_by_policy.entry(seg.policy.name()).or_default() += 1;
                if seg.policy == PolicyId::Default {
                    sum.default_segments += 1;
                }
                let mut fb = LinkFeedback::new(FeedbackKind::SegmentStarted);
                fb.epoch = link.epoch();
                fb.policy = seg.policy as u32;
                fb.segment_id = u64::from(seg.id);
                fb.first_slot = seg.first_slot;
                fb.segment_len_slots = seg.plan.segment_len_slots;
                fb.samples_per_segment = seg.plan.samples_per_segment;
                publish(&mut fb);
            }
            Action::Send(due) => {
                let i = due.slot as usize % RING;
                if !ring_valid[i] || ring[i].slot() != due.slot {
                    // the robot lost that state (a late cycle): its reading does not exist
                    sum.frames_missing += 1;
                    continue;
                }
                let f = &ring[i];
                let sent_now = link.send_sample(Sample {
                    slot: due.slot,
                    stamp_ns: f.stamp_ns,
                    segment_id: due.segment.id,
                    w: due.segment.plan.segment_len_slots as u16,
                    n: due.segment.plan.samples_per_segment as u16,
                    index: due.index as u16,
                    d_max_us: 0,
                    q: f.q_rad.map(|v| v as f32),
                });
                if sent_now {
                    sent.count_sent(due.segment.id);
                }
            }
        }
    }
}
