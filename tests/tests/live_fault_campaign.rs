//! The fault campaign: each fault during a live session on the sim backend with the recorder
//! running (twin, impairment proxy, bridge device, agent, rt-core and `twinsync record` as their
//! own processes). For each: rt-core keeps its 1 kHz tick, every frame is in the recording (or the
//! recorder's own gap is counted and said), the session recovers on its own, and the parts say
//! what happened in words an operator understands. (A killed twin and a killed agent are in
//! `live_faults.rs`.)

use serde_json::json;
use std::time::Duration;
use system_tests::campaign::{
    assert_recording_complete, assert_tick_kept, recorded_frames, recorded_pose_slots, report, signal, slot_now,
    Campaign,
};
use system_tests::live::{read_json, unless_cut_by_the_host};

const CHANNEL: &str = "forward = { delay-ms = 20 }\nbackward = { delay-ms = 20 }";
const LINK: &str = "d-max-margin-ms = 10";
const SOON: Duration = Duration::from_secs(5);

fn sleep_ms(ms: u64) {
    std::thread::sleep(Duration::from_millis(ms));
}

/// The agent's fallbacks (slot, why).
fn fallbacks(agent: &serde_json::Value) -> Vec<(u64, String)> {
    agent["fallback_log"]
        .as_array()
        .map(|a| a.iter().map(|e| (e[0].as_u64().unwrap_or(0), e[1].as_str().unwrap_or("").to_string())).collect())
        .unwrap_or_default()
}

/// The twin showed the arm again after `from`: at least `min` poses of later slots.
fn twin_shows_the_arm_after(rec: &std::path::Path, from: u64, min: usize) {
    let poses = recorded_pose_slots(rec);
    let after = poses.iter().filter(|&&s| s > from).count();
    eprintln!("{after} poses of the twin after slot {from} ({} in all)", poses.len());
    assert!(after >= min, "{after} poses after slot {from}, expected {min} or more");
}

#[test]
fn a_five_second_partition_is_said_ridden_out_and_recovered_from() {
    let Some((mut c, rt, (cut_at, restored_at))) = unless_cut_by_the_host("partition", || {
        let mut c = Campaign::start("partition", "16s", CHANNEL, LINK, None);
        let proxy = c.s.proxy.as_ref().expect("proxy");
        sleep_ms(4000);
        let cut_at = slot_now();
        signal(proxy, libc::SIGUSR1);
        c.proxy_said.expect(&["partition:", "cut both ways"], SOON);
        c.device_said.expect(&["the twin has been silent"], SOON);
        sleep_ms(5000);
        let restored_at = slot_now();
        signal(proxy, libc::SIGUSR2);
        c.proxy_said.expect(&["partition over after 5."], SOON);
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (cut_at, restored_at)))
    }) else {
        return;
    };
    c.finish();
    let (ag, px) = (read_json(&c.dir.join("agent.json")), read_json(&c.dir.join("proxy.json")));

    assert_tick_kept(&rt, &c.dir, Some((cut_at, restored_at + 1000)));
    assert_recording_complete(&c.dir.join("recording.mcap"), rt["frames_published"].as_u64().unwrap_or(0));
    assert_eq!(px["partitions"], 1, "{px}");
    assert!(px["forward"]["data_partitioned"].as_u64() > Some(0), "{px}");
    // the agent fell back during the cut, saying why, and took the session back after it
    let log = fallbacks(&ag);
    eprintln!("the agent: {log:?}");
    let (fell, why) = log.iter().find(|(s, _)| (cut_at..restored_at).contains(s)).cloned().expect("a fallback");
    assert!(why.contains("silent") || why.contains("behind") || why.contains("session"), "{why}");
    assert!(fell - cut_at < 1000, "fell back {} ms after the cut", fell - cut_at);
    let back = log.iter().find(|(s, r)| *s > restored_at && r == "resumed").map(|(s, _)| *s).expect("resumed");
    eprintln!(
        "cut at {cut_at}, fell back {} ms later, restored at {restored_at}, resumed {} ms later",
        fell - cut_at,
        back - restored_at
    );
    twin_shows_the_arm_after(&c.dir.join("recording.mcap"), restored_at + 2000, 100);
    let w = Some((cut_at, restored_at + 1000));
    report(
        "partition 5 s",
        &rt,
        w,
        &c.dir,
        json!({
            "fell_back_after_ms": fell - cut_at, "why": why, "resumed_after_restore_ms": back - restored_at,
            "datagrams_partitioned": px["forward"]["partitioned"].as_u64().unwrap_or(0) + px["backward"]["partitioned"].as_u64().unwrap_or(0),
            "frames_recorded_of_published": "all",
        }),
    );
}

