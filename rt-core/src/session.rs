//! A whole session: build the source, the backend and the tick from validated [`Settings`], run
//! the loop on its own real-time thread, collect statistics on another, and summarise.

use crate::backend::{BackendError, RobotBackend};
use crate::config::{ClockKind, Settings, Source};
use crate::frame_log::{FrameLog, WhenFull};
use crate::frames::JointFrame;
use crate::ipc::{self, IpcFrameSink, IpcTargets, ServiceNames};
use crate::ports::{DigestSink, NoTargets, StreamTargets, TargetInput};
use crate::robot_config::BackendSettings;
use crate::rt::{self, RtReport};
use crate::stats::{self, PercentilesUs, StatsOutcome, TickShared};
use crate::tick::{ControlTick, FrameClock, TickConfig};
use motion::operator::{star_session, StarConfig};
use motion::replay::{load_ee_path_replay, load_joint_replay, EePathOptions, JointReplayOptions};
use motion::targets::TargetStream;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::Arc;
use std::time::Duration;

/// Why a session could not run.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    /// The motion source could not be built.
    #[error("source: {0}")]
    Source(String),
    /// IPC setup failed.
    #[error(transparent)]
    Ipc(#[from] ipc::IpcError),
    /// Real time was required and not permitted.
    #[error(transparent)]
    Rt(#[from] rt::RtSetupError),
    /// The loop thread died.
    #[error("the real-time thread panicked")]
    LoopPanicked,
    /// The robot could not be reached or set up.
    #[error("robot: {0}")]
    Robot(String),
    /// The recording could not be written (what was written before is kept).
    #[error(transparent)]
    Record(#[from] crate::frame_log::LogError),
}

/// The summary of a session, written as JSON at exit.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SessionSummary {
    /// "sim" or "franka".
    pub backend: &'static str,
    /// The arm: "panda" or "fr3".
    pub robot_model: &'static str,
    /// What drove the arm.
    pub source: String,
    /// What loading the source did (resampling report), if anything.
    pub source_report: Option<String>,
    /// "virtual" or "real-time".
    pub clock: &'static str,
    /// Seed.
    pub seed: u64,
    /// Requested length, s.
    pub duration_s: f64,
    /// "finished", "reflex", "link-lost" or "aborted".
    pub end: &'static str,
    /// The error that ended the run, if any.
    pub error: Option<String>,
    /// libfranka name of the reflex that stopped the arm, if any.
    pub reflex: Option<&'static str>,
    /// Ticks run.
    pub ticks: u64,
    /// Frames handed to the sinks.
    pub frames_published: u64,
    /// Frames not delivered.
    pub publish_failures: u64,
    /// Ticks that ended after the next deadline.
    pub overruns: u64,
    /// Wake-ups more than a period late (cyclictest's overrun, for comparison with it).
    pub late_wakeups: u64,
    /// Of those, the ones late because the previous cycle's work ran past their deadline.
    pub late_wakeups_overdue: u64,
    /// States lost on the link.
    pub states_lost: u64,
    /// Wake-up lateness (empty on the virtual clock), µs.
    pub lateness_us: PercentilesUs,
    /// Tick duration, µs.
    pub tick_us: PercentilesUs,
    /// Publish cost per frame, µs.
    pub publish_us: PercentilesUs,
    /// The backend's own work per cycle on the real-time thread (the simulated arm's steps and
    /// the state's assembly), µs; empty when the backend cannot time it.
    pub backend_us: PercentilesUs,
    /// Most subscribers attached at once.
    pub subscribers_max: u64,
    /// Statistics snapshots whose iceoryx2 publish failed.
    pub stats_unpublished: u64,
    /// Ticks holding.
    pub holding_ticks: u64,
    /// Holds started because targets stopped.
    pub watchdog_trips: u64,
    /// Targets taken.
    pub targets_received: u64,
    /// Targets refused.
    pub targets_rejected: u64,
    /// Targets clamped.
    pub targets_clamped: u64,
    /// Targets already older than the watchdog age when they arrived (not taken).
    pub targets_stale: u64,
    /// Targets moved into the workspace.
    pub targets_outside_workspace: u64,
    /// Targets the envelope refused (a jump between consecutive targets, a joint target
    /// outside the workspace).
    pub targets_refused_by_envelope: u64,
    /// Holds the operator asked for (enable released).
    pub operator_holds: u64,
    /// Non-finite states.
    pub invalid_states: u64,
    /// Timing samples missed.
    pub samples_dropped: u64,
    /// FNV-1a 64 of every frame's bytes in order: equal digests mean identical streams.
    pub frames_digest: Option<String>,
    /// Frames written to the recording.
    pub recorded_frames: Option<usize>,
    /// Frames the recording's writer had no room for (it fell [`crate::frame_log::FRAME_QUEUE_LEN`]
    /// frames behind); they were still published.
    pub recording_dropped: u64,
    /// Reflexes the session recovered from automatically (`auto-recover`), by libfranka name.
    pub reflexes_recovered: Vec<&'static str>,
    /// Real-time setup.
    pub rt: RtReport,
    /// `CLOCK_MONOTONIC` when the real-time thread was started and when it had ended, ns: the
    /// host's clock every process shares, so a witness of the host's stalls in another process
    /// can say what it saw over the loop's life or just before it ended.
    pub loop_mono_ns: (u64, u64),
}

/// 64-bit FNV-1a over the frames' bytes.
pub fn frames_digest(frames: &[JointFrame]) -> u64 {
    let mut d = crate::frames::FramesDigest::new();
    frames.iter().for_each(|f| d.add(f));
    d.value()
}

/// Builds the target stream of a source (non-RT: IK and resampling happen here).
pub fn build_stream(
    source: &Source,
    seed: u64,
    duration: Duration,
) -> Result<Option<(TargetStream, Option<String>)>, SessionError> {
    Ok(match source {
        Source::Star => {
            let cfg = StarConfig { duration_s: duration.as_secs_f64(), ..StarConfig::default() };
            Some((star_session(seed, &cfg).map_err(|e| SessionError::Source(e.to_string()))?, None))
        }
        Source::Replay { path, group } => {
            let r = load_joint_replay(path, &JointReplayOptions { group: *group, ..Default::default() })
                .map_err(|e| SessionError::Source(e.to_string()))?;
            let mut report = r.report.to_string();
            if !r.filled_joints.is_empty() {
                report.push_str(&format!("; joints {:?} not in the file, held at the home pose", r.filled_joints));
            }
            Some((r.stream, Some(report)))
        }
        Source::Mcap { path } => {
            let (r, rep) =
                crate::recording_source::load_recording(path).map_err(|e| SessionError::Source(e.to_string()))?;
            let mut report = format!("{} joint states from the recording", rep.states);
            if rep.malformed + rep.out_of_order > 0 {
                report
                    .push_str(&format!("; {} malformed and {} out of order dropped", rep.malformed, rep.out_of_order));
            }
            if rep.cut {
                report.push_str("; the recording ends in a cut chunk (a killed recorder): replayed up to it");
            }
            report.push_str(&format!("; {}", r.report));
            Some((r.stream, Some(report)))
        }
        Source::EePath { path, group, time_scale } => {
            let r = load_ee_path_replay(path, &EePathOptions { group: *group, time_scale: *time_scale })
                .map_err(|e| SessionError::Source(e.to_string()))?;
            Some((r.stream, Some(r.report.to_string())))
        }
        Source::Ipc | Source::Hold => None,
    })
}

enum Input<'a> {
    Stream(StreamTargets<'a>),
    Ipc(IpcTargets),
    None(NoTargets),
}

impl TargetInput for Input<'_> {
    fn poll(&mut self, elapsed_ns: u64) -> Option<crate::frames::TeleopTarget> {
        match self {
            Input::Stream(s) => s.poll(elapsed_ns),
            Input::Ipc(s) => s.poll(elapsed_ns),
            Input::None(s) => s.poll(elapsed_ns),
        }
    }

    fn stamp_clock(&self) -> crate::ports::StampClock {
        match self {
            Input::Stream(s) => s.stamp_clock(),
            Input::Ipc(s) => s.stamp_clock(),
            Input::None(s) => s.stamp_clock(),
        }
    }
}

