//! `[robot]`: which backend runs the loop, and for the real arm how to reach it.
//!
//! ```toml
//! [robot]
//! backend = "franka"          # or "sim" (default)
//! model = "panda"             # or "fr3": libfranka-rs on protocol 5, or franka-rs on 10
//! address = "172.16.0.2"      # the arm's FCI address
//! motion = "joint-position"   # monitor | joint-position | cartesian-pose (default: from the source)
//! realtime = "ignore"         # or "enforce" (libfranka-rs demands /sys/kernel/realtime)
//! limit-rate = true           # libfranka's own rate limiter
//! cutoff-hz = 100.0           # libfranka's command low-pass filter (1000: off)
//! hang-timeout = "2500ms"     # a silent robot inside a libfranka-rs call ends the process
//! ```

use crate::config::{invalid, parse_duration, ConfigError, SourceKind};
use std::net::IpAddr;
use std::time::Duration;

/// Backend names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum BackendKind {
    /// The simulated Panda.
    Sim,
    /// The Panda through libfranka-rs (feature `franka`).
    Franka,
}

/// Which Franka arm (`[robot] model`, `--robot-model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelName {
    /// The Panda: libfranka-rs, protocol 5 (feature `franka`).
    #[default]
    Panda,
    /// The FR3: franka-rs, protocol 10 (feature `fr3`).
    Fr3,
}

impl From<ModelName> for franka_facts::model::RobotModel {
    fn from(m: ModelName) -> Self {
        match m {
            ModelName::Panda => Self::Panda,
            ModelName::Fr3 => Self::Fr3,
        }
    }
}

/// Which motion a run on the real arm is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Motion {
    /// Read-only monitoring (`Robot::read`): the arm is not commanded; motion commands are
    /// ignored.
    Monitor,
    /// Joint-position motion generator, joint impedance controller.
    JointPosition,
    /// Cartesian-pose motion generator, Cartesian impedance controller.
    CartesianPose,
}

/// Whether libfranka-rs demands a real-time kernel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Realtime {
    /// libfranka-rs's `Enforce`: needs `/sys/kernel/realtime`, then sets SCHED_FIFO itself.
    Enforce,
    /// libfranka-rs's `Ignore`: twinsync's own `[rt]` setup (SCHED_FIFO, mlockall) applies.
    Ignore,
}

/// `[robot]` as written.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct RobotSection {
    /// Backend.
    pub backend: Option<BackendKind>,
    /// Which arm (franka backend).
    pub model: Option<ModelName>,
    /// The arm's address.
    pub address: Option<String>,
    /// Motion generator.
    pub motion: Option<Motion>,
    /// Real-time kernel check.
    pub realtime: Option<Realtime>,
    /// libfranka's rate limiter.
    pub limit_rate: Option<bool>,
    /// libfranka's low-pass cutoff, Hz.
    pub cutoff_hz: Option<f64>,
    /// e.g. "2500ms".
    pub hang_timeout: Option<String>,
}

/// The real arm's settings, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct FrankaSettings {
    /// Which arm, and so which client library and protocol.
    pub model: franka_facts::model::RobotModel,
    /// Address.
    pub address: IpAddr,
    /// Motion of each run.
    pub motion: Motion,
    /// Real-time kernel check.
    pub realtime: Realtime,
    /// libfranka's rate limiter.
    pub limit_rate: bool,
    /// Low-pass cutoff, Hz.
    pub cutoff_hz: f64,
    /// Hang deadline.
    pub hang_timeout: Duration,
}

/// The backend, validated.
#[derive(Debug, Clone, PartialEq)]
pub enum BackendSettings {
    /// The simulated Panda.
    Sim,
    /// The real arm.
    Franka(FrankaSettings),
}

