//! The bridge's settings: the session file's `[link]` and `[twin]` sections (flags override
//! them), validated once into [`DeviceSettings`] and [`TwinSettings`].

use crate::device::link::{DMax, LinkConfig};
use crate::device::timeline::TimelineConfig;
use crate::device::DeviceSettings;
use crate::twin::TwinSettings;
use crate::wire::FeedbackMode;
use codesign::sampling::SegmentPlan;
use codesign::settings::{ModelKeys, TwinModel};
use rt_core::config::{parse_duration, ConfigError, FileConfig};
use std::net::SocketAddr;
use std::path::PathBuf;
use std::time::Duration;

fn invalid(key: &'static str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid { key, message: message.into() }
}

fn addr(key: &'static str, text: &str) -> Result<SocketAddr, ConfigError> {
    text.parse().map_err(|_| invalid(key, format!("`{text}` is not an address like 127.0.0.1:47100")))
}

fn ms(key: &'static str, v: Option<f64>, default: f64, range: (f64, f64)) -> Result<Duration, ConfigError> {
    let v = v.unwrap_or(default);
    if !(v.is_finite() && v >= range.0 && v <= range.1) {
        return Err(invalid(key, format!("must be within {}..={} ms, got {v}", range.0, range.1)));
    }
    Ok(Duration::from_secs_f64(v / 1e3))
}

/// The link's liveness: how long the twin may be quiet before the device probes it, before it
/// counts as silent (the budget within which a dead twin is reported), and the longest the twin
/// holds a report (and stays silent). The twin is heard at least once per feedback interval, so
/// the silence must outlast two of them (one datagram lost is not a dead twin), and a probe is
/// sent only once one was missed.
fn liveness(l: &rt_core::session_config::LinkSection) -> Result<(Duration, Duration, Duration), ConfigError> {
    let silence = ms("link.twin-silence-ms", l.twin_silence_ms, 250.0, (5.0, 60_000.0))?;
    let interval = match l.feedback_interval_ms {
        Some(0.0) => Duration::ZERO,
        v => ms("link.feedback-interval-ms", v, 100.0, (1.0, 1000.0))?,
    };
    // a twin that reports per close sends nothing between closes: the probes are its heartbeat
    // then, every 20 ms of quiet as before the interval existed
    let default_heartbeat = if interval.is_zero() { 20.0 } else { 150.0 };
    let heartbeat = ms("link.heartbeat-ms", l.heartbeat_ms, default_heartbeat, (1.0, 10_000.0))?;
    if interval.is_zero() && silence < 2 * heartbeat {
        return Err(invalid(
            "link.twin-silence-ms",
            format!(
                "must be at least twice link.heartbeat-ms ({} ms) when the twin reports per close \
                 (feedback-interval-ms = 0): its probes' answers are all the device hears between closes",
                heartbeat.as_millis()
            ),
        ));
    }
    if !interval.is_zero() && silence < 2 * interval {
        return Err(invalid(
            "link.twin-silence-ms",
            format!(
                "must be at least twice link.feedback-interval-ms ({} ms): the twin is heard once per interval, and \
                 one datagram lost is not a dead twin",
                interval.as_millis()
            ),
        ));
    }
    if heartbeat < interval {
        return Err(invalid(
            "link.heartbeat-ms",
            format!(
                "must be at least link.feedback-interval-ms ({} ms): the device would probe a twin that is not late",
                interval.as_millis()
            ),
        ));
    }
    Ok((heartbeat, silence, interval))
}

fn plan(key: &'static str, w: Option<u32>, n: Option<u32>) -> Result<SegmentPlan, ConfigError> {
    let (w, n) = (w.unwrap_or(50), n.unwrap_or(50));
    if w > rt_core::link::MAX_SEGMENT_LEN_SLOTS || n > rt_core::link::MAX_SAMPLES_PER_SEGMENT {
        return Err(invalid(key, format!("W = {w}, n = {n} is beyond the link's limits (W <= 10000, n <= 1024)")));
    }
    SegmentPlan::new(w, n).map_err(|e| invalid(key, e.to_string()))
}

/// The key file of `[link]`.
pub fn key_file(c: &FileConfig) -> Result<PathBuf, ConfigError> {
    c.link.key_file.clone().ok_or_else(|| {
        invalid("link.key-file", "the link needs a pre-shared key file (`bridge keygen --out FILE` makes one)")
    })
}

/// D_max's margin over the probed delay when the session file gives none, ms: 2 for a sender
/// of plans, published ahead of their slots; 10 for a sender that decides per reading, whose
/// sample leaves the device only once the agent has read the frame and decided (two process
/// hops, about 1 ms at the median on a shared 2-core host and past 2 ms in its tail: a sample
/// later than D_max is dropped as stale, and the sender's mirror resynchronises on each).
pub fn default_d_max_margin_ms(agent: &rt_core::session_config::AgentSection) -> f64 {
    if agent.decides_per_reading() {
        10.0
    } else {
        2.0
    }
}

