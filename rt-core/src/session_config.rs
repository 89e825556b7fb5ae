//! The sections of the one session file that rt-core does not run itself: `[link]` (both bridge
//! endpoints and the agent), `[agent]`, `[twin]` and `[proxy]`. Every process reads the whole
//! file, so a typo anywhere is an error naming the key and its line in every process; each
//! validates only the sections it runs (the bridge, the agent and the proxy turn these raw
//! values into their own settings).
//!
//! ```toml
//! [link]
//! twin-address = "127.0.0.1:47100"
//! key-file = "twinsync.key"
//! d-max-ms = 55            # absent: measured by the probe
//!
//! [agent]
//! policy = "kc-td3"
//! model = "models/kc-td3-actor-star-bound-1_8.onnx"
//!
//! [twin]
//! listen = "127.0.0.1:47100"
//! predictor = "kalman"
//! viewers = ["127.0.0.1:47200"]
//! http = "127.0.0.1:8080"   # the twin's page
//!
//! [proxy]
//! listen = "127.0.0.1:47101"
//! twin = "127.0.0.1:47100"
//! seed = 7
//! forward = { delay-ms = 50, loss = 0.01 }
//! backward = { delay-ms = 50 }
//! ```

use std::path::PathBuf;

/// `[link]`: the device–twin link, shared by both endpoints and the agent.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct LinkSection {
    /// Where the device sends (the twin endpoint, or the impairment proxy in front of it).
    pub twin_address: Option<String>,
    /// The device's local address (default: 127.0.0.1, any port).
    pub device_bind: Option<String>,
    /// The pre-shared key: 64 hex digits, readable by its owner only.
    pub key_file: Option<PathBuf>,
    /// D_max, ms; absent: measured at session start (one-way delay percentile plus margin).
    pub d_max_ms: Option<f64>,
    /// Percentile of the probed one-way delay D_max covers (default 99).
    pub d_max_percentile: Option<f64>,
    /// Margin over that percentile, ms (default 2 for a sender of plans, 10 for one that decides
    /// per reading: its samples leave when the agent has decided, a hop of two processes).
    pub d_max_margin_ms: Option<f64>,
    /// Outage target for N_min (default 1e-5).
    pub outage: Option<f64>,
    /// N_min instead of the measured one.
    pub n_min: Option<u32>,
    /// Probes at session start (default 64).
    pub probes: Option<u32>,
    /// Spacing of those probes, ms (default 4).
    pub probe_interval_ms: Option<f64>,
    /// Once up, the device probes the path when nothing came from the twin for this long, ms
    /// (default 150: one of the twin's feedback datagrams missed); none while the twin is heard.
    pub heartbeat_ms: Option<f64>,
    /// ... and at least this often whatever it hears, for the clock and path estimates, ms
    /// (default 2000).
    pub clock_refresh_ms: Option<f64>,
    /// The twin is silent when nothing came from it for this long, ms (default 250: the link's
    /// liveness budget, within which a dead twin is reported).
    pub twin_silence_ms: Option<f64>,
    /// The longest the twin holds a close's report to send it with others (sooner when the
    /// segment lost a sample), and the longest it stays silent while the session lives, ms
    /// (default 100; 0: a feedback datagram per close at once, and none between).
    pub feedback_interval_ms: Option<f64>,
    /// `report` (default: which samples arrived and when; the device re-runs the twin) or
    /// `predictions` (the twin's predicted trajectory, as the paper sends it).
    pub feedback: Option<String>,
    /// Segment reports in each feedback datagram, the newest and those before it (default 2:
    /// each report is sent twice, so one lost datagram loses none).
    pub feedback_redundancy: Option<u32>,
    /// The bridge's default plan while no plans come from the agent: W (default 50).
    pub default_w: Option<u32>,
    /// ... and n (default 50: every reading).
    pub default_n: Option<u32>,
    /// No plan from the agent for this long means the agent is gone, ms (default 200).
    pub agent_silence_ms: Option<f64>,
    /// Slots the bridge waits for a late plan before it starts the default one (default 5).
    pub plan_grace_slots: Option<u32>,
}