/// Validates `[robot]` against the rest of the session.
pub fn validate(
    r: &RobotSection,
    source: SourceKind,
    virtual_clock: bool,
    faults: usize,
) -> Result<BackendSettings, ConfigError> {
    if r.backend.unwrap_or(BackendKind::Sim) == BackendKind::Sim {
        if r.address.is_some() || r.motion.is_some() {
            return Err(invalid("robot.address", "the sim backend has no address or motion: set backend = \"franka\""));
        }
        if !cfg!(feature = "sim") {
            return Err(invalid(
                "robot.backend",
                "this rt-core was built without the simulated Panda (feature `sim`): set backend = \"franka\"",
            ));
        }
        return Ok(BackendSettings::Sim);
    }
    let model = r.model.unwrap_or_default();
    if model == ModelName::Panda && !cfg!(feature = "franka") {
        return Err(invalid(
            "robot.backend",
            "this rt-core was built without the `franka` feature (libfranka-rs is EUPL-1.2, see the README): \
             cargo build --release -p rt-core --features franka",
        ));
    }
    if model == ModelName::Fr3 && !cfg!(feature = "fr3") {
        return Err(invalid(
            "robot.model",
            "this rt-core was built without the `fr3` feature (franka-rs, for the FR3): \
             cargo build --release -p rt-core --features fr3",
        ));
    }
    let text =
        r.address.as_deref().ok_or_else(|| invalid("robot.address", "the franka backend needs the arm's address"))?;
    let address: IpAddr = text
        .parse()
        .map_err(|_| invalid("robot.address", format!("`{text}` is not an IP address (FCI: e.g. 172.16.0.2)")))?;
    if address.is_ipv6() {
        return Err(invalid("robot.address", format!("`{text}`: the arm's clients speak IPv4 only")));
    }
    if virtual_clock {
        return Err(invalid("session.clock", "the real arm runs in real time: drop clock = \"virtual\""));
    }
    if faults > 0 {
        return Err(invalid("faults", "fault injection is for the sim backend (the FCI server injects its own)"));
    }
    let default_motion = match source {
        SourceKind::Hold => Motion::Monitor,
        SourceKind::EePath => Motion::CartesianPose,
        SourceKind::Star | SourceKind::Replay | SourceKind::Mcap | SourceKind::Ipc => Motion::JointPosition,
    };
    let motion = r.motion.unwrap_or(default_motion);
    let fits = match motion {
        Motion::Monitor => source == SourceKind::Hold,
        Motion::JointPosition => source != SourceKind::EePath,
        Motion::CartesianPose => matches!(source, SourceKind::EePath | SourceKind::Ipc | SourceKind::Hold),
    };
    if !fits {
        return Err(invalid(
            "robot.motion",
            format!("{motion:?} cannot play a {source:?} source (monitor: hold; joint-position: joint targets; cartesian-pose: ee-path)"),
        ));
    }
    let cutoff_hz = r.cutoff_hz.unwrap_or(100.0);
    if !(cutoff_hz.is_finite() && cutoff_hz > 0.0) {
        return Err(invalid("robot.cutoff-hz", format!("must be positive, got {cutoff_hz}")));
    }
    let hang_timeout = match &r.hang_timeout {
        Some(t) => parse_duration(t).map_err(|m| invalid("robot.hang-timeout", m.to_string()))?,
        None => Duration::from_millis(2500),
    };
    if hang_timeout <= Duration::from_millis(1100) {
        return Err(invalid("robot.hang-timeout", "must exceed the clients' own 1 s UDP timeout"));
    }
    Ok(BackendSettings::Franka(FrankaSettings {
        model: model.into(),
        address,
        motion,
        realtime: r.realtime.unwrap_or(Realtime::Ignore),
        limit_rate: r.limit_rate.unwrap_or(true),
        cutoff_hz,
        hang_timeout,
    }))
}

#[cfg(test)]
mod tests {
    use crate::config::{ConfigError, FileConfig, Settings};
    use crate::robot_config::{BackendSettings, Motion};
    use std::path::Path;

    fn parse(text: &str) -> Result<Settings, ConfigError> {
        Settings::from_file_config(&FileConfig::parse(text, Path::new("t.toml"))?)
    }

    fn key_of(text: &str) -> &'static str {
        match parse(text) {
            Err(ConfigError::Invalid { key, .. }) => key,
            other => panic!("{text}: expected an invalid setting, got {other:?}"),
        }
    }

    #[test]
    fn the_sim_is_the_default_and_takes_no_address() {
        assert_eq!(parse("").expect("valid").backend, BackendSettings::Sim);
        assert_eq!(key_of("[robot]\naddress = \"10.0.0.2\"\n"), "robot.address");
    }

    #[test]
    fn the_model_chooses_the_client_and_the_simulated_arm() {
        use franka_facts::model::RobotModel;
        let sim_fr3 = parse("[robot]\nmodel = \"fr3\"\n").expect("valid");
        assert_eq!((sim_fr3.backend, sim_fr3.model), (BackendSettings::Sim, RobotModel::Fr3));
        assert_eq!(parse("").expect("valid").model, RobotModel::Panda);
        let ur5 = parse("[robot]\nmodel = \"ur5\"\n").expect_err("not a Franka arm").to_string();
        assert!(ur5.contains("unknown variant `ur5`, expected `panda` or `fr3`"), "{ur5}");
        let fr3 = "[robot]\nbackend = \"franka\"\nmodel = \"fr3\"\naddress = \"10.0.0.2\"\n";
        if cfg!(feature = "fr3") {
            assert!(matches!(
                parse(fr3).expect("valid").backend,
                BackendSettings::Franka(f) if f.model == franka_facts::model::RobotModel::Fr3
            ));
        } else {
            assert_eq!(key_of(fr3), "robot.model");
        }
    }

    #[test]
    fn the_franka_backend_is_validated_against_the_session() {
        if !cfg!(feature = "franka") {
            assert_eq!(key_of("[robot]\nbackend = \"franka\"\naddress = \"10.0.0.2\"\n"), "robot.backend");
            return;
        }
        let base = "[robot]\nbackend = \"franka\"\n";
        assert_eq!(key_of(base), "robot.address");
        assert_eq!(key_of(&format!("{base}address = \"panda.local\"\n")), "robot.address");
        assert_eq!(key_of(&format!("{base}address = \"::1\"\n")), "robot.address");
        let ok = format!("{base}address = \"10.0.0.2\"\n");
        match parse(&ok).expect("valid").backend {
            BackendSettings::Franka(f) => {
                assert_eq!(f.motion, Motion::JointPosition, "the star drives joints");
                assert!(f.limit_rate);
            }
            other => panic!("{other:?}"),
        }
        let hold = format!("[session]\nsource = \"hold\"\n{ok}");
        assert!(
            matches!(parse(&hold).expect("valid").backend, BackendSettings::Franka(f) if f.motion == Motion::Monitor)
        );
        assert_eq!(key_of(&format!("[session]\nclock = \"virtual\"\n{ok}")), "session.clock");
        assert_eq!(key_of(&format!("{ok}motion = \"monitor\"\n")), "robot.motion");
        assert_eq!(key_of(&format!("{ok}hang-timeout = \"500ms\"\n")), "robot.hang-timeout");
        assert_eq!(key_of(&format!("{ok}[[faults]]\nkind = \"dead-link\"\nat-ms = 5\n")), "faults");
    }
}
