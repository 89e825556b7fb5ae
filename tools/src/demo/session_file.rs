//! The session file the demo writes for its parts: every part on a loopback address and an
//! iceoryx2 prefix of the demo's own (two demos side by side do not collide), the shipped actor
//! of the policy, the proxy's impairment, and the user's `[envelope]` and `[operator]`.

use super::DemoOptions;
use std::net::Ipv4Addr;
use std::path::{Path, PathBuf};

/// Where the demo's parts meet.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Wiring {
    /// The demo's process id: its iceoryx2 prefix.
    pub pid: u32,
    /// The loopback address of every socket of the session.
    pub ip: Ipv4Addr,
    /// The link's key file.
    pub key: PathBuf,
}

impl Wiring {
    /// The wiring of the demo with process id `pid`: an address in 127.77.0.0/16 of its own.
    pub fn new(pid: u32, key: &Path) -> Self {
        let ip = Ipv4Addr::new(127, 77, (1 + pid % 250) as u8, (1 + (pid / 250) % 250) as u8);
        Wiring { pid, ip, key: key.to_path_buf() }
    }
}

/// The shipped actor of `policy` (the event-triggered sender has its own), as an absolute path.
pub fn shipped_model(policy: &str) -> PathBuf {
    let shipped = if policy == "event-triggered" {
        "event-triggered-actor-star-bound-1_8.onnx"
    } else {
        "kc-td3-actor-star-bound-1_8.onnx"
    };
    Path::new("models")
        .join(shipped)
        .canonicalize()
        .unwrap_or_else(|_| Path::new(env!("CARGO_MANIFEST_DIR")).join("../models").join(shipped))
}

/// The `[session]` motion lines: the operator's stream over iceoryx2, a replayed trajectory or
/// the star; and `[robot]` when the real arm is asked for.
fn source_lines(o: &DemoOptions) -> String {
    let mut source = match (&o.operator, &o.trajectory) {
        (Some(_), _) => "source = \"ipc\"".to_string(),
        (None, Some(t)) => {
            format!("source = \"replay\"\ntrajectory = \"{}\"", t.canonicalize().unwrap_or(t.clone()).display())
        }
        (None, None) => "source = \"star\"".to_string(),
    };
    source.push_str(&format!("\n[robot]\nmodel = \"{}\"", o.robot_model.name()));
    if let Some(addr) = &o.robot {
        source.push_str(&format!("\nbackend = \"franka\"\naddress = \"{addr}\""));
    }
    source
}

/// The whole session file; `limits_text` is the user's `[envelope]` and `[operator]`, checked.
pub fn text(o: &DemoOptions, w: &Wiring, limits_text: &str) -> String {
    format!(
        r#"# twinsync demo session (written by `twinsync demo`)
[session]
duration = "{duration}"
seed = {seed}
{source}
[control]
auto-recover = {auto_recover}
[ipc]
service-prefix = "twinsync-demo-{pid}"
[link]
twin-address = "{ip}:47101"
key-file = "{key}"
feedback = "{feedback}"
feedback-interval-ms = {interval}
{margin}[twin]
listen = "{ip}:47100"
viewers = ["{ip}:47200"{more_viewers}]
publish-arrivals = true
{http}[proxy]
listen = "{ip}:47101"
twin = "{ip}:47100"
seed = {seed}
forward = {{ delay-ms = {delay}, loss = {loss} }}
backward = {{ delay-ms = {delay} }}
[agent]
policy = "{policy}"
model = "{model}"
{bound}{limits_text}"#,
        duration = o.duration,
        seed = o.seed,
        source = source_lines(o),
        auto_recover = o.auto_recover,
        pid = w.pid,
        ip = w.ip,
        key = w.key.display(),
        feedback = o.feedback,
        delay = o.delay_ms,
        loss = o.loss,
        policy = o.policy,
        model = shipped_model(&o.policy).display(),
        bound = match (o.bound_deg2, o.bound_fraction) {
            (Some(b), _) => format!("bound-deg2 = {b:e}\n"),
            (None, Some(f)) => format!("bound-fraction = {f}\n"),
            (None, None) => String::new(),
        } + &o.calibrator.as_ref().map_or(String::new(), |c| format!("calibrator = \"{c}\"\n")),
        interval = o.feedback_interval_ms,
        margin = o.d_max_margin_ms.map_or(String::new(), |m| format!("d-max-margin-ms = {m}\n")),
        more_viewers = o.viewers.iter().map(|v| format!(", \"{v}\"")).collect::<String>(),
        http = o.http.as_ref().map_or(String::new(), |a| format!("http = \"{a}\"\n")),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use rt_core::config::{FileConfig, Settings};

    fn options() -> DemoOptions {
        DemoOptions {
            duration: "20s".into(),
            policy: "kc-td3".into(),
            delay_ms: 50.0,
            loss: 0.01,
            trajectory: None,
            seed: 7,
            auto_recover: 0,
            feedback: "report".into(),
            out_dir: None,
            operator: None,
            limits: None,
            robot: None,
            robot_model: franka_facts::model::RobotModel::Panda,
            http: Some("127.0.0.1:8080".into()),
            foxglove: None,
            viewers: vec!["127.0.0.1:47300".into()],
            record_split_every: None,
            bound_deg2: None,
            bound_fraction: None,
            calibrator: None,
            feedback_interval_ms: 100.0,
            d_max_margin_ms: Some(2.0),
        }
    }

    #[test]
    fn every_part_accepts_the_demos_session_file_and_they_meet_where_it_says() {
        let dir = std::env::temp_dir().join(format!("twinsync-demo-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let key = dir.join("twinsync.key");
        bridge::keyfile::generate(&key).expect("key");
        let w = Wiring::new(4242, &key);
        let c = FileConfig::parse(&text(&options(), &w, ""), Path::new("session.toml")).expect("rt-core parses it");
        let rt = Settings::from_file_config(&c).expect("rt-core accepts it");
        assert_eq!((rt.seed, rt.duration.as_secs(), rt.service_prefix.as_str()), (7, 20, "twinsync-demo-4242"));
        let agent = agent::live::AgentSettings::from_file_config(&c).expect("the agent accepts it");
        assert_eq!(agent.service_prefix, rt.service_prefix);
        let proxy = crate::impair::ProxySettings::from_file_config(&c).expect("the proxy accepts it");
        let device = bridge::config::device(&c, None).expect("the device accepts it");
        let (twin, _) = bridge::config::twin(&c, None).expect("the twin accepts it");
        // the device sends to the proxy, the proxy to the twin, all on the demo's own address
        assert_eq!(device.link.twin, proxy.listen);
        assert_eq!(proxy.twin, twin.listen);
        assert_eq!(twin.listen.ip(), w.ip);
        assert_eq!(twin.viewers.len(), 2, "the recorder's and the one asked for");
        std::fs::remove_dir_all(&dir).expect("cleaned up");
    }

    #[test]
    fn two_demos_get_addresses_of_their_own() {
        let key = Path::new("k");
        assert_ne!(Wiring::new(1, key).ip, Wiring::new(2, key).ip);
        assert_ne!(Wiring::new(1, key).ip, Wiring::new(251, key).ip);
        assert!(Wiring::new(u32::MAX, key).ip.is_loopback());
    }
}
