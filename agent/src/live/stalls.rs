//! The machine's disturbances of the arm, as the frames show them: a stall of rt-core that lost
//! [`STALL_STATES`] states or more (a gap in the frames' slots) or a reflex (the arm stopped).
//! The twin then tracks a jump or a sudden stop, and the samples held up by the same stall
//! arrive stale, so the error of the segments (and windows) that see one, or lie within
//! [`REACH_SLOTS`] after it, says more about the host than about the policy. The agent counts
//! them apart, so that a summary can give the error with and without them (the live tests leave
//! out the same slots). A state or two lost is a straight line through the gap: not a
//! disturbance.

use std::collections::VecDeque;

/// States lost in one gap that make it a stall (5 ms of the arm's motion unseen).
pub const STALL_STATES: u64 = 5;

/// Slots after a stall that still count as disturbed (the stale samples, the twin's catch-up).
pub const REACH_SLOTS: u64 = 200;

/// Spans held at most: a display that never advances (a silent twin) cannot grow the list; past
/// it, the newest two spans are merged (more slots count as disturbed, never fewer).
const SPANS_MAX: usize = 256;

/// Slots a span is kept after its last: the display may step back a little (a new twin session
/// starts from its first report), never by more than the truth the mirror keeps.
const KEEP_SLOTS: u64 = 1 << 16;

/// The disturbed spans not long passed by the display.
#[derive(Debug, Default)]
pub struct Stalls {
    /// (first, last) slot disturbed, in slot order, not overlapping.
    spans: VecDeque<(u64, u64)>,
    /// Stalls of rt-core seen (gaps of [`STALL_STATES`] states or more).
    pub stalls: u64,
    /// States lost in those stalls.
    pub states_lost: u64,
    /// Frames with the reflex flag.
    pub reflex_frames: u64,
}

impl Stalls {
    /// A frame of `slot` after the frame of `prev` (`None`: the first); `reflex`: the arm
    /// stopped with a reflex in it.
    pub fn on_frame(&mut self, prev: Option<u64>, slot: u64, reflex: bool) {
        let lost = prev.map_or(0, |p| slot.saturating_sub(p + 1));
        if lost >= STALL_STATES {
            self.stalls += 1;
            self.states_lost += lost;
            self.push(slot - lost, slot + REACH_SLOTS);
        }
        if reflex {
            self.reflex_frames += 1;
            self.push(slot, slot + REACH_SLOTS);
        }
    }

    fn push(&mut self, first: u64, last: u64) {
        match self.spans.back_mut() {
            Some(b) if first <= b.1.saturating_add(1) => b.1 = b.1.max(last),
            _ => self.spans.push_back((first, last)),
        }
        if self.spans.len() > SPANS_MAX {
            if let Some((_, last)) = self.spans.pop_back() {
                if let Some(b) = self.spans.back_mut() {
                    b.1 = b.1.max(last);
                }
            }
        }
    }

    /// Whether `slot` is disturbed. Spans that ended [`KEEP_SLOTS`] before `slot` are forgotten
    /// (the display asks in increasing order, stepping back by less than that).
    pub fn disturbs(&mut self, slot: u64) -> bool {
        while self.spans.front().is_some_and(|s| s.1.saturating_add(KEEP_SLOTS) < slot) {
            self.spans.pop_front();
        }
        self.spans.iter().any(|s| s.0 <= slot && slot <= s.1)
    }

    /// Spans held (bounded by [`SPANS_MAX`]).
    pub fn held(&self) -> usize {
        self.spans.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gap_of_five_states_or_more_disturbs_it_and_the_next_200_slots_and_a_smaller_one_does_not() {
        let mut s = Stalls::default();
        let mut prev = None;
        for slot in (0..100).chain(104..200).chain(206..2000) {
            s.on_frame(prev, slot, false);
            prev = Some(slot);
        }
        assert_eq!((s.stalls, s.states_lost), (1, 6), "the 3-state gap is not a stall, the 6-state one is");
        let disturbed: Vec<u64> = (0..2000).filter(|&k| s.disturbs(k)).collect();
        assert_eq!(disturbed.first(), Some(&200), "from the first lost state");
        assert_eq!(disturbed.last(), Some(&(206 + REACH_SLOTS)));
        assert_eq!(disturbed.len() as u64, 6 + 1 + REACH_SLOTS);
        assert!(s.disturbs(300), "a step back is still answered");
        assert!(!s.disturbs(206 + REACH_SLOTS + KEEP_SLOTS + 1));
        assert_eq!(s.held(), 0, "long passed spans are forgotten");
    }

    #[test]
    fn a_reflex_disturbs_and_overlapping_spans_merge() {
        let mut s = Stalls::default();
        s.on_frame(Some(99), 100, true);
        s.on_frame(Some(100), 150, false); // 49 lost, inside the reflex's reach
        assert_eq!((s.reflex_frames, s.stalls, s.held()), (1, 1, 1));
        assert!(!s.disturbs(99));
        assert!(s.disturbs(100) && s.disturbs(150 + REACH_SLOTS));
        assert!(!s.disturbs(151 + REACH_SLOTS));
    }

    #[test]
    fn spans_stay_bounded_when_the_display_never_advances_and_none_is_lost() {
        let mut s = Stalls::default();
        let mut prev = None;
        // 10,000 stalls, each followed by 250 frames (past the reach: spans of their own)
        for k in 0..10_000u64 {
            for slot in 1000 * k..1000 * k + 250 {
                s.on_frame(prev, slot, false);
                prev = Some(slot);
            }
        }
        assert_eq!(s.stalls, 9_999);
        assert_eq!(s.held(), SPANS_MAX);
        // every stall's slots still count, merged or not
        // the first stall lost 250..1000; the last frames came 250 after the last stall began
        assert!(!s.disturbs(249) && s.disturbs(250) && s.disturbs(5_000_000));
        assert!(s.disturbs(9_999_200) && !s.disturbs(9_999_201));
    }
}
