//! The live agent's logic without its ports: the link's statistics and feedback, the twin's
//! predictions and the frames in; the plans (or readings) out, the fallback when the twin's
//! feedback stops, and the tally of what the twin showed. [`super::run`] is the I/O loop around it;
//! [`Ports`] is all it touches.

use super::mirror::{Mirror, Tracked};
use super::policy::{ConstraintGuard, LivePolicy};
use super::tally;
use super::{AgentSettings, AgentSummary, IpcFaults, SegmentRow, LOST_SLOTS_KEPT, STARTUP_LISTEN_SLOTS};
use crate::policy::deadband::{DeadbandGuard, DeadbandSender};
use codesign::sampling::SegmentPlan;
use codesign::settings::TwinModel;
use rt_core::frames::JointFrame;
use rt_core::link::{FeedbackKind, LinkFeedback, LinkState, LinkStats, PolicyId, SamplingPlan, TwinPrediction};
use std::collections::HashMap;

/// The display may lag the frames by D_max, a round trip and the slack, plus this much (a
/// long segment), before the feedback counts as missing.
const MAX_LAG_SEGMENT_SLOTS: u64 = 100;

/// What the agent's logic touches: the plans' publisher and the log.
pub trait Ports {
    /// Hands the bridge device one plan; false when the publish failed.
    fn publish_plan(&mut self, p: &SamplingPlan) -> bool;
    /// One line an operator should know.
    fn log(&mut self, line: &str);
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Policy,
    Fallback,
}

/// The live agent between polls.
pub struct LiveAgent {
    policy: LivePolicy,
    guard: Option<ConstraintGuard>,
    twin: TwinModel,
    fallback: SegmentPlan,
    feedback_slack_slots: u64,
    lead_slots: u64,
    bound_deg2: Option<f64>,
    mirror: Mirror,
    tally: tally::Tally,
    link: LinkStats,
    seq: u64,
    sum: AgentSummary,
    newest: Option<u64>,
    next_first: Option<u64>,
    last_frame_ns: u64,
    last_keepalive_slot: u64,
    mode: Mode,
    twin_silent: bool,
    epoch_seen: u64,
    states: HashMap<u64, f64>,
}

impl LiveAgent {
    /// An agent on `s`'s policy, mirroring the twin in `mirror`, counting into `tally`.
    pub fn new(s: AgentSettings, mirror: Mirror, tally: tally::Tally) -> Self {
        let sum = AgentSummary::empty(s.policy.name(), s.bound_deg2);
        Self {
            policy: s.policy,
            guard: s.guard,
            twin: s.twin,
            fallback: s.fallback,
            feedback_slack_slots: s.feedback_slack_slots,
            lead_slots: s.lead_slots,
            bound_deg2: s.bound_deg2,
            mirror,
            tally,
            link: LinkStats::default(),
            seq: 0,
            sum,
            newest: None,
            next_first: None,
            last_frame_ns: 0,
            last_keepalive_slot: 0,
            mode: Mode::Policy,
            twin_silent: false,
            epoch_seen: 0,
            states: HashMap::new(),
        }
    }

    /// When the last frame came, ns (0: none yet).
    pub fn last_frame_ns(&self) -> u64 {
        self.last_frame_ns
    }

    /// Frames taken so far.
    pub fn frames(&self) -> u64 {
        self.sum.frames
    }

    /// Failed hand-offs so far, to be added to.
    pub fn ipc_faults(&mut self) -> &mut IpcFaults {
        &mut self.sum.ipc
    }

    fn publish(&mut self, io: &mut dyn Ports, p: SamplingPlan) {
        self.seq += 1;
        if !io.publish_plan(&SamplingPlan { seq: self.seq, issued_ns: super::now_ns(), ..p }) {
            self.sum.ipc.plans_unpublished += 1;
        }
    }

    /// The bridge device's newest link statistics.
    pub fn on_link_stats(&mut self, st: LinkStats) {
        self.link = st;
    }

