//! Session configuration: a TOML file (unknown keys are errors naming the key) plus command-line
//! overrides, validated once into [`Settings`]. Nothing after validation sees raw values.
//!
//! ```toml
//! [session]
//! duration = "20s"
//! seed = 7
//! clock = "real-time"      # or "virtual"
//! source = "star"          # star | replay | ee-path | mcap | ipc | hold
//!
//! [rt]
//! priority = 80
//! cpu = 1
//! idle-poll = true         # hold a CPU wake-up latency of 0 us while it runs (default)
//!
//! [[faults]]
//! kind = "stall"
//! at-ms = 2000
//! cycles = 5
//! ```
//!
//! `[robot]` chooses the backend (the simulated Panda, or the arm through libfranka-rs): see
//! [`crate::robot_config`]. The same file configures the other processes of a session (`[link]`,
//! `[agent]`, `[twin]`, `[proxy]`): see [`crate::session_config`].

use crate::rt::RtSettings;
#[cfg(feature = "sim")]
use franka_facts::Reflex;
#[cfg(feature = "sim")]
use sim_backend::faults::{Fault, FaultEvent, FaultPlan};
use std::path::{Path, PathBuf};
use std::time::Duration;

/// A configuration that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read config {path}: {source}")]
    Read {
        /// File.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The file is not valid TOML for this schema (unknown key, wrong type); the message names
    /// the key and its line.
    #[error("config {path}: {message}")]
    Parse {
        /// File.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A value is out of range or settings contradict each other.
    #[error("invalid setting `{key}`: {message}")]
    Invalid {
        /// The setting.
        key: &'static str,
        /// Why.
        message: String,
    },
}

pub(crate) fn invalid(key: &'static str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid { key, message: message.into() }
}

/// How the clock runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClockKind {
    /// As fast as possible, deterministic.
    Virtual,
    /// 1 kHz with absolute-time sleeps.
    RealTime,
}

/// Where targets come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SourceKind {
    /// The synthetic star-drawing operator.
    Star,
    /// A recorded joint trajectory (CSV).
    Replay,
    /// A recorded end-effector path (CSV) through the Cartesian-pose generator.
    EePath,
    /// A twinsync recording (MCAP): its measured joints replayed.
    Mcap,
    /// `TeleopTarget`s over iceoryx2 from another process.
    Ipc,
    /// No operator: the arm holds still.
    Hold,
}

/// `[session]`.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct SessionSection {
    /// e.g. "5s", "500ms", "2m".
    pub duration: Option<String>,
    /// Seed of the simulated world and operator.
    pub seed: Option<u64>,
    /// Clock.
    pub clock: Option<ClockKind>,
    /// Target source.
    pub source: Option<SourceKind>,
    /// Trajectory file for `replay` and `ee-path`.
    pub trajectory: Option<PathBuf>,
    /// Recording to use from a file of several (`run` / `rec` column).
    pub group: Option<i64>,
    /// Time scale of an end-effector path file.
    pub time_scale: Option<f64>,
    /// Write the frames to this CSV at exit.
    pub record: Option<PathBuf>,
    /// Write the JSON summary here.
    pub json: Option<PathBuf>,
}

/// `[rt]`.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct RtSection {
    /// SCHED_FIFO priority 1..=99, or 0 for the normal scheduler.
    pub priority: Option<u8>,
    /// CPU to pin the loop to.
    pub cpu: Option<usize>,
    /// mlockall.
    pub lock_memory: Option<bool>,
    /// Fail when real time is not permitted.
    pub require_rt: Option<bool>,
    /// Hold a CPU wake-up latency of 0 µs while the session runs (idle CPUs poll; default true).
    pub idle_poll: Option<bool>,
}

/// `[control]`.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct ControlSection {
    /// Hold the arm when the newest target is older than this, ms.
    pub max_target_age_ms: Option<f64>,
    /// Fraction (0, 1] of the Panda limits the rate limiter uses.
    pub limit_scale: Option<f64>,
    /// Recover automatically from up to this many reflexes and carry on (default 0). For the
    /// simulated arm and benchmarks; on a real arm a person should decide.
    pub auto_recover: Option<u32>,
}

