//! An event-triggered sender over a recorded trajectory, walked slot by slot: the device's
//! [`DeadbandSender`] decides per reading, each reading it sends is a one-slot segment through the
//! channel, and the twin closes and shows them by the live twin's rule ([`SegmentAssembler`],
//! [`Display`]). The tuned deadband ([`crate::baselines::deadband_guarded`]) walks a whole session
//! with one threshold; the learned event-triggered sender ([`crate::event_env`]) walks it a
//! period at a time and changes the threshold and redundancy between periods.
//!
//! Beside what the twin shows, it keeps what the device can know ([`PeriodMeter`]): the error of
//! its own mirror of the twin against the readings, the arm's speed, what it sent, and the share
//! of its samples lost, learnt one round trip after each was sent (the twin's receive reports).

use crate::env::EnvConfig;
use crate::policy::deadband::{DeadbandGuard, DeadbandSender};
use crate::policy::event_trigger::{LossMeter, PeriodMeter, PeriodView};
use codesign::assembler::{SampleMeta, SegmentAssembler};
use codesign::channel::{Channel, Delivery};
use codesign::display::Display;
use codesign::predict::Predictor;
use codesign::sampling::SegmentPlan;
use codesign::JOINTS;
use std::collections::VecDeque;
use std::sync::Arc;

/// When the device learns a reading's fate (the twin's receive report).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReportTiming {
    /// One typical round trip after the send: the evaluation's, an idealisation (the live twin
    /// cannot report a reading it never heard of before a later one closes it).
    RoundTrip,
    /// As the live twin reports: when it closes the reading's segment (on arrival; a lost one
    /// when a later reading closes it empty), one typical feedback delay later.
    TwinCloses,
}

/// The sender, its channel and the twin over one trajectory.
pub struct SenderSim<P: Predictor> {
    traj: Arc<[[f64; JOINTS]]>,
    cfg: EnvConfig,
    sender: DeadbandSender<P>,
    display: Display<P>,
    assembler: SegmentAssembler,
    channel: Channel,
    in_flight: VecDeque<(u64, SampleMeta, [f64; JOINTS])>,
    missing: Vec<bool>,
    /// A live session's losses replayed ([`SenderSim::losing_at`]): the readings sent in these
    /// slots are lost, every other one arrives (the channel still draws its delay).
    lost_at: Option<std::collections::BTreeSet<u64>>,
    timing: ReportTiming,
    /// [`ReportTiming::TwinCloses`]: (segment id, slot) of the readings whose close is to come.
    awaiting_close: VecDeque<(u64, u64)>,
    feedback_slots: u64,
    sent: u64,
    shown: Vec<[f64; JOINTS]>,
    next_slot: u64,
    round_trip_slots: u64,
    /// (slot the device learns the fate, slot of the reading, lost): receive reports on their way back.
    reports: VecDeque<(u64, u64, bool)>,
    loss: LossMeter,
    meter: PeriodMeter,
    /// Readings the channel lost (or delivered too late), the slot of the last that arrived,
    /// and the longest run of slots between two that arrived.
    lost: u64,
    last_arrived: u64,
    longest_gap: u64,
}

impl<P: Predictor> core::fmt::Debug for SenderSim<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("SenderSim").field("slot", &self.next_slot).field("sent", &self.sent).finish()
    }
}

impl<P: Predictor + Clone> SenderSim<P> {
    /// A session over `traj` with a sender at `threshold_deg` and `guard`; the readings of the
    /// `missing` slots do not exist (a live session's lost states), so they are never sent.
    pub fn new(
        traj: Arc<[[f64; JOINTS]]>,
        cfg: &EnvConfig,
        predictor: &P,
        threshold_deg: f64,
        guard: DeadbandGuard,
        missing: &[bool],
    ) -> Self {
        let sender = DeadbandSender::new(cfg.twin, predictor.clone(), threshold_deg, 0, traj[0]).with_guard(guard);
        let display = if cfg.start_known {
            Display::with_start(cfg.twin, predictor.clone(), 0, traj[0])
        } else {
            Display::new(cfg.twin, predictor.clone())
        };
        let ch = &cfg.channel;
        let round_trip_slots = [ch.forward, ch.feedback].iter().map(crate::env::typical_delay_slots).sum();
        Self {
            sender,
            display,
            assembler: SegmentAssembler::new(cfg.channel.d_max_slots, 0),
            channel: Channel::new(cfg.channel, cfg.seed),
            in_flight: VecDeque::new(),
            missing: missing.to_vec(),
            lost_at: None,
            timing: ReportTiming::RoundTrip,
            awaiting_close: VecDeque::new(),
            feedback_slots: crate::env::typical_delay_slots(&ch.feedback),
            sent: 0,
            shown: Vec::with_capacity(traj.len()),
            next_slot: 0,
            round_trip_slots,
            reports: VecDeque::new(),
            loss: LossMeter::default(),
            meter: PeriodMeter::default(),
            lost: 0,
            last_arrived: 0,
            longest_gap: 0,
            traj,
            cfg: *cfg,
        }
    }
}