struct LoopResult {
    run: Result<crate::backend::RunReport, BackendError>,
    /// Reflexes recovered from: code and robot time.
    recovered: Vec<(u32, u64)>,
    rt: RtReport,
    /// The virtual clock's digest of every frame, and how many.
    digest: Option<(u64, u64)>,
    /// The robot library's own message about the failure, if any.
    detail: Option<String>,
}

/// Runs the backend, recovering from up to `auto_recover` reflexes. The report it returns (or
/// the error's) counts the cycles and states of every run of the session, the recovered ones too.
#[allow(clippy::result_large_err)]
fn drive<B: RobotBackend, T: crate::backend::Tick>(
    backend: &mut B,
    tick: &mut T,
    auto_recover: u32,
    stop: &AtomicBool,
    recovered: &mut Vec<(u32, u64)>,
) -> Result<crate::backend::RunReport, BackendError> {
    let mut earlier: Option<crate::backend::RunReport> = None;
    loop {
        let mut run = backend.run(tick);
        if let Some(e) = &earlier {
            match &mut run {
                Ok(r) => r.add_earlier(e),
                Err(err) => err.report_mut().add_earlier(e),
            }
        }
        match run {
            Err(BackendError::Reflex { code, at_ns, report })
                if (recovered.len() as u32) < auto_recover && !stop.load(Relaxed) && backend.recover() =>
            {
                recovered.push((code, at_ns));
                earlier = Some(report);
            }
            other => return other,
        }
    }
}

