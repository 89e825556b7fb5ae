//! The bridge device's logic without its sockets and ports: the frames kept for their readings,
//! the agent's plans onto the segment timeline, the readings to send, the twin's reports and
//! predictions turned into what the agent is told, the agent's silence and the default plan, and
//! the counts. [`super::run`] is the I/O loop around it; [`Ports`] is all it touches.

use super::feedback::{self, ChunkOutcome, Predictions, SentLog};
use super::link::LinkEvent;
use super::timeline::{self, Action, Timeline};
use super::{DeviceSettings, DeviceSummary};
use crate::wire::Sample;
use rt_core::frames::JointFrame;
use rt_core::link::{FeedbackKind, LinkFeedback, PolicyId, SamplingPlan, TwinPrediction};

/// Frames kept for their readings (a plan may name a slot up to this many frames back).
pub const RING: usize = 8192;

/// What the device's logic touches: the session with the twin and the agent's two ports.
pub trait Ports {
    /// The session's epoch (0 before the first).
    fn epoch(&self) -> u64;
    /// A frame's slot and stamp, the link's reference for the samples' times.
    fn set_slot_ref(&mut self, slot: u64, stamp_ns: u64);
    /// Sends one reading to the twin; false when it was not sent (no session).
    fn send_sample(&mut self, sample: Sample) -> bool;
    /// Hands the agent one item of feedback; false when the publish failed.
    fn publish_feedback(&mut self, fb: &LinkFeedback) -> bool;
    /// Hands the agent one whole prediction of the twin; false when the publish failed.
    fn publish_prediction(&mut self, p: &TwinPrediction) -> bool;
    /// One line an operator should know.
    fn log(&mut self, line: &str);
}

/// Failed hand-offs to and from the agent, counted (none is retried: the next one supersedes it).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct DeviceIpcFaults {
    /// Feedback the publish refused.
    pub feedback_unpublished: u64,
    /// Whole predictions the publish refused.
    pub predictions_unpublished: u64,
    /// Link statistics the publish refused.
    pub stats_unpublished: u64,
    /// Plans or frames whose receive failed (the drain stops there until the next poll).
    pub receive_errors: u64,
}

/// The device's state between polls.
#[derive(Debug)]
pub struct Device {
    agent_silence_ns: u64,
    default_plan: codesign::sampling::SegmentPlan,
    ring: Vec<JointFrame>,
    ring_valid: Vec<bool>,
    sent: SentLog,
    timeline: Timeline,
    assembly: Predictions,
    sum: DeviceSummary,
    last_plan_ns: u64,
    last_frame_ns: u64,
    on_default: bool,
    got_plan: bool,
    feedback_seq: u64,
    last_as_of_sent: (u64, u64),
    session_up_ns: u64,
    actions: Vec<Action>,
    /// Frame stamp to the send of each reading sent, ns.
    hold: hdrhistogram::Histogram<u64>,
}

impl Device {
    /// A device for `s`, with nothing seen yet.
    pub fn new(s: &DeviceSettings) -> Self {
        Self {
            agent_silence_ns: s.agent_silence.as_nanos() as u64,
            default_plan: s.timeline.default_plan,
            ring: vec![JointFrame::ZERO; RING],
            ring_valid: vec![false; RING],
            sent: SentLog::new(RING),
            timeline: Timeline::new(s.timeline, 0),
            assembly: Predictions::default(),
            sum: DeviceSummary::default(),
            last_plan_ns: 0,
            last_frame_ns: 0,
            on_default: false,
            got_plan: false,
            feedback_seq: 0,
            last_as_of_sent: (0, 0),
            session_up_ns: 0,
            actions: Vec::new(),
            hold: crate::twin::histogram(),
        }
    }

    /// The counts so far (the link's own are filled in at exit).
    pub fn summary(&self) -> &DeviceSummary {
        &self.sum
    }

    /// Failed hand-offs so far, to be added to.
    pub fn ipc_faults(&mut self) -> &mut DeviceIpcFaults {
        &mut self.sum.ipc
    }

    /// When the last frame came, ns (0: none yet).
    pub fn last_frame_ns(&self) -> u64 {
        self.last_frame_ns
    }

