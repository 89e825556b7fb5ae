//! One device's session at the twin: its keys and replay window, its clock (the device's slot
//! now), the segment assembler and the display — the same [`Display`] the offline environment and
//! the device run — and the receive reports it sends back.

use crate::crypto::{Direction, SessionKeys};
use crate::drops::{DropCounts, DropReason};
use crate::replay::ReplayWindow;
use crate::wire::{
    Body, Feedback, FeedbackMode, Header, MsgType, Probe, ProbeReply, Report, Sample, HEADER_LEN, MAX_DATAGRAM, TAG_LEN,
};
use codesign::assembler::{ClosedSegment, SampleMeta, SampleVerdict, SegmentAssembler};
use codesign::display::Display;
use codesign::predict::Predictor;
use codesign::sampling::SegmentPlan;
use codesign::twin::TwinConfig;
use std::collections::{HashMap, VecDeque};
use std::net::SocketAddr;

/// Reports kept for repeats and requests (a power of two: the deque's capacity stops there,
/// 4,096 × 144 bytes = 576 KiB a session, reached after 4,096 segments and flat from then on).
const REPORTS_KEPT: usize = 4096;

/// Keeps `r` as the newest of at most `REPORTS_KEPT`: the oldest goes first, so the deque never
/// holds one more and never doubles past the bound.
fn keep_report(reports: &mut VecDeque<Report>, r: Report) {
    while reports.len() >= REPORTS_KEPT {
        reports.pop_front();
    }
    reports.push_back(r);
}

/// The longest feedback interval a device may ask for, ms.
pub const MAX_FEEDBACK_INTERVAL_MS: u16 = 1000;

/// Counters of one session.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct SessionCounters {
    /// Samples accepted.
    pub samples_accepted: u64,
    /// Samples already in (duplicates) or for a segment already closed.
    pub samples_duplicate: u64,
    /// Samples that contradicted their segment.
    pub samples_inconsistent: u64,
    /// Segments closed (reports made).
    pub segments_closed: u64,
    /// Segments closed with fewer samples than rebuilding needs.
    pub outages: u64,
    /// Feedback datagrams sent.
    pub feedback_datagrams: u64,
    /// Feedback bytes sent.
    pub feedback_bytes: u64,
    /// Reports sent again on request.
    pub reports_resent: u64,
    /// Probes answered.
    pub probes: u64,
    /// Poses sent to viewers.
    pub poses: u64,
    /// Datagrams the AEAD could not seal (none is ever sent without its tag).
    pub seal_failures: u64,
    /// Feedback datagrams sent only to say the twin lives (nothing else went to the device for
    /// the feedback interval).
    pub keepalives: u64,
    /// Datagrams sent to the device, by kind.
    pub sent: crate::wire::traffic::Traffic,
    /// Datagrams from the device accepted, by kind.
    pub received: crate::wire::traffic::Traffic,
}

#[derive(Debug, Clone, Copy, Default)]
struct Delays {
    sum_us: u64,
    max_us: u64,
    count: u64,
}

/// A datagram to send.
#[derive(Debug, Clone)]
pub struct Outgoing {
    /// To.
    pub to: SocketAddr,
    /// Bytes.
    pub bytes: Vec<u8>,
}

/// One session.
pub struct TwinSession<P: Predictor> {
    /// Session id (chosen by the device).
    pub id: u64,
    /// The device's address.
    pub peer: SocketAddr,
    /// The device's nonce (a Hello seen again is answered with the same ack until the session is
    /// in use).
    pub device_nonce: [u8; 32],
    /// The sealed HelloAck, for a repeated Hello.
    pub ack: Vec<u8>,
    keys: SessionKeys,
    rx: ReplayWindow,
    tx_seq: u64,
    feedback: FeedbackMode,
    redundancy: usize,
    /// The longest a report is held, and the longest the device hears nothing, ns (0: a report
    /// per close, at once, and nothing between).
    feedback_interval_ns: u64,
    /// When a datagram last went to the device.
    last_sent_ns: u64,
    /// Reports made and not yet sent, and whether one of them lost a sample (sent at once: the
    /// device's event sender resynchronises on it).
    pending: (usize, bool),
    offset_ns: i64,
    slot_ref: Option<(u64, u64)>,
    d_max_us: u64,
    assembler: Option<SegmentAssembler>,
    display: Display<P>,
    frontier: Option<u64>,
    reports: VecDeque<Report>,
    delays: HashMap<u64, Delays>,
    ghost: Option<(u64, [f64; 7])>,
    /// Twin clock of the last accepted datagram.
    pub last_rx_ns: u64,
    /// Whether any session datagram was accepted.
    pub used: bool,
    /// When the device closed it (it lingers a moment, so late copies still count as replays),
    /// and why, as the device said ([`crate::wire::Close`]'s reasons).
    pub closed: Option<(u64, u8)>,
    /// Counters.
    pub counters: SessionCounters,
    /// Drops attributed to this session.
    pub drops: DropCounts,
    next_pose_ns: u64,
    /// The device-clock robot time of the sample accepted last (for the endpoint's latency).
    pub last_accepted_stamp_ns: Option<u64>,
    /// Sample age on acceptance (robot time of the reading to accepted here, the clock offset
    /// taken out), ns.
    pub sample_age: hdrhistogram::Histogram<u64>,
    /// The same without the offset: meaningful only with device and twin on one host and clock
    /// (benchmarks on loopback), ns.
    pub sample_age_one_clock: hdrhistogram::Histogram<u64>,
    /// Samples accepted since the endpoint last drained them (`None`: not kept).
    pub arrivals: Option<Vec<rt_core::link::SampleArrival>>,
}

