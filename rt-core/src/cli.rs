//! The `rt-core` command line: raw flags, merged over the TOML file, then validated once.

use crate::config::{ClockKind, ConfigError, FileConfig, Settings, SourceKind};
use clap::Parser;
use std::path::PathBuf;

/// Runs twinsync's 1 kHz real-time core on a robot backend.
#[derive(Debug, Parser)]
#[command(name = "rt-core", version, about)]
pub struct Args {
    /// Robot backend: `sim` (the simulated Panda, default) or `franka` (the arm through
    /// libfranka-rs; needs the `franka` feature and `--robot`).
    #[arg(long)]
    pub backend: Option<String>,
    /// The arm's FCI address (franka backend), e.g. 172.16.0.2.
    #[arg(long)]
    pub robot: Option<String>,
    /// Which arm on the franka backend: `panda` (libfranka-rs, protocol 5, default) or `fr3`
    /// (franka-rs, protocol 10; needs the `fr3` feature).
    #[arg(long)]
    pub robot_model: Option<String>,
    /// Motion generator on the arm: `monitor`, `joint-position` or `cartesian-pose` (default: from
    /// the source).
    #[arg(long)]
    pub motion: Option<String>,
    /// What drives the arm: `star`, `replay FILE` (joint CSV), `ee-path FILE` (end-effector CSV),
    /// `mcap FILE` (a twinsync recording),
    /// `ipc` (TeleopTargets from other processes) or `hold`.
    #[arg(long, num_args = 1..=2, value_names = ["KIND", "FILE"])]
    pub source: Vec<String>,
    /// Session length, e.g. 5s, 500ms, 2m.
    #[arg(long)]
    pub duration: Option<String>,
    /// Seed of the simulated world and operator.
    #[arg(long)]
    pub seed: Option<u64>,
    /// `real-time` (1 kHz, absolute sleeps) or `virtual` (as fast as possible, deterministic).
    #[arg(long)]
    pub clock: Option<String>,
    /// TOML configuration; command-line flags override it.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Write the JSON summary here.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write every frame to this CSV (replayable with `--source replay`): as the session runs on
    /// the real-time clock (in FILE.partial until it ends), at exit on the virtual clock.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Recording to use from a file holding several (`run`/`rec` column).
    #[arg(long)]
    pub group: Option<i64>,
    /// Seconds per nominal second of an end-effector path file.
    #[arg(long)]
    pub time_scale: Option<f64>,
    /// SCHED_FIFO priority (1..=99; 0 keeps the normal scheduler).
    #[arg(long)]
    pub priority: Option<u8>,
    /// Pin the loop to this CPU.
    #[arg(long)]
    pub cpu: Option<usize>,
    /// Do not mlockall.
    #[arg(long)]
    pub no_mlock: bool,
    /// Fail instead of falling back to soft real time.
    #[arg(long)]
    pub require_rt: bool,
    /// Prefix of the iceoryx2 service names.
    #[arg(long)]
    pub service_prefix: Option<String>,
    /// Do not publish over iceoryx2.
    #[arg(long)]
    pub no_ipc: bool,
    /// Hold the arm when the newest target is older than this, ms.
    #[arg(long)]
    pub max_target_age_ms: Option<f64>,
    /// Fraction (0, 1] of the Panda limits the rate limiter uses.
    #[arg(long)]
    pub limit_scale: Option<f64>,
    /// Recover automatically from up to N reflexes and carry on (sim and benchmarks).
    #[arg(long)]
    pub auto_recover: Option<u32>,
    /// Print only the JSON summary.
    #[arg(long, short)]
    pub quiet: bool,
}

fn parse_kebab<T: serde::de::DeserializeOwned>(key: &'static str, value: &str) -> Result<T, ConfigError> {
    T::deserialize(serde::de::value::StrDeserializer::<serde::de::value::Error>::new(value))
        .map_err(|e| ConfigError::Invalid { key, message: format!("`{value}`: {e}") })
}

impl Args {
    /// The flags of a plain `rt-core` invocation (everything from defaults).
    pub fn default_for_demo() -> Self {
        Args::parse_from(["rt-core"])
    }

    /// The file configuration with these flags applied on top, validated.
    pub fn settings(&self) -> Result<Settings, ConfigError> {
        let mut c = match &self.config {
            Some(p) => FileConfig::load(p)?,
            None => FileConfig::default(),
        };
        let s = &mut c.session;
        if let Some(kind) = self.source.first() {
            s.source = Some(parse_kebab::<SourceKind>("source", kind)?);
            if let Some(file) = self.source.get(1) {
                s.trajectory = Some(file.into());
            }
        }
        if let Some(b) = &self.backend {
            c.robot.backend = Some(parse_kebab("backend", b)?);
        }
        if let Some(m) = &self.motion {
            c.robot.motion = Some(parse_kebab("motion", m)?);
        }
        if let Some(a) = &self.robot {
            c.robot.address = Some(a.clone());
        }
        if let Some(m) = &self.robot_model {
            c.robot.model = Some(parse_kebab("robot-model", m)?);
        }
        if let Some(clock) = &self.clock {
            s.clock = Some(parse_kebab::<ClockKind>("clock", clock)?);
        }
        macro_rules! over {
            ($dst:expr, $src:expr) => {
                if let Some(v) = $src.clone() {
                    $dst = Some(v);
                }
            };
        }
        over!(s.duration, self.duration);
        over!(s.seed, self.seed);
        over!(s.json, self.json);
        over!(s.record, self.record);
        over!(s.group, self.group);
        over!(s.time_scale, self.time_scale);
        over!(c.rt.priority, self.priority);
        over!(c.rt.cpu, self.cpu);
        over!(c.ipc.service_prefix, self.service_prefix);
        over!(c.control.max_target_age_ms, self.max_target_age_ms);
        over!(c.control.limit_scale, self.limit_scale);
        over!(c.control.auto_recover, self.auto_recover);
        if self.no_mlock {
            c.rt.lock_memory = Some(false);
        }
        if self.require_rt {
            c.rt.require_rt = Some(true);
        }
        if self.no_ipc {
            c.ipc.enabled = Some(false);
        }
        Settings::from_file_config(&c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_override_and_validate() {
        let a = Args::parse_from(["rt-core", "--source", "replay", "x.csv", "--clock", "virtual", "--duration", "2s"]);
        let s = a.settings().expect("valid");
        assert_eq!(s.source, crate::config::Source::Replay { path: "x.csv".into(), group: None });
        assert_eq!(s.ticks(), 2000);
        let a = Args::parse_from(["rt-core", "--source", "teleporter"]);
        assert!(a.settings().expect_err("bad source").to_string().contains("teleporter"));
        let a = Args::parse_from(["rt-core", "--backend", "franka"]);
        assert!(a.settings().expect_err("no address, or not built").to_string().contains("franka"));
        let a = Args::parse_from(["rt-core", "--backend", "ufo"]);
        assert!(a.settings().expect_err("unknown").to_string().contains("ufo"));
    }
}