/// `[envelope]`: where targets may take the end effector and how fast (docs/teleop.md).
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct EnvelopeSection {
    /// Lower corner of the workspace box, base frame, m: `[x, y, z]`.
    pub min_m: Option<[f64; 3]>,
    /// Upper corner.
    pub max_m: Option<[f64; 3]>,
    /// The floor plane's height, m.
    pub floor_z_m: Option<f64>,
    /// Radius of the keep-out cylinder around the base, m (0: none).
    pub keepout_radius_m: Option<f64>,
    /// Its height, m.
    pub keepout_height_m: Option<f64>,
    /// Largest translation between consecutive targets, m.
    pub max_jump_m: Option<f64>,
    /// Largest rotation between consecutive targets, rad.
    pub max_jump_rad: Option<f64>,
    /// Teleop speed cap, m/s.
    pub max_speed_m_s: Option<f64>,
    /// Teleop rotation speed cap, rad/s.
    pub max_rotation_rad_s: Option<f64>,
}

impl EnvelopeSection {
    /// The envelope, defaults where unset, validated.
    pub fn envelope(&self) -> Result<crate::envelope::Envelope, ConfigError> {
        let d = crate::envelope::Envelope::default();
        let e = crate::envelope::Envelope {
            workspace: crate::envelope::Workspace {
                min_m: self.min_m.unwrap_or(d.workspace.min_m),
                max_m: self.max_m.unwrap_or(d.workspace.max_m),
                floor_z_m: self.floor_z_m.unwrap_or(d.workspace.floor_z_m),
                keepout_radius_m: self.keepout_radius_m.unwrap_or(d.workspace.keepout_radius_m),
                keepout_height_m: self.keepout_height_m.unwrap_or(d.workspace.keepout_height_m),
            },
            max_jump_m: self.max_jump_m.unwrap_or(d.max_jump_m),
            max_jump_rad: self.max_jump_rad.unwrap_or(d.max_jump_rad),
            max_speed_m_s: self.max_speed_m_s.unwrap_or(d.max_speed_m_s),
            max_rotation_rad_s: self.max_rotation_rad_s.unwrap_or(d.max_rotation_rad_s),
        };
        if e.max_speed_m_s > franka_facts::limits::P_DOT_MAX_M_S {
            return Err(invalid("envelope.max-speed-m-s", "the teleop cap must be below the Panda's 1.7 m/s"));
        }
        e.validate().map_err(|m| invalid("envelope", m.to_string()))?;
        Ok(e)
    }
}

/// `[ipc]`.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct IpcSection {
    /// Prefix of every service name.
    pub service_prefix: Option<String>,
    /// Publish over iceoryx2 at all.
    pub enabled: Option<bool>,
}

impl SessionSection {
    /// The session's length, its source's kind, and the source (with its trajectory file).
    fn validate(&self) -> Result<(Duration, SourceKind, Source), ConfigError> {
        let duration = match &self.duration {
            Some(d) => parse_duration(d).map_err(|m| invalid("session.duration", m.to_string()))?,
            None => Duration::from_secs(5),
        };
        if duration > Duration::from_secs(24 * 3600) {
            return Err(invalid("session.duration", "at most 24 h"));
        }
        let kind = self.source.unwrap_or(SourceKind::Star);
        let need_file = |key| {
            self.trajectory
                .clone()
                .ok_or_else(|| invalid(key, "this source needs a trajectory file (--source replay FILE)"))
        };
        let time_scale = self.time_scale.unwrap_or(1.0);
        if !(time_scale.is_finite() && time_scale > 0.0) {
            return Err(invalid("session.time-scale", format!("must be positive, got {time_scale}")));
        }
        let source = match kind {
            SourceKind::Star => Source::Star,
            SourceKind::Replay => Source::Replay { path: need_file("session.trajectory")?, group: self.group },
            SourceKind::EePath => {
                Source::EePath { path: need_file("session.trajectory")?, group: self.group, time_scale }
            }
            SourceKind::Mcap => Source::Mcap { path: need_file("session.trajectory")? },
            SourceKind::Ipc => Source::Ipc,
            SourceKind::Hold => Source::Hold,
        };
        Ok((duration, kind, source))
    }
}

