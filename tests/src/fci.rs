//! The two rigs of the conformance suite: the simulated Panda directly, and the whole real-arm
//! path (FrankaBackend -> libfranka-rs -> the FCI v5 server of sim-backend -> simulated Panda).

use crate::conformance::Rig;
pub use franka_facts::model::RobotModel;
use franka_facts::Reflex;
use rt_core::backend::RobotBackend;
use rt_core::fr3::Fr3Backend;
use rt_core::franka::watchdog::HangReport;
use rt_core::franka::{FrankaBackend, FrankaConfig};
use rt_core::rt::RtSettings;
use rt_core::sim::{SimBackend, SimBackendConfig};
use rt_core::tick::FrameClock;
use sim_backend::faults::Fault;
use sim_backend::fci::server::{FaultInjector, FciServer, FciServerConfig, LinkFault};
use sim_backend::world::SimConfig;
use std::net::IpAddr;
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex};

/// The simulated Panda on the virtual clock.
#[derive(Debug)]
pub struct SimRig {
    backend: SimBackend,
    faults: Sender<Fault>,
    model: RobotModel,
}

impl SimRig {
    /// A fresh arm at home.
    pub fn new() -> Self {
        Self::at(franka_facts::limits::Q_HOME_RAD)
    }

    /// A fresh arm standing at `q`.
    pub fn at(q: [f64; 7]) -> Self {
        Self::losing(q, sim_backend::faults::FaultPlan::none())
    }

    /// A fresh arm standing at `q` whose link loses what `faults` says (a real-time run's losses
    /// replayed: [`crate::replayed_losses::losses_of`]).
    pub fn losing(q: [f64; 7], faults: sim_backend::faults::FaultPlan) -> Self {
        Self::model_losing(RobotModel::Panda, q, faults)
    }

    /// As [`SimRig::losing`], the simulated `model` (its limits, the tick's too).
    pub fn model_losing(model: RobotModel, q: [f64; 7], faults: sim_backend::faults::FaultPlan) -> Self {
        let world = SimConfig { start_q_rad: q, model, ..SimConfig::default() };
        let mut backend = SimBackend::new(SimBackendConfig { world, faults, ..SimBackendConfig::default() });
        let faults = backend.fault_injector();
        Self { backend, faults, model }
    }
}

impl Default for SimRig {
    fn default() -> Self {
        Self::new()
    }
}

impl Rig for SimRig {
    type Backend = SimBackend;
    fn backend(&mut self) -> &mut SimBackend {
        &mut self.backend
    }
    fn reflex_injector(&mut self) -> Box<dyn FnMut(Reflex)> {
        let tx = self.faults.clone();
        Box::new(move |r| {
            let _ = tx.send(Fault::Reflex(r));
        })
    }
    fn frame_clock(&self) -> FrameClock {
        FrameClock::Virtual
    }
    fn model(&self) -> RobotModel {
        self.model
    }
}

/// Hangs the watchdog saw (tests record them instead of exiting).
pub type Hangs = Arc<Mutex<Vec<HangReport>>>;

/// An FCI server on its own loopback address (the FCI port is fixed, so parallel tests each take
/// one) and a backend connected to it, in real time: a FrankaBackend (libfranka-rs) on the
/// simulated Panda, or an Fr3Backend (franka-rs) on the simulated FR3 ([`FciRig::start_fr3`]).
#[derive(Debug)]
pub struct FciRig<B = FrankaBackend> {
    /// The simulated robot's network interface.
    pub server: FciServer,
    /// The backend under test.
    pub backend: B,
    /// Hangs reported by the backend's watchdog.
    pub hangs: Hangs,
    /// When the rig started on `CLOCK_MONOTONIC` (ns): the witness's window opens here.
    pub started_ns: u64,
    /// The simulated arm.
    pub model: RobotModel,
}

/// The address of test number `n`: 127.0.0.(10 + n). Taken: 1-3, 14, 15, 28, 29, 33
/// (backend_conformance), 4-13, 16-19 (fci_faults), 25-27 (fr3_client); rt-core's own process
/// tests use 127.0.0.30-34.
pub fn test_address(n: u8) -> IpAddr {
    IpAddr::from([127, 0, 0, 10 + n])
}