/// `[agent]`: the live policy.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct AgentSection {
    /// `kc-td3` (the trained actor of `model`), `fixed`, `deadband` or `baseline`.
    pub policy: Option<String>,
    /// The actor (ONNX) for `kc-td3`.
    pub model: Option<PathBuf>,
    /// W of the fixed plan.
    pub w: Option<u32>,
    /// n of the fixed plan.
    pub n: Option<u32>,
    /// Threshold of the deadband sender, deg.
    pub threshold_deg: Option<f64>,
    /// Window the deadband's error is averaged over, slots (default 100).
    pub error_window_slots: Option<u32>,
    /// The bound on the average error, deg^2 (default: the actor's own; required otherwise for
    /// `constraint_met`).
    pub bound_deg2: Option<f64>,
    /// The calibrated sender's bound as a fraction of the session's own Baseline error (every
    /// reading sent, none predicted), measured online by the agent from the readings and the
    /// probed delay, instead of `bound-deg2` (e.g. 0.125: an eighth of it).
    pub bound_fraction: Option<f64>,
    /// How the calibrated sender sets its threshold: `ratio` (a model of the error against the
    /// threshold, fitted to the windows it ran) or `bank` (what the twin would have shown at
    /// every threshold, from senders the agent runs on the readings beside the real one).
    pub calibrator: Option<String>,
    /// Keep the bound with the learned policy: while the mean of the last `guard-window` errors
    /// is above it, segments are held to the action space's shortest (default true).
    pub guard: Option<bool>,
    /// Errors the guard averages (default 20).
    pub guard_window: Option<u32>,
    /// The safe plan while feedback is missing: W (default 50).
    pub fallback_w: Option<u32>,
    /// ... and n (default 50).
    pub fallback_n: Option<u32>,
    /// Feedback is missing when a segment's report is this late, ms beyond when it was due
    /// (default 30).
    pub feedback_slack_ms: Option<f64>,
    /// Plans are published this many slots before their segment starts (default 10: the agent is
    /// not real-time, and a plan 10 ms ahead costs the state 10 ms of age beside a feedback delay
    /// of tens).
    pub lead_slots: Option<u32>,
    /// Stop after this many slots of frames (default: run until the frames stop or Ctrl-C).
    pub max_slots: Option<u64>,
    /// Stop when no frame came for this long, ms (default 2000; 0: never).
    pub idle_exit_ms: Option<f64>,
    /// Write the reconstructed display (what the twin showed, slot by slot) here (binary).
    pub display_log: Option<PathBuf>,
    /// Write every counted segment here as it becomes final (CSV: first_slot, w, n, policy,
    /// error_deg2, state_deg2); the JSON summary keeps the first 2,000.
    pub segments_csv: Option<PathBuf>,
    /// Write the JSON summary here.
    pub json: Option<PathBuf>,
}

