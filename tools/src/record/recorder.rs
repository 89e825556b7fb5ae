//! The recorder's logic without its ports and socket: each message in (a frame, a plan, feedback,
//! link and loop statistics, an accepted sample, the twin's pose, a log line) becomes its topics'
//! messages in the recording; the frames' gaps and silences, the chunk flushes, the part splits and
//! the live status are kept on each tick. [`super::run`] is the I/O loop around it.

use super::topics::{self, Topic};
use super::FRAMES_STOPPED_AFTER;
use super::{LiveStatus, RecordSettings, RecordSummary, Recording, WallClock, ARM_TF_EVERY_SLOTS, CHUNK_PERIOD};
use anyhow::Context;
use rt_core::frames::{JointFrame, RtStats};
use rt_core::link::{LinkFeedback, LinkStats, PlanKind, SampleArrival, SamplingPlan};

/// The recorder between polls; times are `CLOCK_MONOTONIC` ns.
pub(super) struct Recorder {
    rec: Recording,
    clock: WallClock,
    description: Vec<u8>,
    live: LiveStatus,
    load: (f64, u64),
    error: (f64, u64),
    /// readings an event-triggered sender asked for, and the frames since its first
    events: u64,
    frames_at_first_event: Option<u64>,
    last_seq: Option<u64>,
    last_frame_ns: u64,
    frames_stopped: bool,
    last_flush_ns: u64,
    last_status_ns: u64,
    lines: Vec<String>,
}

impl Recorder {
    /// A recorder writing `rec`, started at `now` (the robot description already in it).
    pub(super) fn new(rec: Recording, clock: WallClock, description: Vec<u8>, now: u64) -> Self {
        Self {
            rec,
            clock,
            description,
            live: LiveStatus::default(),
            load: (0.0, 0),
            error: (0.0, 0),
            events: 0,
            frames_at_first_event: None,
            last_seq: None,
            last_frame_ns: now,
            frames_stopped: false,
            last_flush_ns: now,
            last_status_ns: now,
            lines: Vec::new(),
        }
    }

    /// The lines for an operator since the last call (the I/O prints them).
    pub(super) fn take_lines(&mut self) -> Vec<String> {
        std::mem::take(&mut self.lines)
    }

    /// Counts a failed receive from one of the ports.
    pub(super) fn receive_failed(&mut self) {
        self.rec.sum.receive_errors += 1;
    }

    /// A frame from rt-core, received at `rx`.
    pub(super) fn on_frame(&mut self, f: JointFrame, rx: u64) {
        match self.last_seq {
            Some(l) if self.frames_stopped => {
                self.lines.push(format!(
                    "recorder: frames from rt-core again at frame {} after {:.1} s without ({} frames missed)",
                    f.seq,
                    rx.saturating_sub(self.last_frame_ns) as f64 / 1e9,
                    f.seq.saturating_sub(l + 1)
                ));
                self.frames_stopped = false;
            }
            None if f.seq > 0 => self.lines.push(format!(
                "recorder: joined the session at frame {} (robot time {:.3} s): the {} frames before it are not in \
                 this recording",
                f.seq,
                f.stamp_ns as f64 / 1e9,
                f.seq
            )),
            _ => {}
        }
        if let Some(l) = self.last_seq {
            self.rec.sum.frames_missed += f.seq.saturating_sub(l + 1);
        }
        self.last_seq = Some(f.seq);
        self.last_frame_ns = rx;
        if self.rec.sum.write_error.is_some() {
            self.rec.sum.frames_unrecorded += 1;
            self.rec.sum.messages_unrecorded += 1;
            return;
        }
        self.rec.took_frame(f.seq);
        if !(f.q_rad.iter().chain(&f.dq_rad_s).chain(&f.tau_measured_nm).all(|v| v.is_finite())) {
            self.rec.sum.frames_not_finite += 1;
        }
        let c = self.clock;
        let t = c.wall(f.stamp_ns);
        let js = topics::joint_states(t, &f.q_rad, Some(&f.dq_rad_s), Some(&f.tau_measured_nm));
        self.rec.put(Topic::ArmJoints, t, c.wall(f.sent_ns), &js);
        self.rec.put(Topic::ArmCommanded, t, c.wall(f.sent_ns), &topics::joint_states(t, &f.q_cmd_rad, None, None));
        self.rec.put(Topic::FrameTiming, t, c.wall(rx), &topics::frame_timing(&f, rx));
        if f.slot().is_multiple_of(ARM_TF_EVERY_SLOTS) && f.q_rad.iter().all(|v| v.is_finite()) {
            self.rec.put(Topic::ArmTf, t, t, &topics::frame_transforms(t, &f.q_rad, ""));
        }
        self.live.frames += 1;
    }