    /// When the last plan came, ns (the first frame counts as one: the agent's silence is
    /// measured from it).
    pub fn last_plan_ns(&self) -> u64 {
        self.last_plan_ns
    }

    /// Sending on the default plan, the agent silent.
    pub fn on_default(&self) -> bool {
        self.on_default
    }

    fn publish(&mut self, fb: &mut LinkFeedback, io: &mut dyn Ports) {
        self.feedback_seq += 1;
        fb.seq = self.feedback_seq;
        fb.stamp_ns = super::link::now_ns();
        if !io.publish_feedback(fb) {
            self.sum.ipc.feedback_unpublished += 1;
        }
    }

    /// The twin's as-of on its own (feedback `AsOf`).
    fn publish_as_of(&mut self, as_of: u64, io: &mut dyn Ports) {
        let mut fb = LinkFeedback::new(FeedbackKind::AsOf);
        fb.epoch = io.epoch();
        fb.as_of_slot = as_of;
        self.publish(&mut fb, io);
    }

    /// A plan from the agent at `now` (the plans of one poll come before its frames, so a plan
    /// that came with a frame is used for it).
    pub fn on_plan(&mut self, p: &SamplingPlan, now: u64) {
        self.got_plan = true;
        self.last_plan_ns = now;
        match self.timeline.on_plan(p, &mut self.actions) {
            Ok(()) => self.sum.plans_used += 1,
            Err(timeline::PlanRefused::Late) => self.sum.plans_late += 1,
            Err(timeline::PlanRefused::Invalid) => self.sum.plans_invalid += 1,
        }
    }

    /// The poll's plans are in: says so when they resumed after the default plan.
    pub fn plans_done(&mut self, io: &mut dyn Ports) {
        if std::mem::take(&mut self.got_plan) && self.on_default {
            self.on_default = false;
            io.log("plans from the agent again");
        }
    }

    /// A frame from rt-core at `now`: kept, the timeline stepped, what is due sent.
    pub fn on_frame(&mut self, f: JointFrame, now: u64, io: &mut dyn Ports) {
        let slot = f.slot();
        let i = slot as usize % RING;
        self.ring[i] = f;
        self.ring_valid[i] = true;
        self.sum.frames_seen += 1;
        io.set_slot_ref(slot, f.stamp_ns);
        if self.last_frame_ns == 0 {
            self.last_plan_ns = self.last_plan_ns.max(now); // the agent's silence limit runs from the first frame
        }
        self.last_frame_ns = now;
        let agent_alive = now.saturating_sub(self.last_plan_ns) < self.agent_silence_ns;
        if !agent_alive && !self.on_default {
            self.on_default = true;
            io.log(&format!(
                "no plan from the agent for {} ms: sending on the default plan (W = {}, n = {})",
                now.saturating_sub(self.last_plan_ns) / 1_000_000,
                self.default_plan.segment_len_slots,
                self.default_plan.samples_per_segment
            ));
        }
        self.timeline.on_frame(slot, agent_alive, &mut self.actions);
        self.act(io);
    }