    /// One item of the link's feedback.
    pub fn on_feedback(&mut self, fb: &LinkFeedback) {
        let now_slot = self.newest.unwrap_or(0);
        let fb = *fb;
        match FeedbackKind::try_from(fb.kind) {
            Ok(FeedbackKind::SegmentStarted) => {
                self.mirror.on_started(&fb);
                if self.next_first.is_none() && !self.policy.is_event_triggered() {
                    // a bridge already running segments (the agent restarted): plan from the
                    // end of its current one
                    self.next_first = Some(fb.first_slot + u64::from(fb.segment_len_slots));
                }
                if fb.policy == PolicyId::Default as u32 {
                    self.sum.default_segments += 1;
                    // the bridge ran its default: the next plan is for the slot after it
                    let end = fb.first_slot + u64::from(fb.segment_len_slots);
                    if !self.policy.is_event_triggered() || self.mode == Mode::Fallback {
                        self.next_first = Some(self.next_first.map_or(end, |n| n.max(end)));
                    }
                }
            }
            Ok(FeedbackKind::SegmentClosed) => {
                if fb.epoch != self.epoch_seen {
                    self.epoch_seen = fb.epoch;
                    self.sum.epochs += 1;
                }
                self.mirror.on_closed(&fb, now_slot);
                self.twin_silent = false;
                if let LivePolicy::EventTriggered(l) = &mut self.policy {
                    if fb.policy == PolicyId::EventTriggered as u32 {
                        let n = fb.samples_per_segment.min(1024);
                        let arrived = (0..n).filter(|&i| fb.sample_arrived(i)).count();
                        l.on_report(n, arrived as u32);
                    }
                }
                // a reading of the deadband sender's the twin never had: out of its mirror
                if let LivePolicy::Deadband { sender: Some(d), .. } = &mut self.policy {
                    let deadband = fb.policy == PolicyId::Deadband as u32 || fb.policy == PolicyId::Calibrated as u32;
                    let lost = deadband && !fb.sample_arrived(0);
                    if lost && self.sum.deadband_lost_slots.len() < LOST_SLOTS_KEPT {
                        self.sum.deadband_lost_slots.push((fb.first_slot, now_slot));
                    }
                    if lost && d.on_lost(fb.first_slot) {
                        self.sum.deadband_resyncs += 1;
                    }
                }
                if let LivePolicy::Deadband { calibration: Some(c), .. } = &mut self.policy {
                    if fb.policy == PolicyId::Calibrated as u32 {
                        c.on_report(fb.sample_arrived(0));
                    }
                }
            }
            Ok(FeedbackKind::AsOf) => self.mirror.on_as_of(&fb, now_slot),
            Ok(FeedbackKind::TwinSilent) => self.twin_silent = true,
            Ok(FeedbackKind::TwinSession) => self.twin_silent = false,
            Err(_) => self.sum.ipc.feedback_unknown += 1,
        }
    }

    /// One of the twin's predictions, fed back whole (feedback mode `predictions`).
    pub fn on_prediction(&mut self, p: &TwinPrediction) {
        self.mirror.on_prediction(p);
    }

    /// A frame from rt-core at `now`: the mirror stepped, the fallback judged, and the plan due
    /// (or the reading's decision) published.
    pub fn on_frame(&mut self, f: &JointFrame, now: u64, io: &mut dyn Ports) {
        self.last_frame_ns = now;
        self.sum.frames += 1;
        let slot = f.slot();
        if self.newest.is_none() {
            self.sum.slots.0 = slot;
            io.log(&format!("first frame: slot {slot}"));
        }
        if self.newest.is_some_and(|n| slot <= n) {
            return; // a frame out of order or twice: never happens with one rt-core
        }
        self.newest = Some(slot);
        self.sum.slots.1 = slot;
        self.mirror.on_frame(slot, f.q_rad, f.status & rt_core::frames::status::REFLEX != 0);
        self.calibrate(slot, &f.q_rad);
        let reason = self.feedback_missing(slot, now);
        self.switch_mode(reason, slot, io);
        if self.policy.is_event_triggered() && self.mode == Mode::Policy {
            self.next_first = None;
            self.on_reading(slot, &f.q_rad, io);
        } else {
            self.plan_segment(slot, io);
        }
    }

