//! What a recording holds: its channels, their schemas (JSON Schema, JSON messages) and the
//! encoding of each stream. Foxglove's own schemas (`foxglove.JointStates`,
//! `foxglove.FrameTransforms`, `foxglove.Log`) are named as Foxglove requires, so it shows them
//! as joints, a transform tree and a log; twinsync's own streams carry `twinsync.*` schemas.

use crate::record::tf;
use rt_core::frames::{JointFrame, RtStats};
use rt_core::link::{LinkFeedback, LinkStats, SamplingPlan};
use serde_json::{json, Value};
use std::fmt::Write as _;

/// Joint names, as the robot description names them.
pub const JOINT_NAMES: [&str; 7] =
    ["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"];

/// One channel of a recording.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Topic {
    /// Every frame's joints (`foxglove.JointStates`).
    ArmJoints,
    /// Every frame's commanded joints (`foxglove.JointStates`, positions only): what a replay plays.
    ArmCommanded,
    /// Every frame's timing: robot stamp, hand-off to iceoryx2, receipt by the recorder.
    FrameTiming,
    /// The arm's links from forward kinematics (`foxglove.FrameTransforms`), every 10th slot.
    ArmTf,
    /// What the twin shows, per pose of the stream (`foxglove.JointStates`).
    TwinJoints,
    /// The twin's shown pose as a second tree under `twin/` (`foxglove.FrameTransforms`).
    TwinTf,
    /// The pose stream's datagrams as they came (slot shown, newest reading, samples accepted).
    TwinPose,
    /// Samples the twin accepted (from the twin endpoint on this host).
    Arrivals,
    /// The agent's plans.
    Plans,
    /// The link's feedback to the agent.
    Feedback,
    /// The link's statistics (20 Hz).
    LinkStats,
    /// The loop's health (1 Hz).
    RtStats,
    /// Log lines of every part (`foxglove.Log`).
    Log,
    /// The robot description (URDF), once.
    RobotDescription,
}

impl Topic {
    /// Every topic, in the order the recording declares them.
    pub const ALL: [Topic; 14] = [
        Topic::RobotDescription,
        Topic::ArmJoints,
        Topic::ArmCommanded,
        Topic::FrameTiming,
        Topic::ArmTf,
        Topic::TwinJoints,
        Topic::TwinTf,
        Topic::TwinPose,
        Topic::Arrivals,
        Topic::Plans,
        Topic::Feedback,
        Topic::LinkStats,
        Topic::RtStats,
        Topic::Log,
    ];