impl<P: Predictor> core::fmt::Debug for TwinSession<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TwinSession").field("id", &self.id).field("peer", &self.peer).finish()
    }
}

/// What a session's tick produced for the endpoint's own accounting.
#[derive(Debug, Clone, Copy, Default)]
pub struct TickOutcome {
    /// Feedback datagrams of reports (or predictions) sent this tick.
    pub feedback_sent: u32,
    /// Whether a feedback datagram went only to say the twin lives.
    pub keepalive: bool,
}

impl<P: Predictor> TwinSession<P> {
    /// A session after a verified Hello.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        id: u64,
        peer: SocketAddr,
        device_nonce: [u8; 32],
        ack: Vec<u8>,
        keys: SessionKeys,
        feedback: FeedbackMode,
        redundancy: u8,
        feedback_interval_ms: u16,
        twin: TwinConfig,
        predictor: P,
        now_ns: u64,
    ) -> Self {
        Self {
            id,
            peer,
            device_nonce,
            ack,
            keys,
            rx: ReplayWindow::default(),
            tx_seq: 0,
            feedback,
            redundancy: usize::from(redundancy.clamp(1, 16)),
            feedback_interval_ns: u64::from(feedback_interval_ms.min(MAX_FEEDBACK_INTERVAL_MS)) * 1_000_000,
            last_sent_ns: now_ns,
            pending: (0, false),
            offset_ns: 0,
            slot_ref: None,
            d_max_us: 0,
            assembler: None,
            display: Display::new(twin, predictor),
            frontier: None,
            reports: VecDeque::new(),
            delays: HashMap::new(),
            ghost: None,
            last_rx_ns: now_ns,
            used: false,
            closed: None,
            counters: SessionCounters::default(),
            drops: DropCounts::default(),
            next_pose_ns: 0,
            last_accepted_stamp_ns: None,
            sample_age: crate::twin::histogram(),
            sample_age_one_clock: crate::twin::histogram(),
            arrivals: None,
        }
    }

    /// The feedback mode asked for.
    pub fn feedback_mode(&self) -> FeedbackMode {
        self.feedback
    }

    /// `body` sealed for the device; `None` (counted) if it cannot be.
    fn seal(&mut self, body: &Body) -> Option<Outgoing> {
        self.tx_seq += 1;
        let h = Header { kind: body.kind(), session_id: self.id, seq: self.tx_seq };
        match self.keys.seal(Direction::TwinToDevice, &h, &body.encode()) {
            Ok(bytes) => {
                self.counters.sent.add(h.kind, bytes.len());
                Some(Outgoing { to: self.peer, bytes })
            }
            Err(_) => {
                self.counters.seal_failures += 1;
                None
            }
        }
    }

    /// Twin clock minus device clock, ns (the device's estimate).
    pub fn offset_ns(&self) -> i64 {
        self.offset_ns
    }

    /// The device's slot at twin time `now_ns`, once known.
    pub fn slot_now(&self, now_ns: u64) -> Option<u64> {
        let (slot, stamp) = self.slot_ref?;
        let ahead = device_ns_since(now_ns, self.offset_ns, stamp).max(0) as u64 / 1_000_000;
        Some(slot.saturating_add(ahead))
    }

    /// Every close effective before this slot has been reported (the slot after the last shown).
    fn as_of(&self) -> u64 {
        self.frontier.map_or(0, |f| f.saturating_add(1))
    }

    /// A datagram of this session (header already parsed, address matched).
    pub fn on_datagram(
        &mut self,
        h: &Header,
        d: &[u8],
        now_ns: u64,
        out: &mut Vec<Outgoing>,
    ) -> Result<(), DropReason> {
        if !h.kind.device_to_twin() || h.kind == MsgType::Hello {
            return Err(DropReason::Malformed);
        }
        let plain = self.keys.open(Direction::DeviceToTwin, h, d)?;
        if !self.rx.accept(h.seq) {
            return Err(DropReason::Replayed);
        }
        let body = Body::decode(h.kind, &plain).map_err(|_| DropReason::Malformed)?;
        self.last_rx_ns = now_ns;
        self.used = true;
        self.counters.received.add(h.kind, d.len());
        match body {
            Body::Sample(s) => self.on_sample(&s, now_ns)?,
            Body::Probe(p) => self.on_probe(&p, now_ns, out),
            Body::ReportRequest(r) => {
                let first = self.reports.front().map(|r| r.segment_id);
                if let Some(first) = first {
                    let from = r.from_segment_id.wrapping_sub(first) as usize;
                    let wanted: Vec<Report> =
                        self.reports.iter().skip(from).take(usize::from(r.count).max(1)).copied().collect();
                    // old reports again: they say nothing of the closes held for the feedback
                    // interval, so the as-of only goes with them when none is held (and only on
                    // the last datagram)
                    let chunks = pack(&wanted);
                    let last = chunks.len().saturating_sub(1);
                    for (i, chunk) in chunks.into_iter().enumerate() {
                        self.counters.reports_resent += chunk.len() as u64;
                        let as_of = if i == last && self.pending.0 == 0 { self.as_of() } else { 0 };
                        out.extend(self.seal(&Body::Feedback(Feedback { as_of_slot: as_of, reports: chunk })));
                        self.last_sent_ns = now_ns;
                    }
                }
            }
            Body::Close(c) => self.closed = Some((now_ns, c.reason)), // the endpoint evicts it soon
            _ => return Err(DropReason::Malformed),
        }
        Ok(())
    }

    fn on_probe(&mut self, p: &Probe, t2: u64, out: &mut Vec<Outgoing>) {
        self.offset_ns = p.offset_ns;
        if p.stamp_ref_ns > 0 && self.slot_ref.is_none_or(|(s, _)| p.slot_ref > s) {
            self.slot_ref = Some((p.slot_ref, p.stamp_ref_ns));
        }
        if p.d_max_us > 0 {
            self.d_max_us = u64::from(p.d_max_us);
        }
        self.counters.probes += 1;
        let as_of = self.as_of();
        let reply = ProbeReply {
            probe_id: p.probe_id,
            t1_ns: p.t1_ns,
            t2_ns: t2,
            t3_ns: crate::device::link::now_ns(),
            as_of_slot: as_of,
            accepted: self.counters.samples_accepted,
            stale: self.drops.get(DropReason::Stale) as u32,
            duplicates: self.counters.samples_duplicate as u32,
            next_report_id: self.reports.back().map_or(0, |r| u64::from(r.segment_id) + 1),
        };
        out.extend(self.seal(&Body::ProbeReply(reply)));
        self.last_sent_ns = t2;
    }

    fn on_sample(&mut self, s: &Sample, now_ns: u64) -> Result<(), DropReason> {
        self.d_max_us = u64::from(s.d_max_us);
        let age_ns = device_ns_since(now_ns, self.offset_ns, s.stamp_ns);
        if age_ns > self.d_max_us as i64 * 1000 {
            return Err(DropReason::Stale);
        }
        if self.slot_ref.is_none_or(|(slot, _)| s.slot > slot) {
            self.slot_ref = Some((s.slot, s.stamp_ns));
        }
        let now_slot = self.slot_now(now_ns).unwrap_or(s.slot);
        let d_max_slots = (self.d_max_us / 1000).min(u64::from(u32::MAX)) as u32;
        let asm = self.assembler.get_or_insert_with(|| SegmentAssembler::new(d_max_slots, u64::from(s.segment_id)));
        asm.set_d_max_slots(d_max_slots);
        let plan = SegmentPlan { segment_len_slots: u32::from(s.w), samples_per_segment: u32::from(s.n) };
        let offset = u64::from(s.w / s.n) * u64::from(s.index);
        let meta = SampleMeta {
            segment_id: u64::from(s.segment_id),
            first_slot: s.slot.checked_sub(offset).ok_or(DropReason::Malformed)?,
            plan,
            index: u32::from(s.index),
        };
        let q = s.q.map(f64::from);
        match asm.on_sample(meta, q, now_slot) {
            SampleVerdict::Accepted => {
                self.counters.samples_accepted += 1;
                self.last_accepted_stamp_ns = Some(s.stamp_ns);
                let now = crate::device::link::now_ns();
                let _ = self.sample_age.record(device_ns_since(now, self.offset_ns, s.stamp_ns).max(1) as u64);
                let _ = self.sample_age_one_clock.record(device_ns_since(now, 0, s.stamp_ns).max(1) as u64);
                if let Some(a) = self.arrivals.as_mut().filter(|a| a.len() < 65_536) {
                    a.push(rt_core::link::SampleArrival {
                        session_id: self.id,
                        slot: s.slot,
                        stamp_ns: s.stamp_ns,
                        accepted_ns: now,
                        offset_ns: self.offset_ns,
                        segment_id: u64::from(s.segment_id),
                        index: u32::from(s.index),
                        samples_per_segment: u32::from(s.n),
                        segment_len_slots: u32::from(s.w),
                        reserved: 0,
                    });
                }
                let d = self.delays.entry(meta.segment_id).or_default();
                let us = (age_ns.max(0) / 1000) as u64;
                d.sum_us += us;
                d.max_us = d.max_us.max(us);
                d.count += 1;
                if self.ghost.is_none_or(|(slot, _)| s.slot > slot) {
                    self.ghost = Some((s.slot, q));
                }
                Ok(())
            }
            SampleVerdict::Duplicate | SampleVerdict::AlreadyClosed => {
                self.counters.samples_duplicate += 1;
                Ok(())
            }
            SampleVerdict::Inconsistent => {
                self.counters.samples_inconsistent += 1;
                Err(DropReason::Malformed)
            }
        }
    }

    fn report(&mut self, c: &ClosedSegment) -> Report {
        let mut arrived = [0u64; 16];
        for (i, a) in c.arrived.iter().enumerate().take(1024) {
            if *a {
                arrived[i / 64] |= 1 << (i % 64);
            }
        }
        let d = self.delays.remove(&c.segment.index).unwrap_or_default();
        let to10 = |us: u64| (us / 10).min(u64::from(u16::MAX)) as u16;
        Report {
            segment_id: c.segment.index as u32,
            effective_delta: if c.known { (c.effective_slot.saturating_sub(c.segment.start_slot)) as u32 } else { 0 },
            n: if c.known { c.segment.plan.samples_per_segment as u16 } else { 0 },
            arrived,
            mean_delay_10us: to10(d.sum_us / d.count.max(1)),
            max_delay_10us: to10(d.max_us),
        }
    }

    /// Closes what is due, sends its feedback, shows the slot now. Returns the pose to stream
    /// when `pose_period_ns` has passed since the last.
    pub fn tick(
        &mut self,
        now_ns: u64,
        pose_period_ns: u64,
        out: &mut Vec<Outgoing>,
    ) -> (TickOutcome, Option<crate::viewer::Pose>) {
        let mut outcome = TickOutcome::default();
        let Some(now_slot) = self.slot_now(now_ns) else {
            // no slot clock yet (no frame at the device): still told the twin lives
            let as_of = self.as_of();
            self.keep_alive(now_ns, as_of, &mut outcome, out);
            return (outcome, None);
        };
        // a slot is shown once it is over, so a sample that arrives in slot s shows from s on, as
        // in the offline environment; a close never changes a slot already shown
        let show_slot = now_slot.saturating_sub(1);
        let floor = self.frontier.map_or(0, |f| f.saturating_add(1));
        let as_of = self.frontier.map_or(show_slot, |f| f.max(show_slot)).saturating_add(1);
        let mut closes = Vec::new();
        if let Some(asm) = self.assembler.as_mut() {
            while let Some(c) = asm.due(now_slot, floor) {
                closes.push(c);
            }
        }
        for c in closes {
            let r = self.report(&c);
            if c.known && c.points.len() < usize::from(c.segment.plan.samples_per_segment.min(2) as u16) {
                self.counters.outages += 1;
            }
            let lost = !c.known || c.points.len() < c.segment.plan.samples_per_segment as usize;
            self.counters.segments_closed += 1;
            keep_report(&mut self.reports, r);
            self.display.push(c);
            self.pending = (self.pending.0 + 1, self.pending.1 || lost);
            // a datagram's worth is sent at once: the reports kept are bounded, the closes of a
            // pass are not
            if self.feedback == FeedbackMode::Report && self.pending.0 + self.redundancy > crate::wire::MAX_REPORTS {
                // more closes of this pass follow: this datagram's as-of cannot say them reported
                outcome.feedback_sent += self.send_new_reports(self.pending.0, 0, out);
                self.pending = (0, false);
            }
        }
        // the reports made since the last feedback in as few datagrams as hold them, each
        // repeating the few reports before it: one close, one datagram with the last `redundancy`
        // reports; many at once (a segment far ahead, a partition's end, a stall of this process)
        // do not become a datagram each (a device answers a gap with a request). They are held
        // up to the feedback interval, so the closes of that time share a datagram, and sent at
        // once when one lost a sample
        let quiet_ns = now_ns.saturating_sub(self.last_sent_ns);
        let due = self.feedback_interval_ns == 0 || self.pending.1 || quiet_ns >= self.feedback_interval_ns;
        if self.feedback == FeedbackMode::Report && self.pending.0 > 0 && due {
            outcome.feedback_sent += self.send_new_reports(self.pending.0, as_of, out);
            self.pending = (0, false);
        }
        if self.feedback == FeedbackMode::Predictions {
            self.pending = (0, false);
        }
        if outcome.feedback_sent > 0 {
            self.last_sent_ns = now_ns;
        }
        self.keep_alive(now_ns, as_of, &mut outcome, out);
        if self.frontier.is_some_and(|f| show_slot <= f) {
            return (outcome, None);
        }
        let mut applied = Vec::new();
        let want = self.feedback == FeedbackMode::Predictions;
        self.display.apply_due_with(show_slot, |c, twin, predicted| {
            if want {
                let p = predicted.then(|| (twin.prediction().0, twin.prediction().1.to_vec()));
                applied.push((c.segment, c.effective_slot, p));
            }
        });
        let as_of = show_slot.saturating_add(1);
        for (segment, effective, p) in applied {
            self.send_feedback(segment.index, as_of, out);
            self.last_sent_ns = now_ns;
            outcome.feedback_sent += 1;
            if let Some((start, q)) = p {
                self.send_prediction(&segment, effective, start, &q, out);
            }
        }
        self.frontier = Some(show_slot);
        if now_ns < self.next_pose_ns {
            return (outcome, None);
        }
        self.next_pose_ns = now_ns + pose_period_ns;
        self.counters.poses += 1;
        let pose = crate::viewer::Pose {
            session_id: self.id,
            slot: show_slot,
            twin_time_ns: now_ns,
            shown: self.display.peek(show_slot),
            ghost: self.ghost,
            samples_accepted: self.counters.samples_accepted,
        };
        (outcome, Some(pose))
    }
}

