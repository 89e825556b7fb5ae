//! The payloads between the agent and the bridge device over iceoryx2, beside the frames:
//! the agent's [`SamplingPlan`] for the next segment, the link's [`LinkFeedback`] (what the bridge
//! sent and what the twin reported back) and the link's health, [`LinkStats`].
//!
//! Same rules as [`crate::frames`]: `#[repr(C)]`, `Copy`, [`ZeroCopySend`], versioned type names,
//! enums as integers read back with `TryFrom`. Slots are the frames' `seq` (1 ms each).

use iceoryx2::prelude::ZeroCopySend;

/// Largest number of samples per segment the link carries (the width of the arrival bitmask).
pub const MAX_SAMPLES_PER_SEGMENT: u32 = 1024;

/// Longest segment the link carries, slots.
pub const MAX_SEGMENT_LEN_SLOTS: u32 = 10_000;

macro_rules! int_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident = $n:expr),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[repr(u32)]
        pub enum $name { $($(#[$vm])* $v = $n),+ }

        impl TryFrom<u32> for $name {
            type Error = u32;
            fn try_from(v: u32) -> Result<Self, u32> {
                match v {
                    $($n => Ok($name::$v),)+
                    other => Err(other),
                }
            }
        }
    };
}

int_enum! {
    /// What a [`SamplingPlan`] asks of the bridge device.
    PlanKind {
        /// A segment: `segment_len_slots` slots from `first_slot`, `samples_per_segment` of them
        /// sent at the paper's indices.
        Segment = 0,
        /// One reading, of slot `first_slot`, now (the event-triggered senders).
        Event = 1,
        /// Nothing to send; the agent is alive (event-triggered senders between events).
        Keepalive = 2,
    }
}

int_enum! {
    /// Who chose a plan.
    PolicyId {
        /// The bridge device's own safe default (no plan from the agent).
        Default = 0,
        /// Every reading (the paper's Baseline).
        Baseline = 1,
        /// A fixed (W, n).
        Fixed = 2,
        /// The predictive deadband sender.
        Deadband = 3,
        /// The trained KC-TD3 actor.
        KcTd3 = 4,
        /// The agent's safe plan while the twin's feedback is missing.
        Fallback = 5,
        /// The learned event-triggered sender (a deadband sender whose threshold and redundancy a
        /// trained policy sets once a period).
        EventTriggered = 6,
        /// The self-calibrating sender (a deadband sender whose threshold is set each window
        /// from the errors the twin's reports give, against the bound).
        Calibrated = 7,
    }
}

impl PolicyId {
    /// Name for logs and summaries.
    pub fn name(self) -> &'static str {
        match self {
            PolicyId::Default => "bridge-default",
            PolicyId::Baseline => "baseline",
            PolicyId::Fixed => "fixed",
            PolicyId::Deadband => "deadband",
            PolicyId::KcTd3 => "kc-td3",
            PolicyId::Fallback => "agent-fallback",
            PolicyId::EventTriggered => "event-triggered",
            PolicyId::Calibrated => "calibrated",
        }
    }
}

/// The agent's plan, published ahead of the segment it is for.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::SamplingPlan/v1")]
pub struct SamplingPlan {
    /// The agent's counter.
    pub seq: u64,
    /// Segment: its first slot; event: the slot whose reading is sent.
    pub first_slot: u64,
    /// W, slots (segment; 1 for an event).
    pub segment_len_slots: u32,
    /// n (segment; 1 for an event).
    pub samples_per_segment: u32,
    /// [`PlanKind`] as integer.
    pub kind: u32,
    /// [`PolicyId`] as integer.
    pub policy: u32,
    /// Reserved, zero.
    pub reserved: u32,
    /// Reserved, zero.
    pub reserved2: u32,
    /// The state the policy saw (e(k) as the device knew it), deg^2; NaN when it had none.
    pub state_error_deg2: f64,
    /// When the agent published it, `CLOCK_MONOTONIC` ns.
    pub issued_ns: u64,
}

impl SamplingPlan {
    /// A segment plan.
    pub fn segment(seq: u64, first_slot: u64, w: u32, n: u32, policy: PolicyId, state_error_deg2: f64) -> Self {
        Self {
            seq,
            first_slot,
            segment_len_slots: w,
            samples_per_segment: n,
            kind: PlanKind::Segment as u32,
            policy: policy as u32,
            reserved: 0,
            reserved2: 0,
            state_error_deg2,
            issued_ns: 0,
        }
    }

