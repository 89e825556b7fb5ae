//! `twinsync profile`: the latency of each stage of a session, from its recording (or, with
//! `--live`, from a running session's streams recorded for a while), as HDR
//! histograms; a report with CCDF and histogram plots (PNG and SVG), a Markdown summary and JSON.
//!
//! | stage | per | from |
//! |---|---|---|
//! | `rt.deadline_to_handoff` | frame | the cycle's deadline (the frame's robot time) to the frame handed to iceoryx2: wake-up lateness plus the tick |
//! | `ipc.handoff_to_recorder` | frame | handed to iceoryx2 to taken by the recorder (a subscriber polling every 250 µs) |
//! | `link.reading_to_twin` | sample | the reading's robot time to the sample accepted by the twin, the clock offset taken out: the device's hand-off, the network and the twin's receive |
//! | `link.feedback_return` | segment | the slot the twin showed a segment's close to its report at the device |
//! | `twin.display_lag` | pose | how old the newest reading behind the twin's shown pose is |
//!
//! rt-core's own wake-up lateness and tick duration histograms (over every tick) come as the
//! percentiles of its last RtStats in the recording.

pub mod plots;

use anyhow::Context;
use hdrhistogram::Histogram;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// One stage.
#[derive(Debug, Clone)]
pub struct Stage {
    /// Its name.
    pub name: &'static str,
    /// What it measures.
    pub what: &'static str,
    /// What one value is (frame, sample, segment, pose).
    pub per: &'static str,
    /// Values, ns.
    pub hist: Histogram<u64>,
    /// Values that were negative (an offset estimate off by more than the path): counted, not kept.
    pub negative: u64,
    /// Values from after the arm's last frame (the twin showing on once the session has ended, a
    /// reading ever older): counted, not kept.
    pub after_arm: u64,
}

impl Stage {
    fn new(name: &'static str, per: &'static str, what: &'static str) -> Self {
        let hist = Histogram::new_with_bounds(1, 600_000_000_000, 3)
            .unwrap_or_else(|_| Histogram::new(3).unwrap_or_else(|_| unreachable!("3 significant digits are valid")));
        Self { name, what, per, hist, negative: 0, after_arm: 0 }
    }

    fn record(&mut self, ns: i64) {
        if ns < 0 {
            self.negative += 1;
        } else {
            let _ = self.hist.record((ns as u64).max(1));
        }
    }

    /// Percentiles in µs.
    pub fn summary(&self) -> StageSummary {
        let h = &self.hist;
        let us = |q: f64| if h.is_empty() { 0.0 } else { h.value_at_quantile(q) as f64 / 1e3 };
        StageSummary {
            name: self.name.to_string(),
            per: self.per.to_string(),
            what: self.what.to_string(),
            count: h.len(),
            negative: self.negative,
            after_arm: self.after_arm,
            min_us: if h.is_empty() { 0.0 } else { h.min() as f64 / 1e3 },
            p50_us: us(0.5),
            p90_us: us(0.9),
            p99_us: us(0.99),
            p999_us: us(0.999),
            max_us: if h.is_empty() { 0.0 } else { h.max() as f64 / 1e3 },
        }
    }
}

/// A stage's figures (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct StageSummary {
    /// Name.
    pub name: String,
    /// What one value is.
    pub per: String,
    /// What it measures.
    pub what: String,
    /// Values.
    pub count: u64,
    /// Negative values, not counted.
    pub negative: u64,
    /// Values from after the arm's last frame, not counted.
    pub after_arm: u64,
    /// Smallest, µs.
    pub min_us: f64,
    /// Median, µs.
    pub p50_us: f64,
    /// 90th percentile, µs.
    pub p90_us: f64,
    /// 99th percentile, µs.
    pub p99_us: f64,
    /// 99.9th percentile, µs (with fewer than 1000 values: the maximum's neighbourhood).
    pub p999_us: f64,
    /// Largest, µs.
    pub max_us: f64,
}

/// The profile (`--json`).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Profile {
    /// The recording read.
    pub recording: PathBuf,
    /// Every stage.
    pub stages: Vec<StageSummary>,
    /// rt-core's own last RtStats (its lateness and tick percentiles over every tick), if any.
    pub rt_core: Option<Value>,
    /// Whether the recording ended in a cut chunk (read up to it).
    pub cut: bool,
    /// Files written.
    pub files: Vec<PathBuf>,
}