    /// Why the twin's feedback counts as missing at `slot` (`now`), if it does.
    fn feedback_missing(&self, slot: u64, now: u64) -> Option<String> {
        let stats_age = now.saturating_sub(self.link.stamp_ns);
        let d_max = self.link.d_max_us.div_ceil(1000).max(1);
        let one_way = self.link.one_way_us.div_ceil(1000);
        // the twin may hold a report for its feedback interval before it sends it
        let held = u64::from(self.link.feedback_interval_ms);
        let lag_limit = d_max + 2 * one_way + held + self.feedback_slack_slots + MAX_LAG_SEGMENT_SLOTS;
        let lag = self.mirror.display_lag(slot);
        if self.link.seq == 0 && slot.saturating_sub(self.sum.slots.0) > 1000 {
            Some("no word from the bridge device".to_string())
        } else if self.link.seq > 0 && stats_age > 1_000_000_000 {
            Some(format!("no word from the bridge device for {} ms", stats_age / 1_000_000))
        } else if self.twin_silent || self.link.state == LinkState::TwinSilent as u32 {
            Some("the twin is silent".to_string())
        } else if self.link.seq > 0 && (self.link.state != LinkState::Up as u32 || self.link.epoch == 0) {
            Some("no session with the twin".to_string())
        } else if lag.is_some_and(|l| l > lag_limit) {
            Some(format!("the twin's reports are {} ms behind", lag.unwrap_or(0)))
        } else {
            None
        }
    }

    /// To the safe plan when the feedback went missing, back to the policy when it returned.
    fn switch_mode(&mut self, reason: Option<String>, slot: u64, io: &mut dyn Ports) {
        match (self.mode, reason) {
            (Mode::Policy, Some(r)) => {
                self.mode = Mode::Fallback;
                // an event sender's model of the twin is void once the twin gets something else
                match &mut self.policy {
                    LivePolicy::Deadband { sender, .. } => *sender = None,
                    LivePolicy::EventTriggered(l) => l.stop(),
                    _ => {}
                }
                self.sum.fallbacks += 1;
                io.log(&format!(
                    "slot {slot}: {r}: falling back to the safe plan (W = {}, n = {})",
                    self.fallback.segment_len_slots, self.fallback.samples_per_segment
                ));
                self.sum.fallback_log.push((slot, r));
            }
            (Mode::Fallback, None) => {
                self.mode = Mode::Policy;
                io.log(&format!("slot {slot}: the twin's feedback is back: {} resumes", self.policy.name()));
                self.sum.fallback_log.push((slot, "resumed".into()));
            }
            _ => {}
        }
    }

    /// An event-triggered sender's decision on the reading of `slot`, published.
    fn on_reading(&mut self, slot: u64, q: &[f64; 7], io: &mut dyn Ports) {
        let id = self.policy.id();
        // None: the sender starts here; Some(sent): its decision on this reading
        let decision = match &mut self.policy {
            LivePolicy::Deadband { threshold_deg, guard, sender, calibration } => match sender {
                None => {
                    if calibration.is_some() {
                        // the longest silence the twin's prediction covers with the reading on
                        // its way (the path's delay as probed; the horizon before it is known)
                        let delay = self.link.one_way_us.div_ceil(1000);
                        let heartbeat = crate::policy::calibrate::heartbeat_slots(self.twin.cfg.horizon_slots, delay);
                        *guard = DeadbandGuard::resynced(heartbeat);
                    }
                    let predictor = self.twin.predictor();
                    let d = DeadbandSender::new(self.twin.cfg, predictor, *threshold_deg, slot, *q);
                    *sender = Some(d.with_guard(*guard));
                    None
                }
                Some(d) => Some(d.on_reading(slot, q)),
            },
            LivePolicy::EventTriggered(l) if !l.started() => {
                let d = DeadbandSender::new(self.twin.cfg, self.twin.predictor(), 1.0, slot, *q);
                l.start(d, slot, q);
                None
            }
            LivePolicy::EventTriggered(l) => Some(l.on_reading(slot, q)),
            _ => Some(false),
        };
        match decision {
            None => {
                // the start reading, so the twin can anchor
                self.publish(io, SamplingPlan::event(0, slot, id));
                self.sum.plans_published += 1;
                self.sum.first_planned_slot.get_or_insert(slot);
                self.last_keepalive_slot = slot;
            }
            Some(true) => {
                self.publish(io, SamplingPlan::event(0, slot, id));
                self.sum.plans_published += 1;
                self.last_keepalive_slot = slot;
            }
            Some(false) if slot >= self.last_keepalive_slot + 20 => {
                self.publish(io, SamplingPlan::keepalive(0, id));
                self.last_keepalive_slot = slot;
            }
            Some(false) => {}
        }
    }

