//! What the page is told: per session, each pose as the twin streamed it, plus two figures the
//! twin can know on its own host: the load (samples accepted per slot over the last second:
//! packets over slots, time-weighted) and the per-joint error of what it showed against the
//! true arm, where the true arm is known (a received reading, one delay after the fact).
//!
//! The error at the ghost's slot g is (shown(g) - q(g))^2 per joint in deg^2, shown(g)
//! interpolated linearly between the two shown poses around g; none when g is older than the
//! shown poses kept (5 s) or newer than the newest shown.

use crate::viewer::Pose;
use serde_json::{json, Value};
use std::collections::{HashMap, VecDeque};

/// Shown poses kept per session (5 s at the default 100 Hz).
const SHOWN_KEPT: usize = 512;
/// The load's window, slots.
const LOAD_WINDOW_SLOTS: u64 = 1000;
/// A session with no pose for this long leaves the list, ns.
pub const SESSION_GONE_NS: u64 = 2_000_000_000;

#[derive(Debug, Default)]
struct SessionView {
    shown: VecDeque<(u64, [f64; 7])>,
    /// (slot, samples accepted) of recent poses, for the load.
    counts: VecDeque<(u64, u64)>,
    last_ghost_slot: Option<u64>,
    last_seen_ns: u64,
    last: Option<Pose>,
}

impl SessionView {
    fn shown_at(&self, g: u64) -> Option<[f64; 7]> {
        let after = self.shown.iter().position(|(s, _)| *s >= g)?;
        let (sb, qb) = self.shown[after];
        if sb == g {
            return Some(qb);
        }
        let (sa, qa) = *self.shown.get(after.checked_sub(1)?)?;
        let f = (g - sa) as f64 / (sb - sa) as f64;
        Some(core::array::from_fn(|j| qa[j] + f * (qb[j] - qa[j])))
    }

    fn load(&self) -> Option<f64> {
        let (s1, n1) = *self.counts.back()?;
        let (s0, n0) = *self.counts.front()?;
        (s1 > s0).then(|| n1.saturating_sub(n0) as f64 / (s1 - s0) as f64)
    }
}

/// Every session's view (the web hub's state).
#[derive(Debug, Default)]
pub struct Views {
    sessions: HashMap<u64, SessionView>,
}

fn finite_or_null(q: &[f64; 7]) -> Value {
    Value::from(q.iter().map(|v| if v.is_finite() { Value::from(*v) } else { Value::Null }).collect::<Vec<_>>())
}

impl Views {
    /// Takes one pose received at `now_ns` (any monotonic clock) and returns the page's message
    /// for it; `sent_unix_ms` is when it leaves for the page (the page's staleness).
    pub fn on_pose(&mut self, p: &Pose, now_ns: u64, sent_unix_ms: f64) -> Value {
        let v = self.sessions.entry(p.session_id).or_default();
        v.last_seen_ns = now_ns;
        if v.shown.back().is_some_and(|(s, _)| p.slot < *s) || v.counts.back().is_some_and(|(s, _)| p.slot < *s) {
            // a new device session reusing the id from the start: begin again
            *v = SessionView { last_seen_ns: now_ns, ..Default::default() };
        }
        if let Some(q) = p.shown {
            v.shown.push_back((p.slot, q));
            if v.shown.len() > SHOWN_KEPT {
                v.shown.pop_front();
            }
        }
        v.counts.push_back((p.slot, p.samples_accepted));
        while v.counts.front().is_some_and(|(s, _)| p.slot.saturating_sub(*s) > LOAD_WINDOW_SLOTS) {
            v.counts.pop_front();
        }
        let mut err = Value::Null;
        if let Some((g, qg)) = p.ghost {
            if v.last_ghost_slot != Some(g) {
                if let Some(s) = v.shown_at(g) {
                    let e: [f64; 7] = core::array::from_fn(|j| (s[j] - qg[j]).to_degrees().powi(2));
                    err = json!({"slot": g, "deg2": finite_or_null(&e)});
                    v.last_ghost_slot = Some(g);
                }
            }
        }
        let load = v.load();
        v.last = Some(*p);
        json!({
            "t": "pose",
            "session": format!("{:016x}", p.session_id),
            "slot": p.slot,
            "twin_ns": p.twin_time_ns,
            "shown": p.shown.as_ref().map(finite_or_null),
            "ghost_slot": p.ghost.map(|g| g.0),
            "ghost": p.ghost.as_ref().map(|g| finite_or_null(&g.1)),
            "samples": p.samples_accepted,
            "load": load,
            "error": err,
            "sent_unix_ms": sent_unix_ms,
        })
    }