impl<P: Predictor> TwinSession<P> {
    /// Nothing went to the device for the feedback interval: the newest report again (a device
    /// that lost it sees the gap) and the as-of, which also say this twin lives.
    fn keep_alive(&mut self, now_ns: u64, as_of: u64, outcome: &mut TickOutcome, out: &mut Vec<Outgoing>) {
        let quiet_ns = now_ns.saturating_sub(self.last_sent_ns);
        if self.feedback_interval_ns == 0 || !self.used || quiet_ns < self.feedback_interval_ns {
            return;
        }
        let newest: Vec<Report> = self.reports.back().copied().into_iter().collect();
        self.push_feedback(newest, as_of, out);
        self.counters.keepalives += 1;
        outcome.keepalive = true;
        self.last_sent_ns = now_ns;
    }

    /// The feedback datagram of segment `id`'s close: its report and the few before it.
    fn send_feedback(&mut self, id: u64, as_of: u64, out: &mut Vec<Outgoing>) {
        let end =
            self.reports.iter().rposition(|r| u64::from(r.segment_id) == id).map_or(self.reports.len(), |i| i + 1);
        let recent: Vec<Report> = self.reports.iter().take(end).rev().take(self.redundancy).rev().copied().collect();
        let chunk = pack(&recent).pop().unwrap_or_default();
        self.push_feedback(chunk, as_of, out);
    }

