//! The predictive deadband (dead-reckoning) sender's decision, shared by the offline evaluation
//! and the live agent: the device runs the twin's predictor on what it has sent and sends a
//! reading when that prediction is off by more than the threshold on any joint.

use codesign::predict::Predictor;
use codesign::reconstruct::Point;
use codesign::sampling::{Segment, SegmentPlan};
use codesign::twin::{Twin, TwinConfig};
use codesign::JOINTS;
use std::collections::VecDeque;

/// Slots held beyond what the predictor reads, for a resynchronising sender's rebuild.
const RESYNC_MARGIN_SLOTS: u64 = 256;

/// What a real event-triggered sender adds to the bare threshold, so that a lost update is not
/// lost for good: a heartbeat (a reading at the latest `max_silence_slots` after the last one),
/// redundancy (each triggered reading followed by `copies - 1` more, the fresh reading of each
/// following slot) and resynchronisation (a reading the twin's receive report says was lost is
/// taken out of the sender's mirror, so the mirror shows what the twin shows and the next reading
/// off it by more than the threshold is sent).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DeadbandGuard {
    /// Longest silence, slots (`None`: no heartbeat).
    pub max_silence_slots: Option<u64>,
    /// Readings sent per trigger, at least 1.
    pub copies: u32,
    /// Rebuild the mirror without the readings reported lost ([`DeadbandSender::on_lost`]).
    pub resync: bool,
}

impl DeadbandGuard {
    /// The bare threshold sender: no heartbeat, one reading per trigger.
    pub const NONE: Self = Self { max_silence_slots: None, copies: 1, resync: false };

    /// A heartbeat every `max_silence_slots` and a mirror resynchronised from the receive
    /// reports, one reading per trigger: recovery from a loss one round trip after it, instead of
    /// copies sent in advance against it.
    pub fn resynced(max_silence_slots: u64) -> Self {
        Self { max_silence_slots: Some(max_silence_slots.max(1)), copies: 1, resync: true }
    }

    /// Redundancy from the measured loss: the fewest copies for which all of them are lost with
    /// probability at most `residual` when each is lost with probability `loss`, and a heartbeat
    /// every `max_silence_slots`.
    pub fn for_loss(loss: f64, residual: f64, max_silence_slots: u64) -> Self {
        let copies = if loss <= 0.0 || loss >= 1.0 || residual <= 0.0 || residual >= 1.0 {
            1
        } else {
            (residual.ln() / loss.ln()).ceil().clamp(1.0, 16.0) as u32
        };
        Self { max_silence_slots: Some(max_silence_slots.max(1)), copies, resync: false }
    }
}

/// The sender's model of the twin (as if every reading it sent arrived at once, less those
/// reported lost when it resynchronises) and its threshold.
pub struct DeadbandSender<P: Predictor> {
    mirror: Twin<P>,
    /// With `guard.resync`: the readings the mirror holds, oldest first, spanning at least what
    /// the predictor reads, and the reading before them (the twin has it: its fate was known
    /// long before it left the span).
    held: VecDeque<Point>,
    anchor: Point,
    threshold_rad: f64,
    start_slot: u64,
    sent: u64,
    guard: DeadbandGuard,
    last_sent_slot: u64,
    copies_due: u32,
}

impl<P: Predictor> core::fmt::Debug for DeadbandSender<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("DeadbandSender").field("threshold_rad", &self.threshold_rad).field("sent", &self.sent).finish()
    }
}

impl<P: Predictor> DeadbandSender<P> {
    /// A sender that starts at `start_slot` with the arm at `start_q` (which the twin knows).
    pub fn new(cfg: TwinConfig, predictor: P, threshold_deg: f64, start_slot: u64, start_q: [f64; JOINTS]) -> Self {
        Self {
            mirror: Twin::new(cfg, predictor, start_slot, start_q),
            held: VecDeque::new(),
            anchor: Point { slot: start_slot, q: start_q },
            threshold_rad: threshold_deg.to_radians(),
            start_slot,
            sent: 0,
            guard: DeadbandGuard::NONE,
            last_sent_slot: start_slot,
            copies_due: 0,
        }
    }