    /// An event: send the reading of `slot` now.
    pub fn event(seq: u64, slot: u64, policy: PolicyId) -> Self {
        Self { kind: PlanKind::Event as u32, ..Self::segment(seq, slot, 1, 1, policy, f64::NAN) }
    }

    /// A keepalive.
    pub fn keepalive(seq: u64, policy: PolicyId) -> Self {
        Self { kind: PlanKind::Keepalive as u32, ..Self::segment(seq, 0, 0, 0, policy, f64::NAN) }
    }
}

int_enum! {
    /// What a [`LinkFeedback`] reports.
    FeedbackKind {
        /// The bridge device started a segment (its plan, who chose it, its id on the wire).
        SegmentStarted = 0,
        /// The twin closed a segment: which samples arrived, and from which slot it showed them.
        SegmentClosed = 1,
        /// A new session with the twin (new `epoch`): the twin starts from nothing again.
        TwinSession = 2,
        /// The twin has said nothing for longer than the link's silence limit.
        TwinSilent = 3,
        /// The twin's newest "as of" slot: every close effective before it has been reported.
        AsOf = 4,
    }
}

/// One event of the link, for the agent.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::LinkFeedback/v1")]
pub struct LinkFeedback {
    /// The bridge's counter.
    pub seq: u64,
    /// [`FeedbackKind`] as integer.
    pub kind: u32,
    /// [`PolicyId`] of the segment (SegmentStarted, SegmentClosed).
    pub policy: u32,
    /// The twin session (its id on the wire); 0 before the first.
    pub epoch: u64,
    /// The segment's id on the wire (per epoch).
    pub segment_id: u64,
    /// The segment's first slot.
    pub first_slot: u64,
    /// W, slots.
    pub segment_len_slots: u32,
    /// n.
    pub samples_per_segment: u32,
    /// SegmentClosed: the first slot the twin showed the close in.
    pub effective_slot: u64,
    /// The twin's "as of" slot when it sent this (SegmentClosed, AsOf): every close effective
    /// before it has been handed over, this one included (0: no news, as on every report but
    /// the last of a datagram).
    pub as_of_slot: u64,
    /// SegmentClosed: bit i set when sample i arrived in time (n <= 1024).
    pub arrived: [u64; 16],
    /// SegmentClosed: mean one-way delay of the arrived samples, µs.
    pub mean_delay_us: u32,
    /// SegmentClosed: largest one-way delay of the arrived samples, µs.
    pub max_delay_us: u32,
    /// When the bridge published it, `CLOCK_MONOTONIC` ns.
    pub stamp_ns: u64,
}

impl LinkFeedback {
    /// An empty event of `kind`.
    pub fn new(kind: FeedbackKind) -> Self {
        Self {
            seq: 0,
            kind: kind as u32,
            policy: 0,
            epoch: 0,
            segment_id: 0,
            first_slot: 0,
            segment_len_slots: 0,
            samples_per_segment: 0,
            effective_slot: 0,
            as_of_slot: 0,
            arrived: [0; 16],
            mean_delay_us: 0,
            max_delay_us: 0,
            stamp_ns: 0,
        }
    }

    /// Whether sample `i` arrived.
    pub fn sample_arrived(&self, i: u32) -> bool {
        i < MAX_SAMPLES_PER_SEGMENT && self.arrived[(i / 64) as usize] & (1u64 << (i % 64)) != 0
    }

    /// Marks sample `i` as arrived (ignored beyond the bitmask).
    pub fn set_arrived(&mut self, i: u32) {
        if i < MAX_SAMPLES_PER_SEGMENT {
            self.arrived[(i / 64) as usize] |= 1u64 << (i % 64);
        }
    }

    /// How many samples arrived.
    pub fn arrived_count(&self) -> u32 {
        self.arrived.iter().map(|w| w.count_ones()).sum()
    }
}

/// Longest prediction carried to the agent, slots.
pub const MAX_PREDICTION_SLOTS: usize = 512;