    /// A segment plan, when the next is due at `slot`: each goes out `lead` slots before it
    /// starts; the first waits for the link's N_min (the bridge's first statistics) and listens a
    /// moment for segments the bridge is already running (then it plans from their end).
    fn plan_segment(&mut self, slot: u64, io: &mut dyn Ports) {
        if self.next_first.is_none()
            && (self.link.seq == 0 || slot.saturating_sub(self.sum.slots.0) < STARTUP_LISTEN_SLOTS)
        {
            return;
        }
        let first = *self.next_first.get_or_insert(slot + self.lead_slots);
        if slot + self.lead_slots >= first {
            let state = self.mirror.ledger.state_at(slot).map_or(0.0, |(_, e)| e);
            let (plan, id) = match self.mode {
                Mode::Policy => {
                    let p = self.policy.plan(state, self.link.n_min.max(1));
                    (self.guard.as_mut().map_or(p, |g| g.apply(p)), self.policy.id())
                }
                Mode::Fallback => (self.fallback, PolicyId::Fallback),
            };
            if self.mode == Mode::Fallback {
                self.sum.fallback_slots += u64::from(plan.segment_len_slots);
            }
            self.publish(
                io,
                SamplingPlan::segment(0, first, plan.segment_len_slots, plan.samples_per_segment, id, state),
            );
            self.sum.plans_published += 1;
            self.sum.first_planned_slot.get_or_insert(first);
            self.states.insert(first, state);
            self.next_first = Some(first + u64::from(plan.segment_len_slots));
        }
    }

    /// The calibrated sender: the window that the frame of `slot` begins gets its threshold
    /// (every window, whichever mode the agent is in, so each error it learns is paired with the
    /// threshold its window ran with).
    fn calibrate(&mut self, slot: u64, q: &[f64; 7]) {
        let since_origin = slot.saturating_sub(self.sum.slots.0);
        let delay = (self.link.one_way_us > 0).then(|| self.link.one_way_us.div_ceil(1000));
        if let LivePolicy::Deadband { threshold_deg, sender, calibration: Some(c), .. } = &mut self.policy {
            c.cal.on_reading(q, delay);
            if let Some(th) = c.on_slot(since_origin) {
                *threshold_deg = th;
                if let Some(d) = sender.as_mut() {
                    d.set_threshold_deg(th);
                }
            }
        }
    }

    /// After a poll's frames: the mirror advanced, its final segments and windows counted (and
    /// told to the calibrated sender), the constraint guard told the new errors.
    pub fn after_frames(&mut self, io: &mut dyn Ports) {
        if let Some(n) = self.newest {
            self.mirror.advance(n);
            let (tally, policy) = (&mut self.tally, &mut self.policy);
            self.mirror.take_window_errors(|e, d| {
                tally.window(e, d);
                if let LivePolicy::Deadband { calibration: Some(c), .. } = policy {
                    c.cal.on_window_error(e);
                }
            });
            // segments out of the truth kept are final: counted, and forgotten (bounded memory)
            if let Some(start) = self.sum.first_planned_slot {
                self.mirror.retire(n, |t| count(&mut self.tally, &mut self.states, start, u64::MAX, &t));
            }
            for e in self.mirror.take_new_errors() {
                if let Some(g) = self.guard.as_mut() {
                    if g.on_error(e) {
                        io.log(&format!(
                            "slot {n}: the recent errors average {:.3e} deg^2 against the bound {:.3e}: {}",
                            g.recent_mean(),
                            self.bound_deg2.unwrap_or(0.0),
                            if g.active() { format!("segments held to W <= {}", g.w_cap) } else { "released".into() }
                        ));
                    }
                }
            }
        }
    }

