//! Which readings the bridge device sends, and when: the agent's plans turned into segments on
//! the frame clock (slot = frame seq).
//!
//! The bridge owns the segment boundaries. At each boundary it takes the agent's plan for it; a
//! plan that has not come yet is waited for `grace` slots (the frames are kept, so its early
//! samples still go out, a little late); after that, or at once while the agent is silent, the
//! segment is run on the default plan and the agent is told. A plan for a later slot leaves a
//! gap until then; one for an earlier slot is late and dropped. Events (the deadband sender)
//! send one reading each, outside the boundaries. Pure logic: no sockets, no IPC.

use codesign::sampling::SegmentPlan;
use rt_core::link::{PlanKind, PolicyId, SamplingPlan, MAX_SAMPLES_PER_SEGMENT, MAX_SEGMENT_LEN_SLOTS};
use std::collections::VecDeque;

/// How far ahead of the newest frame an event may be, slots.
const MAX_EVENT_AHEAD: u64 = 1000;

/// A segment the bridge started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Started {
    /// Its id on the wire.
    pub id: u32,
    /// Its first slot.
    pub first_slot: u64,
    /// Its plan.
    pub plan: SegmentPlan,
    /// Who chose it.
    pub policy: PolicyId,
}

/// A reading to send now.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Due {
    /// The segment.
    pub segment: Started,
    /// Which of its samples.
    pub index: u32,
    /// The reading's slot.
    pub slot: u64,
}

/// What the timeline asks of the bridge.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// A segment started (tell the agent).
    Start(Started),
    /// Send the reading of this slot.
    Send(Due),
}

/// Settings of the timeline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimelineConfig {
    /// The plan while the agent is silent.
    pub default_plan: SegmentPlan,
    /// Slots to wait for a late plan at a boundary.
    pub grace_slots: u32,
}

/// Why a plan was not used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanRefused {
    /// Its first slot was already passed (or covered by another segment).
    Late,
    /// Not a valid plan (n outside 1..=W, beyond the link's limits, unknown kind).
    Invalid,
}

#[derive(Debug, Clone, Copy)]
struct Active {
    seg: Started,
    next_index: u32,
}

/// The timeline.
#[derive(Debug, Clone)]
pub struct Timeline {
    cfg: TimelineConfig,
    active: Option<Active>,
    /// Where the next segment starts (None before the first).
    boundary: Option<u64>,
    plans: VecDeque<(u64, SegmentPlan, PolicyId)>,
    /// Events for frames not seen yet (the agent can be a frame ahead of the bridge).
    events: VecDeque<(u64, PolicyId)>,
    /// The agent's newest plan was an event or a keepalive: no boundaries to keep while it lives.
    event_mode: bool,
    next_id: u32,
    /// Newest slot seen.
    slot: Option<u64>,
}

fn valid_plan(w: u32, n: u32) -> Option<SegmentPlan> {
    if w > MAX_SEGMENT_LEN_SLOTS || n > MAX_SAMPLES_PER_SEGMENT || w > u32::from(u16::MAX) {
        return None;
    }
    SegmentPlan::new(w, n).ok()
}

impl Timeline {
    /// A timeline whose first segment id is `first_id`.
    pub fn new(cfg: TimelineConfig, first_id: u32) -> Self {
        Self {
            cfg,
            active: None,
            boundary: None,
            plans: VecDeque::new(),
            events: VecDeque::new(),
            event_mode: false,
            next_id: first_id,
            slot: None,
        }
    }

    /// The next segment id.
    pub fn next_id(&self) -> u32 {
        self.next_id
    }

    /// The segment being sent, if any.
    pub fn active(&self) -> Option<Started> {
        self.active.map(|a| a.seg)
    }

    /// Where the next segment starts, once known.
    pub fn boundary(&self) -> Option<u64> {
        self.boundary
    }

    fn start(&mut self, first_slot: u64, plan: SegmentPlan, policy: PolicyId, out: &mut Vec<Action>) {
        let seg = Started { id: self.next_id, first_slot, plan, policy };
        self.next_id = self.next_id.wrapping_add(1);
        self.active = Some(Active { seg, next_index: 0 });
        self.boundary = Some(first_slot + u64::from(plan.segment_len_slots));
        out.push(Action::Start(seg));
    }

    /// Sends every reading of the active segment due by `slot`.
    fn send_due(&mut self, slot: u64, out: &mut Vec<Action>) {
        let Some(a) = self.active.as_mut() else { return };
        let step = u64::from(a.seg.plan.segment_len_slots / a.seg.plan.samples_per_segment);
        while a.next_index < a.seg.plan.samples_per_segment {
            let s = a.seg.first_slot + step * u64::from(a.next_index);
            if s > slot {
                break;
            }
            out.push(Action::Send(Due { segment: a.seg, index: a.next_index, slot: s }));
            a.next_index += 1;
        }
    }