impl<P: Predictor> SenderSim<P> {
    /// The channel's losses replaced by a live session's (slots from the trajectory's start):
    /// the readings sent in `slots` are lost, no other (their delays are still drawn). A live
    /// session held to this run then differs from it only by the loop, not by which readings
    /// the dice took.
    pub fn losing_at(mut self, slots: impl IntoIterator<Item = u64>) -> Self {
        self.lost_at = Some(slots.into_iter().collect());
        self
    }

    /// When the device learns each reading's fate (default [`ReportTiming::RoundTrip`]).
    pub fn reporting(mut self, timing: ReportTiming) -> Self {
        self.timing = timing;
        self
    }

    /// Slots in the trajectory.
    pub fn len_slots(&self) -> u64 {
        self.traj.len() as u64
    }

    /// The next slot to walk.
    pub fn next_slot(&self) -> u64 {
        self.next_slot
    }

    /// Whether every slot has been walked.
    pub fn done(&self) -> bool {
        self.next_slot >= self.len_slots()
    }

    /// The sender (to change its threshold or guard between slots).
    pub fn sender_mut(&mut self) -> &mut DeadbandSender<P> {
        &mut self.sender
    }

    /// Slots between the twin showing a pose and the device learning what it showed (one
    /// typical feedback delay).
    pub fn feedback_slots(&self) -> u64 {
        self.feedback_slots
    }

    /// Readings sent so far.
    pub fn sent(&self) -> u64 {
        self.sent
    }

    /// Readings sent that never reached the twin in time.
    pub fn lost(&self) -> u64 {
        self.lost
    }

    /// The longest run of slots between two readings that reached the twin (from slot 0, and
    /// up to the last slot walked): how long the twin went without news.
    pub fn longest_gap_slots(&self) -> u64 {
        self.longest_gap.max(self.next_slot.saturating_sub(self.last_arrived))
    }

    /// The share of samples lost as the device knows it (receive reports back so far, recent
    /// ones weighted most; late samples count as lost, as the twin drops them).
    pub fn measured_loss(&self) -> f64 {
        self.loss.loss()
    }

    /// What the device saw since the last call, over `slots` slots (a learned sender's period).
    pub fn take_period(&mut self, slots: u64) -> PeriodView {
        self.meter.take(slots, self.loss.loss())
    }

    /// The trajectory.
    pub fn truth(&self) -> &[[f64; JOINTS]] {
        &self.traj
    }

    /// What the twin showed in each slot walked so far (NaN before it showed anything).
    pub fn shown(&self) -> &[[f64; JOINTS]] {
        &self.shown
    }

    /// Walks the slots up to `end` (exclusive, clipped to the trajectory).
    pub fn walk_to(&mut self, end: u64) {
        let end = end.min(self.len_slots());
        while self.next_slot < end {
            self.walk_one();
        }
    }