/// The stages of the recording at `path`.
pub fn stages(path: &Path) -> anyhow::Result<(Vec<Stage>, Option<Value>, bool)> {
    let data = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    anyhow::ensure!(data.starts_with(mcap::MAGIC), "{} is not an MCAP recording", path.display());
    rt_core::recording_source::check_chunk_sizes(&data, path)?;
    let mut rt = Stage::new("rt.deadline_to_handoff", "frame", "cycle deadline to frame handed to iceoryx2");
    let mut ipc = Stage::new("ipc.handoff_to_recorder", "frame", "handed to iceoryx2 to taken by the recorder");
    let mut link = Stage::new("link.reading_to_twin", "sample", "reading to accepted by the twin, offset taken out");
    let mut back = Stage::new("link.feedback_return", "segment", "close shown by the twin to its report at the device");
    let mut lag = Stage::new("twin.display_lag", "pose", "age of the newest reading behind the shown pose");
    let mut rt_core = None;
    let mut cut = false;
    let mut closed = std::collections::HashSet::new();
    // the twin's shown poses (slot, lag): judged against the arm's last frame once it is known
    let (mut poses, mut last_frame_slot) = (Vec::new(), i64::MIN);
    let stream = mcap::MessageStream::new_with_options(&data, mcap::read::Options::IgnoreEndMagic.into())?;
    for m in stream {
        let Ok(m) = m else {
            cut = true;
            break;
        };
        let topic = m.channel.topic.as_str();
        if !matches!(topic, "/arm/frame_timing" | "/twin/arrivals" | "/link/feedback" | "/twin/pose" | "/rt/stats") {
            continue;
        }
        let Ok(v) = serde_json::from_slice::<Value>(&m.data) else { continue };
        let i = |k: &str| v[k].as_i64();
        match topic {
            "/arm/frame_timing" => {
                if let (Some(stamp), Some(sent), Some(rx)) = (i("stamp_ns"), i("sent_ns"), i("received_ns")) {
                    rt.record(sent - stamp);
                    ipc.record(rx - sent);
                    last_frame_slot = last_frame_slot.max(stamp / 1_000_000);
                }
            }
            "/twin/arrivals" => {
                if let Some(age) = i("age_ns") {
                    link.record(age);
                }
            }
            "/link/feedback" => {
                // SegmentClosed, once per (epoch, segment)
                let key = (i("epoch"), i("segment_id"));
                if i("kind") == Some(rt_core::link::FeedbackKind::SegmentClosed as u32 as i64) && closed.insert(key) {
                    if let (Some(stamp), Some(eff)) = (i("stamp_ns"), i("effective_slot")) {
                        back.record(stamp - eff * 1_000_000);
                    }
                }
            }
            "/twin/pose" => {
                if let (Some(slot), Some(ghost)) = (i("slot"), i("ghost_slot")) {
                    if v["shown"].is_array() {
                        poses.push((slot, (slot - ghost) * 1_000_000));
                    }
                }
            }
            _ => rt_core = Some(v),
        }
    }
    for (slot, ns) in poses {
        if slot > last_frame_slot {
            lag.after_arm += 1;
        } else {
            lag.record(ns);
        }
    }
    Ok((vec![rt, ipc, link, back, lag], rt_core, cut))
}

/// Profiles the recording at `path`; the report goes to `out` (PNG, SVG, Markdown).
pub fn profile(path: &Path, out: &Path, font: &Path) -> anyhow::Result<Profile> {
    let (stages, rt_core, cut) = stages(path)?;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut files = plots::draw(&stages, out, font)?;
    let p = Profile {
        recording: path.to_path_buf(),
        stages: stages.iter().map(Stage::summary).collect(),
        rt_core,
        cut,
        files: Vec::new(),
    };
    let md = out.join("profile.md");
    std::fs::write(&md, markdown(&p)).with_context(|| format!("cannot write {}", md.display()))?;
    files.push(md);
    Ok(Profile { files, ..p })
}