    /// A plan from the agent. Events act at once; a segment plan waits for its slot.
    pub fn on_plan(&mut self, p: &SamplingPlan, out: &mut Vec<Action>) -> Result<(), PlanRefused> {
        let policy = PolicyId::try_from(p.policy).unwrap_or(PolicyId::Fixed);
        match PlanKind::try_from(p.kind) {
            Ok(PlanKind::Keepalive) => {
                self.event_mode = true;
                Ok(())
            }
            Ok(PlanKind::Event) => {
                self.event_mode = true;
                let newest = self.slot.unwrap_or(p.first_slot);
                if p.first_slot > newest + MAX_EVENT_AHEAD || self.events.len() >= 1024 {
                    return Err(PlanRefused::Invalid);
                }
                if self.events.back().is_some_and(|(s, _)| p.first_slot <= *s) {
                    return Err(PlanRefused::Late);
                }
                self.events.push_back((p.first_slot, policy));
                self.send_events(newest, out);
                Ok(())
            }
            Ok(PlanKind::Segment) => {
                let plan = valid_plan(p.segment_len_slots, p.samples_per_segment).ok_or(PlanRefused::Invalid)?;
                self.event_mode = false;
                let covered = self.boundary.is_some_and(|b| p.first_slot < b);
                if covered || self.plans.back().is_some_and(|(f, _, _)| p.first_slot <= *f) {
                    return Err(PlanRefused::Late);
                }
                self.plans.push_back((p.first_slot, plan, policy));
                if let Some(slot) = self.slot {
                    // a waited-for plan: start it now and send what is already due
                    self.advance(slot, false, out);
                }
                Ok(())
            }
            Err(_) => Err(PlanRefused::Invalid),
        }
    }

    /// The frame of `slot` arrived; `agent_alive` says whether plans are still coming.
    pub fn on_frame(&mut self, slot: u64, agent_alive: bool, out: &mut Vec<Action>) {
        self.slot = Some(slot);
        self.send_events(slot, out);
        self.advance(slot, !agent_alive, out);
    }

    /// Sends the events whose frame has arrived.
    fn send_events(&mut self, slot: u64, out: &mut Vec<Action>) {
        if self.slot.is_none() {
            return;
        }
        while let Some(&(s, policy)) = self.events.front() {
            if s > slot {
                break;
            }
            self.events.pop_front();
            let seg = Started { id: self.next_id, first_slot: s, plan: SegmentPlan::ONE, policy };
            self.next_id = self.next_id.wrapping_add(1);
            out.push(Action::Start(seg));
            out.push(Action::Send(Due { segment: seg, index: 0, slot: s }));
        }
    }

