//! `agent run`: the co-design live. Follows the frames, publishes the plan of each next segment
//! (or, for the deadband sender, each reading to send), and re-runs the twin from its receive
//! reports to know e(k) exactly as the twin showed it ([`mirror`]). The policy's state is e(k)
//! as the device knows it when the reports are in ([`codesign::feedback::ErrorLedger`],
//! the same rule as the offline environment's).
//!
//! When the twin's feedback stops (a report overdue, the twin silent, no session), the agent
//! falls back to a safe plan and says so; when feedback returns, the policy resumes.

pub mod learned_sender;
pub mod mirror;
pub mod policy;
pub mod stalls;
pub mod state;
pub mod tally;

use crate::policy::calibrate::CalibrationConfig;
use crate::policy::calibrate_bank::BankConfig;
use crate::policy::calibrate_bound::BoundSpec;
use crate::policy::deadband::DeadbandGuard;
use crate::policy::onnx_actor::OnnxActor;
use codesign::settings::{ModelKeys, TwinModel};
use mirror::Mirror;
use policy::LivePolicy;
use rt_core::config::{ConfigError, FileConfig};
use rt_core::ipc::{self, ServiceNames};
use rt_core::link::SamplingPlan;
use state::{LiveAgent, Ports};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::time::Duration;

use codesign::sampling::SegmentPlan;

/// Validated settings of the live agent.
#[derive(Debug)]
pub struct AgentSettings {
    /// The policy.
    pub policy: LivePolicy,
    /// The bound on the average error, deg^2, if known.
    pub bound_deg2: Option<f64>,
    /// The twin the agent mirrors (the same `[twin]` the endpoint runs).
    pub twin: TwinModel,
    /// The safe plan.
    pub fallback: SegmentPlan,
    /// Slack on a report's due time.
    pub feedback_slack_slots: u64,
    /// Plans go out this many slots before their segment.
    pub lead_slots: u64,
    /// Window of the deadband's errors.
    pub error_window_slots: u32,
    /// The constraint guard (learned policy only; None: off).
    pub guard: Option<policy::ConstraintGuard>,
    /// Stop after this many slots of frames.
    pub max_slots: Option<u64>,
    /// Stop when no frame came for this long after the first.
    pub idle_exit: Option<Duration>,
    /// The display log.
    pub display_log: Option<PathBuf>,
    /// Every counted segment, as it is final (CSV).
    pub segments_csv: Option<PathBuf>,
    /// The link's feedback is the twin's predictions (`[link] feedback = "predictions"`).
    pub predictions_feedback: bool,
    /// iceoryx2 service prefix.
    pub service_prefix: String,
}

fn invalid(key: &'static str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid { key, message: message.into() }
}