    /// The summary at the end: the segments still open counted as far as the frames went.
    pub fn finish(mut self) -> AgentSummary {
        self.mirror.flush();
        self.sum.guard = self.guard.as_ref().map(|g| (g.engagements, g.capped_segments));
        match &self.policy {
            LivePolicy::KcTd3(actor) => self.sum.actor_failures = actor.failures(),
            LivePolicy::EventTriggered(l) => {
                self.sum.actor_failures = l.failures();
                self.sum.event_periods = Some((l.periods, l.measured_loss()));
            }
            LivePolicy::Deadband { calibration: Some(c), .. } => {
                if c.cal.fraction().is_some() {
                    // the bound a fraction of the Baseline: the Baseline over the whole session
                    self.bound_deg2 = c.cal.bound_deg2();
                    self.sum.bound_deg2 = self.bound_deg2;
                    self.sum.baseline_online_deg2 = c.cal.baseline_deg2();
                    self.sum.bound_fraction = c.cal.fraction();
                }
                self.sum.calibrated_thresholds_deg = c
                    .mean_threshold_deg()
                    .map(|mean| (c.threshold_range_deg.0, mean, c.threshold_range_deg.1, c.windows));
                self.sum.calibrator = Some((c.cal.kind().name().to_string(), c.loss.loss()));
            }
            _ => {}
        }
        let start = self.sum.first_planned_slot.unwrap_or(self.sum.slots.0);
        let end = self.sum.slots.1 + 1;
        self.mirror.take_window_errors(|e, d| self.tally.window(e, d));
        self.mirror.drain(|t| count(&mut self.tally, &mut self.states, start, end, &t));
        finish(&mut self.sum, &self.mirror, self.tally, self.policy.is_event_triggered(), self.bound_deg2);
        self.sum.cpu_s = super::process_cpu_s();
        self.sum
    }
}

/// Counts segment `t` if it lies in the measured span `[start, end)`.
fn count(
    tally: &mut tally::Tally,
    states: &mut std::collections::HashMap<u64, f64>,
    start: u64,
    end: u64,
    t: &Tracked,
) {
    let state = states.remove(&t.first_slot);
    if t.first_slot >= start && t.end_slot() <= end {
        tally.segment(SegmentRow {
            first_slot: t.first_slot,
            w: t.plan.segment_len_slots,
            n: t.plan.samples_per_segment,
            policy: t.policy.name(),
            error_deg2: t.error_deg2.filter(|e| e.is_finite()),
            state_deg2: state,
            disturbed: t.disturbed,
        });
    }
}

fn finish(sum: &mut AgentSummary, mirror: &Mirror, tally: tally::Tally, event_triggered: bool, bound: Option<f64>) {
    sum.slots_shown = mirror.slots_shown;
    sum.slots_lost = mirror.slots_filled;
    sum.predictions_missing = mirror.predictions_missing;
    sum.closes_late = (mirror.closes_late_count, mirror.closes_late.clone());
    let start = sum.first_planned_slot.unwrap_or(sum.slots.0);
    let end = sum.slots.1 + 1;
    sum.packets_per_slot = tally.sent as f64 / (end.saturating_sub(start)).max(1) as f64;
    sum.machine_stalls = (mirror.stalls.stalls, mirror.stalls.states_lost);
    let ((errors_known, error_sum), (clean_known, clean_sum)) = if event_triggered {
        sum.errors_counted = tally.windows_counted;
        sum.errors_disturbed = tally.windows_disturbed;
        (tally.window_errors, tally.undisturbed_window_errors)
    } else {
        sum.errors_counted = tally.segments;
        sum.errors_disturbed = tally.segments_disturbed;
        (tally.segment_errors, tally.undisturbed_segment_errors)
    };
    sum.load = if event_triggered {
        sum.packets_per_slot
    } else {
        // packets over the counted segments' slots: the offline evaluation's definition
        tally.sent as f64 / tally.slots.max(1) as f64
    };
    sum.errors_known = errors_known;
    if errors_known > 0 {
        sum.avg_error_deg2 = error_sum / errors_known as f64;
    }
    sum.constraint_met = bound.filter(|_| errors_known > 0).map(|b| sum.avg_error_deg2 <= b);
    sum.undisturbed_errors_known = clean_known;
    if clean_known > 0 {
        sum.undisturbed_avg_error_deg2 = clean_sum / clean_known as f64;
    }
    sum.undisturbed_constraint_met = bound.filter(|_| clean_known > 0).map(|b| sum.undisturbed_avg_error_deg2 <= b);
    let (rows, rows_omitted, windows, windows_omitted, csv_error) = tally.finish();
    sum.segments = rows;
    sum.segments_omitted = rows_omitted;
    if event_triggered {
        sum.window_errors_deg2 = windows;
        sum.windows_omitted = windows_omitted;
    }
    sum.segments_csv_error = csv_error;
}