#[test]
fn thirty_percent_bursty_loss_is_ridden_out_and_every_sample_accounted_for() {
    let channel =
        "forward = { delay-ms = 20, loss = 0.3, burst = 4 }\nbackward = { delay-ms = 20, loss = 0.3, burst = 4 }";
    let Some((mut c, rt)) = unless_cut_by_the_host("bursty30", || {
        let mut c = Campaign::start("bursty30", "12s", channel, LINK, None);
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt))
    }) else {
        return;
    };
    c.finish();
    let (dev, px, twin) = (
        read_json(&c.dir.join("device.json")),
        read_json(&c.dir.join("proxy.json")),
        read_json(&c.dir.join("twin.json")),
    );
    // the loss is on for the whole session: the tick's late wake-ups are held to 1 % of ticks
    // (a tick that waited on the link would be late at every lost packet)
    assert_tick_kept(&rt, &c.dir, None);
    let published = rt["frames_published"].as_u64().unwrap_or(0);
    assert_recording_complete(&c.dir.join("recording.mcap"), published);
    // every sample sent is delivered or lost by the channel; every one delivered is accepted by
    // the twin or dropped by it for a reason
    let (fwd, sent) = (&px["forward"], dev["link"]["samples_sent"].as_u64().unwrap_or(0));
    let loss = fwd["data_lost"].as_f64().unwrap_or(0.0) / fwd["data"].as_f64().unwrap_or(1.0);
    eprintln!(
        "samples sent {sent}, lost by the channel {} ({loss:.3}), delivered {}",
        fwd["data_lost"], fwd["data_delivered"]
    );
    assert_eq!(fwd["data"].as_u64(), Some(sent), "the proxy saw every sample the device sent");
    assert_eq!(
        fwd["data"].as_u64(),
        Some(fwd["data_lost"].as_u64().unwrap_or(0) + fwd["data_delivered"].as_u64().unwrap_or(0))
    );
    assert!((0.2..0.4).contains(&loss), "the channel lost {loss} of the samples");
    let accepted: u64 = twin["sessions"]
        .as_array()
        .expect("sessions")
        .iter()
        .filter_map(|s| s["counters"]["samples_accepted"].as_u64())
        .sum();
    let dropped: u64 =
        twin["drops_total"].as_object().expect("drops").values().filter_map(serde_json::Value::as_u64).sum();
    let dup: u64 = twin["sessions"]
        .as_array()
        .expect("sessions")
        .iter()
        .filter_map(|s| s["counters"]["samples_duplicate"].as_u64())
        .sum();
    eprintln!("the twin accepted {accepted}, dropped {dropped} datagrams by reason, {dup} duplicates");
    assert!(accepted + dup <= fwd["data_delivered"].as_u64().unwrap_or(0));
    assert!(
        accepted + dup + dropped >= fwd["data_delivered"].as_u64().unwrap_or(0),
        "a delivered sample is unaccounted for"
    );
    // the device measured the loss and raised its samples per segment over it: on the samples
    // the twin reported (the probes of a session opened in a good spell of the bursts can see
    // almost nothing lost), so N_min is at least what a tenth of the 30 % needs
    let n_min = dev["n_min"].as_u64().unwrap_or(0);
    let lw = &dev["loss_watch"];
    eprintln!(
        "the device's N_min {n_min}, probed loss {}, {} of the last {} samples lost, N_min raised {} and lowered {} times on them",
        dev["path"]["loss"], lw["window_lost"], lw["window_reported"], lw["raised"], lw["lowered"]
    );
    report(
        "30 % bursty loss both ways (mean burst 4)",
        &rt,
        None,
        &c.dir,
        json!({
            "late_wakeups": rt["late_wakeups"], "samples_sent": sent, "samples_lost_by_channel": fwd["data_lost"],
            "samples_delivered": fwd["data_delivered"], "samples_accepted": accepted, "twin_drops": dropped,
            "n_min": n_min, "probed_loss": dev["path"]["loss"], "loss_watch": lw,
            "frames_recorded_of_published": "all",
        }),
    );
    let floor = codesign::outage::min_samples(0.1, 1e-5, 1024).expect("N_min at 10 %");
    assert!(n_min >= u64::from(floor), "N_min {n_min} at 30 % loss (10 % alone needs {floor})");
    // the twin went on showing the arm to the end
    let frames = recorded_frames(&c.dir.join("recording.mcap"));
    let end = frames.last().map_or(0, |f| f.1 / 1_000_000);
    twin_shows_the_arm_after(&c.dir.join("recording.mcap"), end.saturating_sub(3000), 100);
}