type FrankaOutcome = (Result<crate::backend::RunReport, BackendError>, Option<String>);

/// A session on the real arm: the Panda through libfranka-rs, the FR3 through franka-rs.
fn franka_run<T: crate::backend::Tick>(
    f: &crate::robot_config::FrankaSettings,
    tick: &mut T,
    auto_recover: u32,
    stop: &AtomicBool,
    recovered: &mut Vec<(u32, u64)>,
) -> Result<FrankaOutcome, SessionError> {
    use franka_facts::model::RobotModel;
    #[cfg(any(feature = "franka", feature = "fr3"))]
    let refused = |e: crate::arm::FrankaError| SessionError::Robot(e.to_string());
    match f.model {
        #[cfg(feature = "franka")]
        RobotModel::Panda => {
            let mut b =
                crate::franka::FrankaBackend::connect(crate::arm::FrankaConfig::from_settings(f)).map_err(refused)?;
            Ok((drive(&mut b, tick, auto_recover, stop, recovered), b.last_error().map(str::to_string)))
        }
        #[cfg(feature = "fr3")]
        RobotModel::Fr3 => {
            let mut b = crate::fr3::Fr3Backend::connect(crate::arm::FrankaConfig::from_settings(f)).map_err(refused)?;
            Ok((drive(&mut b, tick, auto_recover, stop, recovered), b.last_error().map(str::to_string)))
        }
        #[allow(unreachable_patterns)]
        m => {
            // not an error swallowed: the arguments are unused in a build without the features
            let _ = (&tick, auto_recover, stop, &recovered);
            Err(SessionError::Robot(format!(
                "this rt-core was built without the `{}` feature",
                if m == RobotModel::Panda { "franka" } else { "fr3" }
            )))
        }
    }
}

#[cfg(feature = "sim")]
fn sim_run<T: crate::backend::Tick>(
    settings: &Settings,
    start_q: [f64; franka_facts::limits::JOINTS],
    tick: &mut T,
    stop: &AtomicBool,
    recovered: &mut Vec<(u32, u64)>,
) -> Result<Result<crate::backend::RunReport, BackendError>, SessionError> {
    use crate::sim::{SimBackend, SimBackendConfig};
    use sim_backend::clock::Pacing;
    use sim_backend::world::SimConfig;
    let mut backend = SimBackend::new(SimBackendConfig {
        world: SimConfig { seed: settings.seed, start_q_rad: start_q, model: settings.model, ..SimConfig::default() },
        pacing: match settings.clock {
            ClockKind::Virtual => Pacing::Virtual,
            ClockKind::RealTime => Pacing::RealTime,
        },
        faults: settings.faults.clone(),
        link_timeout_ms: 100,
    });
    Ok(drive(&mut backend, tick, settings.auto_recover, stop, recovered))
}