impl AgentSettings {
    /// From the session file's `[agent]` and `[twin]` (flags already merged).
    pub fn from_file_config(c: &FileConfig) -> Result<Self, ConfigError> {
        let a = &c.agent;
        // the device's re-run of the twin: the twin endpoint's keys (bridge::config::twin)
        let t = &c.twin;
        let keys = ModelKeys {
            predictor: t.predictor.as_deref(),
            model: t.model.as_deref(),
            horizon_slots: t.horizon_slots,
            reconstruction: t.reconstruction.as_deref(),
        };
        let twin = TwinModel::from_keys(&keys).map_err(|e| invalid(e.key, e.message))?;
        let policy = live_policy(a, &twin)?;
        let bound_deg2 = a.bound_deg2.or(policy.trained_bound_deg2());
        if let Some(b) = bound_deg2 {
            if !(b.is_finite() && b > 0.0) {
                return Err(invalid("agent.bound-deg2", format!("must be positive, got {b}")));
            }
        }
        let fallback = SegmentPlan::new(a.fallback_w.unwrap_or(50), a.fallback_n.unwrap_or(50))
            .map_err(|e| invalid("agent.fallback-n", e.to_string()))?;
        let slack = a.feedback_slack_ms.unwrap_or(30.0);
        if !(slack.is_finite() && (0.0..=10_000.0).contains(&slack)) {
            return Err(invalid("agent.feedback-slack-ms", format!("must be within 0..=10000, got {slack}")));
        }
        let idle = a.idle_exit_ms.unwrap_or(2000.0);
        if !(idle.is_finite() && (0.0..=1e12).contains(&idle)) {
            return Err(invalid("agent.idle-exit-ms", format!("must be within 0..=1e12 (ms), got {idle}")));
        }
        let guard = match (&policy, bound_deg2, a.guard.unwrap_or(true)) {
            (LivePolicy::KcTd3(actor), Some(b), true) => {
                Some(policy::ConstraintGuard::new(b, a.guard_window.unwrap_or(20) as usize, actor.space().w_min))
            }
            _ => None,
        };
        Ok(Self {
            guard,
            policy,
            bound_deg2,
            twin,
            fallback,
            feedback_slack_slots: slack.ceil() as u64,
            lead_slots: u64::from(a.lead_slots.unwrap_or(10).min(1000)),
            error_window_slots: if a.policy.as_deref() == Some("calibrated") {
                calibrated_window_slots(a)
            } else {
                a.error_window_slots.unwrap_or(100).max(1)
            },
            max_slots: a.max_slots,
            idle_exit: (idle > 0.0).then(|| Duration::from_secs_f64(idle / 1e3)),
            display_log: a.display_log.clone(),
            segments_csv: a.segments_csv.clone(),
            predictions_feedback: match c.link.feedback.as_deref() {
                None | Some("report") => false,
                Some("predictions") => true,
                Some(o) => return Err(invalid("link.feedback", format!("`{o}`: use report or predictions"))),
            },
            service_prefix: c.ipc.service_prefix.clone().unwrap_or_else(|| "twinsync".into()),
        })
    }
}

/// This process's CPU time so far, user and system, s (NaN where it cannot be read).
pub fn process_cpu_s() -> f64 {
    // SAFETY: getrusage writes the struct it is given and reads nothing else
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 {
        return f64::NAN;
    }
    let s = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    s(u.ru_utime) + s(u.ru_stime)
}

/// The calibrated sender's controller when `[agent] calibrator` is not given.
pub const DEFAULT_CALIBRATOR: policy::CalibratorKind = policy::CalibratorKind::Ratio;

/// The calibrated sender's window, slots: the agent's error window, 50 unless set (the
/// evaluation's, its shortest W).
fn calibrated_window_slots(a: &rt_core::session_config::AgentSection) -> u32 {
    a.error_window_slots.unwrap_or(50).max(1)
}