    /// Carries out what the timeline asked for: segments started (told to the agent), readings
    /// sent. Called after each frame and once after the poll's frames.
    pub fn act(&mut self, io: &mut dyn Ports) {
        let mut actions = std::mem::take(&mut self.actions);
        for a in actions.drain(..) {
            match a {
                Action::Start(seg) => {
                    self.sent.insert(seg);
                    *self.sum.segments_by_policy.entry(seg.policy.name()).or_default() += 1;
                    if seg.policy == PolicyId::Default {
                        self.sum.default_segments += 1;
                    }
                    let mut fb = LinkFeedback::new(FeedbackKind::SegmentStarted);
                    fb.epoch = io.epoch();
                    fb.policy = seg.policy as u32;
                    fb.segment_id = u64::from(seg.id);
                    fb.first_slot = seg.first_slot;
                    fb.segment_len_slots = seg.plan.segment_len_slots;
                    fb.samples_per_segment = seg.plan.samples_per_segment;
                    self.publish(&mut fb, io);
                }
                Action::Send(due) => {
                    let i = due.slot as usize % RING;
                    if !self.ring_valid[i] || self.ring[i].slot() != due.slot {
                        // the robot lost that state (a late cycle): its reading does not exist
                        self.sum.frames_missing += 1;
                        continue;
                    }
                    let f = &self.ring[i];
                    let sent_now = io.send_sample(Sample {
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
                        self.sent.count_sent(due.segment.id);
                        // clamped to the histogram's range (1 ns to 60 s): a longer hold is counted
                        // as 60 s, never dropped
                        self.hold.saturating_record(super::link::now_ns().saturating_sub(f.stamp_ns));
                    }
                }
            }
        }
        // the buffer is kept for the next call (no allocation per frame)
        self.actions = actions;
    }

    /// One event of the session with the twin at `now`.
    pub fn on_link_event(&mut self, e: LinkEvent, now: u64, io: &mut dyn Ports) {
        match e {
            LinkEvent::SessionUp { epoch, d_max_us, n_min, estimate, host_stall_us, attempts } => {
                self.session_up_ns = self.session_up_ns.max(super::link::now_ns());
                if self.sum.initial_path.is_none() {
                    self.sum.initial_path = estimate;
                }
                io.log(&super::session_line(epoch, d_max_us, n_min, estimate.as_ref()));
                if host_stall_us > 0 {
                    io.log(&format!(
                        "this host stalled the device in each of {attempts} measurements of the path ({} ms in \
                         the last): D_max may hold the host's delay besides the path's",
                        host_stall_us / 1000
                    ));
                }
                let mut fb = LinkFeedback::new(FeedbackKind::TwinSession);
                fb.epoch = epoch;
                self.publish(&mut fb, io);
            }
            LinkEvent::Reports { reports, as_of_slot } => {
                // the datagram's as-of holds once all of its reports are in, and the agent may
                // act between two of them (it reads what has been published when it wakes): only
                // the last carries it, the others say 0 (no news)
                let last = reports.len().saturating_sub(1);
                for (i, r) in reports.into_iter().enumerate() {
                    let as_of = if i == last { as_of_slot } else { 0 };
                    let Some(seg) = self.sent.get(r.segment_id) else {
                        self.sum.reports_unmatched += 1;
                        if i == last && as_of > 0 {
                            self.publish_as_of(as_of, io);
                        }
                        continue;
                    };
                    let mut fb = feedback::segment_closed(&seg, &r, as_of, io.epoch());
                    let arrived = fb.arrived_count();
                    self.sum.samples_arrived += u64::from(arrived);
                    // a report says arrived what was sent; a count that says less (the
                    // segment's log entry reused) is held to what arrived
                    self.sum.samples_reported +=
                        u64::from(self.sent.sent_count(r.segment_id).unwrap_or(0).max(arrived));
                    self.sum.segments_closed += 1;
                    self.publish(&mut fb, io);
                }
            }
            LinkEvent::AsOf(a) => {
                // at most one every 10 ms
                if a > self.last_as_of_sent.0 && now.saturating_sub(self.last_as_of_sent.1) > 10_000_000 {
                    self.last_as_of_sent = (a, now);
                    self.publish_as_of(a, io);
                }
            }
            LinkEvent::Prediction(chunk) => {
                match self.assembly.on_chunk(&chunk, self.sent.get(chunk.segment_id), io.epoch()) {
                    ChunkOutcome::Unmatched => self.sum.reports_unmatched += 1,
                    ChunkOutcome::Partial => {}
                    ChunkOutcome::Whole(p) => {
                        if !io.publish_prediction(&p) {
                            self.sum.ipc.predictions_unpublished += 1;
                        }
                    }
                }
            }
            LinkEvent::TwinSilent { silent_us } => {
                io.log(&format!("the twin has been silent for {} ms", silent_us / 1000));
                let mut fb = LinkFeedback::new(FeedbackKind::TwinSilent);
                fb.epoch = io.epoch();
                self.publish(&mut fb, io);
            }
            LinkEvent::Reconnecting => io.log("the twin is gone or ended the session: opening a new session"),
            LinkEvent::ProbeDisturbed { stalled_us, attempt } => io.log(&format!(
                "this host stalled the device for {} ms while it measured the path (a delay the path did not \
                 add): measuring again ({attempt} of {})",
                stalled_us / 1000,
                super::link::PROBE_ATTEMPTS
            )),
        }
    }

    /// The summary, the link's own figures still to be filled in; `end` and the session's
    /// feedback bytes give the feedback rate.
    pub fn finish(mut self, start_ns: u64, end_ns: u64, feedback_bytes: u64) -> DeviceSummary {
        (self.sum.predictions, self.sum.predictions_incomplete) = (self.assembly.whole, self.assembly.incomplete);
        self.sum.seconds = (end_ns - start_ns) as f64 / 1e9;
        self.sum.sample_hold_us = crate::twin::LatencyUs::of(&self.hold);
        if self.session_up_ns > 0 {
            self.sum.feedback_bytes_per_s =
                feedback_bytes as f64 / ((end_ns - self.session_up_ns) as f64 / 1e9).max(1e-3);
        }
        self.sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::device::link::LinkEvent;
    use crate::wire::Report;
    use rt_core::config::FileConfig;

    const MS: u64 = 1_000_000;

    /// Ports that keep what the device did.
    #[derive(Default)]
    struct Seen {
        epoch: u64,
        samples: Vec<Sample>,
        feedback: Vec<LinkFeedback>,
        predictions: usize,
        lines: Vec<String>,
        refuse_publish: bool,
        no_session: bool,
    }

    impl Ports for Seen {
        fn epoch(&self) -> u64 {
            self.epoch
        }
        fn set_slot_ref(&mut self, _: u64, _: u64) {}
        fn send_sample(&mut self, sample: Sample) -> bool {
            self.samples.push(sample);
            !self.no_session
        }
        fn publish_feedback(&mut self, fb: &LinkFeedback) -> bool {
            self.feedback.push(*fb);
            !self.refuse_publish
        }
        fn publish_prediction(&mut self, _: &TwinPrediction) -> bool {
            self.predictions += 1;
            !self.refuse_publish
        }
        fn log(&mut self, line: &str) {
            self.lines.push(line.to_string());
        }
    }

    fn device(session: &str) -> Device {
        let c = FileConfig::parse(session, std::path::Path::new("t.toml")).expect("toml");
        Device::new(&crate::config::device(&c, None).expect("valid"))
    }

    fn frame(slot: u64) -> JointFrame {
        JointFrame { seq: slot, stamp_ns: slot * MS, q_rad: [slot as f64 * 1e-3; 7], ..JointFrame::ZERO }
    }

    fn kinds(seen: &Seen) -> Vec<u32> {
        seen.feedback.iter().map(|f| f.kind).collect()
    }

    #[test]
    fn a_plan_sends_its_readings_as_their_frames_come_and_tells_the_agent_the_segment_started() {
        let mut d = device("");
        let mut io = Seen { epoch: 7, ..Seen::default() };
        d.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::KcTd3, 0.0), 0);
        d.plans_done(&mut io);
        for s in 100..150 {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        let sent: Vec<(u64, u16, u16)> = io.samples.iter().map(|s| (s.slot, s.index, s.w)).collect();
        assert_eq!(sent, vec![(100, 0, 50), (125, 1, 50)]);
        assert_eq!(io.samples[1].q, [0.125f32; 7], "the reading is the frame's own");
        assert_eq!(kinds(&io), vec![FeedbackKind::SegmentStarted as u32]);
        let started = io.feedback[0];
        assert_eq!((started.epoch, started.first_slot, started.segment_len_slots), (7, 100, 50));
        let s = d.summary();
        assert_eq!((s.frames_seen, s.plans_used, s.segments_by_policy.get("kc-td3").copied()), (50, 1, Some(1)));
    }

    #[test]
    fn a_silent_agent_puts_the_device_on_the_default_plan_and_a_plan_takes_it_back() {
        let mut d = device("");
        let mut io = Seen::default();
        let silence = 1_000; // ms: longer than any default agent-silence
        for s in 0..silence {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        assert!(d.on_default(), "{:?}", io.lines);
        assert!(io.lines.iter().any(|l| l.contains("sending on the default plan")), "{:?}", io.lines);
        assert!(d.summary().default_segments > 0 && !io.samples.is_empty());
        let next = d.summary().default_segments;
        d.on_plan(&SamplingPlan::segment(1, 2_000, 50, 2, PolicyId::KcTd3, 0.0), silence * MS);
        d.plans_done(&mut io);
        assert!(!d.on_default() && io.lines.last().is_some_and(|l| l == "plans from the agent again"));
        assert_eq!(d.summary().default_segments, next);
    }

    #[test]
    fn a_reading_whose_frame_the_robot_lost_is_counted_missing_not_sent() {
        let mut d = device("");
        let mut io = Seen::default();
        d.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::Fixed, 0.0), 0);
        for s in (100..150).filter(|s| *s != 125) {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        assert_eq!(io.samples.len(), 1);
        assert_eq!(d.summary().frames_missing, 1);
    }

    #[test]
    fn a_report_becomes_the_segments_closed_feedback_and_an_unknown_one_is_counted() {
        let mut d = device("");
        let mut io = Seen { epoch: 3, ..Seen::default() };
        d.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::Fixed, 0.0), 0);
        for s in 100..150 {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        let mut arrived = [0u64; 16];
        arrived[0] = 0b01; // the first of two arrived
        let report =
            Report { segment_id: 0, effective_delta: 50, n: 2, arrived, mean_delay_10us: 5, max_delay_10us: 5 };
        let unknown = Report { segment_id: 999, ..report };
        d.on_link_event(LinkEvent::Reports { reports: vec![report, unknown], as_of_slot: 160 }, 160 * MS, &mut io);
        let [closed, as_of] = &io.feedback[io.feedback.len() - 2..] else { panic!("feedback") };
        assert_eq!(closed.kind, FeedbackKind::SegmentClosed as u32);
        // not the datagram's last report: its as-of is not yet true
        assert_eq!((closed.epoch, closed.as_of_slot, closed.arrived_count()), (3, 0, 1));
        // the last was unmatched: its as-of goes to the agent on its own
        assert_eq!((as_of.kind, as_of.as_of_slot), (FeedbackKind::AsOf as u32, 160));
        let s = d.summary();
        assert_eq!((s.samples_arrived, s.samples_reported, s.segments_closed, s.reports_unmatched), (1, 2, 1, 1));
    }