#[test]
fn a_twin_that_stops_answering_is_said_and_taken_back_when_it_answers_again() {
    let Some((mut c, rt, (stopped_at, resumed_at))) = unless_cut_by_the_host("silenttwin", || {
        let mut c = Campaign::start("silenttwin", "14s", CHANNEL, LINK, None);
        sleep_ms(4000);
        let stopped_at = slot_now();
        signal(c.s.twin.as_ref().expect("twin"), libc::SIGSTOP);
        c.device_said.expect(&["the twin has been silent"], SOON);
        sleep_ms(3000);
        let resumed_at = slot_now();
        signal(c.s.twin.as_ref().expect("twin"), libc::SIGCONT);
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (stopped_at, resumed_at)))
    }) else {
        return;
    };
    c.finish();
    let ag = read_json(&c.dir.join("agent.json"));
    assert_tick_kept(&rt, &c.dir, Some((stopped_at, resumed_at + 1000)));
    assert_recording_complete(&c.dir.join("recording.mcap"), rt["frames_published"].as_u64().unwrap_or(0));
    let log = fallbacks(&ag);
    eprintln!("the agent: {log:?}");
    assert!(log.iter().any(|(s, _)| (stopped_at..resumed_at).contains(s)), "no fallback while the twin was silent");
    let back = log.iter().find(|(s, r)| *s > resumed_at && r == "resumed").map(|(s, _)| *s).expect("resumed");
    eprintln!("stopped at {stopped_at}, continued at {resumed_at}, the agent resumed {} ms later", back - resumed_at);
    report(
        "twin stops answering 3 s (SIGSTOP)",
        &rt,
        Some((stopped_at, resumed_at + 1000)),
        &c.dir,
        json!({
            "fallbacks": log, "resumed_after_continue_ms": back - resumed_at, "frames_recorded_of_published": "all",
        }),
    );
    twin_shows_the_arm_after(&c.dir.join("recording.mcap"), resumed_at + 2000, 100);
}

