//! What the device knows of the tracking error, and from when: the state the policy sees.
//!
//! The device learns e(k) from the twin's receive reports: with the reports of segments 0..=k in
//! hand (they come in order; each feedback datagram repeats the last few, and a gap is asked for
//! again) it re-runs the twin and compares with the frames it recorded, once segment k is over.
//! So e(k) is known from `max(end_k, the slot the last of reports 0..=k arrived)`, and the policy
//! deciding at slot t sees the newest e(k) known by t: the same rule offline (where the arrival
//! slots are modelled with the channel) and live (where they are observed).

use crate::channel::{Channel, Delivery};
use std::collections::VecDeque;

#[derive(Debug, Clone, Copy)]
struct Entry {
    end_slot: u64,
    report_at: Option<u64>,
    error_deg2: Option<f64>,
}

/// Per segment: when its report arrived, when it ended, its error; and the newest error known
/// at a slot.
#[derive(Debug, Clone, Default)]
pub struct ErrorLedger {
    first: u64,
    entries: VecDeque<Entry>,
    /// Reports 0..=k are all in from this slot on (for the prefix walked so far).
    prefix_reports_at: u64,
    /// Entries from `first` up to here are available (prefix walked).
    walked: usize,
    newest: Option<(u64, f64)>,
}

impl ErrorLedger {
    /// An empty ledger starting at segment `first`.
    pub fn new(first: u64) -> Self {
        Self { first, ..Self::default() }
    }

    fn entry(&mut self, k: u64) -> Option<&mut Entry> {
        if k < self.first {
            return None;
        }
        let i = (k - self.first) as usize;
        while self.entries.len() <= i {
            self.entries.push_back(Entry { end_slot: u64::MAX, report_at: None, error_deg2: None });
        }
        self.entries.get_mut(i)
    }

    /// Segment `k` ends at `end_slot` (exclusive).
    pub fn segment(&mut self, k: u64, end_slot: u64) {
        if let Some(e) = self.entry(k) {
            e.end_slot = end_slot;
        }
    }

    /// The report of segment `k` reached the device in `slot` (the first arrival counts).
    pub fn report(&mut self, k: u64, slot: u64) {
        if let Some(e) = self.entry(k) {
            e.report_at = Some(e.report_at.map_or(slot, |s| s.min(slot)));
        }
    }

    /// Whether the report of `k` is in.
    pub fn has_report(&self, k: u64) -> bool {
        k >= self.first && self.entries.get((k - self.first) as usize).is_some_and(|e| e.report_at.is_some())
    }

    /// e(k), deg^2 (`None`: it cannot be known, e.g. before the twin's anchor).
    pub fn error(&mut self, k: u64, error_deg2: Option<f64>) {
        if let Some(e) = self.entry(k) {
            e.error_deg2 = error_deg2.or(Some(f64::NAN));
        }
    }

    /// The newest error known at `slot` and its segment: the policy's state.
    pub fn state_at(&mut self, slot: u64) -> Option<(u64, f64)> {
        while let Some(e) = self.entries.get(self.walked).copied() {
            let (Some(report_at), Some(err)) = (e.report_at, e.error_deg2) else { break };
            let at = self.prefix_reports_at.max(report_at);
            if at.max(e.end_slot) > slot {
                break;
            }
            self.prefix_reports_at = at;
            if err.is_finite() {
                self.newest = Some((self.first + self.walked as u64, err));
            }
            self.walked += 1;
        }
        // keep the walked prefix short: it is never read again
        while self.walked > 64 {
            self.entries.pop_front();
            self.first += 1;
            self.walked -= 1;
        }
        self.newest
    }
}

/// The offline model of the feedback path: one feedback datagram per close carrying the last
/// `redundancy` reports, each datagram's fate drawn from its own seeded channel; a report lost in
/// every datagram that carried it is asked for again and arrives a round trip after the next
/// datagram that got through (the live bridge does that).
#[derive(Debug, Clone)]
pub struct FeedbackModel {
    channel: Channel,
    redundancy: u64,
    round_trip_slots: u64,
    unreported: VecDeque<u64>,
}

impl FeedbackModel {
    /// The model; `channel` draws each feedback datagram's delay and loss.
    pub fn new(channel: Channel, redundancy: u32, round_trip_slots: u64) -> Self {
        Self { channel, redundancy: u64::from(redundancy.max(1)), round_trip_slots, unreported: VecDeque::new() }
    }

    /// The twin closed segment `k` in `slot` and sent its feedback datagram: records in `ledger`
    /// when reports arrive.
    pub fn on_close(&mut self, k: u64, slot: u64, ledger: &mut ErrorLedger) {
        self.unreported.push_back(k);
        let Delivery::Arrives(at) = self.channel.feedback(slot) else { return };
        let oldest_carried = k.saturating_sub(self.redundancy - 1);
        while let Some(&i) = self.unreported.front() {
            // carried by this datagram, or asked for again once it shows the gap
            let arrival = if i >= oldest_carried { at } else { at + self.round_trip_slots };
            ledger.report(i, arrival);
            self.unreported.pop_front();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::channel::{ChannelConfig, DelayModel, LossModel};

    #[test]
    fn the_state_is_the_newest_error_whose_segment_ended_and_whose_reports_are_in() {
        let mut l = ErrorLedger::new(0);
        for k in 0..4 {
            l.segment(k, 50 * (k + 1));
        }
        l.error(0, Some(1.0));
        l.error(1, Some(2.0));
        l.error(2, Some(3.0));
        l.report(0, 120);
        l.report(2, 200);
        assert_eq!(l.state_at(119), None);
        assert_eq!(l.state_at(130), Some((0, 1.0)));
        assert_eq!(l.state_at(300), Some((0, 1.0)), "report 1 missing: 2 cannot be re-run either");
        l.report(1, 310);
        assert_eq!(l.state_at(309), Some((0, 1.0)));
        assert_eq!(l.state_at(310), Some((2, 3.0)));
    }

    #[test]
    fn an_unknowable_error_is_skipped() {
        let mut l = ErrorLedger::new(5);
        l.segment(5, 10);
        l.segment(6, 20);
        l.error(5, None);
        l.error(6, Some(0.5));
        l.report(5, 1);
        l.report(6, 1);
        assert_eq!(l.state_at(25), Some((6, 0.5)));
    }

    #[test]
    fn lost_feedback_is_covered_by_the_next_datagram_or_asked_again() {
        let cfg = ChannelConfig {
            forward: DelayModel::Constant { ms: 5.0 },
            feedback: DelayModel::Constant { ms: 5.0 },
            d_max_slots: 10,
            loss: LossModel::None,
            feedback_loss: LossModel::Bernoulli { p: 0.5 },
        };
        let mut m = FeedbackModel::new(Channel::new(cfg, 3), 2, 10);
        let mut l = ErrorLedger::new(0);
        for k in 0..200 {
            m.on_close(k, 10 * k, &mut l);
        }
        let known = (0..200).filter(|k| l.has_report(*k)).count();
        assert!(known > 190, "{known}: all but the last few are in");
    }
}