#[cfg(not(feature = "sim"))]
fn sim_run<T: crate::backend::Tick>(
    _: &Settings,
    _: [f64; franka_facts::limits::JOINTS],
    _: &mut T,
    _: &AtomicBool,
    _: &mut Vec<(u32, u64)>,
) -> Result<Result<crate::backend::RunReport, BackendError>, SessionError> {
    Err(SessionError::Robot("this rt-core was built without the simulated Panda (feature `sim`)".into()))
}

/// Runs a session to its end. `stop` ends it early (e.g. on Ctrl-C).
pub fn run_session(settings: &Settings, stop: Arc<AtomicBool>) -> Result<SessionSummary, SessionError> {
    let stream = build_stream(&settings.source, settings.seed, settings.duration)?;
    let names = ServiceNames::new(&settings.service_prefix);
    let shared = TickShared::new();
    let stats_done = Arc::new(AtomicBool::new(false));
    let stats_thread =
        stats::spawn(shared.clone(), stats_done.clone(), settings.ipc.then(|| names.clone()), Duration::from_secs(1));
    // The recording is written as frames come, so rt-core's memory does not grow with the
    // session; the virtual clock waits for its writer (it waits for no deadline), the real-time
    // clock never does. Virtual sessions are compared by their frames' digest.
    let virtual_clock = settings.clock == ClockKind::Virtual;
    let when_full = if virtual_clock { WhenFull::Wait } else { WhenFull::Count };
    let (log, log_sink) = match &settings.record {
        Some(path) => {
            let (log, sink) = FrameLog::start(path, crate::frame_log::FRAME_QUEUE_LEN, when_full)?;
            (Some(log), Some(sink))
        }
        None => (None, None),
    };

    let loop_started = franka_facts::clock::monotonic_ns();
    let rt_loop = RtLoop { settings, stream: &stream, names: &names, shared: &shared, stop: &stop, virtual_clock };
    let result = std::thread::scope(|scope| {
        let handle =
            std::thread::Builder::new().name("twinsync-rt".into()).spawn_scoped(scope, || rt_loop.run(log_sink));
        match handle {
            Ok(h) => h.join().map_err(|_| SessionError::LoopPanicked)?,
            Err(e) => Err(SessionError::Source(format!("cannot start the real-time thread: {e}"))),
        }
    });
    let loop_ended = franka_facts::clock::monotonic_ns();
    stats_done.store(true, Relaxed);
    // the recording is closed whatever ended the loop: what it holds is kept
    let logged = log.map(FrameLog::finish).transpose();
    let outcome: StatsOutcome = stats_thread.join().map_err(|_| SessionError::LoopPanicked)?;
    let result = result?;
    let logged = logged?;
    Ok(summarise(settings, &stream, result, outcome, logged, (loop_started, loop_ended)))
}

/// What the real-time thread needs of the session.
struct RtLoop<'a> {
    settings: &'a Settings,
    stream: &'a Option<(TargetStream, Option<String>)>,
    names: &'a ServiceNames,
    shared: &'a Arc<TickShared>,
    stop: &'a Arc<AtomicBool>,
    virtual_clock: bool,
}