#[test]
fn a_killed_device_is_said_by_the_twin_and_a_restarted_one_opens_a_new_session() {
    let Some((mut c, rt, (killed_at, restarted_at, ended, said))) = unless_cut_by_the_host("devicekill", || {
        let mut c = Campaign::start("devicekill", "16s", CHANNEL, LINK, None);
        sleep_ms(4000);
        let killed_at = slot_now();
        if let Some(d) = c.s.device.take() {
            d.kill();
        }
        // the twin ends the dead device's session after its time-out (5 s), in words
        let ended = c.twin_said.expect(&["ended: nothing from the device"], Duration::from_secs(10));
        eprintln!("the twin said: {ended}");
        let mut device = system_tests::live::Session::spawn_device(&c.file, &c.dir, "device2.json");
        device.wait_for("a new session", |l| l.contains("is up"));
        let restarted_at = slot_now();
        let said = system_tests::campaign::Said::keep(&mut device, "device2");
        c.s.device = Some(device);
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (killed_at, restarted_at, ended, said)))
    }) else {
        return;
    };
    c.finish();
    let (ag, twin) = (read_json(&c.dir.join("agent.json")), read_json(&c.dir.join("twin.json")));
    assert_tick_kept(&rt, &c.dir, Some((killed_at, restarted_at + 1000)));
    assert_recording_complete(&c.dir.join("recording.mcap"), rt["frames_published"].as_u64().unwrap_or(0));
    assert_eq!(twin["sessions_opened"], 2, "{}", twin["sessions_opened"]);
    let log = fallbacks(&ag);
    eprintln!("the agent: {log:?}; the device said {:?}", said.lines());
    assert!(log.iter().any(|(s, _)| (killed_at..restarted_at).contains(s)), "no fallback while the device was down");
    let back = log.iter().find(|(s, r)| *s > restarted_at && r == "resumed").map(|(s, _)| *s).expect("resumed");
    eprintln!(
        "killed at {killed_at}, the new session up at {restarted_at}, the agent resumed {} ms later",
        back - restarted_at
    );
    twin_shows_the_arm_after(&c.dir.join("recording.mcap"), restarted_at + 2000, 100);
    report(
        "bridge device SIGKILL, restarted after the twin timed it out",
        &rt,
        Some((killed_at, restarted_at + 1000)),
        &c.dir,
        json!({
            "twin_said": ended, "fallbacks": log, "resumed_after_new_session_ms": back - restarted_at,
            "sessions_opened": twin["sessions_opened"], "frames_recorded_of_published": "all",
        }),
    );
}

#[test]
fn a_killed_recorder_refuses_to_overwrite_and_its_restart_states_the_gap_it_left() {
    let Some((mut c, rt, (first, killed_at, second, joined))) = unless_cut_by_the_host("recorderkill", || {
        let mut c = Campaign::start("recorderkill", "12s", CHANNEL, LINK, None);
        let first = c.dir.join("recording.mcap");
        sleep_ms(4000);
        let killed_at = slot_now();
        if let Some(r) = c.recorder.take() {
            r.kill();
        }
        // restarted with the same file: refused, the cut recording kept
        let before = std::fs::metadata(&first).map(|m| m.len()).unwrap_or(0);
        let mut again = c.spawn_recorder(&first, "refused.json");
        let status = again.child.wait().expect("the recorder exits");
        assert!(!status.success(), "a recorder overwrote an earlier recording");
        assert_eq!(std::fs::metadata(&first).map(|m| m.len()).unwrap_or(0), before, "the cut recording was touched");
        sleep_ms(1500);
        let second = c.dir.join("recording-2.mcap");
        c.start_recorder(&second, "recording-2.json");
        let joined = c.recorder_said.expect(&["joined the session at frame"], SOON);
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (first, killed_at, second, joined)))
    }) else {
        return;
    };
    c.finish();
    let published = rt["frames_published"].as_u64().unwrap_or(0);
    assert_tick_kept(&rt, &c.dir, Some((killed_at, killed_at + 2000)));

    // the cut file recovers; with the second it holds every frame but the gap, which is stated
    let fixed = c.dir.join("recovered.mcap");
    let out = std::process::Command::new(system_tests::live::bin("twinsync"))
        .args(["recover", &first.display().to_string(), "--out", &fixed.display().to_string()])
        .output()
        .expect("recover runs");
    assert!(out.status.success(), "recover failed: {}", String::from_utf8_lossy(&out.stderr));
    let (a, b) = (recorded_frames(&fixed), recorded_frames(&second));
    let sum2 = read_json(&c.dir.join("recording-2.json"));
    let first_of_b = sum2["first_frame_seq"].as_u64().expect("first_frame_seq");
    assert_eq!(b.first().map(|f| f.0), Some(first_of_b));
    assert!(joined.contains(&format!("at frame {first_of_b} ")), "{joined}");
    assert!(a.iter().enumerate().all(|(i, f)| f.0 == i as u64), "the recovered file holds frames from 0 in order");
    assert!(b.iter().zip(first_of_b..).all(|(f, s)| f.0 == s), "the second file holds frames in order");
    assert_eq!(b.last().map(|f| f.0 + 1), Some(published), "the second file holds every frame to the end");
    let gap = first_of_b - a.len() as u64;
    eprintln!(
        "first file: frames 0..{} (recovered); gap {gap} frames; second file: {first_of_b}..{published}; said: {joined}",
        a.len()
    );
    // the gap is the recorder's down time (1.5 s and its start) plus at most the last second the
    // killed recorder had not yet written out
    assert!((1500..4500).contains(&gap), "a gap of {gap} frames for a recorder down 1.5 s");
    assert_eq!(sum2["frames_missed"], 0, "{sum2}");
    report(
        "recorder SIGKILL, restarted 1.5 s later",
        &rt,
        Some((killed_at, killed_at + 2000)),
        &c.dir,
        json!({
            "first_file_frames_recovered": a.len(), "gap_frames": gap, "second_file_from": first_of_b,
            "published": published, "recorder_said": joined, "restart_with_same_file": "refused, file untouched",
        }),
    );
}