impl std::fmt::Debug for LiveAgent {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveAgent")
            .field("policy", &self.policy.name())
            .field("frames", &self.sum.frames)
            .field("newest", &self.newest)
            .field("mode", &self.mode)
            .finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rt_core::config::{ConfigError, FileConfig};

    const MS: u64 = 1_000_000;

    /// Ports that keep what the agent did.
    #[derive(Default)]
    struct Seen {
        plans: Vec<SamplingPlan>,
        lines: Vec<String>,
        refuse: bool,
    }

    impl Ports for Seen {
        fn publish_plan(&mut self, p: &SamplingPlan) -> bool {
            self.plans.push(*p);
            !self.refuse
        }
        fn log(&mut self, line: &str) {
            self.lines.push(line.to_string());
        }
    }

    fn agent(agent_section: &str) -> LiveAgent {
        let text = format!("[agent]\n{agent_section}\n");
        let s =
            AgentSettings::from_file_config(&FileConfig::parse(&text, std::path::Path::new("t.toml")).expect("toml"))
                .expect("valid");
        let mirror = Mirror::new(s.twin.clone(), s.error_window_slots, None);
        LiveAgent::new(s, mirror, tally::Tally::new(None).expect("no csv"))
    }

    /// The bridge device's statistics of a link that is up, stamped at `now`.
    fn link_up(seq: u64, now: u64) -> LinkStats {
        LinkStats {
            seq,
            stamp_ns: now,
            state: LinkState::Up as u32,
            epoch: 1,
            d_max_us: 50_000,
            one_way_us: 50_000,
            n_min: 2,
            ..LinkStats::default()
        }
    }

    fn frame(slot: u64) -> JointFrame {
        JointFrame { seq: slot, stamp_ns: slot * MS, q_rad: [0.1; 7], ..JointFrame::ZERO }
    }

    /// Frames `slots` at a frame a millisecond, each poll's link statistics fresh.
    fn run(a: &mut LiveAgent, io: &mut Seen, slots: std::ops::Range<u64>) {
        for slot in slots {
            a.on_link_stats(link_up(slot + 1, slot * MS));
            a.on_frame(&frame(slot), slot * MS, io);
            a.after_frames(io);
        }
    }

    #[test]
    fn a_fixed_plan_listens_first_then_plans_each_segment_its_lead_ahead() {
        let mut a = agent("policy = \"fixed\"\nw = 70\nn = 2\nlead-slots = 10");
        let mut io = Seen::default();
        run(&mut a, &mut io, 0..400);
        let firsts: Vec<(u64, u32, u32)> =
            io.plans.iter().map(|p| (p.first_slot, p.segment_len_slots, p.samples_per_segment)).collect();
        assert_eq!(firsts, vec![(110, 70, 2), (180, 70, 2), (250, 70, 2), (320, 70, 2), (390, 70, 2)]);
        assert!(io.plans.iter().all(|p| p.policy == PolicyId::Fixed as u32), "{:?}", io.plans[0]);
        let seqs: Vec<u64> = io.plans.iter().map(|p| p.seq).collect();
        assert_eq!(seqs, vec![1, 2, 3, 4, 5], "numbered in order");
        let s = a.finish();
        assert_eq!((s.frames, s.plans_published, s.first_planned_slot, s.fallbacks), (400, 5, Some(110), 0));
    }

    #[test]
    fn a_silent_bridge_device_puts_the_agent_on_the_safe_plan_and_its_return_resumes_the_policy() {
        let mut a = agent("policy = \"fixed\"\nw = 70\nn = 2\nlead-slots = 10\nfallback-w = 50\nfallback-n = 50");
        let mut io = Seen::default();
        run(&mut a, &mut io, 0..200);
        // the statistics stop at slot 199: a second later the device is taken as silent
        for slot in 200..1_400 {
            a.on_frame(&frame(slot), slot * MS, &mut io);
            a.after_frames(&mut io);
        }
        assert!(io.lines.iter().any(|l| l.contains("no word from the bridge device for")), "{:?}", io.lines);
        let fallback = io.plans.iter().filter(|p| p.policy == PolicyId::Fallback as u32).count();
        assert!(fallback > 0 && io.plans.iter().rev().take(fallback).all(|p| p.segment_len_slots == 50));
        run(&mut a, &mut io, 1_400..1_600);
        assert!(io.lines.iter().any(|l| l.contains("the twin's feedback is back: fixed resumes")), "{:?}", io.lines);
        assert_eq!(io.plans.last().map(|p| p.policy), Some(PolicyId::Fixed as u32));
        let s = a.finish();
        assert_eq!(s.fallbacks, 1);
        assert!(s.fallback_slots >= 50 * fallback as u64);
        assert_eq!(s.fallback_log.last().map(|(_, why)| why.as_str()), Some("resumed"));
    }