/// The device's settings.
pub fn device(c: &FileConfig, duration: Option<Duration>) -> Result<DeviceSettings, ConfigError> {
    let l = &c.link;
    let twin = addr("link.twin-address", l.twin_address.as_deref().unwrap_or("127.0.0.1:47100"))?;
    let bind = match &l.device_bind {
        Some(b) => addr("link.device-bind", b)?,
        None if twin.is_ipv4() => addr("link.device-bind", "127.0.0.1:0")?,
        None => addr("link.device-bind", "[::1]:0")?,
    };
    let d_max = match l.d_max_ms {
        Some(v) if v.is_finite() && (1.0..=10_000.0).contains(&v) => DMax::Fixed((v * 1e3).round() as u64),
        Some(v) => return Err(invalid("link.d-max-ms", format!("must be within 1..=10000 ms, got {v}"))),
        None => {
            let percentile = l.d_max_percentile.unwrap_or(99.0);
            if !(50.0..=100.0).contains(&percentile) {
                return Err(invalid("link.d-max-percentile", format!("must be within 50..=100, got {percentile}")));
            }
            let margin_ms = l.d_max_margin_ms.unwrap_or(default_d_max_margin_ms(&c.agent));
            if !(margin_ms.is_finite() && (0.0..=1000.0).contains(&margin_ms)) {
                return Err(invalid("link.d-max-margin-ms", format!("must be within 0..=1000, got {margin_ms}")));
            }
            DMax::Probe { percentile, margin_ms }
        }
    };
    let outage = l.outage.unwrap_or(1e-5);
    if !(outage > 0.0 && outage < 1.0) {
        return Err(invalid("link.outage", format!("must be within (0, 1), got {outage}")));
    }
    if let Some(n) = l.n_min {
        if !(1..=1024).contains(&n) {
            return Err(invalid("link.n-min", format!("must be within 1..=1024, got {n}")));
        }
    }
    let probes = l.probes.unwrap_or(64);
    if !(4..=4096).contains(&probes) {
        return Err(invalid("link.probes", format!("must be within 4..=4096, got {probes}")));
    }
    let feedback = match l.feedback.as_deref() {
        None | Some("report") => FeedbackMode::Report,
        Some("predictions") => FeedbackMode::Predictions,
        Some(o) => return Err(invalid("link.feedback", format!("`{o}`: use report or predictions"))),
    };
    let redundancy = l.feedback_redundancy.unwrap_or(2);
    if !(1..=16).contains(&redundancy) {
        return Err(invalid("link.feedback-redundancy", format!("must be within 1..=16, got {redundancy}")));
    }
    let (heartbeat, twin_silence, feedback_interval) = liveness(l)?;
    Ok(DeviceSettings {
        link: LinkConfig {
            twin,
            bind,
            d_max,
            outage,
            n_min: l.n_min,
            probes,
            probe_interval: ms("link.probe-interval-ms", l.probe_interval_ms, 4.0, (0.1, 1000.0))?,
            heartbeat,
            clock_refresh: ms("link.clock-refresh-ms", l.clock_refresh_ms, 2000.0, (10.0, 60_000.0))?,
            twin_silence,
            feedback_interval,
            feedback,
            redundancy: redundancy as u8,
        },
        timeline: TimelineConfig {
            default_plan: plan("link.default-w", l.default_w, l.default_n)?,
            grace_slots: l.plan_grace_slots.unwrap_or(5).min(1000),
        },
        agent_silence: ms("link.agent-silence-ms", l.agent_silence_ms, 200.0, (10.0, 60_000.0))?,
        service_prefix: c.ipc.service_prefix.clone().unwrap_or_else(|| "twinsync".into()),
        poll: Duration::from_micros(100),
        idle_exit: None,
        duration,
    })
}

/// The twin endpoint's settings and its model.
pub fn twin(c: &FileConfig, duration: Option<Duration>) -> Result<(TwinSettings, TwinModel), ConfigError> {
    let t = &c.twin;
    let keys = ModelKeys {
        predictor: t.predictor.as_deref(),
        model: t.model.as_deref(),
        horizon_slots: t.horizon_slots,
        reconstruction: t.reconstruction.as_deref(),
    };
    let model = TwinModel::from_keys(&keys).map_err(|e| invalid(e.key, e.message))?;
    let listen = addr("twin.listen", t.listen.as_deref().unwrap_or("127.0.0.1:47100"))?;
    let viewers =
        t.viewers.clone().unwrap_or_default().iter().map(|v| addr("twin.viewers", v)).collect::<Result<_, _>>()?;
    let rate = t.viewer_rate_hz.unwrap_or(100.0);
    if !(rate.is_finite() && (0.1..=1000.0).contains(&rate)) {
        return Err(invalid("twin.viewer-rate-hz", format!("must be within 0.1..=1000, got {rate}")));
    }
    let max_sessions = t.max_sessions.unwrap_or(256);
    if !(1..=65_536).contains(&max_sessions) {
        return Err(invalid("twin.max-sessions", format!("must be within 1..=65536, got {max_sessions}")));
    }
    Ok((
        TwinSettings {
            listen,
            twin: model.cfg,
            viewers,
            pose_period: Duration::from_secs_f64(1.0 / rate),
            max_sessions: max_sessions as usize,
            session_timeout: ms("twin.session-timeout-ms", t.session_timeout_ms, 5000.0, (100.0, 3_600_000.0))?,
            duration,
            arrivals_prefix: t
                .publish_arrivals
                .unwrap_or(false)
                .then(|| c.ipc.service_prefix.clone().unwrap_or_else(|| "twinsync".into())),
            http: t.http.as_deref().map(|a| addr("twin.http", a)).transpose()?,
            http_origins: t.http_origins.clone().unwrap_or_default(),
        },
        model,
    ))
}