    #[test]
    fn as_of_news_goes_to_the_agent_at_most_every_10_ms() {
        let mut d = device("");
        let mut io = Seen::default();
        for (k, slot) in [(11u64, 100u64), (15, 101), (30, 102), (31, 102)] {
            d.on_link_event(LinkEvent::AsOf(slot), k * MS, &mut io);
        }
        let as_of: Vec<u64> = io.feedback.iter().map(|f| f.as_of_slot).collect();
        assert_eq!(as_of, vec![100, 102]);
        let seqs: Vec<u64> = io.feedback.iter().map(|f| f.seq).collect();
        assert_eq!(seqs, vec![1, 2], "numbered in order");
    }

    #[test]
    fn every_refused_publish_is_counted() {
        let mut d = device("");
        let mut io = Seen { refuse_publish: true, ..Seen::default() };
        d.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::Fixed, 0.0), 0);
        for s in 100..150 {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        d.on_link_event(LinkEvent::TwinSilent { silent_us: 80_000 }, 150 * MS, &mut io);
        assert_eq!(d.summary().ipc.feedback_unpublished, 2, "the segment's start and the twin's silence");
        assert!(io.lines.iter().any(|l| l.contains("silent for 80 ms")));
    }

    #[test]
    fn a_reading_the_link_could_not_send_is_not_counted_sent() {
        let mut d = device("");
        let mut io = Seen { no_session: true, ..Seen::default() };
        d.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::Fixed, 0.0), 0);
        for s in 100..150 {
            d.on_frame(frame(s), s * MS, &mut io);
        }
        let mut arrived = [0u64; 16];
        arrived[0] = 0;
        let report =
            Report { segment_id: 0, effective_delta: 50, n: 2, arrived, mean_delay_10us: 0, max_delay_10us: 0 };
        d.on_link_event(LinkEvent::Reports { reports: vec![report], as_of_slot: 160 }, 160 * MS, &mut io);
        assert_eq!(d.summary().samples_reported, 0, "none was sent, so none was reported on");
    }
}