    /// One feedback datagram of `reports`, sealed and counted.
    fn push_feedback(&mut self, reports: Vec<Report>, as_of: u64, out: &mut Vec<Outgoing>) {
        if let Some(o) = self.seal(&Body::Feedback(Feedback { as_of_slot: as_of, reports })) {
            self.counters.feedback_datagrams += 1;
            self.counters.feedback_bytes += o.bytes.len() as u64;
            out.push(o);
        }
    }

    /// The `new` newest reports, with the `redundancy - 1` before them, in the fewest feedback
    /// datagrams that hold them; how many were sent. Only the last carries `as_of`: the device
    /// may hand the agent one datagram's reports before the next has come, and an as-of in the
    /// first would say the closes in the others reported (the others say 0, no news).
    fn send_new_reports(&mut self, new: usize, as_of: u64, out: &mut Vec<Outgoing>) -> u32 {
        let take = (new + self.redundancy.saturating_sub(1)).min(self.reports.len());
        let recent: Vec<Report> = self.reports.iter().skip(self.reports.len() - take).copied().collect();
        let chunks = pack(&recent);
        let sent = chunks.len() as u32;
        let last = chunks.len().saturating_sub(1);
        for (i, chunk) in chunks.into_iter().enumerate() {
            self.push_feedback(chunk, if i == last { as_of } else { 0 }, out);
        }
        sent
    }

