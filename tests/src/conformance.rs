//! One backend conformance suite, run against every [`RobotBackend`]: the simulated Panda
//! directly, and FrankaBackend -> libfranka-rs -> FCI server -> simulated Panda. Whatever
//! path the frames take, a tick sees the same contract.

use franka_facts::limits::{DQ_MAX_RAD_S, JOINTS, Q_HOME_RAD};
use franka_facts::Reflex;
use motion::operator::{star_session, StarConfig};
use motion::targets::{Target, TargetStream};
use rt_core::backend::{BackendError, Command, RobotBackend, RobotState, RunReport, Tick, TickOutput, TickTiming};
use rt_core::frames::JointFrame;
use rt_core::ports::{MemorySink, StreamTargets};
use rt_core::stats::TickShared;
use rt_core::tick::{ControlTick, FrameClock, TickConfig};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// A backend under test and how to reach into its robot.
pub trait Rig {
    /// The backend.
    type Backend: RobotBackend;
    /// The backend.
    fn backend(&mut self) -> &mut Self::Backend;
    /// A function that stops the arm with `reflex` at the next cycle, callable from a tick.
    fn reflex_injector(&mut self) -> Box<dyn FnMut(Reflex)>;
    /// Clock of the frame timestamps.
    fn frame_clock(&self) -> FrameClock;
    /// The arm (its limits are the tick's).
    fn model(&self) -> franka_facts::model::RobotModel {
        franka_facts::model::RobotModel::Panda
    }
    /// How closely the state says the desired angles, rad: a double's on protocol 5, a float's
    /// (about 1.2e-7 at 2.4 rad) on the FR3's protocol 10.
    fn angle_resolution(&self) -> f64 {
        1e-9
    }
}

/// A tick that holds the arm for `ticks` states and keeps what it saw; `at` calls `inject`
/// once at that tick.
#[allow(missing_debug_implementations)] // holds a boxed closure
pub struct Hold {
    /// States and timings seen.
    pub seen: Vec<(RobotState, TickTiming)>,
    ticks: usize,
    at: Option<(usize, Box<dyn FnMut()>)>,
}

impl Hold {
    /// Holds for `ticks` ticks.
    pub fn new(ticks: usize) -> Self {
        Self { seen: Vec::with_capacity(ticks.min(100_000)), ticks, at: None }
    }

    /// Calls `f` at tick `k`.
    pub fn with_event(mut self, k: usize, f: Box<dyn FnMut()>) -> Self {
        self.at = Some((k, f));
        self
    }
}

impl Tick for Hold {
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
        self.seen.push((*state, *timing));
        if let Some((k, f)) = &mut self.at {
            if self.seen.len() == *k {
                f();
            }
        }
        TickOutput { command: Command::Idle, finished: self.seen.len() >= self.ticks }
    }
}

/// A held arm: every state delivered once, robot time strictly increasing in whole cycles, the
/// arm where it started, the report consistent with what the tick saw.
pub fn holds_still(rig: &mut impl Rig) {
    let mut tick = Hold::new(300);
    let report = rig.backend().run(&mut tick).expect("a clean run");
    assert_eq!(report.states_delivered, 300);
    assert_eq!(tick.seen.len(), 300);
    let mut lost = 0;
    for w in tick.seen.windows(2) {
        let dt = w[1].0.time_ns - w[0].0.time_ns;
        assert!(dt >= 1_000_000 && dt.is_multiple_of(1_000_000), "robot time steps in whole cycles: {dt} ns");
        assert_eq!(w[1].1.period_ns, dt, "the period is the robot time since the last state");
        lost += dt / 1_000_000 - 1;
    }
    assert_eq!(report.states_lost, lost);
    assert_eq!(report.final_state, tick.seen[299].0);
    for (s, _) in &tick.seen {
        assert_eq!(s.reflex, 0);
        for j in 0..JOINTS {
            assert!((s.q_rad[j] - Q_HOME_RAD[j]).abs() < 1e-3, "joint {j} moved: {}", s.q_rad[j]);
            assert!(
                (s.q_d_rad[j] - Q_HOME_RAD[j]).abs() < rig.angle_resolution(),
                "joint {j}'s desired angle moved: {} from {}",
                s.q_d_rad[j],
                Q_HOME_RAD[j]
            );
        }
    }
}