    #[test]
    fn the_calibrated_sender_needs_its_bound_and_sends_as_itself_with_a_threshold_a_window() {
        let text = "[agent]\npolicy = \"calibrated\"\n";
        let c = FileConfig::parse(text, std::path::Path::new("t.toml")).expect("toml");
        let e = AgentSettings::from_file_config(&c).expect_err("no bound").to_string();
        assert!(e.contains("agent.bound-deg2") && e.contains("needs the bound"), "{e}");
        let text = "[agent]\npolicy = \"calibrated\"\nbound-deg2 = 0.01\n";
        let c = FileConfig::parse(text, std::path::Path::new("t.toml")).expect("toml");
        assert_eq!(AgentSettings::from_file_config(&c).expect("valid").error_window_slots, 50, "the evaluation's");
        let mut a = agent("policy = \"calibrated\"\nbound-deg2 = 0.01");
        let mut io = Seen::default();
        for slot in 0..400 {
            a.on_link_stats(link_up(slot + 1, slot * MS));
            let q1 = 0.1 + (slot as f64 * 0.01).sin() * 0.2;
            let f = JointFrame { q_rad: [q1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], ..frame(slot) };
            a.on_frame(&f, slot * MS, &mut io);
            a.after_frames(&mut io);
        }
        assert!(!io.plans.is_empty() && io.plans.iter().all(|p| p.policy == PolicyId::Calibrated as u32));
        let s = a.finish();
        assert_eq!(s.policy, "calibrated");
        let (lo, mean, hi, windows) = s.calibrated_thresholds_deg.expect("thresholds");
        assert_eq!(windows, 8, "a threshold each 50 slots");
        assert!(lo > 0.0 && lo <= mean && mean <= hi, "{lo} {mean} {hi}");
    }