/// The twin's prediction made at a segment's close (feedback mode `predictions`), reassembled by
/// the bridge device from its chunks.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::TwinPrediction/v1")]
pub struct TwinPrediction {
    /// The bridge's counter.
    pub seq: u64,
    /// The twin session.
    pub epoch: u64,
    /// The segment whose close made it.
    pub segment_id: u64,
    /// The first slot the twin showed it in.
    pub effective_slot: u64,
    /// The slot of `q[0]`.
    pub start_slot: u64,
    /// Slots in `q` (at most [`MAX_PREDICTION_SLOTS`]).
    pub len: u32,
    /// Reserved, zero.
    pub reserved: u32,
    /// Predicted joint angles, rad, one row per slot.
    pub q: [[f32; 7]; MAX_PREDICTION_SLOTS],
}

/// One sample the twin accepted, published by the twin endpoint on its own host (`[twin]
/// publish-arrivals`): what a recorder and the profiler need for the one-way path per sample.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
#[repr(C)]
#[type_name("twinsync::SampleArrival/v1")]
pub struct SampleArrival {
    /// The session.
    pub session_id: u64,
    /// The reading's slot.
    pub slot: u64,
    /// Robot time of the reading, the device's clock, ns.
    pub stamp_ns: u64,
    /// When the twin accepted it, the twin's clock (`CLOCK_MONOTONIC`), ns.
    pub accepted_ns: u64,
    /// The twin's estimate of its clock minus the device's, ns (from the probe).
    pub offset_ns: i64,
    /// The segment.
    pub segment_id: u64,
    /// Which of the segment's n samples.
    pub index: u32,
    /// n.
    pub samples_per_segment: u32,
    /// W.
    pub segment_len_slots: u32,
    /// Reserved, zero.
    pub reserved: u32,
}

impl SampleArrival {
    /// Reading to accepted at the twin with the clock offset taken out, ns (negative only if the
    /// offset estimate is off by more than the path).
    pub fn age_ns(&self) -> i64 {
        self.accepted_ns as i64 - self.offset_ns - self.stamp_ns as i64
    }
}

int_enum! {
    /// Where the link stands.
    LinkState {
        /// No session with the twin: handshaking.
        Connecting = 0,
        /// Handshake done, measuring the path.
        Probing = 1,
        /// Sending.
        Up = 2,
        /// The twin has been silent past the limit; the device keeps trying.
        TwinSilent = 3,
    }
}

/// Why datagrams were dropped: the index of each counter in [`LinkStats::drops`].
pub const DROP_REASON_NAMES: [&str; 8] =
    ["wrong-version", "truncated", "oversized", "unknown-session", "bad-tag", "replayed", "stale", "malformed"];

/// The kinds of the bridge's datagrams, as they are counted: the index of each counter in
/// [`LinkStats`]'s `*_by_kind` arrays. Samples; feedback (receive reports and predictions);
/// heartbeats (probes and their answers); the handshake (Hello, Challenge, HelloAck); requests
/// (reports asked for again); closes.
pub const TRAFFIC_KIND_NAMES: [&str; 6] = ["sample", "feedback", "heartbeat", "handshake", "request", "close"];

/// IPv4 (20) and UDP (8) headers: what a datagram costs on the wire beside its payload.
pub const IP_UDP_HEADER_BYTES: u64 = 28;