    /// Drops sessions silent for [`SESSION_GONE_NS`]; true if any left.
    pub fn expire(&mut self, now_ns: u64) -> bool {
        let before = self.sessions.len();
        self.sessions.retain(|_, v| now_ns.saturating_sub(v.last_seen_ns) <= SESSION_GONE_NS);
        self.sessions.len() != before
    }

    /// Sessions known now.
    pub fn len(&self) -> usize {
        self.sessions.len()
    }

    /// No session.
    pub fn is_empty(&self) -> bool {
        self.sessions.is_empty()
    }

    /// The session list message.
    pub fn list(&self) -> Value {
        let mut ids: Vec<_> = self.sessions.keys().copied().collect();
        ids.sort_unstable();
        let sessions: Vec<Value> = ids
            .iter()
            .map(|id| {
                let v = &self.sessions[id];
                json!({
                    "session": format!("{id:016x}"),
                    "slot": v.last.map(|p| p.slot),
                    "samples": v.last.map(|p| p.samples_accepted),
                    "load": v.load(),
                })
            })
            .collect();
        json!({"t": "sessions", "sessions": sessions})
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(slot: u64, shown: f64, ghost: Option<(u64, f64)>, samples: u64) -> Pose {
        Pose {
            session_id: 7,
            slot,
            twin_time_ns: slot * 1_000_000,
            shown: Some([shown; 7]),
            ghost: ghost.map(|(s, q)| (s, [q; 7])),
            samples_accepted: samples,
        }
    }

    #[test]
    fn the_error_is_against_what_was_shown_at_the_ghosts_slot() {
        let mut v = Views::default();
        v.on_pose(&pose(100, 0.0, None, 0), 0, 0.0);
        v.on_pose(&pose(110, 0.01, None, 1), 0, 0.0);
        // the reading of slot 105 arrives later: shown(105) = 0.005 by interpolation
        let m = v.on_pose(&pose(160, 0.2, Some((105, 0.005 + 0.001)), 2), 0, 0.0);
        let e = m["error"]["deg2"][3].as_f64().expect("an error");
        assert!((e - 0.001f64.to_degrees().powi(2)).abs() < 1e-9, "{e}");
        assert_eq!(m["error"]["slot"], 105);
        // the same reading again adds no second point
        let m = v.on_pose(&pose(170, 0.2, Some((105, 0.0)), 2), 0, 0.0);
        assert!(m["error"].is_null());
        // a reading older than every shown pose kept has no error
        let m = v.on_pose(&pose(180, 0.2, Some((50, 0.0)), 3), 0, 0.0);
        assert!(m["error"].is_null());
    }

    #[test]
    fn the_load_is_samples_over_slots_of_the_last_second() {
        let mut v = Views::default();
        let mut last = Value::Null;
        for k in 0..300u64 {
            // one sample every 40 slots
            last = v.on_pose(&pose(k * 10, 0.0, None, k * 10 / 40), 0, 0.0);
        }
        let load = last["load"].as_f64().expect("a load");
        assert!((load - 1.0 / 40.0).abs() < 0.002, "{load}");
        assert_eq!(v.list()["sessions"][0]["session"], "0000000000000007");
    }

    #[test]
    fn shown_angles_reach_the_page_bit_for_bit_and_silent_sessions_leave() {
        let mut v = Views::default();
        let q = [0.1 + 0.2, -1.0 / 3.0, 1e-300, 2.5, -0.0, 1.0, std::f64::consts::PI];
        let p = Pose { shown: Some(q), ..pose(5, 0.0, None, 0) };
        let text = v.on_pose(&p, 0, 0.0).to_string();
        let back: Value = serde_json::from_str(&text).expect("json");
        for j in 0..7 {
            assert_eq!(back["shown"][j].as_f64().map(f64::to_bits), Some(q[j].to_bits()), "joint {j}");
        }
        let nan = Pose { shown: Some([f64::NAN; 7]), ..pose(6, 0.0, None, 0) };
        assert!(v.on_pose(&nan, 0, 0.0)["shown"][0].is_null());
        assert!(!v.expire(SESSION_GONE_NS));
        assert!(v.expire(SESSION_GONE_NS + 1));
        assert!(v.is_empty());
    }
}