/// A server for test `n`: the simulated `model`.
pub fn server(n: u8, model: RobotModel) -> FciServer {
    server_at(n, model, franka_facts::limits::Q_HOME_RAD)
}

/// A server for test `n` whose arm (the simulated `model`) stands at `q`.
pub fn server_at(n: u8, model: RobotModel, q: [f64; 7]) -> FciServer {
    FciServer::start(FciServerConfig {
        address: test_address(n),
        world: SimConfig { start_q_rad: q, model, ..SimConfig::default() },
        fifo_priority: Some(80),
        ..FciServerConfig::default()
    })
    .unwrap_or_else(|e| panic!("cannot serve on {}: {e}", test_address(n)))
}

/// Backend settings for test `n` whose hangs are recorded in `hangs`.
pub fn backend_config(n: u8, hangs: &Hangs) -> FrankaConfig {
    let h = hangs.clone();
    FrankaConfig {
        on_hang: Arc::new(move |r: &HangReport| h.lock().expect("not poisoned").push(r.clone())),
        ..FrankaConfig::new(test_address(n))
    }
}

/// The calling thread runs SCHED_FIFO with memory locked where permitted, as rt-core's loop does,
/// so that other tests on the machine do not starve it and page faults do not stall it; and, as
/// rt-core does, the process holds a CPU wake-up latency of 0 µs (idle CPUs poll: a halted vCPU
/// waits for the host to wake it, and the server and the client both wake every millisecond).
pub fn real_time_thread() {
    let _ = rt_core::rt::apply(&RtSettings {
        priority: Some(70),
        cpu: None,
        lock_memory: true,
        prefault_stack_kib: 256,
        require: false,
        idle_poll: true,
    });
}

impl FciRig {
    /// Server and backend for test `n`; `tweak` adjusts the backend's settings.
    pub fn start(n: u8, tweak: impl FnOnce(&mut FrankaConfig)) -> Self {
        Self::start_at(n, franka_facts::limits::Q_HOME_RAD, tweak)
    }

    /// As [`FciRig::start`], with the arm standing at `q`.
    pub fn start_at(n: u8, q: [f64; 7], tweak: impl FnOnce(&mut FrankaConfig)) -> Self {
        let (server, hangs, cfg, started_ns) = rig_parts(n, RobotModel::Panda, q, tweak);
        let backend = FrankaBackend::connect(cfg).unwrap_or_else(|e| panic!("cannot connect: {e}"));
        Self { server, backend, hangs, started_ns, model: RobotModel::Panda }
    }
}

impl FciRig<Fr3Backend> {
    /// The simulated FR3 (protocol 10) and an Fr3Backend (franka-rs) connected to it, for test
    /// `n`; `tweak` adjusts the backend's settings.
    pub fn start_fr3(n: u8, tweak: impl FnOnce(&mut FrankaConfig)) -> Self {
        let (server, hangs, cfg, started_ns) = rig_parts(n, RobotModel::Fr3, franka_facts::limits::Q_HOME_RAD, tweak);
        let backend = Fr3Backend::connect(cfg).unwrap_or_else(|e| panic!("cannot connect: {e}"));
        Self { server, backend, hangs, started_ns, model: RobotModel::Fr3 }
    }
}

/// The server, the hang log, the backend's settings and the start time of a rig.
fn rig_parts(
    n: u8,
    model: RobotModel,
    q: [f64; 7],
    tweak: impl FnOnce(&mut FrankaConfig),
) -> (FciServer, Hangs, FrankaConfig, u64) {
    real_time_thread();
    // the witness process of the host's stalls, running before the rig is
    crate::witness::global();
    let started_ns = franka_facts::clock::monotonic_ns();
    let server = server_at(n, model, q);
    let hangs = Hangs::default();
    let mut cfg = backend_config(n, &hangs);
    cfg.model = model;
    tweak(&mut cfg);
    (server, hangs, cfg, started_ns)
}

impl<B> FciRig<B> {
    /// Whether the machine's stalls account for the path's losses so far (`states_lost` states
    /// and the commands the server lost): a cycle the host took costs the path at most its state
    /// and its command, so its witnesses must have missed at least one deadline per two losses
    /// (a stall is counted in cycles, as the losses are: [`crate::witness`]). Says what they saw
    /// either way.
    pub fn host_stalled(&self, states_lost: u64) -> (bool, String) {
        self.host_stalled_besides(states_lost, 0)
    }