impl IpcSection {
    /// The prefix of every service name (default `twinsync`), 1..=128 of [A-Za-z0-9-_/.].
    fn prefix(&self) -> Result<String, ConfigError> {
        let prefix = self.service_prefix.clone().unwrap_or_else(|| "twinsync".into());
        if prefix.is_empty()
            || prefix.len() > 128
            || !prefix.chars().all(|ch| ch.is_ascii_alphanumeric() || "-_/.".contains(ch))
        {
            return Err(invalid(
                "ipc.service-prefix",
                format!("use 1..=128 characters of [A-Za-z0-9-_/.], got `{prefix}`"),
            ));
        }
        Ok(prefix)
    }
}

/// `[rt] priority`: SCHED_FIFO's 1..=99 (default 80), or 0 for the normal scheduler.
fn fifo_priority(priority: Option<u8>) -> Result<Option<u8>, ConfigError> {
    Ok(match priority {
        None => Some(80),
        Some(0) => None,
        Some(p) if p <= 99 => Some(p),
        Some(p) => {
            return Err(invalid(
                "rt.priority",
                format!("SCHED_FIFO priorities are 1..=99 (0: normal scheduler), got {p}"),
            ))
        }
    })
}

/// One `[[faults]]` entry.
#[derive(Debug, Clone, PartialEq, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum FaultSpec {
    /// The link stalls.
    #[serde(rename_all = "kebab-case")]
    Stall {
        /// When, ms.
        at_ms: u64,
        /// For how many cycles.
        cycles: u32,
    },
    /// States are lost.
    #[serde(rename_all = "kebab-case")]
    DropStates {
        /// When, ms.
        at_ms: u64,
        /// How many.
        count: u32,
    },
    /// Commands are lost on the way to the arm (the tick is not told).
    #[serde(rename_all = "kebab-case")]
    DropCommands {
        /// When, ms.
        at_ms: u64,
        /// How many.
        count: u32,
    },
    /// The link dies.
    #[serde(rename_all = "kebab-case")]
    DeadLink {
        /// When, ms.
        at_ms: u64,
    },
    /// A reflex, by libfranka name (e.g. "cartesian_reflex").
    #[serde(rename_all = "kebab-case")]
    Reflex {
        /// When, ms.
        at_ms: u64,
        /// libfranka's error name.
        reflex: String,
    },
    /// States arrive with NaN.
    #[serde(rename_all = "kebab-case")]
    NanState {
        /// When, ms.
        at_ms: u64,
        /// How many.
        count: u32,
    },
}

/// The whole file.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct FileConfig {
    /// `[session]`.
    pub session: SessionSection,
    /// `[rt]`.
    pub rt: RtSection,
    /// `[control]`.
    pub control: ControlSection,
    /// `[ipc]`.
    pub ipc: IpcSection,
    /// `[envelope]`.
    pub envelope: EnvelopeSection,
    /// `[robot]`.
    pub robot: crate::robot_config::RobotSection,
    /// `[[faults]]`.
    pub faults: Vec<FaultSpec>,
    /// `[link]` (the bridge endpoints and the agent).
    pub link: crate::session_config::LinkSection,
    /// `[agent]`.
    pub agent: crate::session_config::AgentSection,
    /// `[twin]`.
    pub twin: crate::session_config::TwinSection,
    /// `[proxy]`.
    pub proxy: crate::session_config::ProxySection,
    /// `[operator]`.
    pub operator: crate::session_config::OperatorSection,
}

impl FileConfig {
    /// Reads and parses a TOML file.
    pub fn load(path: &Path) -> Result<Self, ConfigError> {
        let text =
            std::fs::read_to_string(path).map_err(|source| ConfigError::Read { path: path.to_path_buf(), source })?;
        Self::parse(&text, path)
    }