    /// The channel's topic.
    pub fn name(self) -> &'static str {
        match self {
            Topic::ArmJoints => "/arm/joint_states",
            Topic::ArmCommanded => "/arm/commanded_joints",
            Topic::FrameTiming => "/arm/frame_timing",
            Topic::ArmTf => "/arm/tf",
            Topic::TwinJoints => "/twin/joint_states",
            Topic::TwinTf => "/twin/tf",
            Topic::TwinPose => "/twin/pose",
            Topic::Arrivals => "/twin/arrivals",
            Topic::Plans => "/link/plans",
            Topic::Feedback => "/link/feedback",
            Topic::LinkStats => "/link/stats",
            Topic::RtStats => "/rt/stats",
            Topic::Log => "/log",
            Topic::RobotDescription => "/robot_description",
        }
    }

    /// The schema's name.
    pub fn schema_name(self) -> &'static str {
        match self {
            Topic::ArmJoints | Topic::ArmCommanded | Topic::TwinJoints => "foxglove.JointStates",
            Topic::ArmTf | Topic::TwinTf => "foxglove.FrameTransforms",
            Topic::Log => "foxglove.Log",
            Topic::FrameTiming => "twinsync.FrameTiming",
            Topic::TwinPose => "twinsync.TwinPose",
            Topic::Arrivals => "twinsync.SampleArrival",
            Topic::Plans => "twinsync.SamplingPlan",
            Topic::Feedback => "twinsync.LinkFeedback",
            Topic::LinkStats => "twinsync.LinkStats",
            Topic::RtStats => "twinsync.RtStats",
            // the name Foxglove's URDF layer takes from a topic
            Topic::RobotDescription => "std_msgs/String",
        }
    }

    /// The schema (JSON Schema).
    pub fn schema(self) -> Value {
        let time = json!({"type": "object", "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}});
        let vec3 = json!({"type": "object", "properties": {
            "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}}});
        let quat = json!({"type": "object", "properties": {
            "x": {"type": "number"}, "y": {"type": "number"}, "z": {"type": "number"}, "w": {"type": "number"}}});
        let mut s = match self {
            Topic::ArmJoints | Topic::ArmCommanded | Topic::TwinJoints => json!({"type": "object", "properties": {
                "timestamp": time,
                "joints": {"type": "array", "items": {"type": "object", "properties": {
                    "name": {"type": "string"}, "position": {"type": "number"},
                    "velocity": {"type": "number"}, "effort": {"type": "number"}}}}}}),
            Topic::ArmTf | Topic::TwinTf => json!({"type": "object", "properties": {
                "transforms": {"type": "array", "items": {"type": "object", "properties": {
                    "timestamp": time, "parent_frame_id": {"type": "string"}, "child_frame_id": {"type": "string"},
                    "translation": vec3, "rotation": quat}}}}}),
            Topic::Log => json!({"type": "object", "properties": {
                "timestamp": time, "level": {"type": "integer"}, "message": {"type": "string"},
                "name": {"type": "string"}, "file": {"type": "string"}, "line": {"type": "integer"}}}),
            Topic::RobotDescription => json!({"type": "object", "properties": {"data": {"type": "string"}}}),
            _ => json!({"type": "object"}),
        };
        s["title"] = Value::from(self.schema_name());
        s
    }
}

/// Seconds and nanoseconds of `ns`, Foxglove's time.
pub fn time(ns: u64) -> Value {
    json!({"sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000})
}

/// A frame's joints as `foxglove.JointStates` at wall time `t_ns`.
pub fn joint_states(t_ns: u64, q: &[f64; 7], dq: Option<&[f64; 7]>, tau: Option<&[f64; 7]>) -> Vec<u8> {
    // written by hand: 1000 of these a second
    let mut s = String::with_capacity(640);
    let _ = write!(
        s,
        "{{\"timestamp\":{{\"sec\":{},\"nsec\":{}}},\"joints\":[",
        t_ns / 1_000_000_000,
        t_ns % 1_000_000_000
    );
    for i in 0..7 {
        if i > 0 {
            s.push(',');
        }
        let _ = write!(s, "{{\"name\":\"{}\",\"position\":{}", JOINT_NAMES[i], finite(q[i]));
        if let Some(dq) = dq {
            let _ = write!(s, ",\"velocity\":{}", finite(dq[i]));
        }
        if let Some(tau) = tau {
            let _ = write!(s, ",\"effort\":{}", finite(tau[i]));
        }
        s.push('}');
    }
    s.push_str("]}");
    s.into_bytes()
}

/// JSON has no NaN: a value that is not finite is written as 0 (and counted by the caller's
/// frame checks, which drop such frames before they get here).
fn finite(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}

/// A frame's timing.
pub fn frame_timing(f: &JointFrame, received_ns: u64) -> Vec<u8> {
    format!(
        "{{\"seq\":{},\"slot\":{},\"stamp_ns\":{},\"sent_ns\":{},\"received_ns\":{},\"status\":{},\"reflex\":{}}}",
        f.seq,
        f.slot(),
        f.stamp_ns,
        f.sent_ns,
        received_ns,
        f.status,
        f.reflex
    )
    .into_bytes()
}

/// The links of `q` as `foxglove.FrameTransforms`, frame names under `prefix`.
pub fn frame_transforms(t_ns: u64, q: &[f64; 7], prefix: &str) -> Vec<u8> {
    let mut s = String::with_capacity(2400);
    s.push_str("{\"transforms\":[");
    for (i, link) in tf::links(q).iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        let parent =
            if link.parent == tf::WORLD { link.parent.to_string() } else { format!("{prefix}{}", link.parent) };
        let _ = write!(
            s,
            "{{\"timestamp\":{{\"sec\":{},\"nsec\":{}}},\"parent_frame_id\":\"{parent}\",\"child_frame_id\":\"{prefix}{}\",\
             \"translation\":{{\"x\":{},\"y\":{},\"z\":{}}},\"rotation\":{{\"x\":{},\"y\":{},\"z\":{},\"w\":{}}}}}",
            t_ns / 1_000_000_000,
            t_ns % 1_000_000_000,
            link.child,
            link.t[0],
            link.t[1],
            link.t[2],
            link.r[0],
            link.r[1],
            link.r[2],
            link.r[3]
        );
    }
    s.push_str("]}");
    s.into_bytes()
}

/// A sample the twin accepted.
pub fn arrival(a: &rt_core::link::SampleArrival) -> Vec<u8> {
    format!(
        "{{\"session_id\":{},\"slot\":{},\"stamp_ns\":{},\"accepted_ns\":{},\"offset_ns\":{},\"age_ns\":{},\
         \"segment_id\":{},\"index\":{},\"n\":{},\"w\":{}}}",
        a.session_id,
        a.slot,
        a.stamp_ns,
        a.accepted_ns,
        a.offset_ns,
        a.age_ns(),
        a.segment_id,
        a.index,
        a.samples_per_segment,
        a.segment_len_slots
    )
    .into_bytes()
}

/// A plan.
pub fn plan(p: &SamplingPlan) -> Vec<u8> {
    let policy = rt_core::link::PolicyId::try_from(p.policy).map_or("unknown", |p| p.name());
    json!({
        "seq": p.seq, "first_slot": p.first_slot, "w": p.segment_len_slots, "n": p.samples_per_segment,
        "kind": p.kind, "policy": policy,
        "state_error_deg2": if p.state_error_deg2.is_finite() { Value::from(p.state_error_deg2) } else { Value::Null },
        "issued_ns": p.issued_ns,
    })
    .to_string()
    .into_bytes()
}

/// A feedback record.
pub fn feedback(f: &LinkFeedback) -> Vec<u8> {
    let arrived: Vec<u32> = (0..f.samples_per_segment.min(rt_core::link::MAX_SAMPLES_PER_SEGMENT))
        .filter(|i| f.sample_arrived(*i))
        .collect();
    json!({
        "seq": f.seq, "kind": f.kind, "policy": f.policy, "epoch": f.epoch, "segment_id": f.segment_id,
        "first_slot": f.first_slot, "w": f.segment_len_slots, "n": f.samples_per_segment,
        "effective_slot": f.effective_slot, "as_of_slot": f.as_of_slot, "arrived": arrived,
        "mean_delay_us": f.mean_delay_us, "max_delay_us": f.max_delay_us, "stamp_ns": f.stamp_ns,
    })
    .to_string()
    .into_bytes()
}

/// The link's statistics.
pub fn link_stats(s: &LinkStats) -> Vec<u8> {
    let mut v = serde_json::to_value(s).unwrap_or(Value::Null);
    let drops: serde_json::Map<String, Value> =
        rt_core::link::DROP_REASON_NAMES.iter().zip(s.drops).map(|(n, c)| (n.to_string(), Value::from(c))).collect();
    v["drops"] = Value::Object(drops);
    let by_kind = |counts: [u64; 6]| -> Value {
        rt_core::link::TRAFFIC_KIND_NAMES.iter().zip(counts).map(|(n, c)| (n.to_string(), Value::from(c))).collect()
    };
    v["sent_datagrams_by_kind"] = by_kind(s.sent_datagrams_by_kind);
    v["sent_bytes_by_kind"] = by_kind(s.sent_bytes_by_kind);
    v["received_datagrams_by_kind"] = by_kind(s.received_datagrams_by_kind);
    v["received_bytes_by_kind"] = by_kind(s.received_bytes_by_kind);
    if !s.drift_ppm.is_finite() {
        v["drift_ppm"] = Value::Null;
    }
    if !s.loss.is_finite() {
        v["loss"] = Value::Null;
    }
    v.to_string().into_bytes()
}

/// The loop's health.
pub fn rt_stats(s: &RtStats) -> Vec<u8> {
    serde_json::to_vec(s).unwrap_or_default()
}

/// A pose of the twin's stream.
pub fn twin_pose(p: &bridge::viewer::Pose) -> Vec<u8> {
    json!({
        "session_id": p.session_id, "slot": p.slot, "twin_time_ns": p.twin_time_ns,
        "shown": p.shown, "ghost_slot": p.ghost.map(|g| g.0), "ghost": p.ghost.map(|g| g.1),
        "samples_accepted": p.samples_accepted,
    })
    .to_string()
    .into_bytes()
}

/// Log levels of `foxglove.Log`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Information.
    Info = 2,
    /// A warning.
    Warning = 3,
    /// An error.
    Error = 4,
}

impl Level {
    /// The level a part's line reads as.
    pub fn of(line: &str) -> Level {
        let l = line.to_ascii_lowercase();
        if l.contains("error") || l.contains("failed") {
            Level::Error
        } else if l.contains("warning") || l.contains("fell back") || l.contains("default plan") {
            Level::Warning
        } else {
            Level::Info
        }
    }
}

/// A log line as `foxglove.Log`.
pub fn log(t_ns: u64, name: &str, message: &str) -> Vec<u8> {
    json!({"timestamp": time(t_ns), "level": Level::of(message) as u8, "message": message,
           "name": name, "file": "", "line": 0})
    .to_string()
    .into_bytes()
}

/// The robot description as `std_msgs/String`.
pub fn robot_description(urdf: &str) -> Vec<u8> {
    json!({ "data": urdf }).to_string().into_bytes()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hand_written_messages_are_json_of_the_schema() {
        let q = [0.1, -0.2, 0.3, -1.5, 0.0, 1.6, 0.7];
        let v: Value = serde_json::from_slice(&joint_states(1_500_000_123, &q, Some(&q), None)).expect("json");
        assert_eq!(v["timestamp"]["sec"], 1);
        assert_eq!(v["timestamp"]["nsec"], 500_000_123);
        assert_eq!(v["joints"][3]["name"], "panda_joint4");
        assert_eq!(v["joints"][3]["position"], -1.5);
        assert!(v["joints"][3].get("effort").is_none());
        let t: Value = serde_json::from_slice(&frame_transforms(7, &q, "twin/")).expect("json");
        let tr = t["transforms"].as_array().expect("array");
        assert_eq!(tr.len(), tf::links(&q).len());
        assert_eq!(tr[0]["parent_frame_id"], "world");
        assert_eq!(tr[0]["child_frame_id"], "twin/panda_link0");
        assert_eq!(tr[1]["parent_frame_id"], "twin/panda_link0");
        let w = &tr[3]["rotation"];
        let norm: f64 = ["x", "y", "z", "w"].iter().map(|k| w[k].as_f64().unwrap_or(0.0).powi(2)).sum();
        assert!((norm - 1.0).abs() < 1e-9, "unit quaternion: {norm}");
    }

    #[test]
    fn a_non_finite_value_never_makes_invalid_json() {
        let q = [f64::NAN, f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert!(serde_json::from_slice::<Value>(&joint_states(0, &q, None, None)).is_ok());
    }

    #[test]
    fn log_levels_follow_the_line() {
        assert_eq!(Level::of("rt-core: error: no backend"), Level::Error);
        assert_eq!(Level::of("no plan from the agent: sending on the default plan"), Level::Warning);
        assert_eq!(Level::of("listening on 127.0.0.1:1"), Level::Info);
    }
}
