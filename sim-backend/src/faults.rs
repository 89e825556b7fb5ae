//! Fault injection: a seeded or scripted plan of what goes wrong, and when.

use franka_facts::Reflex;

/// One thing that goes wrong.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fault {
    /// The host (or link) stalls for this many cycles: no states arrive, no commands are sent.
    Stall {
        /// Cycles without a state.
        cycles: u32,
    },
    /// This many consecutive states are lost on the way to the host.
    DropStates {
        /// States lost.
        count: u32,
    },
    /// The host's answers to this many consecutive states are lost on the way to the arm: the
    /// host sees each state and sends its command, and the arm runs that cycle on its last
    /// command instead (as FCI does with a late or lost command), without the host being told.
    DropCommands {
        /// Commands lost.
        count: u32,
    },
    /// The link dies for good: no state arrives again.
    DeadLink,
    /// The arm raises a reflex (an external collision, say).
    Reflex(Reflex),
    /// This many consecutive states arrive with NaN joint angles and torques.
    NanState {
        /// States corrupted.
        count: u32,
    },
}

/// A fault and the cycle (ms since start) it strikes at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaultEvent {
    /// Cycle, ms since start.
    pub at_ms: u64,
    /// What happens.
    pub fault: Fault,
}

/// Faults in time order; [`FaultPlan::due`] hands out each once.
#[derive(Debug, Clone, Default)]
pub struct FaultPlan {
    events: Vec<FaultEvent>,
    next: usize,
}

impl FaultPlan {
    /// A plan from events in any order.
    pub fn new(mut events: Vec<FaultEvent>) -> Self {
        events.sort_by_key(|e| e.at_ms);
        Self { events, next: 0 }
    }

    /// No faults.
    pub fn none() -> Self {
        Self::default()
    }

    /// All events of the plan.
    pub fn events(&self) -> &[FaultEvent] {
        &self.events
    }

    /// The next fault due at or before cycle `now_ms`, if any. Allocation-free.
    pub fn due(&mut self, now_ms: u64) -> Option<Fault> {
        let e = self.events.get(self.next)?;
        if e.at_ms <= now_ms {
            self.next += 1;
            Some(e.fault)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn faults_come_out_once_in_time_order() {
        let mut p = FaultPlan::new(vec![
            FaultEvent { at_ms: 30, fault: Fault::DeadLink },
            FaultEvent { at_ms: 10, fault: Fault::Stall { cycles: 5 } },
        ]);
        assert_eq!(p.due(5), None);
        assert_eq!(p.due(10), Some(Fault::Stall { cycles: 5 }));
        assert_eq!(p.due(10), None);
        assert_eq!(p.due(40), Some(Fault::DeadLink));
        assert_eq!(p.due(50), None);
    }
}