    fn walk_one(&mut self) {
        let slot = self.next_slot;
        let q = self.traj[slot as usize];
        let announce = slot == 0 && !self.cfg.start_known;
        let seen = !self.missing.get(slot as usize).copied().unwrap_or(false);
        let mirror = self.sender.mirror_shown(slot);
        let send = seen && (announce || self.sender.on_reading(slot, &q));
        if seen {
            self.meter.on_reading(slot, &q, &mirror, send);
        }
        if send {
            let meta = SampleMeta { segment_id: self.sent, first_slot: slot, plan: SegmentPlan::ONE, index: 0 };
            let delivery = match &self.lost_at {
                Some(lost) => self.channel.forward_lost_as(slot, lost.contains(&slot)),
                None => self.channel.forward(slot),
            };
            if let Delivery::Arrives(at) = delivery {
                let i = self.in_flight.partition_point(|(a, _, _)| *a <= at);
                self.in_flight.insert(i, (at, meta, q));
                self.longest_gap = self.longest_gap.max(slot - self.last_arrived);
                self.last_arrived = slot;
            } else {
                self.lost += 1;
            }
            match self.timing {
                ReportTiming::RoundTrip => self.reports.push_back((
                    slot + self.round_trip_slots,
                    slot,
                    !matches!(delivery, Delivery::Arrives(_)),
                )),
                ReportTiming::TwinCloses => self.awaiting_close.push_back((self.sent, slot)),
            }
            self.sent += 1;
        }
        while self.reports.front().is_some_and(|(known, _, _)| *known <= slot) {
            if let Some((_, sent_slot, lost)) = self.reports.pop_front() {
                self.loss.on_report(1, u32::from(!lost));
                if lost {
                    let _ = self.sender.on_lost(sent_slot);
                }
            }
        }
        while self.in_flight.front().is_some_and(|(at, _, _)| *at <= slot) {
            if let Some((_, meta, q)) = self.in_flight.pop_front() {
                self.assembler.on_sample(meta, q, slot);
            }
        }
        while let Some(c) = self.assembler.due(slot, 0) {
            if self.timing == ReportTiming::TwinCloses {
                self.report_close(&c, slot);
            }
            self.display.push(c);
        }
        self.shown.push(self.display.show(slot).unwrap_or([f64::NAN; JOINTS]));
        self.next_slot = slot + 1;
    }

    /// The twin's report of the close `c` made in `slot`, on its way back to the device.
    fn report_close(&mut self, c: &codesign::assembler::ClosedSegment, slot: u64) {
        while self.awaiting_close.front().is_some_and(|(id, _)| *id < c.segment.index) {
            self.awaiting_close.pop_front();
        }
        if self.awaiting_close.front().is_some_and(|(id, _)| *id == c.segment.index) {
            if let Some((_, sent_slot)) = self.awaiting_close.pop_front() {
                let arrived = c.known && c.arrived.first() == Some(&true);
                self.reports.push_back((slot + self.feedback_slots, sent_slot, !arrived));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::channel::ChannelConfig;
    use codesign::predict::LinearExtrapolation;
    use codesign::twin::TwinConfig;

    /// A swing of every joint: a deadband at 0.3 deg sends every few dozen slots.
    fn swing() -> Arc<[[f64; JOINTS]]> {
        (0..3000).map(|i| core::array::from_fn(|j| 0.4 * (i as f64 * 2e-3 * (1.0 + 0.2 * j as f64)).sin())).collect()
    }

    fn sim(traj: &Arc<[[f64; JOINTS]]>) -> SenderSim<LinearExtrapolation> {
        let cfg = EnvConfig::new(ChannelConfig::table2(), TwinConfig::default(), 3);
        SenderSim::new(traj.clone(), &cfg, &LinearExtrapolation::default(), 0.3, DeadbandGuard::NONE, &[])
    }

    /// The slots readings were sent in, and the first slot the device knew of a loss.
    fn walk(mut s: SenderSim<LinearExtrapolation>) -> (Vec<u64>, Option<u64>) {
        let (mut sends, mut learned) = (Vec::new(), None);
        while !s.done() {
            let (slot, before) = (s.next_slot(), s.sent());
            s.walk_to(slot + 1);
            if s.sent() > before {
                sends.push(slot);
            }
            if learned.is_none() && s.measured_loss() > 0.0 {
                learned = Some(slot);
            }
        }
        (sends, learned)
    }

    #[test]
    fn a_lost_reading_is_learned_of_one_round_trip_after_or_when_the_twin_closes_it() {
        let traj = swing();
        let (sends, none) = walk(sim(&traj));
        assert_eq!(none, None, "nothing lost, nothing learned");
        assert!(sends.len() > 20, "the swing makes the deadband send: {}", sends.len());
        // the fifth reading lost; without a resync the sender sends the same readings after it
        let (lost, next) = (sends[5], sends[6]);
        let (same, round_trip) = walk(sim(&traj).losing_at([lost]));
        assert_eq!(same, sends);
        assert_eq!(round_trip, Some(lost + 100), "50 ms each way");
        let (_, closes) = walk(sim(&traj).losing_at([lost]).reporting(ReportTiming::TwinCloses));
        // the twin hears of the lost one when the next arrives (50 ms on), closes it empty then,
        // and its report takes 50 ms back
        assert_eq!(closes, Some(next + 100));
        assert!(next > lost, "a later reading");
    }
}