#[test]
fn a_killed_rt_core_is_said_by_the_recorder_the_device_and_the_twin() {
    let mut c = Campaign::start("rtkill", "30s", CHANNEL, LINK, None);
    sleep_ms(4000);
    let mut rt = c.rt.take().expect("rt-core");
    let _ = rt.kill();
    let _ = rt.wait();
    let said = c.recorder_said.expect(&["no frame from rt-core for", "the arm's loop has stopped"], SOON);
    c.device_said.expect(&["the arm's frames stopped"], SOON);
    c.twin_said.expect(&["ended: the arm's frames stopped at the device", "the arm is not moving"], SOON);
    c.finish();
    let sum = read_json(&c.dir.join("recording.json"));
    assert_eq!(sum["finished"], true, "{sum}");
    assert_eq!(sum["frame_silences"], 1, "{sum}");
    // every frame rt-core published before it died is in the recording
    let frames = recorded_frames(&c.dir.join("recording.mcap"));
    let last = sum["last_frame_seq"].as_u64().expect("last_frame_seq");
    assert!(said.contains(&format!("after frame {last}:")), "{said}");
    assert_eq!(frames.len() as u64, last + 1);
    assert!(frames.iter().enumerate().all(|(i, f)| f.0 == i as u64));
    assert!(last > 3000, "rt-core ran 4 s: {last} frames");
    // rt-core's own recording (`--record`, the demo's Baseline) is written as the session runs:
    // the killed process leaves its rows so far in frames.csv.partial, frames 0.. in order, the
    // last of them within half a second of the last frame published (its writer drains every 10 ms)
    let text = std::fs::read_to_string(c.dir.join("frames.csv.partial")).expect("rt-core's partial recording");
    let mut lines: Vec<&str> = text.split_inclusive('\n').filter(|l| l.ends_with('\n')).collect();
    let header: Vec<&str> = lines.remove(0).trim_end().split(',').collect();
    let seq_col = header.iter().position(|h| *h == "seq").expect("a seq column");
    let seqs: Vec<u64> =
        lines.iter().map(|l| l.split(',').nth(seq_col).and_then(|v| v.parse().ok()).expect("a seq")).collect();
    assert!(seqs.iter().enumerate().all(|(i, s)| *s == i as u64), "rows out of order");
    let kept = seqs.len() as u64;
    assert!(kept <= last + 1 && kept + 500 > last, "{kept} rows kept of {} frames published", last + 1);
    assert!(!c.dir.join("frames.csv").exists(), "a killed session's rows stay under .partial");
    eprintln!(
        "campaign {}",
        json!({
            "fault": "rt-core SIGKILL", "frames_published_before": last + 1, "frames_recorded": frames.len(),
            "rt_core_csv_rows_kept": kept, "recorder_said": said,
        })
    );
}

/// A tmpfs of `kib` KiB at `dir` (this test runs as root, as the CI does), unmounted on drop.
/// A tmpfs of a few KiB mounted in a scratch folder of its own, unmounted before the folder is
/// removed (a removal through the mount would take the recording the test still reads).
struct SmallDisk {
    at: std::path::PathBuf,
    _folder: system_tests::live::Scratch,
}