    /// The prediction a close made, in chunks that fit a datagram (feedback mode `predictions`).
    fn send_prediction(
        &mut self,
        segment: &codesign::sampling::Segment,
        effective: u64,
        start: u64,
        q: &[[f64; 7]],
        out: &mut Vec<Outgoing>,
    ) {
        let total = q.len().min(crate::wire::MAX_PREDICTION_SLOTS);
        for first in (0..total).step_by(crate::wire::PREDICTION_CHUNK_SLOTS) {
            let end = (first + crate::wire::PREDICTION_CHUNK_SLOTS).min(total);
            let chunk = crate::wire::PredictionChunk {
                segment_id: segment.index as u32,
                effective_delta: effective.saturating_sub(segment.start_slot) as u32,
                start_slot: start,
                total: total as u16,
                first: first as u16,
                q: q[first..end].iter().map(|r| r.map(|v| v as f32)).collect(),
            };
            if let Some(o) = self.seal(&Body::Prediction(chunk)) {
                self.counters.feedback_datagrams += 1;
                self.counters.feedback_bytes += o.bytes.len() as u64;
                out.push(o);
            }
        }
    }
}

/// Reports packed into feedback datagrams (the last chunk holds the newest).
/// Nanoseconds of the device's clock from `stamp_ns` to twin time `now_ns`, the twin's clock
/// being `offset_ns` ahead of the device's, saturated at i64's range: the offset and the stamps
/// are the device's word, and a device with the key and a wild clock must not overflow the
/// twin's arithmetic.
pub(super) fn device_ns_since(now_ns: u64, offset_ns: i64, stamp_ns: u64) -> i64 {
    let d = i128::from(now_ns) - i128::from(offset_ns) - i128::from(stamp_ns);
    d.clamp(i128::from(i64::MIN), i128::from(i64::MAX)) as i64
}