impl AgentSection {
    /// The session-file names of the policies that decide per reading (their samples leave the
    /// device when the agent has decided on the frame, not at a slot planned ahead).
    pub const PER_READING: [&'static str; 4] = ["deadband", "deadband-resynced", "calibrated", "event-triggered"];

    /// Whether the policy asked for decides per reading.
    pub fn decides_per_reading(&self) -> bool {
        self.policy.as_deref().is_some_and(|p| Self::PER_READING.contains(&p))
    }
}

/// `[twin]`: the twin endpoint.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct TwinSection {
    /// UDP address the twin listens on (default 127.0.0.1:47100).
    pub listen: Option<String>,
    /// `kalman` (default: the filter fed the received readings only), `kalman-every-slot` (the
    /// default before 2026-12-21, fed every rebuilt slot), `linear`, `hold` or `mlp` (the ONNX
    /// model of `model`).
    pub predictor: Option<String>,
    /// The ONNX predictor for `mlp`.
    pub model: Option<PathBuf>,
    /// Slots each prediction covers (default 250).
    pub horizon_slots: Option<u32>,
    /// `linear` (default), `zero-order-hold` or `cubic`.
    pub reconstruction: Option<String>,
    /// Where the predicted "now" pose of each session is streamed (UDP, loopback by default).
    pub viewers: Option<Vec<String>>,
    /// Poses per second to the viewers (default 100).
    pub viewer_rate_hz: Option<f64>,
    /// Sessions at once (default 256).
    pub max_sessions: Option<u32>,
    /// Serve the twin's page (three.js, live over a WebSocket) on this address; loopback is
    /// meant (the page and its stream are not authenticated). Absent: no page.
    pub http: Option<String>,
    /// Origins besides the page's own whose pages may open its WebSocket, e.g.
    /// `["http://twin.lab:8080"]` (a browser refuses nothing by itself: every other website
    /// open in it is refused by the server).
    pub http_origins: Option<Vec<String>>,
    /// Publish every accepted sample over iceoryx2 on this host (`[ipc] service-prefix`), for a
    /// recorder and the profiler (default false).
    pub publish_arrivals: Option<bool>,
    /// A session with nothing from its device for this long is closed, ms (default 5000).
    pub session_timeout_ms: Option<f64>,
    /// Write the JSON summary here.
    pub json: Option<PathBuf>,
}

/// One direction of the impairment proxy.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct DirectionSection {
    /// One-way delay, ms (default 0).
    pub delay_ms: Option<f64>,
    /// Uniform jitter: the delay is drawn from delay ± jitter, ms.
    pub jitter_ms: Option<f64>,
    /// Exponential queueing tail with this mean on top of the delay, ms (instead of jitter).
    pub tail_ms: Option<f64>,
    /// Mean loss probability.
    pub loss: Option<f64>,
    /// Mean burst length in packets: Gilbert–Elliott loss with this burst and mean `loss`
    /// (absent: Bernoulli).
    pub burst: Option<f64>,
    /// Probability that a packet is held back an extra `reorder-ms` (reordering).
    pub reorder: Option<f64>,
    /// How long a reordered packet is held back, ms (default 5).
    pub reorder_ms: Option<f64>,
    /// Probability that a packet is sent twice.
    pub duplicate: Option<f64>,
    /// Most packets per second (token bucket, one second of burst); beyond it they are dropped.
    pub rate_pps: Option<f64>,
}

/// `[proxy]`: the user-space impairment proxy between device and twin.
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct ProxySection {
    /// Where the device's datagrams come in (the device's `twin-address`).
    pub listen: Option<String>,
    /// The twin endpoint.
    pub twin: Option<String>,
    /// Seed of every packet's fate.
    pub seed: Option<u64>,
    /// Device to twin.
    pub forward: DirectionSection,
    /// Twin to device.
    pub backward: DirectionSection,
    /// Stop after this long (e.g. "60s"; default: until Ctrl-C).
    pub duration: Option<String>,
    /// Stop after this many packets relayed.
    pub max_packets: Option<u64>,
    /// Packets held at once, at most (default 65536): beyond, new ones are dropped and counted.
    pub max_in_flight: Option<usize>,
    /// Write the JSON summary here.
    pub json: Option<PathBuf>,
}

/// `[operator]`: the teleop receiver of the operator pose stream (docs/teleop.md).
#[derive(Debug, Clone, Default, serde::Deserialize)]
#[serde(default, deny_unknown_fields, rename_all = "kebab-case")]
pub struct OperatorSection {
    /// A pose older than this when it arrives (the sender's time on the receiver's clock) is
    /// refused as stale, ms (default 50).
    pub max_age_ms: Option<f64>,
    /// Another stream may take the arm only once its owner has sent nothing fresh for this
    /// long, ms (default 500).
    pub owner_timeout_ms: Option<f64>,
}