/// An injected reflex ends the run with that reflex, after the tick has seen the state that
/// carries it; recovery clears it and the next run is clean.
pub fn reflex_then_recovery(rig: &mut impl Rig) {
    let mut inject = rig.reflex_injector();
    let mut tick = Hold::new(usize::MAX).with_event(50, Box::new(move || inject(Reflex::CartesianReflex)));
    let e = rig.backend().run(&mut tick).expect_err("the reflex ends the run");
    match e {
        BackendError::Reflex { code, report, .. } => {
            assert_eq!(code, Reflex::CartesianReflex.code());
            assert_eq!(report.final_state.reflex, code);
        }
        other => panic!("expected the reflex, got {other}"),
    }
    assert_eq!(tick.seen.last().map(|(s, _)| s.reflex), Some(Reflex::CartesianReflex.code()));
    assert!(tick.seen.len() >= 50 && tick.seen.len() < 80, "{} states before the reflex", tick.seen.len());
    assert!(e.to_string().contains("cartesian_reflex"), "{e}");
    assert!(rig.backend().recover(), "recovery clears the reflex");
    let mut again = Hold::new(100);
    let r = rig.backend().run(&mut again).expect("a clean run after recovery");
    assert_eq!(r.states_delivered, 100);
    assert!(again.seen.iter().all(|(s, _)| s.reflex == 0));
}

/// What a star session through a backend did.
#[derive(Debug)]
pub struct StarRun {
    /// The frames the tick published.
    pub frames: Vec<JointFrame>,
    /// How the run ended.
    pub report: RunReport,
    /// The operator's targets.
    pub stream: TargetStream,
}

/// The star operator for `seconds`, through the control tick.
pub fn star_run(rig: &mut impl Rig, seconds: f64) -> StarRun {
    stream_run(rig, star(seconds), seconds)
}

/// The star operator's session of `seconds`.
pub fn star(seconds: f64) -> TargetStream {
    star_session(1, &StarConfig { duration_s: seconds, ..StarConfig::default() }).expect("star")
}

/// Any target stream for `seconds`, through the control tick (the arm must stand at the stream's
/// start).
pub fn stream_run(rig: &mut impl Rig, stream: TargetStream, seconds: f64) -> StarRun {
    stream_run_with(rig, stream, seconds, Vec::new())
}

/// Calls `events` at their tick counts around an inner tick.
struct WithEvents<T> {
    inner: T,
    ticks: usize,
    events: Vec<(usize, Box<dyn FnMut()>)>,
}

impl<T: Tick> Tick for WithEvents<T> {
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
        self.ticks += 1;
        for (k, f) in &mut self.events {
            if *k == self.ticks {
                f();
            }
        }
        self.inner.on_state(state, timing)
    }
}

/// As [`stream_run`], calling each event's function at its tick.
pub fn stream_run_with(
    rig: &mut impl Rig,
    stream: TargetStream,
    seconds: f64,
    events: Vec<(usize, Box<dyn FnMut()>)>,
) -> StarRun {
    try_stream_run_with(rig, stream, seconds, events).expect("the session runs to its end")
}

/// As [`stream_run_with`], with how the run ended when it did not reach its end: a real-time run
/// the host stalls for 20 cycles is stopped by the robot's communication reflex, as the Panda
/// stops it ([`crate::fci::cut_by_the_host`] judges whose doing that was).
#[allow(clippy::result_large_err)] // the backend's own error, as its run returns it
pub fn try_stream_run_with(
    rig: &mut impl Rig,
    stream: TargetStream,
    seconds: f64,
    events: Vec<(usize, Box<dyn FnMut()>)>,
) -> Result<StarRun, BackendError> {
    let ticks = (seconds * 1000.0) as u64;
    let cfg = TickConfig {
        duration_ns: ticks * 1_000_000,
        clock: rig.frame_clock(),
        model: rig.model(),
        ..TickConfig::default()
    };
    let inner = ControlTick::new(
        cfg,
        MemorySink::with_capacity(ticks as usize + 10),
        StreamTargets::new(stream.cursor()),
        TickShared::new(),
        Arc::new(AtomicBool::new(false)),
    );
    let mut tick = WithEvents { inner, ticks: 0, events };
    let report = rig.backend().run(&mut tick)?;
    Ok(StarRun { frames: tick.inner.into_sink().into_frames(), report, stream })
}

/// The end-effector path a Cartesian stream asks for at `elapsed_ns`, against where the arm's end
/// effector was: the largest distance, m, after `settle_ms`.
pub fn follows_the_path(run: &StarRun, settle_ms: u64, tolerance_m: f64) -> f64 {
    let worst = distance_from_the_path(run, settle_ms);
    assert!(worst < tolerance_m, "the end effector strayed {worst:.4} m from the path");
    worst
}