    /// Parses TOML text (`path` is for messages).
    pub fn parse(text: &str, path: &Path) -> Result<Self, ConfigError> {
        toml::from_str(text)
            .map_err(|e| ConfigError::Parse { path: path.to_path_buf(), message: e.to_string().trim_end().to_string() })
    }
}

/// Why a text is not a duration.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DurationError {
    /// No number first.
    #[error("`{0}` is not a duration like 500ms, 5s, 2m or 1h")]
    NotANumber(String),
    /// A unit other than ms, s, m or h.
    #[error("unknown unit `{unit}` in `{text}` (use ms, s, m or h)")]
    UnknownUnit {
        /// The unit.
        unit: String,
        /// The whole text.
        text: String,
    },
    /// Zero or less.
    #[error("`{0}` must be positive")]
    NotPositive(String),
    /// More seconds than a `Duration` holds.
    #[error("`{0}` is too long for a duration")]
    TooLong(String),
}

/// Parses "250ms", "5s", "1.5s", "2m".
pub fn parse_duration(text: &str) -> Result<Duration, DurationError> {
    let t = text.trim();
    let split = t.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let value: f64 = num.parse().map_err(|_| DurationError::NotANumber(text.to_string()))?;
    let seconds = match unit.trim() {
        "ms" => value / 1e3,
        "s" | "" => value,
        "m" | "min" => value * 60.0,
        "h" => value * 3600.0,
        other => return Err(DurationError::UnknownUnit { unit: other.to_string(), text: text.to_string() }),
    };
    if !(seconds.is_finite() && seconds > 0.0) {
        return Err(DurationError::NotPositive(text.to_string()));
    }
    // beyond u64 seconds there is no Duration (and `from_secs_f64` would panic)
    Duration::try_from_secs_f64(seconds).map_err(|_| DurationError::TooLong(text.to_string()))
}

/// Where the session's targets come from, validated.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// Star operator.
    Star,
    /// Joint trajectory.
    Replay {
        /// File.
        path: PathBuf,
        /// Recording.
        group: Option<i64>,
    },
    /// A twinsync recording (MCAP).
    Mcap {
        /// File.
        path: PathBuf,
    },
    /// End-effector path.
    EePath {
        /// File.
        path: PathBuf,
        /// Recording.
        group: Option<i64>,
        /// Time scale.
        time_scale: f64,
    },
    /// iceoryx2 targets.
    Ipc,
    /// None.
    Hold,
}

/// Validated session settings.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Length.
    pub duration: Duration,
    /// Seed.
    pub seed: u64,
    /// Clock: virtual (the simulated Panda as fast as it goes) or real time.
    pub clock: ClockKind,
    /// Targets.
    pub source: Source,
    /// RT setup of the loop thread.
    pub rt: RtSettings,
    /// Watchdog age, ns.
    pub max_target_age_ns: u64,
    /// Limit scale.
    pub limit_scale: f64,
    /// Reflexes to recover from automatically.
    pub auto_recover: u32,
    /// Service prefix.
    pub service_prefix: String,
    /// Publish over iceoryx2.
    pub ipc: bool,
    /// Faults injected into the simulated Panda.
    #[cfg(feature = "sim")]
    pub faults: FaultPlan,
    /// Frame recording.
    pub record: Option<PathBuf>,
    /// JSON summary.
    pub json: Option<PathBuf>,
    /// The backend.
    pub backend: crate::robot_config::BackendSettings,
    /// The arm (`[robot] model`): the simulated arm's limits on the sim backend, the client on
    /// the franka backend, and the tick's limits on both.
    pub model: franka_facts::model::RobotModel,
    /// The envelope every target passes.
    pub envelope: crate::envelope::Envelope,
}

