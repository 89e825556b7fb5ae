//! The losses of a real-time run on the FCI path, replayed on the simulated Panda's virtual clock:
//! the reference a real-time run is compared with loses the same states and the same commands at
//! the same robot times, so the two are comparable through the losses a stalled host causes
//! instead of only away from them.
//!
//! On the FCI path a state the host did not take in time is gone (libfranka keeps the newest
//! datagram), and the robot runs that cycle, and any whose command came late, on its last command
//! (the FCI server logs those cycles: [`sim_backend::fci::server::FciServer::lost_commands_ms`]). The
//! simulated Panda's [`Fault::DropStates`] and [`Fault::DropCommands`] do the same at a cycle.

use crate::conformance::StarRun;
use sim_backend::faults::{Fault, FaultEvent, FaultPlan};

const MS: u64 = 1_000_000;

/// On the virtual clock the first state is at robot time 1 ms (cycle 1).
const FIRST_CYCLE: u64 = 1;

/// The fault plan that makes a virtual-clock run lose the states `run` lost: those between two
/// of its frames more than a cycle apart (`DropStates` at the first missing cycle; the arm runs
/// those cycles on its last command on both paths, and the tick takes its plan up again from the
/// robot's command after them). Cycles are counted from `run`'s first frame, which the
/// reference's first frame stands for.
///
/// Commands lost while their state reached the host are not replayed: the tick is not told of
/// them, and on the direct path, which has no libfranka filter after them, the next command is
/// an acceleration discontinuity the simulated Panda stops for (measured: one lost command
/// mid-star stops it), where libfranka's filter smooths it on the FCI path. The arm runs
/// those cycles on its last command on the FCI path alone; measured, it stays within 1.5 mrad of
/// the direct path through them (35-103 such commands in 4 s under the stall witness's hog).
pub fn losses_of(run: &StarRun) -> FaultPlan {
    let Some(first) = run.frames.first() else { return FaultPlan::none() };
    let origin_ms = first.stamp_ns / MS;
    let mut events = Vec::new();
    for pair in run.frames.windows(2) {
        let (a, b) = (pair[0].stamp_ns / MS, pair[1].stamp_ns / MS);
        if b > a + 1 {
            let count = u32::try_from(b - a - 1).unwrap_or(u32::MAX);
            events.push(FaultEvent { at_ms: a + 1 - origin_ms + FIRST_CYCLE, fault: Fault::DropStates { count } });
        }
    }
    FaultPlan::new(events)
}

/// The robot times (ms) in `lost_ms` (cycles the arm ran without a command: the answer to the
/// state a cycle earlier) whose state reached the host: the losses [`losses_of`] does not replay.
pub fn commands_lost_unseen(run: &StarRun, lost_ms: &[u64]) -> Vec<u64> {
    let delivered: std::collections::HashSet<u64> = run.frames.iter().map(|f| f.stamp_ns / MS).collect();
    lost_ms.iter().copied().filter(|&l| delivered.contains(&l.saturating_sub(1))).collect()
}

/// How many states and commands a plan of [`losses_of`] takes.
pub fn taken(plan: &FaultPlan) -> (u64, u64) {
    plan.events().iter().fold((0, 0), |(s, c), e| match e.fault {
        Fault::DropStates { count } => (s + u64::from(count), c),
        Fault::DropCommands { count } => (s, c + u64::from(count)),
        _ => (s, c),
    })
}