/// The policy `[agent]` names, with its actor loaded or its parameters checked.
fn live_policy(a: &rt_core::session_config::AgentSection, twin: &TwinModel) -> Result<LivePolicy, ConfigError> {
    Ok(match a.policy.as_deref().unwrap_or("kc-td3") {
        "kc-td3" => {
            let path = a.model.clone().unwrap_or_else(|| "models/kc-td3-actor-star-bound-1_8.onnx".into());
            LivePolicy::KcTd3(OnnxActor::load(&path).map_err(|e| invalid("agent.model", e.to_string()))?)
        }
        "fixed" => {
            let (w, n) = (a.w.unwrap_or(70), a.n.unwrap_or(2));
            LivePolicy::Fixed(SegmentPlan::new(w, n).map_err(|e| invalid("agent.n", e.to_string()))?)
        }
        "baseline" => LivePolicy::Baseline,
        name @ ("deadband" | "deadband-resynced") => {
            let t = a.threshold_deg.unwrap_or(0.3);
            if !(t.is_finite() && t > 0.0) {
                return Err(invalid("agent.threshold-deg", format!("must be positive, got {t}")));
            }
            // resynchronised: a reading at least every W_max = 100 slots, and a reading the
            // twin's report says was lost taken out of the sender's mirror
            let guard = if name == "deadband" { DeadbandGuard::NONE } else { DeadbandGuard::resynced(100) };
            LivePolicy::Deadband { threshold_deg: t, guard, sender: None, calibration: None }
        }
        "calibrated" => {
            // told the bound and nothing else about the motion: its windows are the agent's
            // error windows (50 slots unless set, as in the evaluation)
            let window = u64::from(calibrated_window_slots(a));
            let kind = match a.calibrator.as_deref().unwrap_or(DEFAULT_CALIBRATOR.name()) {
                "ratio" => policy::CalibratorKind::Ratio,
                "bank" => policy::CalibratorKind::Bank,
                o => return Err(invalid("agent.calibrator", format!("`{o}`: use ratio or bank"))),
            };
            let spec = match (a.bound_deg2, a.bound_fraction) {
                (Some(_), Some(_)) => return Err(invalid(
                    "agent.bound-fraction",
                    "give the bound in deg^2 (bound-deg2) or as a fraction of the Baseline (bound-fraction), not both",
                )),
                (Some(b), None) if b.is_finite() && b > 0.0 => BoundSpec::Deg2(b),
                (Some(b), None) => return Err(invalid("agent.bound-deg2", format!("must be positive, got {b}"))),
                (None, Some(f)) if f.is_finite() && f > 0.0 && f <= 10.0 => BoundSpec::BaselineFraction(f),
                (None, Some(f)) => {
                    return Err(invalid("agent.bound-fraction", format!("must be within (0, 10], got {f}")))
                }
                (None, None) => {
                    return Err(invalid(
                        "agent.bound-deg2",
                        "the calibrated sender needs the bound it holds the error under: bound-deg2 (deg^2) or \
                         bound-fraction (of the session's Baseline)",
                    ))
                }
            };
            let cal = match kind {
                policy::CalibratorKind::Ratio => {
                    policy::LiveCalibration::new(spec, CalibrationConfig::default(), window)
                }
                policy::CalibratorKind::Bank => {
                    policy::LiveCalibration::bank(spec, BankConfig::default(), window, twin)
                }
            };
            let threshold_deg = cal.cal.threshold_deg();
            // resynchronised; its heartbeat is set from the twin's horizon and the path's delay
            // when the sender starts
            let guard = DeadbandGuard::resynced(100);
            LivePolicy::Deadband { threshold_deg, guard, sender: None, calibration: Some(Box::new(cal)) }
        }
        "event-triggered" => {
            let path = a.model.clone().ok_or_else(|| {
                invalid(
                    "agent.model",
                    "the event-triggered policy needs its actor (agent eval --event-triggered writes it)",
                )
            })?;
            let actor = crate::policy::event_actor::EventActor::load(&path)
                .map_err(|e| invalid("agent.model", e.to_string()))?;
            LivePolicy::EventTriggered(Box::new(learned_sender::LearnedSender::new(actor)))
        }
        other => {
            return Err(invalid(
                "agent.policy",
                format!(
                    "`{other}`: use kc-td3, fixed, deadband, deadband-resynced, calibrated, event-triggered or \
                     baseline"
                ),
            ))
        }
    })
}