impl Settings {
    /// Validates a file configuration (already merged with command-line overrides).
    pub fn from_file_config(c: &FileConfig) -> Result<Self, ConfigError> {
        let (duration, kind, source) = c.session.validate()?;
        let priority = fifo_priority(c.rt.priority)?;
        let age_ms = c.control.max_target_age_ms.unwrap_or(50.0);
        if !(age_ms.is_finite() && (1.0..=10_000.0).contains(&age_ms)) {
            return Err(invalid("control.max-target-age-ms", format!("must be within 1..=10000 ms, got {age_ms}")));
        }
        let limit_scale = c.control.limit_scale.unwrap_or(crate::limiter::DEFAULT_LIMIT_SCALE);
        if !(limit_scale > 0.0 && limit_scale <= 1.0) {
            return Err(invalid("control.limit-scale", format!("must be within (0, 1], got {limit_scale}")));
        }
        let prefix = c.ipc.prefix()?;
        #[cfg(feature = "sim")]
        let faults = fault_plan(&c.faults)?;
        let clock = c.session.clock.unwrap_or(ClockKind::RealTime);
        let backend = crate::robot_config::validate(&c.robot, kind, clock == ClockKind::Virtual, c.faults.len())?;
        let ipc = c.ipc.enabled.unwrap_or(true);
        if kind == SourceKind::Ipc && !ipc {
            return Err(invalid("ipc.enabled", "the ipc source needs iceoryx2"));
        }
        Ok(Self {
            duration,
            seed: c.session.seed.unwrap_or(0),
            clock,
            source,
            rt: RtSettings {
                priority,
                cpu: c.rt.cpu,
                lock_memory: c.rt.lock_memory.unwrap_or(true),
                prefault_stack_kib: 256,
                require: c.rt.require_rt.unwrap_or(false),
                // a virtual clock has no wake-ups to speed up
                idle_poll: clock == ClockKind::RealTime && c.rt.idle_poll.unwrap_or(true),
            },
            max_target_age_ns: (age_ms * 1e6) as u64,
            limit_scale,
            auto_recover: c.control.auto_recover.unwrap_or(0),
            service_prefix: prefix,
            ipc,
            #[cfg(feature = "sim")]
            faults,
            record: c.session.record.clone(),
            json: c.session.json.clone(),
            backend,
            model: c.robot.model.unwrap_or_default().into(),
            envelope: c.envelope.envelope()?,
        })
    }

    /// Ticks the session runs.
    pub fn ticks(&self) -> u64 {
        (self.duration.as_nanos() / 1_000_000) as u64
    }
}