/// A `--duration` flag.
pub fn duration(key: &'static str, text: Option<&str>) -> Result<Option<Duration>, ConfigError> {
    text.map(|t| parse_duration(t).map_err(|m| invalid(key, m.to_string()))).transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> FileConfig {
        FileConfig::parse(text, std::path::Path::new("t.toml")).expect("toml")
    }

    #[test]
    fn d_max_s_margin_covers_the_agents_decision_for_a_sender_that_decides_per_reading() {
        let margin = |text: &str| match device(&parse(text), None).expect("valid").link.d_max {
            DMax::Probe { margin_ms, .. } => margin_ms,
            DMax::Fixed(_) => panic!("{text}: a probed D_max"),
        };
        assert_eq!(margin(""), 2.0);
        assert_eq!(margin("[agent]\npolicy = \"kc-td3\"\n"), 2.0);
        assert_eq!(margin("[agent]\npolicy = \"fixed\"\n"), 2.0);
        for p in rt_core::session_config::AgentSection::PER_READING {
            assert_eq!(margin(&format!("[agent]\npolicy = \"{p}\"\n")), 10.0, "{p}");
        }
        // the user's word stands for either kind
        assert_eq!(margin("[link]\nd-max-margin-ms = 4\n[agent]\npolicy = \"calibrated\"\n"), 4.0);
        assert_eq!(margin("[link]\nd-max-margin-ms = 7\n"), 7.0);
    }

    #[test]
    fn defaults_are_valid_and_bad_values_name_their_key() {
        let d = device(&parse(""), None).expect("defaults");
        assert_eq!(d.link.twin.port(), 47100);
        assert!(matches!(d.link.d_max, DMax::Probe { .. }));
        let (t, m) = twin(&parse(""), None).expect("defaults");
        assert_eq!(t.listen.port(), 47100);
        assert_eq!(m.cfg.horizon_slots, 250);
        for (text, key) in [
            ("[link]\ntwin-address = \"nowhere\"\n", "link.twin-address"),
            ("[link]\nd-max-ms = 0\n", "link.d-max-ms"),
            ("[link]\nfeedback = \"smoke\"\n", "link.feedback"),
            ("[link]\ndefault-w = 10\ndefault-n = 20\n", "link.default-w"),
            ("[link]\nprobes = 1\n", "link.probes"),
        ] {
            match device(&parse(text), None) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        match twin(&parse("[twin]\nviewer-rate-hz = 0\n"), None) {
            Err(ConfigError::Invalid { key, .. }) => assert_eq!(key, "twin.viewer-rate-hz"),
            other => panic!("{other:?}"),
        }
        // the liveness: defaults, and the combinations in which a live twin would look dead
        let l = device(&parse(""), None).expect("defaults").link;
        let ms = |d: Duration| d.as_millis();
        assert_eq!((ms(l.heartbeat), ms(l.twin_silence), ms(l.feedback_interval)), (150, 250, 100));
        let per_close = device(&parse("[link]\nfeedback-interval-ms = 0\n"), None).expect("per close").link;
        assert_eq!((ms(per_close.heartbeat), per_close.feedback_interval), (20, Duration::ZERO));
        for (text, key) in [
            ("[link]\nfeedback-interval-ms = 200\n", "link.twin-silence-ms"),
            ("[link]\nheartbeat-ms = 50\n", "link.heartbeat-ms"),
            ("[link]\nfeedback-interval-ms = 0\nheartbeat-ms = 150\n", "link.twin-silence-ms"),
        ] {
            match device(&parse(text), None) {
                Err(ConfigError::Invalid { key: k, .. }) => assert_eq!(k, key, "{text}"),
                other => panic!("{text}: {other:?}"),
            }
        }
        let e = FileConfig::parse("[link]\ntwin-adress = \"x\"\n", std::path::Path::new("t.toml")).expect_err("typo");
        assert!(e.to_string().contains("twin-adress") && e.to_string().contains("line 2"), "{e}");
        assert!(key_file(&parse("")).expect_err("needed").to_string().contains("bridge keygen"));
    }
}