impl RtLoop<'_> {
    /// The real-time thread: its ports first (they allocate), then its real-time setup, then the
    /// loop on the session's backend.
    fn run(&self, log_sink: Option<crate::frame_log::QueueSink>) -> Result<LoopResult, SessionError> {
        let settings = self.settings;
        let node = if settings.ipc { Some(ipc::create_node("twinsync-rt-core")?) } else { None };
        // no IPC: frames go nowhere (`None` is a sink that takes everything)
        let sink = node.as_ref().map(|n| IpcFrameSink::new(n, self.names)).transpose()?;
        let input = match (&settings.source, self.stream, &node) {
            (Source::Ipc, _, Some(n)) => Input::Ipc(IpcTargets::new(n, self.names)?),
            (_, Some((s, _)), _) => Input::Stream(StreamTargets::new(s.cursor())),
            _ => Input::None(NoTargets),
        };
        let digest = self.virtual_clock.then(DigestSink::default);
        let cfg = TickConfig {
            limit_scale: settings.limit_scale,
            model: settings.model,
            max_target_age_ns: settings.max_target_age_ns,
            duration_ns: settings.duration.as_nanos() as u64,
            clock: if self.virtual_clock { FrameClock::Virtual } else { FrameClock::Monotonic },
            envelope: settings.envelope,
        };
        let mut tick = ControlTick::new(cfg, (sink, (digest, log_sink)), input, self.shared.clone(), self.stop.clone());
        let rt = rt::apply(&settings.rt)?;
        let mut recovered = Vec::new();
        let mut detail = None;
        let start_q = self.stream.as_ref().map_or(franka_facts::limits::Q_HOME_RAD, |(s, _)| s.start_q_rad);
        let run = match &settings.backend {
            BackendSettings::Sim => sim_run(settings, start_q, &mut tick, self.stop, &mut recovered)?,
            BackendSettings::Franka(f) => {
                let (run, last_error) = franka_run(f, &mut tick, settings.auto_recover, self.stop, &mut recovered)?;
                detail = last_error;
                run
            }
        };
        let (_, (digest, _)) = tick.into_sink();
        Ok(LoopResult { run, recovered, rt, digest: digest.map(|d| d.digest()), detail })
    }
}

/// How the loop ended: its name in the summary, the error said, and the states lost.
fn ending(result: &LoopResult) -> (&'static str, Option<String>, u64) {
    let (end, error, states_lost) = match &result.run {
        Ok(r) => ("finished", None, r.states_lost),
        Err(e @ BackendError::Reflex { report, .. }) => ("reflex", Some(e.to_string()), report.states_lost),
        Err(e @ BackendError::LinkLost { report, .. }) => ("link-lost", Some(e.to_string()), report.states_lost),
        Err(e @ BackendError::Aborted { report, .. }) => ("aborted", Some(e.to_string()), report.states_lost),
    };
    let error = match (error, &result.detail) {
        (Some(e), Some(d)) => Some(format!("{e} (libfranka-rs: {d})")),
        (e, _) => e,
    };
    (end, error, states_lost)
}

/// The session's summary from what the loop, the stats thread and the recording reported.
fn summarise(
    settings: &Settings,
    stream: &Option<(TargetStream, Option<String>)>,
    result: LoopResult,
    outcome: StatsOutcome,
    logged: Option<crate::frame_log::LogOutcome>,
    loop_mono_ns: (u64, u64),
) -> SessionSummary {
    let digest = result.digest.map(|(d, _)| d).or(logged.map(|l| l.digest));
    let (end, error, states_lost) = ending(&result);
    let s = outcome.stats;
    SessionSummary {
        backend: match settings.backend {
            BackendSettings::Sim => "sim",
            BackendSettings::Franka(_) => "franka",
        },
        robot_model: settings.model.name(),
        source: stream.as_ref().map_or_else(
            || match settings.source {
                Source::Ipc => "teleop targets over iceoryx2".to_string(),
                _ => "none (the arm holds)".to_string(),
            },
            |(s, _)| s.description.clone(),
        ),
        source_report: stream.as_ref().and_then(|(_, r)| r.clone()),
        clock: if settings.clock == ClockKind::Virtual { "virtual" } else { "real-time" },
        seed: settings.seed,
        duration_s: settings.duration.as_secs_f64(),
        end,
        error,
        reflex: franka_facts::Reflex::try_from(s.reflex).ok().map(|r| r.name()),
        ticks: s.ticks,
        frames_published: s.frames_published,
        publish_failures: s.publish_failures,
        overruns: s.overruns,
        late_wakeups: s.late_wakeups,
        late_wakeups_overdue: outcome.late_overdue,
        states_lost,
        lateness_us: s.lateness_ns.into(),
        tick_us: s.tick_ns.into(),
        publish_us: s.publish_ns.into(),
        backend_us: outcome.backend_ns.into(),
        subscribers_max: outcome.subscribers_max,
        stats_unpublished: outcome.unpublished,
        holding_ticks: s.holding_ticks,
        watchdog_trips: s.watchdog_trips,
        targets_received: s.targets_received,
        targets_rejected: s.targets_rejected,
        targets_clamped: s.targets_clamped,
        targets_stale: s.targets_stale,
        targets_outside_workspace: s.targets_outside_workspace,
        targets_refused_by_envelope: s.targets_refused_by_envelope,
        operator_holds: s.operator_holds,
        invalid_states: s.invalid_states,
        samples_dropped: s.samples_dropped,
        frames_digest: digest.map(|d| format!("{d:016x}")),
        recorded_frames: logged.map(|l| l.written as usize),
        recording_dropped: logged.map_or(0, |l| l.dropped),
        reflexes_recovered: result.recovered.iter().map(|(code, _)| crate::backend::reflex_name(*code)).collect(),
        rt: result.rt,
        loop_mono_ns,
    }
}