/// The `[[faults]]` of a file as the simulated Panda's fault plan (a reflex named by its name).
#[cfg(feature = "sim")]
fn fault_plan(specs: &[FaultSpec]) -> Result<FaultPlan, ConfigError> {
    let mut events = Vec::with_capacity(specs.len());
    for f in specs {
        let (at_ms, fault) = match f {
            FaultSpec::Stall { at_ms, cycles } => (*at_ms, Fault::Stall { cycles: *cycles }),
            FaultSpec::DropStates { at_ms, count } => (*at_ms, Fault::DropStates { count: *count }),
            FaultSpec::DropCommands { at_ms, count } => (*at_ms, Fault::DropCommands { count: *count }),
            FaultSpec::DeadLink { at_ms } => (*at_ms, Fault::DeadLink),
            FaultSpec::NanState { at_ms, count } => (*at_ms, Fault::NanState { count: *count }),
            FaultSpec::Reflex { at_ms, reflex } => {
                let r = Reflex::ALL.iter().copied().find(|r| r.name() == reflex).ok_or_else(|| {
                    invalid(
                        "faults.reflex",
                        format!("unknown reflex `{reflex}` (known: {})", Reflex::ALL.map(|r| r.name()).join(", ")),
                    )
                })?;
                (*at_ms, Fault::Reflex(r))
            }
        };
        events.push(FaultEvent { at_ms, fault });
    }
    Ok(FaultPlan::new(events))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Settings, ConfigError> {
        Settings::from_file_config(&FileConfig::parse(text, Path::new("test.toml"))?)
    }

    #[test]
    fn defaults_are_a_five_second_real_time_star_session() {
        let s = parse("").expect("empty config is valid");
        assert_eq!(s.duration, Duration::from_secs(5));
        assert_eq!(s.source, Source::Star);
        assert_eq!(s.clock, ClockKind::RealTime);
        assert_eq!(s.ticks(), 5000);
    }

    #[test]
    fn an_unknown_key_is_an_error_naming_it() {
        let e = parse("[session]\nduraton = \"5s\"\n").expect_err("typo");
        let m = e.to_string();
        assert!(m.contains("duraton") && m.contains("line 2"), "{m}");
        let e = parse("[rt]\npriority = 80\nturbo = true\n").expect_err("typo");
        assert!(e.to_string().contains("turbo"), "{e}");
        let e = parse("[[faults]]\nkind = \"stall\"\nat-ms = 1\ncycles = 2\nlength = 3\n").expect_err("typo");
        assert!(e.to_string().contains("length"), "{e}");
    }

    #[test]
    fn out_of_range_values_name_their_key() {
        for (text, key) in [
            ("[rt]\npriority = 120\n", "rt.priority"),
            ("[control]\nlimit-scale = 1.5\n", "control.limit-scale"),
            ("[control]\nmax-target-age-ms = 0\n", "control.max-target-age-ms"),
            ("[session]\nduration = \"-3s\"\n", "session.duration"),
            ("[session]\nsource = \"replay\"\n", "session.trajectory"),
            ("[ipc]\nservice-prefix = \"a b\"\n", "ipc.service-prefix"),
            ("[envelope]\nmax-speed-m-s = 2.0\n", "envelope.max-speed-m-s"),
            ("[envelope]\nfloor-z-m = 5.0\n", "envelope"),
            ("[envelope]\nmax-jump-m = -1\n", "envelope"),
            ("[[faults]]\nkind = \"reflex\"\nat-ms = 5\nreflex = \"sneeze\"\n", "faults.reflex"),
        ] {
            match parse(text) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{text}"),
                other => panic!("{text}: expected an invalid {key}, got {other:?}"),
            }
        }
    }

    #[test]
    fn faults_and_sources_are_read() {
        let s = parse(
            "[session]\nsource = \"ee-path\"\ntrajectory = \"p.csv\"\ntime-scale = 1.43\nclock = \"virtual\"\n\
             [[faults]]\nkind = \"nan-state\"\nat-ms = 10\ncount = 2\n[[faults]]\nkind = \"reflex\"\nat-ms = 5\nreflex = \"cartesian_reflex\"\n\
             [[faults]]\nkind = \"drop-commands\"\nat-ms = 20\ncount = 3\n",
        )
        .expect("valid");
        assert_eq!(s.source, Source::EePath { path: "p.csv".into(), group: None, time_scale: 1.43 });
        assert_eq!(s.faults.events().len(), 3);
        assert_eq!(s.faults.events()[0].fault, Fault::Reflex(Reflex::CartesianReflex));
        assert_eq!(s.faults.events()[2].fault, Fault::DropCommands { count: 3 });
    }

    #[test]
    fn durations_parse() {
        assert_eq!(parse_duration("250ms"), Ok(Duration::from_millis(250)));
        assert_eq!(parse_duration("1.5s"), Ok(Duration::from_millis(1500)));
        assert_eq!(parse_duration("2m"), Ok(Duration::from_secs(120)));
        assert_eq!(parse_duration("1h"), Ok(Duration::from_secs(3600)));
        assert!(parse_duration("5 parsecs").is_err());
        assert!(parse_duration("0s").is_err());
    }

    /// Fuzz find (`session_toml`, 2026-12-18): a duration of 70 digits panicked in
    /// `Duration::from_secs_f64` instead of being refused; the input is
    /// `fuzz/seeds/session_toml/regression-duration-of-70-digits`.
    #[test]
    fn regression_a_duration_too_long_for_a_duration_is_refused_not_a_panic() {
        let text = std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fuzz/seeds/session_toml/regression-duration-of-70-digits"
        ))
        .expect("the fuzz find");
        let c = FileConfig::parse(&text, Path::new("find.toml")).expect("valid TOML");
        let e = Settings::from_file_config(&c).expect_err("refused").to_string();
        assert!(e.contains("session.duration") && e.contains("too long for a duration"), "{e}");
        assert!(matches!(parse_duration("20000000000000000000s"), Err(DurationError::TooLong(_))), "past u64 seconds");
        assert!(parse_duration("10000000000000000000s").is_ok(), "inside");
    }
}