impl SmallDisk {
    fn mount(folder: system_tests::live::Scratch, kib: u64) -> Self {
        let dir = folder.join("disk");
        std::fs::create_dir_all(&dir).expect("mount point");
        let out = std::process::Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={kib}k"), "tmpfs", &dir.display().to_string()])
            .output()
            .expect("mount runs");
        assert!(
            out.status.success(),
            "cannot mount a small tmpfs (root is needed): {}",
            String::from_utf8_lossy(&out.stderr)
        );
        Self { at: dir, _folder: folder }
    }
}

impl Drop for SmallDisk {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount").arg("-l").arg(&self.at).status();
    }
}

#[test]
fn a_full_disk_stops_the_recording_keeps_what_it_had_and_counts_every_frame_it_lost() {
    let Some((mut c, rt, (disk, out, full, full_at))) = unless_cut_by_the_host("diskfull", || {
        let disk = SmallDisk::mount(system_tests::live::scratch("diskfull-disk"), 512);
        let out = disk.at.join("recording.mcap");
        let mut c = Campaign::start("diskfull", "12s", CHANNEL, LINK, Some(&out));
        let full = c
            .recorder_said
            .expect(&["cannot write", "No space left on device", "counted, not recorded"], Duration::from_secs(30));
        let full_at = slot_now();
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (disk, out, full, full_at)))
    }) else {
        return;
    };
    // stop the recorder: it says the recording is incomplete and exits with an error
    let mut r = c.recorder.take().expect("recorder");
    signal(&r, libc::SIGINT);
    let status = r.child.wait().expect("the recorder exits");
    c.finish();
    assert!(!status.success(), "an incomplete recording was reported as a success");
    let published = rt["frames_published"].as_u64().unwrap_or(0);
    assert_tick_kept(&rt, &c.dir, Some((full_at.saturating_sub(1000), full_at + 1000)));
    let sum = read_json(&c.dir.join("recording.json"));
    eprintln!("the recorder said: {full}\nits summary: {sum}");
    assert_eq!(sum["finished"], false);
    assert!(sum["write_error"].as_str().unwrap_or_default().contains("No space left"), "{sum}");
    let last = sum["last_frame_seq"].as_u64().expect("last_frame_seq");
    let unrecorded = sum["frames_unrecorded"].as_u64().unwrap_or(0);
    assert_eq!(sum["frames_missed"], 0, "{sum}");
    // every frame published is either recorded (up to `last`) or counted after it
    assert_eq!(last + 1 + unrecorded, published, "frames recorded and counted against published");
    // the failure is said with the frame the writer had taken last; the summary's last frame is
    // what reached the disk, read back, and the difference is counted, not lost silently
    let handed: u64 = full
        .split("after frame ")
        .nth(1)
        .and_then(|r| r.split(';').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no frame in {full}"));
    let lost_unwritten = sum["frames_lost_unwritten"].as_u64().expect("frames_lost_unwritten");
    assert_eq!(handed, last + lost_unwritten, "the frames the writer had taken: kept and lost ({sum})");
    // what the full disk holds recovers, from frame 0 in order: every frame reported written
    let fixed = c.dir.join("recovered.mcap");
    let rec = std::process::Command::new(system_tests::live::bin("twinsync"))
        .args(["recover", &out.display().to_string(), "--out", &fixed.display().to_string()])
        .output()
        .expect("recover runs");
    assert!(rec.status.success(), "recover failed: {}", String::from_utf8_lossy(&rec.stderr));
    let frames = recorded_frames(&fixed);
    assert!(frames.iter().enumerate().all(|(i, f)| f.0 == i as u64));
    let kept = frames.len() as u64;
    eprintln!(
        "{kept} frames recovered of {} reported written ({lost_unwritten} taken by the writer and lost with its last \
         chunk); {unrecorded} counted in all",
        last + 1
    );
    let written = last + 1;
    assert_eq!(kept, written, "every frame reported written is recovered, and no more");
    report(
        "recorder's disk full (512 KiB tmpfs)",
        &rt,
        Some((full_at.saturating_sub(1000), full_at + 1000)),
        &c.dir,
        json!({
            "frames_written": written, "frames_recovered": kept, "frames_counted_after": unrecorded,
            "frames_lost_unwritten": lost_unwritten,
            "published": published, "recorder_said": full,
        }),
    );
    drop(disk);
}