/// Why the agent could not run.
#[derive(Debug, thiserror::Error)]
pub enum AgentError {
    /// iceoryx2.
    #[error(transparent)]
    Ipc(#[from] ipc::IpcError),
    /// The segments file.
    #[error(transparent)]
    Segments(#[from] tally::CsvError),
    /// The display log.
    #[error("cannot write the display log {path}: {source}")]
    Log {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
}

/// One segment in the summary.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct SegmentRow {
    /// First slot.
    pub first_slot: u64,
    /// W.
    pub w: u32,
    /// n.
    pub n: u32,
    /// Who chose it.
    pub policy: &'static str,
    /// e(k), deg^2 (null: not known).
    pub error_deg2: Option<f64>,
    /// The state the plan was chosen on (e(j) as the device knew it), deg^2 (null: the bridge's
    /// default, or no state yet).
    pub state_deg2: Option<f64>,
    /// The machine disturbed it: a stall of rt-core that lost states, or a reflex, in it or
    /// shortly before it ([`stalls`]).
    pub disturbed: bool,
}

/// The summary at exit (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct AgentSummary {
    /// The policy.
    pub policy: &'static str,
    /// Frames seen.
    pub frames: u64,
    /// First and last slot seen.
    pub slots: (u64, u64),
    /// The first slot of the first segment the agent planned (where the measured span starts).
    pub first_planned_slot: Option<u64>,
    /// Load over the agent's segments: packets per slot (sum of n over sum of W; the deadband:
    /// readings sent per slot), the offline evaluation's definition.
    pub load: f64,
    /// Readings sent per slot over the measured span (one load for every policy).
    pub packets_per_slot: f64,
    /// Mean of the known per-segment (deadband: per-window) errors, deg^2.
    pub avg_error_deg2: f64,
    /// Segments (windows) whose error is known / counted.
    pub errors_known: usize,
    /// Segments (windows) counted.
    pub errors_counted: usize,
    /// The bound, deg^2.
    pub bound_deg2: Option<f64>,
    /// Whether the average error is at most the bound.
    pub constraint_met: Option<bool>,
    /// Stalls of rt-core the frames showed (gaps of [`stalls::STALL_STATES`] states or more),
    /// and the states lost in them.
    pub machine_stalls: (u64, u64),
    /// Segments (windows) counted that the machine disturbed: a stall or a reflex in them or
    /// up to [`stalls::REACH_SLOTS`] before them.
    pub errors_disturbed: usize,
    /// Mean of the known errors of the segments (windows) the machine did not disturb, deg^2:
    /// what the policy achieved where the host let the arm run (NaN: none).
    pub undisturbed_avg_error_deg2: f64,
    /// Those segments (windows) whose error is known.
    pub undisturbed_errors_known: usize,
    /// Whether that mean is at most the bound.
    pub undisturbed_constraint_met: Option<bool>,
    /// Plans published.
    pub plans_published: u64,
    /// Times the constraint guard engaged, and segments it capped.
    pub guard: Option<(u64, u64)>,
    /// Runs of the trained actor that failed (each gave the safe plan or knobs).
    pub actor_failures: u64,
    /// The learned event-triggered sender: periods it set its knobs for, and the share of its
    /// samples lost as the twin's reports showed it at the end.
    pub event_periods: Option<(u64, f64)>,
    /// The calibrated sender's thresholds: the smallest, the mean and the largest chosen, deg,
    /// and the windows they were chosen for.
    pub calibrated_thresholds_deg: Option<(f64, f64, f64, u64)>,
    /// The calibrated sender's controller (`ratio` or `bank`), and the share of its readings
    /// the twin's reports said were lost (the meter's last reading).
    pub calibrator: Option<(String, f64)>,
    /// The agent process's CPU time when the summary was made, user and system, s (the
    /// calibrated sender's bank runs 18 senders and their twins beside the real one).
    pub cpu_s: f64,
    /// The calibrated sender's bound as a fraction of the Baseline (None: absolute).
    pub bound_fraction: Option<f64>,
    /// The Baseline's error the agent measured online over the session (every reading, shown
    /// on arrival one probed delay later), deg²: `bound_deg2` is `bound_fraction` of it.
    pub baseline_online_deg2: Option<f64>,
    /// The resynchronised deadband sender: readings the twin's reports said were lost that its
    /// mirror let go of (each rebuilt the mirror).
    pub deadband_resyncs: u64,
    /// The deadband senders: the readings the twin's reports said never arrived, as (the
    /// reading's slot, the slot the agent read the report in), the first [`LOST_SLOTS_KEPT`]:
    /// an offline run can be given the same losses, and the second less the first is how late
    /// the sender learned of each.
    pub deadband_lost_slots: Vec<(u64, u64)>,
    /// What the agent's iceoryx2 hand-offs failed to do, counted (none is retried).
    pub ipc: IpcFaults,
    /// Times the agent fell back to the safe plan.
    pub fallbacks: u64,
    /// Slots planned on the safe plan.
    pub fallback_slots: u64,
    /// Segments the bridge ran on its default plan.
    pub default_segments: u64,
    /// Twin sessions seen.
    pub epochs: u64,
    /// Slots whose display the agent computed.
    pub slots_shown: u64,
    /// Slots without a frame (states the robot lost in late cycles), filled by a straight line.
    pub slots_lost: u64,
    /// Feedback mode `predictions`: closes whose prediction never came.
    pub predictions_missing: u64,
    /// Closes the twin reported after the agent had shown a slot they change (the re-run of
    /// the twin's display is wrong there): counted, and the first few with what the agent knew.
    pub closes_late: (u64, Vec<mirror::LateClose>),
    /// The segments counted, the first [`tally::ROWS_KEPT`] of them (every one is in the
    /// segments file, if one was asked for).
    pub segments: Vec<SegmentRow>,
    /// Segments counted but not in `segments`.
    pub segments_omitted: u64,
    /// Window errors (deadband), deg^2, the first [`tally::ROWS_KEPT`].
    pub window_errors_deg2: Vec<f64>,
    /// Windows counted but not in `window_errors_deg2`.
    pub windows_omitted: u64,
    /// Why the segments file is incomplete, if it is.
    pub segments_csv_error: Option<String>,
    /// (slot, reason) of each fallback, and the slot each ended.
    pub fallback_log: Vec<(u64, String)>,
}

/// Frames the agent listens for the bridge's running segments before it plans its first.
const STARTUP_LISTEN_SLOTS: u64 = 100;

/// The agent's failed iceoryx2 hand-offs.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct IpcFaults {
    /// Plans (and keep-alives) the agent could not publish: the bridge device never saw them.
    pub plans_unpublished: u64,
    /// Receives that failed (frames, link feedback, predictions, link statistics); each ended
    /// that service's drain for the cycle.
    pub receive_errors: u64,
    /// Link feedback of a kind this agent does not know (dropped).
    pub feedback_unknown: u64,
}