    /// As [`FciRig::host_stalled`], leaving out `injected` states and commands the test itself
    /// took from the link.
    pub fn host_stalled_besides(&self, states_lost: u64, injected: u64) -> (bool, String) {
        let seen = crate::witness::global().seen_since(self.started_ns);
        let losses = (states_lost + self.server.lost_commands_ms().len() as u64).saturating_sub(injected);
        let words = format!("{losses} states and commands lost on the FCI path; {seen}");
        (stalls_account_for(seen.missed, losses), words)
    }

    /// The server's fault injector.
    pub fn faults(&self) -> FaultInjector {
        self.server.injector()
    }
}

/// Whether `missed` 1 ms deadlines the witnesses missed account for `losses` states and commands
/// lost on a real-time path: a cycle the host took costs the path at most its state and its
/// command, so at least one missed deadline per two losses (and one at least).
pub fn stalls_account_for(missed: u64, losses: u64) -> bool {
    2 * missed >= losses.max(1)
}

pub use crate::{run_again, RUNS};

/// Judges a run on `rig` that ended in `error` (attempt `attempt` of [`RUNS`]): when the robot
/// stopped it for 20 lost commands in a row (`communication_constraints_violation`, as the Panda
/// does), or for the joint velocity of the Cartesian pose that followed lost commands, and the
/// witnesses put the losses on the host, true while another run may be made (said),
/// and false after the last (said not judged); any other end, or losses the host does not account
/// for (besides `injected`, those the test took), fails the test.
pub fn cut_by_the_host(
    what: &str,
    attempt: usize,
    rig: &FciRig<impl RobotBackend>,
    error: rt_core::backend::BackendError,
    injected: u64,
) -> bool {
    let rt_core::backend::BackendError::Reflex { code, report, .. } = &error else {
        panic!("{what}: the session did not run to its end: {error}")
    };
    // commands lost short of 20 in a row make the Cartesian generator's next pose a jump, which
    // the Panda (and the simulated one) stops for its joint velocity: the host's doing too when
    // commands were lost and the witnesses put them on the host (a CI run of 2026-12-21 saw it)
    let lost = rig.server.lost_commands_ms().len() as u64;
    let jump_after_loss = *code == Reflex::CartesianMotionGeneratorJointVelocityLimitsViolation.code()
        && (report.states_lost + lost).saturating_sub(injected) > 0;
    assert!(
        *code == Reflex::CommunicationConstraintsViolation.code() || jump_after_loss,
        "{what}: the session did not run to its end: {error} ({lost} commands lost)"
    );
    let (host, seen) = rig.host_stalled_besides(report.states_lost, injected);
    let said =
        format!("{what}: the robot stopped run {attempt} after {} cycles for lost commands; {seen}", report.cycles);
    run_again(&said, host, attempt)
}

impl<B: RobotBackend> Rig for FciRig<B> {
    type Backend = B;
    fn backend(&mut self) -> &mut B {
        &mut self.backend
    }
    fn reflex_injector(&mut self) -> Box<dyn FnMut(Reflex)> {
        let f = self.server.injector();
        Box::new(move |r| f.inject(LinkFault::Reflex(r)))
    }
    fn frame_clock(&self) -> FrameClock {
        FrameClock::Monotonic
    }
    fn model(&self) -> RobotModel {
        self.model
    }
    fn angle_resolution(&self) -> f64 {
        match self.model {
            RobotModel::Panda => 1e-9,
            // half a float's spacing at |q| < 4 rad, and the double's
            RobotModel::Fr3 => 2.5e-7,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::stalls_account_for;

    /// The rule the conformance runs excuse losses by: 20 commands dropped in a row are the
    /// host's doing only when its witnesses missed 10 deadlines or more; no loss at all is never
    /// put on a stall-free host.
    #[test]
    fn the_host_is_excused_only_for_the_losses_its_stalls_account_for() {
        assert!(!stalls_account_for(0, 20));
        assert!(!stalls_account_for(9, 20));
        assert!(stalls_account_for(10, 20));
        assert!(stalls_account_for(1, 0));
        assert!(!stalls_account_for(0, 0));
        assert!(!stalls_account_for(17, 35), "the 35 commands fci_faults drops need 18 missed deadlines");
    }
}