    #[test]
    fn the_calibrated_sender_runs_the_controller_named_and_refuses_an_unknown_one() {
        let c = FileConfig::parse(
            "[agent]\npolicy = \"calibrated\"\nbound-deg2 = 0.01\ncalibrator = \"oracle\"\n",
            std::path::Path::new("t"),
        )
        .expect("toml");
        match AgentSettings::from_file_config(&c) {
            Err(ConfigError::Invalid { key, message }) => {
                assert_eq!(key, "agent.calibrator");
                assert!(message.contains("ratio or bank"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        let runs: Vec<_> = [None, Some("ratio"), Some("bank")]
            .into_iter()
            .map(|kind| {
                let extra = kind.map_or(String::new(), |k| format!("\ncalibrator = \"{k}\""));
                let mut a = agent(&format!("policy = \"calibrated\"\nbound-deg2 = 0.01{extra}"));
                let mut io = Seen::default();
                for slot in 0..1000 {
                    a.on_link_stats(link_up(slot + 1, slot * MS));
                    let q1 = 0.1 + (slot as f64 * 0.01).sin() * 0.2;
                    let f = JointFrame { q_rad: [q1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], ..frame(slot) };
                    a.on_frame(&f, slot * MS, &mut io);
                    a.after_frames(&mut io);
                }
                assert!(io.plans.iter().all(|p| p.policy == PolicyId::Calibrated as u32));
                a.finish()
            })
            .collect();
        let named: Vec<_> = runs.iter().map(|s| s.calibrator.as_ref().expect("calibrated").0.as_str()).collect();
        assert_eq!(named, [super::super::DEFAULT_CALIBRATOR.name(), "ratio", "bank"]);
        // the two controllers choose differently on the same frames, each a threshold a window
        let (ratio, bank) =
            (runs[1].calibrated_thresholds_deg.expect("ratio"), runs[2].calibrated_thresholds_deg.expect("bank"));
        assert_eq!((ratio.3, bank.3), (20, 20));
        assert!(ratio.1 != bank.1, "{ratio:?} {bank:?}");
        // the bank starts at its grid's middle
        assert!(
            bank.0 > 0.0
                && bank.2 >= crate::policy::calibrate_bank::BankConfig::default().grid.thresholds_deg()[9] - 1e-12
        );
    }

    #[test]
    fn a_bound_given_as_a_fraction_of_the_baseline_is_that_fraction_of_the_baseline_measured_online() {
        for (text, key) in [
            ("bound-deg2 = 0.01\nbound-fraction = 0.125", "agent.bound-fraction"),
            ("bound-fraction = 0", "agent.bound-fraction"),
            ("bound-fraction = nan", "agent.bound-fraction"),
            ("bound-deg2 = -1", "agent.bound-deg2"),
        ] {
            let c =
                FileConfig::parse(&format!("[agent]\npolicy = \"calibrated\"\n{text}\n"), std::path::Path::new("t"))
                    .expect("toml");
            match AgentSettings::from_file_config(&c) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        let mut a = agent("policy = \"calibrated\"\nbound-fraction = 0.125");
        let mut io = Seen::default();
        let q1 = |slot: u64| 0.1 + (slot as f64 * 0.01).sin() * 0.2;
        for slot in 0..600 {
            a.on_link_stats(link_up(slot + 1, slot * MS));
            let f = JointFrame { q_rad: [q1(slot), 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], ..frame(slot) };
            a.on_frame(&f, slot * MS, &mut io);
            a.after_frames(&mut io);
        }
        let s = a.finish();
        // by hand: the twin 50 slots behind (the probed 50 ms), the start pose before; one joint
        // of seven moves
        let baseline =
            (0..600u64).map(|k| (q1(k) - q1(k.saturating_sub(50))).to_degrees().powi(2) / 7.0).sum::<f64>() / 600.0;
        let online = s.baseline_online_deg2.expect("measured");
        assert!((online - baseline).abs() <= 1e-12 * baseline, "online {online}, by hand {baseline}");
        assert_eq!(s.bound_fraction, Some(0.125));
        assert!((s.bound_deg2.expect("bound") - 0.125 * baseline).abs() <= 1e-12 * baseline);
        let (lo, _, hi, windows) = s.calibrated_thresholds_deg.expect("thresholds");
        assert_eq!(windows, 12);
        assert!(hi > 10.0 * lo, "the threshold left its floor once the Baseline was known: {lo} .. {hi}");
    }

    #[test]
    fn the_deadband_sender_sends_its_start_reading_then_keepalives_and_a_reading_past_its_threshold() {
        let mut a = agent("policy = \"deadband\"\nthreshold-deg = 0.3");
        let mut io = Seen::default();
        for slot in 0..100 {
            a.on_link_stats(link_up(slot + 1, slot * MS));
            // still, then at slot 80 joint 1 jumps by a degree
            let q1 = if slot < 80 { 0.1 } else { 0.1 + 1f64.to_radians() };
            let f = JointFrame { q_rad: [q1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1], ..frame(slot) };
            a.on_frame(&f, slot * MS, &mut io);
            a.after_frames(&mut io);
        }
        let kinds: Vec<(u64, u32)> = io.plans.iter().map(|p| (p.first_slot, p.kind)).collect();
        let event = rt_core::link::PlanKind::Event as u32;
        assert_eq!(kinds.first(), Some(&(0, event)), "the start reading: {kinds:?}");
        assert!(kinds.contains(&(80, event)), "the jump is sent at once: {kinds:?}");
        let keepalives = io.plans.iter().filter(|p| p.kind != event).count();
        assert_eq!(keepalives, 3, "one every 20 slots while still (20, 40, 60): {kinds:?}");
        assert!(io.plans.iter().all(|p| p.policy == PolicyId::Deadband as u32));
    }

    #[test]
    fn a_refused_publish_and_unknown_feedback_are_counted() {
        let mut a = agent("policy = \"fixed\"\nw = 70\nn = 2");
        let mut io = Seen { refuse: true, ..Seen::default() };
        run(&mut a, &mut io, 0..300);
        let mut fb = LinkFeedback::new(FeedbackKind::AsOf);
        fb.kind = 999;
        a.on_feedback(&fb);
        let s = a.finish();
        assert_eq!(s.ipc.plans_unpublished, io.plans.len() as u64);
        assert!(s.ipc.plans_unpublished > 0);
        assert_eq!(s.ipc.feedback_unknown, 1);
    }
}