fn pack(reports: &[Report]) -> Vec<Vec<Report>> {
    let budget = MAX_DATAGRAM - HEADER_LEN - TAG_LEN - 9;
    let mut out: Vec<Vec<Report>> = Vec::new();
    let mut used = usize::MAX;
    for r in reports {
        let len = r.encoded_len();
        if used.saturating_add(len) > budget || out.last().is_some_and(|c| c.len() >= crate::wire::MAX_REPORTS) {
            out.push(Vec::new());
            used = 0;
        }
        used += len;
        if let Some(c) = out.last_mut() {
            c.push(*r);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reports_kept_stop_at_their_bound_and_so_does_their_memory() {
        // pushed then trimmed, the deque held 4,097 for a moment and doubled to 8,192 (the
        // twin's +1.2 MiB over a soak's first minutes, heaptrack: session.rs push_back)
        let mut reports = VecDeque::new();
        for id in 0..3 * REPORTS_KEPT as u32 {
            let r = Report {
                segment_id: id,
                effective_delta: 0,
                n: 0,
                arrived: [0; 16],
                mean_delay_10us: 0,
                max_delay_10us: 0,
            };
            keep_report(&mut reports, r);
        }
        assert_eq!(reports.len(), REPORTS_KEPT);
        assert_eq!(reports.capacity(), REPORTS_KEPT);
        assert_eq!(reports.front().map(|r| r.segment_id), Some(2 * REPORTS_KEPT as u32));
        assert_eq!(reports.back().map(|r| r.segment_id), Some(3 * REPORTS_KEPT as u32 - 1));
    }
}