    /// The same sender with a heartbeat and redundancy.
    pub fn with_guard(mut self, guard: DeadbandGuard) -> Self {
        self.guard = DeadbandGuard { copies: guard.copies.max(1), ..guard };
        self
    }

    /// A new threshold from the next reading on (a learned sender sets one per period).
    pub fn set_threshold_deg(&mut self, threshold_deg: f64) {
        self.threshold_rad = threshold_deg.to_radians();
    }

    /// A new heartbeat and redundancy from the next trigger on (copies already due are sent).
    pub fn set_guard(&mut self, guard: DeadbandGuard) {
        self.guard = DeadbandGuard { copies: guard.copies.max(1), ..guard };
    }

    /// What the sender's mirror of the twin shows for `slot` before the reading is taken in.
    pub fn mirror_shown(&self, slot: u64) -> [f64; JOINTS] {
        self.mirror.shown(slot)
    }

    /// The reading of `slot`: whether it is sent (the mirror then takes it in).
    pub fn on_reading(&mut self, slot: u64, q: &[f64; JOINTS]) -> bool {
        if slot <= self.start_slot {
            return false;
        }
        let send = if self.copies_due > 0 {
            self.copies_due -= 1;
            true
        } else if self.mirror.shown(slot).iter().zip(q.iter()).any(|(p, a)| (p - a).abs() > self.threshold_rad) {
            self.copies_due = self.guard.copies - 1;
            true
        } else {
            self.guard.max_silence_slots.is_some_and(|m| slot - self.last_sent_slot >= m)
        };
        if send {
            let seg = Segment { index: self.sent, start_slot: slot, plan: SegmentPlan::ONE };
            self.mirror.close_segment(&seg, &[Point { slot, q: *q }]);
            self.sent += 1;
            self.last_sent_slot = slot;
            if self.guard.resync {
                self.hold(Point { slot, q: *q });
            }
        }
        send
    }

    /// The twin's receive report says the reading of `slot` never arrived: with
    /// `guard.resync`, the mirror is rebuilt from the readings it still holds, so it shows the
    /// twin's prediction without it (a reading older than the held span is not looked for).
    /// Whether it was rebuilt.
    pub fn on_lost(&mut self, slot: u64) -> bool {
        if !self.guard.resync {
            return false;
        }
        let Ok(i) = self.held.binary_search_by_key(&slot, |p| p.slot) else { return false };
        self.held.remove(i);
        self.mirror.restart(self.anchor.slot, self.anchor.q);
        let (Some(first), Some(last)) = (self.held.front(), self.held.back()) else { return true };
        let (n, span) = (self.held.len() as u32, (last.slot - first.slot + 1) as u32);
        let plan = SegmentPlan::new(span, n).unwrap_or(SegmentPlan::ONE);
        let points: Vec<Point> = self.held.iter().copied().collect();
        self.mirror.close_segment(&Segment { index: self.sent, start_slot: first.slot, plan }, &points);
        true
    }

    /// Keeps a reading sent, and lets go of the oldest while the rest still span what the
    /// predictor reads (and more, so a rebuild starts from the same slots the twin's does).
    fn hold(&mut self, p: Point) {
        self.held.push_back(p);
        let span = self.mirror.predictor().input_len() as u64 + RESYNC_MARGIN_SLOTS;
        while self.held.len() > 2 && self.held[1].slot + span <= p.slot {
            if let Some(old) = self.held.pop_front() {
                self.anchor = old;
            }
        }
    }