/// The Markdown summary.
pub fn markdown(p: &Profile) -> String {
    let mut s = format!("# Latency profile of `{}`\n\n", p.recording.display());
    s.push_str("| stage | per | count | p50 µs | p90 µs | p99 µs | p99.9 µs | max µs |\n|---|---|---:|---:|---:|---:|---:|---:|\n");
    for st in &p.stages {
        // a p99.9 from under 1000 values is the maximum's neighbourhood: say so
        let p999 = if st.count >= 1000 { format!("{:.1}", st.p999_us) } else { "-".into() };
        s.push_str(&format!(
            "| `{}` ({}) | {} | {} | {:.1} | {:.1} | {:.1} | {p999} | {:.1} |\n",
            st.name, st.what, st.per, st.count, st.p50_us, st.p90_us, st.p99_us, st.max_us
        ));
    }
    for st in p.stages.iter().filter(|st| st.after_arm > 0) {
        s.push_str(&format!(
            "\n`{}`: {} values from after the arm's last frame (the twin showing on after the session's end) are not counted.\n",
            st.name, st.after_arm
        ));
    }
    if let Some(rt) = &p.rt_core {
        let pc = |k: &str| {
            let h = &rt[k];
            format!(
                "p50 {:.1}, p99 {:.1}, p99.9 {:.1}, max {:.1} µs over {} ticks",
                h["p50"].as_f64().unwrap_or(0.0) / 1e3,
                h["p99"].as_f64().unwrap_or(0.0) / 1e3,
                h["p999"].as_f64().unwrap_or(0.0) / 1e3,
                h["max"].as_f64().unwrap_or(0.0) / 1e3,
                h["count"]
            )
        };
        s.push_str(&format!(
            "\nrt-core's own histograms (its last RtStats): wake-up lateness {}; tick {}.\n",
            pc("lateness_ns"),
            pc("tick_ns")
        ));
    }
    if p.cut {
        s.push_str("\nThe recording ends in a cut chunk (a killed recorder): profiled up to it.\n");
    }
    s.push_str("\nPlots: `ccdf.svg`/`ccdf.png` (every stage, log-log), `histograms.svg`/`histograms.png`.\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A recording of frames at slots 1000..=1010 and twin poses at `pose_slots` (each showing a
    /// reading 50 slots old).
    fn recording(path: &Path, pose_slots: &[i64]) {
        let file = std::fs::File::create(path).expect("file");
        let mut w = mcap::WriteOptions::new().create(std::io::BufWriter::new(file)).expect("writer");
        let frames = w.add_channel(0, "/arm/frame_timing", "json", &std::collections::BTreeMap::new()).expect("ch");
        let poses = w.add_channel(0, "/twin/pose", "json", &std::collections::BTreeMap::new()).expect("ch");
        let mut put = |channel_id: u16, sequence: u32, t: u64, v: serde_json::Value| {
            let h = mcap::records::MessageHeader { channel_id, sequence, log_time: t, publish_time: t };
            w.write_to_known_channel(&h, v.to_string().as_bytes()).expect("message");
        };
        for (k, slot) in (1000u64..=1010).enumerate() {
            let ns = slot * 1_000_000;
            put(
                frames,
                k as u32,
                ns,
                serde_json::json!({"seq": k, "stamp_ns": ns, "sent_ns": ns + 20_000, "received_ns": ns + 90_000}),
            );
        }
        for (k, slot) in pose_slots.iter().enumerate() {
            let v = serde_json::json!({"slot": slot, "ghost_slot": slot - 50, "shown": vec![0.0; 7]});
            put(poses, k as u32, *slot as u64 * 1_000_000, v);
        }
        w.finish().expect("finish");
    }

    #[test]
    fn poses_the_twin_shows_after_the_arms_last_frame_are_counted_apart() {
        let dir = std::env::temp_dir().join(format!("twinsync-profile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let path = dir.join("r.mcap");
        recording(&path, &[1004, 1010, 1011, 1500]);
        let (stages, _, cut) = stages(&path).expect("profiled");
        assert!(!cut);
        let lag = stages.iter().find(|s| s.name == "twin.display_lag").expect("the stage").summary();
        assert_eq!((lag.count, lag.after_arm), (2, 2), "1004 and 1010 while the arm ran; 1011 and 1500 after");
        assert!((lag.max_us - 50_000.0).abs() < 100.0, "{lag:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
