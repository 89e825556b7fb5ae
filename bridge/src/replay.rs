//! A sliding replay window over sequence numbers, as WireGuard and IPsec (RFC 6479) keep: the
//! highest number seen and a bitmap of the `WINDOW` below it. A number is accepted once; one
//! older than the window is refused. Only authenticated datagrams may update it.

/// Sequence numbers remembered below the highest.
pub const WINDOW: u64 = 4096;
const WORDS: usize = (WINDOW / 64) as usize;

/// The window of one direction of one session.
#[derive(Debug, Clone)]
pub struct ReplayWindow {
    highest: u64,
    bits: [u64; WORDS],
}

impl Default for ReplayWindow {
    fn default() -> Self {
        Self { highest: 0, bits: [0; WORDS] }
    }
}

impl ReplayWindow {
    /// Whether `seq` would be accepted (sequence numbers start at 1).
    pub fn check(&self, seq: u64) -> bool {
        if seq == 0 {
            return false;
        }
        if seq > self.highest {
            return true;
        }
        let back = self.highest - seq;
        back < WINDOW && !self.bit(seq)
    }

    fn bit(&self, seq: u64) -> bool {
        let i = (seq % WINDOW) as usize;
        self.bits[i / 64] & (1 << (i % 64)) != 0
    }

    fn set(&mut self, seq: u64, on: bool) {
        let i = (seq % WINDOW) as usize;
        if on {
            self.bits[i / 64] |= 1 << (i % 64);
        } else {
            self.bits[i / 64] &= !(1 << (i % 64));
        }
    }

    /// Checks and records `seq`; false if it is a replay or too old.
    pub fn accept(&mut self, seq: u64) -> bool {
        if !self.check(seq) {
            return false;
        }
        if seq > self.highest {
            let advance = seq - self.highest;
            if advance >= WINDOW {
                self.bits = [0; WORDS];
            } else {
                for s in self.highest + 1..seq {
                    self.set(s, false);
                }
            }
            self.highest = seq;
        }
        self.set(seq, true);
        true
    }

    /// The highest accepted.
    pub fn highest(&self) -> u64 {
        self.highest
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_number_is_accepted_once_in_any_order_within_the_window() {
        let mut w = ReplayWindow::default();
        assert!(!w.accept(0), "0 is never valid");
        assert!(w.accept(5));
        assert!(w.accept(3), "reordered, within the window");
        assert!(!w.accept(3), "replayed");
        assert!(!w.accept(5));
        assert!(w.accept(4));
        assert!(w.accept(5000));
        assert!(!w.accept(5000 - WINDOW), "older than the window");
        assert!(w.accept(5000 - WINDOW + 1));
        assert!(w.accept(3 * WINDOW + 4999), "a jump far ahead clears the bitmap");
        assert!(!w.accept(5000));
    }

    #[test]
    fn against_a_model() {
        use std::collections::HashSet;
        let mut w = ReplayWindow::default();
        let mut seen = HashSet::new();
        let mut highest = 0u64;
        let mut x = 12345u64;
        for _ in 0..20_000 {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let seq = (highest + 64).saturating_sub((x >> 33) % 5000).max(1);
            let expect = !seen.contains(&seq) && (seq > highest || highest - seq < WINDOW);
            assert_eq!(w.accept(seq), expect, "seq {seq} highest {highest}");
            if expect {
                seen.insert(seq);
                highest = highest.max(seq);
            }
        }
    }
}