/// Lost readings' slots the summary keeps (a 20 s session at 1 % loss has a handful).
pub const LOST_SLOTS_KEPT: usize = 2_000;

/// Runs the agent until `stop`, `max_slots` or the frames stop.
pub fn run(s: AgentSettings, stop: &AtomicBool, log: &mut dyn FnMut(&str)) -> Result<AgentSummary, AgentError> {
    let names = ServiceNames::new(&s.service_prefix);
    let node = ipc::create_node("twinsync-agent")?;
    let frames = ipc::frame_subscriber(&node, &names, ipc::FRAME_BUFFER_MAX)?;
    let plan_service = ipc::sampling_plan_service(&node, &names)?;
    let plans = ipc::publisher(&plan_service, &names.sampling_plans())?;
    let fb_service = ipc::link_feedback_service(&node, &names)?;
    let feedback = ipc::subscriber(&fb_service, &names.link_feedback(), 4096)?;
    let stats_service = ipc::link_stats_service(&node, &names)?;
    let stats_sub = ipc::subscriber(&stats_service, &names.link_stats(), 16)?;
    let log_file = match &s.display_log {
        Some(p) => Some(std::fs::File::create(p).map_err(|source| AgentError::Log { path: p.clone(), source })?),
        None => None,
    };
    let mut mirror = Mirror::new(s.twin.clone(), s.error_window_slots, log_file);
    if s.predictions_feedback {
        mirror = mirror.with_predictions();
    }
    let prediction_service = ipc::twin_prediction_service(&node, &names)?;
    let predictions = ipc::subscriber(&prediction_service, &names.twin_predictions(), 256)?;
    let tally = tally::Tally::new(s.segments_csv.as_deref())?;
    let (idle_exit, max_slots) = (s.idle_exit, s.max_slots);
    let mut agent = LiveAgent::new(s, mirror, tally);
    let mut io = LivePorts { plans: &plans, log };
    loop {
        let now = now_ns();
        if stop.load(Relaxed) {
            break;
        }
        if let Some(idle) = idle_exit {
            if agent.last_frame_ns() > 0 && now - agent.last_frame_ns() > idle.as_nanos() as u64 {
                io.log("the frames stopped: exiting");
                break;
            }
        }
        if max_slots.is_some_and(|m| agent.frames() >= m) {
            break;
        }
        let drains = [
            ipc::drain(&stats_sub, usize::MAX, |st| agent.on_link_stats(*st)),
            ipc::drain(&feedback, 8192, |fb| agent.on_feedback(fb)),
            ipc::drain(&predictions, usize::MAX, |p| agent.on_prediction(p)),
            ipc::drain(&frames, ipc::FRAME_BUFFER_MAX, |f| agent.on_frame(f, now, &mut io)),
        ];
        agent.ipc_faults().receive_errors += drains.iter().filter(|d| d.failed).count() as u64;
        agent.after_frames(&mut io);
        std::thread::sleep(Duration::from_micros(200));
    }
    Ok(agent.finish())
}