/// The link's health, published by the bridge device 20 times a second.
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend, serde::Serialize)]
#[repr(C)]
#[type_name("twinsync::LinkStats/v2")]
pub struct LinkStats {
    /// Publication counter.
    pub seq: u64,
    /// `CLOCK_MONOTONIC` ns.
    pub stamp_ns: u64,
    /// [`LinkState`] as integer.
    pub state: u32,
    /// 1 while the bridge sends on its default plan (no plans from the agent), else 0.
    pub on_default_plan: u32,
    /// The twin session.
    pub epoch: u64,
    /// D_max in use, µs.
    pub d_max_us: u64,
    /// N_min from the measured loss and the outage target.
    pub n_min: u32,
    /// The longest the twin holds a close's report to send it with others, and the longest it
    /// is silent while the session lives, ms (0: a report per close, sent at once).
    pub feedback_interval_ms: u32,
    /// Smallest round trip of the recent probes, µs.
    pub rtt_min_us: u64,
    /// Estimated device-to-twin one-way delay (median of recent probes), µs.
    pub one_way_us: u64,
    /// Twin clock minus device clock, ns.
    pub clock_offset_ns: i64,
    /// Drift of that offset, ppm (0 until two estimates far enough apart).
    pub drift_ppm: f64,
    /// Estimated loss probability device to twin.
    pub loss: f64,
    /// Samples sent.
    pub samples_sent: u64,
    /// Samples the twin reported as arrived.
    pub samples_arrived: u64,
    /// Samples sent in the segments the twin has reported on (arrived or not): `samples_sent`
    /// minus this is what is still in flight or was never reported (a session lost); this
    /// minus `samples_arrived` is what was lost.
    pub samples_reported: u64,
    /// Segments the twin reported closed.
    pub segments_closed: u64,
    /// Datagrams sent, all kinds.
    pub datagrams_sent: u64,
    /// Bytes sent on the wire (UDP payload), all kinds.
    pub bytes_sent: u64,
    /// Bytes received on the wire (UDP payload), all kinds.
    pub bytes_received: u64,
    /// Datagrams from the twin dropped, by reason ([`DROP_REASON_NAMES`]).
    pub drops: [u64; 8],
    /// Time since the twin was last heard from, µs.
    pub twin_silent_us: u64,
    /// Time since the agent's last plan, µs.
    pub agent_silent_us: u64,
    /// Handshakes completed (1 + reconnections).
    pub sessions: u64,
    /// Datagrams sent to the twin, by kind ([`TRAFFIC_KIND_NAMES`]).
    pub sent_datagrams_by_kind: [u64; 6],
    /// Their UDP payload bytes, by kind.
    pub sent_bytes_by_kind: [u64; 6],
    /// Datagrams from the twin accepted, by kind (those dropped are in `drops`).
    pub received_datagrams_by_kind: [u64; 6],
    /// Their UDP payload bytes, by kind.
    pub received_bytes_by_kind: [u64; 6],
}

impl Default for LinkStats {
    fn default() -> Self {
        Self {
            seq: 0,
            stamp_ns: 0,
            state: LinkState::Connecting as u32,
            on_default_plan: 0,
            epoch: 0,
            d_max_us: 0,
            n_min: 0,
            feedback_interval_ms: 0,
            rtt_min_us: 0,
            one_way_us: 0,
            clock_offset_ns: 0,
            drift_ppm: 0.0,
            loss: 0.0,
            samples_sent: 0,
            samples_arrived: 0,
            samples_reported: 0,
            segments_closed: 0,
            datagrams_sent: 0,
            bytes_sent: 0,
            bytes_received: 0,
            drops: [0; 8],
            twin_silent_us: 0,
            agent_silent_us: 0,
            sessions: 0,
            sent_datagrams_by_kind: [0; 6],
            sent_bytes_by_kind: [0; 6],
            received_datagrams_by_kind: [0; 6],
            received_bytes_by_kind: [0; 6],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn enums_cross_as_integers() {
        assert_eq!(PlanKind::try_from(1), Ok(PlanKind::Event));
        assert_eq!(PlanKind::try_from(9), Err(9));
        assert_eq!(PolicyId::try_from(4), Ok(PolicyId::KcTd3));
        assert_eq!(FeedbackKind::try_from(1), Ok(FeedbackKind::SegmentClosed));
        assert_eq!(LinkState::try_from(2), Ok(LinkState::Up));
    }

    #[test]
    fn the_arrival_bitmask_covers_every_index() {
        let mut f = LinkFeedback::new(FeedbackKind::SegmentClosed);
        for i in [0, 1, 63, 64, 500, 1023] {
            f.set_arrived(i);
        }
        f.set_arrived(1024); // beyond: ignored
        assert_eq!(f.arrived_count(), 6);
        assert!(f.sample_arrived(63) && f.sample_arrived(64) && f.sample_arrived(1023));
        assert!(!f.sample_arrived(2) && !f.sample_arrived(1024));
    }

    #[test]
    fn type_names_are_versioned() {
        // SAFETY: type_name is safe to call; it is unsafe only to implement.
        let names = unsafe {
            [
                <SamplingPlan as ZeroCopySend>::type_name(),
                <LinkFeedback as ZeroCopySend>::type_name(),
                <LinkStats as ZeroCopySend>::type_name(),
            ]
        };
        assert_eq!(names, ["twinsync::SamplingPlan/v1", "twinsync::LinkFeedback/v1", "twinsync::LinkStats/v2"]);
    }
}