    /// A plan of the agent's, received at `rx`.
    pub(super) fn on_plan(&mut self, p: &SamplingPlan, rx: u64) {
        let rx = self.clock.wall(rx);
        if p.kind == PlanKind::Segment as u32 && p.segment_len_slots > 0 {
            self.load.0 += f64::from(p.samples_per_segment) / f64::from(p.segment_len_slots);
            self.load.1 += 1;
            if p.state_error_deg2.is_finite() {
                self.error.0 += p.state_error_deg2;
                self.error.1 += 1;
            }
        }
        if p.kind == PlanKind::Event as u32 {
            self.events += 1;
            self.frames_at_first_event.get_or_insert(self.live.frames);
        }
        self.rec.put(Topic::Plans, rx, rx, &topics::plan(p));
    }

    /// The device's feedback to the agent, received at `rx`.
    pub(super) fn on_feedback(&mut self, fb: &LinkFeedback, rx: u64) {
        let rx = self.clock.wall(rx);
        let sent = if fb.stamp_ns > 0 { self.clock.wall(fb.stamp_ns) } else { rx };
        self.rec.put(Topic::Feedback, rx, sent, &topics::feedback(fb));
    }

    /// The device's link statistics, received at `rx`.
    pub(super) fn on_link_stats(&mut self, st: &LinkStats, rx: u64) {
        let rx = self.clock.wall(rx);
        self.live.take_link_stats(st);
        let sent = if st.stamp_ns > 0 { self.clock.wall(st.stamp_ns) } else { rx };
        self.rec.put(Topic::LinkStats, rx, sent, &topics::link_stats(st));
    }

    /// rt-core's loop statistics, received at `rx`.
    pub(super) fn on_rt_stats(&mut self, st: &RtStats, rx: u64) {
        let rx = self.clock.wall(rx);
        if st.lateness_ns.count > 0 {
            self.live.lateness_p99_us = Some(st.lateness_ns.p99 as f64 / 1e3);
        }
        self.rec.put(Topic::RtStats, rx, rx, &topics::rt_stats(st));
    }

    /// A sample the twin accepted.
    pub(super) fn on_arrival(&mut self, a: &SampleArrival) {
        let t = self.clock.wall(a.stamp_ns);
        self.rec.put(Topic::Arrivals, self.clock.wall(a.accepted_ns), t, &topics::arrival(a));
    }

    /// A datagram of the twin's pose stream, received at `rx`; one that is not a pose is counted.
    pub(super) fn on_pose(&mut self, bytes: &[u8], rx: u64) {
        let Some(p) = bridge::viewer::Pose::decode(bytes) else {
            self.rec.sum.poses_malformed += 1;
            return;
        };
        let c = self.clock;
        self.rec.put(Topic::TwinPose, c.wall(rx), c.wall(rx), &topics::twin_pose(&p));
        // the shown pose is the twin's picture of the arm at that slot's robot time (a slot past
        // any clock, from a twin gone wrong, is malformed: never an overflow)
        let at = c.wall_of_slot(p.slot);
        if at.is_none() {
            self.rec.sum.poses_malformed += 1;
        }
        if let (Some(q), Some(t)) = (p.shown.filter(|q| q.iter().all(|v| v.is_finite())), at) {
            self.rec.put(Topic::TwinJoints, t, c.wall(rx), &topics::joint_states(t, &q, None, None));
            self.rec.put(Topic::TwinTf, t, c.wall(rx), &topics::frame_transforms(t, &q, "twin/"));
        }
    }