/// The live ports: the plans' iceoryx2 publisher and the log.
struct LivePorts<'a> {
    plans: &'a ipc::IpcPublisher<SamplingPlan>,
    log: &'a mut dyn FnMut(&str),
}

impl Ports for LivePorts<'_> {
    fn publish_plan(&mut self, p: &SamplingPlan) -> bool {
        ipc::send_copy(self.plans, *p).is_ok()
    }
    fn log(&mut self, line: &str) {
        (self.log)(line)
    }
}

impl AgentSummary {
    /// The summary of an agent that has seen nothing yet.
    fn empty(policy: &'static str, bound_deg2: Option<f64>) -> Self {
        AgentSummary {
            policy,
            frames: 0,
            slots: (0, 0),
            first_planned_slot: None,
            load: 0.0,
            packets_per_slot: 0.0,
            avg_error_deg2: f64::NAN,
            errors_known: 0,
            errors_counted: 0,
            bound_deg2,
            constraint_met: None,
            machine_stalls: (0, 0),
            errors_disturbed: 0,
            undisturbed_avg_error_deg2: f64::NAN,
            undisturbed_errors_known: 0,
            undisturbed_constraint_met: None,
            guard: None,
            actor_failures: 0,
            event_periods: None,
            calibrated_thresholds_deg: None,
            calibrator: None,
            cpu_s: 0.0,
            bound_fraction: None,
            baseline_online_deg2: None,
            deadband_resyncs: 0,
            deadband_lost_slots: Vec::new(),
            ipc: IpcFaults::default(),
            plans_published: 0,
            fallbacks: 0,
            fallback_slots: 0,
            default_segments: 0,
            epochs: 0,
            slots_shown: 0,
            slots_lost: 0,
            predictions_missing: 0,
            closes_late: (0, Vec::new()),
            segments: Vec::new(),
            segments_omitted: 0,
            window_errors_deg2: Vec::new(),
            windows_omitted: 0,
            segments_csv_error: None,
            fallback_log: Vec::new(),
        }
    }
}

/// `CLOCK_MONOTONIC` in ns: the one clock of `franka-facts`.
pub use franka_facts::clock::monotonic_ns as now_ns;

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(text: &str) -> Result<AgentSettings, ConfigError> {
        AgentSettings::from_file_config(&FileConfig::parse(text, std::path::Path::new("t.toml")).expect("toml"))
    }

    #[test]
    fn out_of_range_settings_name_their_key_and_never_panic() {
        assert!(settings("[agent]\npolicy = \"fixed\"\n").is_ok());
        for (text, key) in [
            // 1e300 ms once panicked in Duration::from_secs_f64 (the session_toml fuzz target's
            // agent half found the same in parse_duration)
            ("[agent]\npolicy = \"fixed\"\nidle-exit-ms = 1e300\n", "agent.idle-exit-ms"),
            ("[agent]\npolicy = \"fixed\"\nidle-exit-ms = -1\n", "agent.idle-exit-ms"),
            ("[agent]\npolicy = \"fixed\"\nfeedback-slack-ms = 1e300\n", "agent.feedback-slack-ms"),
            ("[agent]\npolicy = \"deadband\"\nthreshold-deg = 0\n", "agent.threshold-deg"),
            ("[agent]\npolicy = \"fixed\"\nbound-deg2 = -1\n", "agent.bound-deg2"),
            ("[agent]\npolicy = \"dice\"\n", "agent.policy"),
        ] {
            match settings(text) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
    }
}