    fn advance(&mut self, slot: u64, agent_silent: bool, out: &mut Vec<Action>) {
        loop {
            self.send_due(slot, out);
            if let (Some(_), Some(b)) = (self.active, self.boundary) {
                if slot < b {
                    return; // the segment is still running
                }
            }
            self.active = None;
            let boundary = self.boundary;
            // plans for slots already covered are late
            while self.plans.front().is_some_and(|(f, _, _)| boundary.is_some_and(|b| *f < b)) {
                self.plans.pop_front();
            }
            match self.plans.front().copied() {
                Some((f, plan, policy)) => {
                    if slot < f {
                        return; // its slot has not come yet (a gap, if it is beyond the boundary)
                    }
                    self.plans.pop_front();
                    self.start(f, plan, policy, out);
                }
                None if self.event_mode && !agent_silent => {
                    // an event-triggered agent: no segments, and none of the default
                    self.boundary = None;
                    return;
                }
                None => {
                    let start = match boundary {
                        // before the first plan the agent has the first word, unless it is silent
                        None if agent_silent => slot,
                        None => return,
                        Some(b) if agent_silent || slot - b >= u64::from(self.cfg.grace_slots) => b,
                        Some(_) => return,
                    };
                    self.start(start, self.cfg.default_plan, PolicyId::Default, out);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> TimelineConfig {
        TimelineConfig { default_plan: SegmentPlan::new(10, 10).expect("plan"), grace_slots: 3 }
    }

    fn sends(out: &[Action]) -> Vec<(u32, u32, u64)> {
        out.iter()
            .filter_map(|a| match a {
                Action::Send(d) => Some((d.segment.id, d.index, d.slot)),
                Action::Start(_) => None,
            })
            .collect()
    }

    fn starts(out: &[Action]) -> Vec<(u64, u32, PolicyId)> {
        out.iter()
            .filter_map(|a| match a {
                Action::Start(s) => Some((s.first_slot, s.plan.segment_len_slots, s.policy)),
                Action::Send(_) => None,
            })
            .collect()
    }

    #[test]
    fn planned_segments_send_at_the_papers_indices() {
        let mut t = Timeline::new(cfg(), 0);
        let mut out = Vec::new();
        t.on_plan(&SamplingPlan::segment(1, 100, 50, 2, PolicyId::Fixed, 0.0), &mut out).expect("ok");
        t.on_plan(&SamplingPlan::segment(2, 150, 60, 3, PolicyId::Fixed, 0.0), &mut out).expect("ok");
        for s in 90..212 {
            t.on_frame(s, true, &mut out);
        }
        assert_eq!(starts(&out), vec![(100, 50, PolicyId::Fixed), (150, 60, PolicyId::Fixed)]);
        assert_eq!(sends(&out), vec![(0, 0, 100), (0, 1, 125), (1, 0, 150), (1, 1, 170), (1, 2, 190)]);
    }

    #[test]
    fn a_late_plan_is_waited_for_and_then_the_default_runs() {
        let mut t = Timeline::new(cfg(), 0);
        let mut out = Vec::new();
        t.on_plan(&SamplingPlan::segment(1, 0, 20, 2, PolicyId::Fixed, 0.0), &mut out).expect("ok");
        for s in 0..=21 {
            t.on_frame(s, true, &mut out);
        }
        // the plan for 20 comes 2 slots late: still used, its first sample sent at once
        t.on_plan(&SamplingPlan::segment(2, 20, 20, 4, PolicyId::KcTd3, 0.0), &mut out).expect("in grace");
        assert_eq!(sends(&out).last(), Some(&(1, 0, 20)));
        for s in 22..=43 {
            t.on_frame(s, true, &mut out);
        }
        // nothing for 40 within 3 slots: the default plan from 40 (sent from slot 43 on)
        assert_eq!(starts(&out).last(), Some(&(40, 10, PolicyId::Default)));
        // a plan for 40 now is late
        assert_eq!(
            t.on_plan(&SamplingPlan::segment(3, 40, 20, 2, PolicyId::KcTd3, 0.0), &mut out),
            Err(PlanRefused::Late)
        );
    }

    #[test]
    fn a_silent_agent_gets_back_to_back_default_segments_and_a_returning_one_takes_over() {
        let mut t = Timeline::new(cfg(), 5);
        let mut out = Vec::new();
        for s in 0..35 {
            t.on_frame(s, false, &mut out);
        }
        assert_eq!(
            starts(&out),
            vec![
                (0, 10, PolicyId::Default),
                (10, 10, PolicyId::Default),
                (20, 10, PolicyId::Default),
                (30, 10, PolicyId::Default)
            ]
        );
        assert_eq!(sends(&out).len(), 35, "every reading on the default plan");
        assert_eq!(sends(&out)[0].0, 5, "ids from the first one");
        out.clear();
        t.on_plan(&SamplingPlan::segment(9, 40, 50, 2, PolicyId::KcTd3, 0.0), &mut out).expect("ok");
        for s in 35..45 {
            t.on_frame(s, true, &mut out);
        }
        assert_eq!(starts(&out), vec![(40, 50, PolicyId::KcTd3)]);
    }

    #[test]
    fn events_send_one_reading_and_bad_plans_are_refused() {
        let mut t = Timeline::new(cfg(), 0);
        let mut out = Vec::new();
        t.on_frame(10, true, &mut out);
        t.on_plan(&SamplingPlan::event(1, 10, PolicyId::Deadband), &mut out).expect("ok");
        assert_eq!(sends(&out), vec![(0, 0, 10)]);
        // an event for a frame not here yet waits for it; one far ahead is refused
        t.on_plan(&SamplingPlan::event(2, 11, PolicyId::Deadband), &mut out).expect("ok");
        assert_eq!(sends(&out), vec![(0, 0, 10)]);
        t.on_frame(11, true, &mut out);
        assert_eq!(sends(&out), vec![(0, 0, 10), (1, 0, 11)]);
        assert_eq!(t.on_plan(&SamplingPlan::event(3, 5000, PolicyId::Deadband), &mut out), Err(PlanRefused::Invalid));
        // an agent back to events after segment plans gets no default segments between events
        t.on_plan(&SamplingPlan::segment(4, 12, 5, 5, PolicyId::Fallback, 0.0), &mut out).expect("ok");
        for s in 12..17 {
            t.on_frame(s, true, &mut out);
        }
        t.on_plan(&SamplingPlan::keepalive(5, PolicyId::Deadband), &mut out).expect("ok");
        out.clear();
        for s in 17..40 {
            t.on_frame(s, true, &mut out);
        }
        assert!(out.is_empty(), "{out:?}");
        assert_eq!(
            t.on_plan(&SamplingPlan::segment(3, 20, 10, 11, PolicyId::Fixed, 0.0), &mut out),
            Err(PlanRefused::Invalid)
        );
        assert_eq!(
            t.on_plan(&SamplingPlan::segment(3, 20, 0, 0, PolicyId::Fixed, 0.0), &mut out),
            Err(PlanRefused::Invalid)
        );
        let mut bad = SamplingPlan::keepalive(4, PolicyId::Deadband);
        bad.kind = 42;
        assert_eq!(t.on_plan(&bad, &mut out), Err(PlanRefused::Invalid));
    }
}