impl core::fmt::Display for SessionSummary {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let s = self;
        writeln!(f, "twinsync rt-core: {} backend, {} clock, seed {}", s.backend, s.clock, s.seed)?;
        writeln!(f, "  source      {}", s.source)?;
        if let Some(r) = &s.source_report {
            writeln!(f, "  loaded      {r}")?;
        }
        writeln!(f, "  ended       {}{}", s.end, s.error.as_ref().map(|e| format!(": {e}")).unwrap_or_default())?;
        writeln!(
            f,
            "  ticks       {} ({} frames published, {} failed, {} states lost)",
            s.ticks, s.frames_published, s.publish_failures, s.states_lost
        )?;
        let p =
            |x: &PercentilesUs| format!("p50 {:.1}  p99 {:.1}  p99.9 {:.1}  max {:.1} us", x.p50, x.p99, x.p999, x.max);
        if s.lateness_us.count > 0 {
            writeln!(f, "  lateness    {}", p(&s.lateness_us))?;
        }
        writeln!(f, "  tick        {}", p(&s.tick_us))?;
        writeln!(f, "  publish     {}", p(&s.publish_us))?;
        if s.backend_us.count > 0 {
            writeln!(f, "  backend     {}", p(&s.backend_us))?;
        }
        writeln!(
            f,
            "  overruns    {} (late wake-ups {}, {} of them behind the loop's own work)",
            s.overruns, s.late_wakeups, s.late_wakeups_overdue
        )?;
        writeln!(
            f,
            "  targets     {} taken, {} refused, {} clamped; holding {} ticks, watchdog trips {}",
            s.targets_received, s.targets_rejected, s.targets_clamped, s.holding_ticks, s.watchdog_trips
        )?;
        writeln!(
            f,
            "  envelope    {} moved into the workspace, {} refused (jump or outside), {} stale on arrival; {} operator holds",
            s.targets_outside_workspace, s.targets_refused_by_envelope, s.targets_stale, s.operator_holds
        )?;
        writeln!(f, "  subscribers {} at most", s.subscribers_max)?;
        if s.recording_dropped > 0 {
            writeln!(
                f,
                "  recording   {} frames written, {} NOT: the disk fell more than {} s behind (they were published)",
                s.recorded_frames.unwrap_or(0),
                s.recording_dropped,
                crate::frame_log::FRAME_QUEUE_LEN / 1000
            )?;
        }
        if !s.reflexes_recovered.is_empty() {
            writeln!(f, "  recovered   {} reflexes: {}", s.reflexes_recovered.len(), s.reflexes_recovered.join(", "))?;
        }
        let rt = &s.rt;
        writeln!(
            f,
            "  real time   SCHED_FIFO {}, cpu {}, memory {}, idle CPUs {}",
            rt.fifo_priority.map_or("off".into(), |p| p.to_string()),
            rt.cpu.map_or("any".into(), |c| c.to_string()),
            if rt.memory_locked { "locked" } else { "not locked" },
            if rt.idle_poll { "poll (wake-up latency 0 us)" } else { "may sleep" }
        )?;
        Ok(())
    }
}