    /// A log line of the demo's (`name: message`), at `now`.
    pub(super) fn on_log(&mut self, line: &str, now: u64) {
        let t = self.clock.wall(now);
        let (name, msg) = line.split_once(": ").unwrap_or(("demo", line));
        self.rec.put(Topic::Log, t, t, &topics::log(t, name, msg));
    }

    /// The time-driven part, at `now`: a silence of the frames said, a chunk closed every
    /// [`CHUNK_PERIOD`] (and the part split when due), the status line every `status_every`.
    pub(super) fn on_tick(&mut self, s: &RecordSettings, now: u64) {
        let since_frame = now.saturating_sub(self.last_frame_ns);
        if let Some(l) =
            self.last_seq.filter(|_| !self.frames_stopped && since_frame >= FRAMES_STOPPED_AFTER.as_nanos() as u64)
        {
            self.lines.push(format!(
                "recorder: no frame from rt-core for {:.1} s after frame {l}: the arm's loop has stopped (ended or died)",
                FRAMES_STOPPED_AFTER.as_secs_f64()
            ));
            self.frames_stopped = true;
            self.rec.sum.frame_silences += 1;
        }
        if now.saturating_sub(self.last_flush_ns) >= CHUNK_PERIOD.as_nanos() as u64 {
            if self.rec.sum.write_error.is_none() {
                match self.rec.w.flush().context("cannot close a chunk of the recording") {
                    Ok(()) => self.rec.sum.chunks_flushed += 1,
                    Err(e) => self.rec.failed(&e),
                }
                if self.rec.sum.write_error.is_none() && s.split.due(self.rec.part_opened, &self.rec.part.path) {
                    let next = s.split.part_path(&s.out, self.rec.sum.parts.len() + 1);
                    let t = self.clock.wall(now);
                    self.rec.next_part(&next, s.zstd_level, &self.description, t);
                }
            }
            self.last_flush_ns = now;
        }
        if let Some(every) = s.status_every {
            if now.saturating_sub(self.last_status_ns) >= every.as_nanos() as u64 {
                let status = self.status();
                // LiveStatus is plain numbers and flags: serde_json cannot fail on it (it fails
                // only on a map with keys that are not strings, or a Serialize impl that errs)
                self.lines.push(format!("status {}", serde_json::to_string(&status).unwrap_or_default()));
                self.last_status_ns = now;
            }
        }
    }

    /// The live status now: segment plans give their mean n/W, an event-triggered sender its
    /// readings per frame.
    pub(super) fn status(&mut self) -> LiveStatus {
        self.live.load = match self.frames_at_first_event {
            _ if self.load.1 > 0 => Some(self.load.0 / self.load.1 as f64),
            Some(f0) if self.live.frames > f0 => Some(self.events as f64 / (self.live.frames - f0) as f64),
            _ => None,
        };
        self.live.error_deg2 = (self.error.1 > 0).then(|| self.error.0 / self.error.1 as f64);
        self.live.clone()
    }