/// As [`follows_the_path`], the largest distance without judging it (no reflex is still asserted).
pub fn distance_from_the_path(run: &StarRun, settle_ms: u64) -> f64 {
    assert_eq!(run.report.states_delivered as usize, run.frames.len());
    let origin = run.frames[0].stamp_ns;
    let mut worst: f64 = 0.0;
    for f in run.frames.iter().filter(|f| f.stamp_ns - origin >= settle_ms * 1_000_000) {
        assert_eq!(f.reflex, 0, "no reflex");
        let i = run.stream.targets.partition_point(|t| t.t_ns <= f.stamp_ns - origin).saturating_sub(1);
        let Target::Cartesian(goal) = run.stream.targets[i].target else { panic!("a Cartesian stream") };
        let at = franka_facts::kinematics::forward(&f.q_rad);
        worst = worst.max((at.translation.vector - goal.translation.vector).norm());
    }
    worst
}

/// The operator's joint target at `elapsed_ns` into the session.
pub fn target_at(stream: &TargetStream, elapsed_ns: u64) -> [f64; JOINTS] {
    let i = stream.targets.partition_point(|t| t.t_ns <= elapsed_ns).saturating_sub(1);
    match stream.targets[i].target {
        Target::Joint(q) => q,
        Target::Cartesian(_) => panic!("the star operator gives joint targets"),
    }
}

/// The star session follows the operator within the Panda's limits: no reflex, measured joint
/// velocities under the limits, and, once the arm has reached the star (after `settle_ms`),
/// every frame within `tolerance_rad` of the operator's target, which it trails by the rate
/// limiter and the joint controller. Lost states and commands are judged too: the arm runs those
/// cycles on its last command, and the tick takes its plan up again from the robot's command,
/// ahead of it by the lead it had ([`rt_core::limiter::JerkLimitedTracker::resync`]), so a
/// stalled host delays the arm by the cycles it took and no more. Returns the worst distance.
pub fn follows_the_star(run: &StarRun, settle_ms: u64, tolerance_rad: f64) -> f64 {
    assert_eq!(run.report.states_delivered as usize, run.frames.len());
    let origin = run.frames[0].stamp_ns;
    let (mut worst, mut worst_at) = (0.0f64, 0);
    for f in &run.frames {
        assert_eq!(f.reflex, 0, "no reflex");
        for j in 0..JOINTS {
            assert!(f.dq_rad_s[j].abs() <= DQ_MAX_RAD_S[j], "joint {j} at {} rad/s", f.dq_rad_s[j]);
        }
        let t = f.stamp_ns - origin;
        if t < settle_ms * 1_000_000 {
            continue;
        }
        let target = target_at(&run.stream, t);
        let err = (0..JOINTS).map(|j| (f.q_rad[j] - target[j]).abs()).fold(0.0, f64::max);
        if err > worst {
            (worst, worst_at) = (err, t);
        }
    }
    // it really moved: the operator's star spans more than the tolerance
    let span = (0..JOINTS)
        .map(|j| {
            let (lo, hi) =
                run.frames.iter().fold((f64::MAX, f64::MIN), |(lo, hi), f| (lo.min(f.q_rad[j]), hi.max(f.q_rad[j])));
            hi - lo
        })
        .fold(0.0, f64::max);
    assert!(span > 2.0 * tolerance_rad, "the arm moved only {span:.4} rad");
    assert!(
        worst < tolerance_rad,
        "the arm strayed {worst:.4} rad from the operator at {} ms ({} states lost in the run)",
        worst_at / 1_000_000,
        run.report.states_lost
    );
    worst
}

/// The largest joint-angle difference between a run on the virtual clock (`reference`) and a
/// real-time run of the same session, over every frame of `run`, each against the reference's
/// at the same robot time since their starts. The reference lost the states `run` lost
/// ([`crate::replayed_losses::losses_of`]), so every frame of `run` has its counterpart; the
/// commands `run` lost while their states reached the tick are not replayed (the arm ran those
/// cycles on its last command; measured: within 1.5 mrad of the direct path after them). The
/// tick's commands are the same on both paths, so the arms are too, but for libfranka's command
/// filter's lag on the FCI path. Returns it and the frames compared.
pub fn largest_difference(reference: &StarRun, run: &StarRun) -> (f64, usize) {
    let (r0, o0) = (reference.frames[0].stamp_ns, run.frames[0].stamp_ns);
    let by_time: std::collections::HashMap<u64, &JointFrame> =
        reference.frames.iter().map(|f| (f.stamp_ns - r0, f)).collect();
    let mut n = 0;
    let mut worst: f64 = 0.0;
    for f in &run.frames {
        let Some(r) = by_time.get(&(f.stamp_ns - o0)) else { continue };
        n += 1;
        worst = (0..JOINTS).map(|j| (f.q_rad[j] - r.q_rad[j]).abs()).fold(worst, f64::max);
    }
    (worst, n)
}