/// Steps this host's wall clock (`CLOCK_REALTIME`) by `s` seconds (root only, as the CI runs).
fn step_wall_clock(s: i64) {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime and clock_settime read and write the timespec we own.
    let rc = unsafe {
        libc::clock_gettime(libc::CLOCK_REALTIME, &mut ts);
        ts.tv_sec += s as libc::time_t;
        libc::clock_settime(libc::CLOCK_REALTIME, &ts)
    };
    assert_eq!(rc, 0, "cannot step the wall clock (root is needed): {}", std::io::Error::last_os_error());
}

/// Steps the wall clock back on drop, so a failing test leaves the host's clock as it found it.
struct Stepped(i64);

impl Drop for Stepped {
    fn drop(&mut self) {
        step_wall_clock(-self.0);
    }
}

/// NTP (or an operator) steps a host's wall clock: every part keeps time on `CLOCK_MONOTONIC`
/// (the robot's clock, which is never stepped), so the session goes on untouched, and the
/// recording's times, mapped to wall time once at its start, stay continuous.
#[test]
fn a_step_of_the_hosts_wall_clock_changes_nothing_in_the_session_or_its_recording() {
    // the twin counts as silent after 300 ms here (not 75): a stall of this VM is not what is tried
    let Some((mut c, rt, (stepped_at, back_at))) = unless_cut_by_the_host("clockstep", || {
        let mut c = Campaign::start("clockstep", "12s", CHANNEL, system_tests::live::CALM_LINK, None);
        sleep_ms(4000);
        let stepped_at = slot_now();
        // two minutes: far beyond any gap between frames, small enough not to trip the host's
        // own calendar timers
        let step = Stepped(120);
        step_wall_clock(step.0);
        sleep_ms(3000);
        drop(step);
        let back_at = slot_now();
        let rt = c.try_wait_rt_core()?;
        Ok((c, rt, (stepped_at, back_at)))
    }) else {
        return;
    };
    c.finish();
    let ag = read_json(&c.dir.join("agent.json"));
    assert_tick_kept(&rt, &c.dir, Some((stepped_at, back_at + 1000)));
    let rec = c.dir.join("recording.mcap");
    assert_recording_complete(&rec, rt["frames_published"].as_u64().unwrap_or(0));
    // no fallback, no new session: nothing noticed
    let during: Vec<_> = fallbacks(&ag).into_iter().filter(|(s, _)| (stepped_at..back_at + 1000).contains(s)).collect();
    assert!(during.is_empty(), "fallbacks while the clock was stepped: {during:?}");
    assert_eq!(read_json(&c.dir.join("twin.json"))["sessions_opened"], 1);
    // the frames' log times in the recording advance by 1 ms a frame through the steps
    let bytes = std::fs::read(&rec).expect("the recording");
    let times: Vec<u64> = mcap::MessageStream::new(&bytes)
        .expect("readable")
        .map_while(Result::ok)
        .filter(|m| m.channel.topic == "/arm/frame_timing")
        .map(|m| m.log_time)
        .collect();
    let worst = times.windows(2).map(|w| w[1].abs_diff(w[0])).max().unwrap_or(0);
    eprintln!("the wall clock stepped +2 min at slot {stepped_at} and back at {back_at}; largest step between frames' log times {} ms", worst as f64 / 1e6);
    assert!(worst < 1_000_000_000, "the recording's times jumped {} s", worst as f64 / 1e9);
    report(
        "wall clock stepped +2 min for 3 s",
        &rt,
        Some((stepped_at, back_at + 1000)),
        &c.dir,
        json!({
            "largest_log_time_step_ms": worst as f64 / 1e6, "fallbacks": fallbacks(&ag).len(), "sessions_opened": 1,
            "frames_recorded_of_published": "all",
        }),
    );
    twin_shows_the_arm_after(&rec, back_at + 1000, 100);
}