    /// Ends the recording: the last part closed (unless the file failed) and the summary.
    pub(super) fn finish(mut self) -> RecordSummary {
        self.rec.close_part();
        let mut sum = std::mem::take(&mut self.rec.sum);
        sum.finished = sum.write_error.is_none();
        // a writer that failed is not finished (its index would point into a chunk cut short): the
        // file stays as the last write left it, for `twinsync recover`, and is closed at exit
        std::mem::forget(self.rec.w);
        if sum.write_error.is_some() {
            super::count_what_reached_the_disk(&mut sum);
        }
        sum.bytes = sum.parts.iter().map(|p| p.bytes).sum();
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::super::Split;
    use super::*;
    use std::path::{Path, PathBuf};
    use std::time::Duration;

    const MS: u64 = 1_000_000;

    fn settings(out: &Path) -> RecordSettings {
        RecordSettings {
            service_prefix: "unused".into(),
            out: out.to_path_buf(),
            viewer: None,
            log_stdin: false,
            status_every: Some(Duration::from_millis(100)),
            zstd_level: 1,
            foxglove: None,
            foxglove_remote: false,
            overwrite: true,
            split: Split::default(),
        }
    }

    fn recorder(out: &Path) -> Recorder {
        let rec = Recording::create(out, 1).expect("a file");
        Recorder::new(rec, WallClock { offset_ns: 0 }, b"{}".to_vec(), 0)
    }

    fn out(name: &str) -> PathBuf {
        std::env::temp_dir().join(format!("twinsync-recorder-{}-{name}.mcap", std::process::id()))
    }

    fn frame(seq: u64) -> JointFrame {
        JointFrame { seq, stamp_ns: seq * MS, sent_ns: seq * MS, q_rad: [0.1; 7], ..JointFrame::ZERO }
    }

    #[test]
    fn frames_go_in_with_their_gaps_counted_and_a_late_join_said() {
        let p = out("gaps");
        let mut r = recorder(&p);
        for seq in [5, 6, 7, 10, 11] {
            r.on_frame(frame(seq), seq * MS);
        }
        let lines = r.take_lines();
        assert!(lines.len() == 1 && lines[0].contains("joined the session at frame 5"), "{lines:?}");
        let s = r.finish();
        assert_eq!((s.frames_missed, s.first_frame_seq, s.last_frame_seq), (2, Some(5), Some(11)));
        assert_eq!(s.messages.get("/arm/joint_states").copied(), Some(5), "{:?}", s.messages);
        assert!(s.finished && s.bytes > 0);
        let _ = std::fs::remove_file(&p);
    }

    #[test]
    fn a_silence_of_the_frames_is_said_once_and_their_return_too() {
        let p = out("silence");
        let mut r = recorder(&p);
        let s = settings(&p);
        r.on_frame(frame(0), 0);
        r.on_tick(&s, 999 * MS);
        assert!(!r.take_lines().iter().any(|l| l.contains("no frame")), "not yet");
        r.on_tick(&s, 1_000 * MS);
        r.on_tick(&s, 1_500 * MS);
        let said: Vec<String> = r.take_lines().into_iter().filter(|l| l.contains("no frame")).collect();
        assert_eq!(said.len(), 1, "{said:?}");
        r.on_frame(frame(2_000), 2_000 * MS);
        assert!(r
            .take_lines()
            .iter()
            .any(|l| l.contains("again at frame 2000 after 2.0 s without (1999 frames missed)")));
        let sum = r.finish();
        assert_eq!(sum.frame_silences, 1);
        let _ = std::fs::remove_file(&p);
    }

    #[test]
    fn the_status_line_gives_the_plans_load_and_error() {
        let p = out("status");
        let mut r = recorder(&p);
        r.on_plan(&SamplingPlan::segment(1, 0, 50, 2, rt_core::link::PolicyId::KcTd3, 0.01), 0);
        r.on_plan(&SamplingPlan::segment(2, 50, 100, 2, rt_core::link::PolicyId::KcTd3, 0.03), MS);
        r.on_tick(&settings(&p), 100 * MS);
        let line = r.take_lines().into_iter().find(|l| l.starts_with("status ")).expect("a status line");
        let st: LiveStatus = serde_json::from_str(&line["status ".len()..]).expect("json");
        assert!((st.load.expect("a load") - 0.03).abs() < 1e-12, "{st:?}");
        assert!((st.error_deg2.expect("an error") - 0.02).abs() < 1e-12, "{st:?}");
        let _ = std::fs::remove_file(&p);
    }

    #[test]
    fn a_pose_that_is_not_one_and_a_slot_past_any_clock_are_counted_malformed() {
        let p = out("poses");
        let mut r = recorder(&p);
        r.on_pose(b"not a pose", MS);
        let pose = |slot| bridge::viewer::Pose {
            session_id: 1,
            slot,
            twin_time_ns: 0,
            shown: Some([0.0; 7]),
            ghost: None,
            samples_accepted: 0,
        };
        r.on_pose(&pose(10).encode(), MS);
        r.on_pose(&pose(u64::MAX).encode(), MS);
        let s = r.finish();
        assert_eq!(s.poses_malformed, 2);
        assert_eq!(s.messages.get("/twin/joint_states").copied(), Some(1), "{:?}", s.messages);
        let _ = std::fs::remove_file(&p);
    }
}