    /// Readings sent.
    pub fn sent(&self) -> u64 {
        self.sent
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use codesign::predict::Hold;

    /// A hold twin: what it shows is the last reading it has, so a step is sent once.
    fn sender(guard: DeadbandGuard) -> DeadbandSender<Hold> {
        DeadbandSender::new(TwinConfig::default(), Hold, 1.0, 0, [0.0; JOINTS]).with_guard(guard)
    }

    /// Slots at which a sender sends, the arm still until `jump` and then 0.1 rad (5.7 deg) away.
    fn sends(mut s: DeadbandSender<Hold>, jump: u64, slots: u64) -> Vec<u64> {
        (1..slots).filter(|&k| s.on_reading(k, &[if k >= jump { 0.1 } else { 0.0 }; JOINTS])).collect()
    }

    #[test]
    fn a_still_arm_is_sent_only_by_the_heartbeat() {
        assert!(sends(sender(DeadbandGuard::NONE), u64::MAX, 500).is_empty());
        let beat = DeadbandGuard { max_silence_slots: Some(100), copies: 1, resync: false };
        assert_eq!(sends(sender(beat), u64::MAX, 500), vec![100, 200, 300, 400]);
    }

    #[test]
    fn a_trigger_sends_its_copies_in_the_following_slots() {
        assert_eq!(sends(sender(DeadbandGuard::NONE), 50, 200), vec![50]);
        let three = DeadbandGuard { max_silence_slots: None, copies: 3, resync: false };
        assert_eq!(sends(sender(three), 50, 200), vec![50, 51, 52]);
        // the heartbeat counts from the last copy
        let both = DeadbandGuard { max_silence_slots: Some(100), copies: 2, resync: false };
        assert_eq!(sends(sender(both), 50, 300), vec![50, 51, 151, 251]);
    }

    #[test]
    fn a_reading_reported_lost_leaves_the_mirror_and_the_next_one_off_it_is_sent() {
        // the arm steps to 0.1 rad at slot 50 and stays: the bare sender sends once, and if that
        // reading is lost it never sends again (its mirror believes the twin has it)
        let arm = |k: u64| [if k >= 50 { 0.1 } else { 0.0 }; JOINTS];
        let mut bare = sender(DeadbandGuard::NONE);
        let mut resync = sender(DeadbandGuard { max_silence_slots: None, copies: 1, resync: true });
        for s in [&mut bare, &mut resync] {
            assert!((1..50).all(|k| !s.on_reading(k, &arm(k))));
            assert!(s.on_reading(50, &arm(50)));
            assert!((51..150).all(|k| !s.on_reading(k, &arm(k))));
            // the report of slot 50's reading comes back: lost
            s.on_lost(50);
        }
        assert!(!bare.on_lost(50) && !resync.on_lost(50), "a reading is let go of once");
        assert!((bare.mirror_shown(150)[0] - 0.1).abs() < 1e-12, "the bare sender's mirror keeps the lost reading");
        assert!((150..300).all(|k| !bare.on_reading(k, &arm(k))));
        assert_eq!(resync.mirror_shown(150)[0], 0.0, "the resynchronised mirror shows what the twin has");
        assert!(resync.on_reading(150, &arm(150)), "the next reading is off the twin: sent");
        assert!((151..300).all(|k| !resync.on_reading(k, &arm(k))), "and once it arrived, nothing more");
        // a report of a reading never sent (or long gone) changes nothing
        assert!(!resync.on_lost(7));
        assert!((resync.mirror_shown(300)[0] - 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_resynchronising_sender_holds_a_bounded_span_of_readings() {
        let mut s = sender(DeadbandGuard { max_silence_slots: Some(1), copies: 1, resync: true });
        for k in 1..20_000 {
            assert!(s.on_reading(k, &[k as f64 * 1e-6; JOINTS]), "the heartbeat of 1 sends every slot");
        }
        let span = Hold.input_len() as u64 + RESYNC_MARGIN_SLOTS;
        assert!(s.held.len() as u64 <= span + 2, "held {}", s.held.len());
        // losing the newest reading rebuilds the mirror from the rest: it shows the one before
        s.on_lost(19_999);
        assert!((s.mirror_shown(20_000)[0] - 19_998.0 * 1e-6).abs() < 1e-12);
    }

    #[test]
    fn redundancy_follows_the_loss() {
        assert_eq!(DeadbandGuard::for_loss(0.0, 1e-3, 100).copies, 1);
        assert_eq!(DeadbandGuard::for_loss(0.01, 1e-3, 100).copies, 2);
        assert_eq!(DeadbandGuard::for_loss(0.1, 1e-3, 100).copies, 3);
        assert_eq!(DeadbandGuard::for_loss(0.3, 1e-3, 100).copies, 6);
        assert_eq!(DeadbandGuard::for_loss(0.1, 1e-3, 0).max_silence_slots, Some(1));
    }
}
