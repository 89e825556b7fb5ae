//! The recorder as a process beside rt-core: a SIGKILLed recording is recovered into a valid
//! indexed MCAP file that lost at most the last second, and holds every frame up to there in
//! order. Read back with the `mcap` crate (the CI also reads the demo's recording with the
//! Python `mcap` package and Foxglove's own schemas).

use std::path::Path;
use std::time::Duration;
use system_tests::live::{bin, read_json, root, scratch};
use system_tests::ChildLines;

/// (seq, stamp_ns) of every `/arm/frame_timing` message, in file order.
fn frame_timing(mcap_bytes: &[u8]) -> Vec<(u64, u64)> {
    mcap::MessageStream::new(mcap_bytes)
        .expect("a readable MCAP file")
        .map(|m| m.expect("every message of the recovered file reads"))
        .filter(|m| m.channel.topic == "/arm/frame_timing")
        .map(|m| {
            let v: serde_json::Value = serde_json::from_slice(&m.data).expect("json");
            (v["seq"].as_u64().expect("seq"), v["stamp_ns"].as_u64().expect("stamp"))
        })
        .collect()
}

/// The session: the star at SCHED_FIFO 80. A stall of this VM's host of 20 ms or more mid-motion
/// stops the simulated arm with the reflex a real Panda raises for 20 lost commands in a row
/// (the likeliest cause of the exit 1 a CI run of 2026-12-20 saw here; the failure now says how
/// the session ended). It is recovered from, as on the bench and in the live tests, so the
/// session runs its length and the recording is what is judged.
fn session(dir: &Path, test: &str, duration: &str) -> std::path::PathBuf {
    let p = dir.join("session.toml");
    let text = format!(
        "[session]\nduration = \"{duration}\"\nsource = \"star\"\n[rt]\npriority = 80\nlock-memory = false\n\
         [control]\nauto-recover = 5\n[ipc]\nservice-prefix = \"{}\"\n",
        system_tests::prefix(test)
    );
    std::fs::write(&p, text).expect("session file");
    p
}

#[test]
fn a_killed_recording_is_recovered_losing_at_most_the_last_second() {
    let dir = scratch("recording-kill");
    let file = session(&dir, "recording-kill", "8s");
    let cut = dir.join("cut.mcap");
    let twinsync = bin("twinsync");
    let recorder = ChildLines::spawn(
        twinsync.to_str().unwrap_or_default(),
        &["record", "--config", &file.display().to_string(), "--out", &cut.display().to_string()],
    );
    recorder.wait_for("recording", |l| l.contains("recording to"));
    let mut rt = std::process::Command::new(bin("rt-core"))
        .args(["--config", &file.display().to_string(), "-q", "--json", &dir.join("rt.json").display().to_string()])
        .current_dir(root())
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("rt-core starts");
    // mid-session: several chunks are closed, one is open
    std::thread::sleep(Duration::from_millis(4300));
    let killed_at = franka_facts::clock::monotonic_ns();
    recorder.kill();
    let status = rt.wait().expect("rt-core ends");
    let rt_json = read_json(&dir.join("rt.json"));
    assert!(
        status.success(),
        "rt-core failed ({status}): ended {}, error {}, reflexes recovered {}, late wake-ups {} ({} behind its own work)",
        rt_json["end"],
        rt_json["error"],
        rt_json["reflexes_recovered"],
        rt_json["late_wakeups"],
        rt_json["late_wakeups_overdue"]
    );
    let published = rt_json["frames_published"].as_u64().expect("frames_published");

    let cut_bytes = std::fs::read(&cut).expect("the cut recording");
    assert!(!cut_bytes.ends_with(mcap::MAGIC), "the killed recorder cannot have finished its file");
    assert!(mcap::Summary::read(&cut_bytes).is_err() || mcap::Summary::read(&cut_bytes).ok().flatten().is_none());

    let fixed = dir.join("recovered.mcap");
    let out = std::process::Command::new(&twinsync)
        .args(["recover", &cut.display().to_string(), "--out", &fixed.display().to_string()])
        .args(["--json", &dir.join("recover.json").display().to_string()])
        .output()
        .expect("recover runs");
    assert!(out.status.success(), "recover failed: {}", String::from_utf8_lossy(&out.stderr));
    let report = read_json(&dir.join("recover.json"));

    let bytes = std::fs::read(&fixed).expect("the recovered file");
    let summary = mcap::Summary::read(&bytes).expect("a summary section").expect("a summary");
    let stats = summary.stats.as_ref().expect("statistics");
    assert_eq!(stats.message_count, report["total_messages"].as_u64().unwrap_or(0));
    assert!(!summary.chunk_indexes.is_empty(), "the recovered file is indexed");
    let frames = frame_timing(&bytes);
    assert!(!frames.is_empty(), "no frame recovered");
    // every frame from the first, in order, none missing
    for (i, (seq, _)) in frames.iter().enumerate() {
        assert_eq!(*seq, i as u64, "frame {i} of the recovered file has seq {seq}");
    }
    let last_stamp = frames.last().map_or(0, |f| f.1);
    let lost_ns = killed_at.saturating_sub(last_stamp);
    eprintln!(
        "kept {} of {published} frames; the recovered file ends {:.3} s before the kill",
        frames.len(),
        lost_ns as f64 / 1e9
    );
    assert!(
        lost_ns <= 1_000_000_000,
        "the recovered recording ends {:.3} s before the kill (at most 1 s may be lost); {} of {published} frames kept",
        lost_ns as f64 / 1e9,
        frames.len()
    );
    assert!(frames.len() as u64 <= published);
    assert_eq!(
        report["messages"]["/arm/joint_states"].as_u64(),
        Some(frames.len() as u64),
        "as many joint states as frame timings"
    );
    assert_eq!(report["messages"]["/robot_description"].as_u64(), Some(1));
}

fn rt_core(args: &[&str]) -> serde_json::Value {
    let out = std::process::Command::new(bin("rt-core")).args(args).current_dir(root()).output().expect("rt-core runs");
    assert!(out.status.success(), "rt-core {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("rt-core -q prints its JSON summary")
}

#[test]
fn a_recording_drives_the_arm_again_as_its_csv_does() {
    let dir = scratch("recording-replay");
    let file = session(&dir, "recording-replay", "3s");
    let rec = dir.join("session.mcap");
    let mut recorder = ChildLines::spawn(
        bin("twinsync").to_str().unwrap_or_default(),
        &["record", "--config", &file.display().to_string(), "--out", &rec.display().to_string()],
    );
    recorder.wait_for("recording", |l| l.contains("recording to"));
    let csv = dir.join("frames.csv");
    let live = rt_core(&["--config", &file.display().to_string(), "-q", "--record", &csv.display().to_string()]);
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(recorder.child.id() as libc::pid_t, libc::SIGINT) };
    recorder.wait_for("the recorder's summary", |l| l.starts_with("recorded "));
    let _ = recorder.child.wait();

    let (r, c) = (rec.display().to_string(), csv.display().to_string());
    let from_mcap = rt_core(&["--source", "mcap", &r, "--clock", "virtual", "--duration", "3s", "-q"]);
    let from_csv = rt_core(&["--source", "replay", &c, "--clock", "virtual", "--duration", "3s", "-q"]);
    // on the real-time clock the CSV is written as the session runs: every frame, none dropped
    assert_eq!(live["recorded_frames"], live["frames_published"], "{live}");
    assert_eq!(live["recording_dropped"], 0, "{live}");
    let report = from_mcap["source_report"].as_str().unwrap_or_default().to_string();
    assert!(report.contains(&format!("{} joint states", live["frames_published"])), "{report}");
    assert!(from_mcap["source"].as_str().unwrap_or_default().contains("commanded"), "{}", from_mcap["source"]);
    assert_eq!(from_mcap["frames_published"], from_csv["frames_published"]);
    assert_eq!(
        from_mcap["frames_digest"], from_csv["frames_digest"],
        "the MCAP recording and rt-core's CSV of the same frames replay differently"
    );
}

/// A recording split into parts (`--split-every`): each part a whole indexed file that starts
/// with the robot description, the frames contiguous across the parts (none missing, none twice),
/// the summary's parts as the files say, and each close said in words. A second recorder of the
/// same name is refused: the parts are never overwritten.
#[test]
fn a_split_recording_keeps_every_frame_across_whole_parts() {
    let dir = scratch("recording-split");
    let file = session(&dir, "recording-split", "5s");
    let (f, out, json) = (file.display().to_string(), dir.join("long.mcap"), dir.join("record.json"));
    let (o, j) = (out.display().to_string(), json.display().to_string());
    let twinsync = bin("twinsync");
    let split = ["record", "--config", &f, "--out", &o, "--split-every", "1500ms", "--json", &j];
    let mut recorder = ChildLines::spawn(twinsync.to_str().unwrap_or_default(), &split);
    let store = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    recorder.keep_lines("recorder", store.clone());
    recorder.wait_for("recording", |l| l.contains("recording to") && l.contains("a new part every 1.5 s"));
    let live = rt_core(&["--config", &f, "-q"]);
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(recorder.child.id() as libc::pid_t, libc::SIGINT) };
    recorder.wait_for("the recorder's summary", |l| l.starts_with("recorded ") && l.contains("parts"));
    let _ = recorder.child.wait();

    let published = live["frames_published"].as_u64().expect("frames_published");
    let sum = read_json(&json);
    let parts = sum["parts"].as_array().expect("the summary lists the parts").clone();
    assert!(parts.len() >= 3, "a session of 5 s split every 1.5 s made {} parts", parts.len());
    let mut seqs = Vec::new();
    let mut bytes_total = 0;
    for (i, p) in parts.iter().enumerate() {
        let path = dir.join(format!("long-{i:03}.mcap"));
        assert_eq!(p["path"].as_str(), Some(path.to_str().unwrap_or_default()), "part {i}");
        assert_eq!(p["finished"], true, "part {i} was not finished");
        let bytes = std::fs::read(&path).expect("the part's file");
        bytes_total += bytes.len() as u64;
        assert_eq!(p["bytes"].as_u64(), Some(bytes.len() as u64), "part {i}'s size");
        let summary = mcap::Summary::read(&bytes).expect("a summary section").expect("a summary");
        assert!(!summary.chunk_indexes.is_empty(), "part {i} is not indexed");
        let stats = summary.stats.as_ref().expect("statistics");
        assert_eq!(Some(stats.message_count), p["messages"].as_u64(), "part {i}'s message count");
        let descriptions = mcap::MessageStream::new(&bytes)
            .expect("a readable MCAP file")
            .filter(|m| m.as_ref().is_ok_and(|m| m.channel.topic == "/robot_description"))
            .count();
        assert_eq!(descriptions, 1, "part {i} holds {descriptions} robot descriptions");
        let frames: Vec<u64> = frame_timing(&bytes).into_iter().map(|(s, _)| s).collect();
        assert_eq!(p["first_frame_seq"].as_u64(), frames.first().copied(), "part {i}'s first frame");
        assert_eq!(p["last_frame_seq"].as_u64(), frames.last().copied(), "part {i}'s last frame");
        seqs.extend(frames);
    }
    assert_eq!(
        seqs,
        (0..published).collect::<Vec<_>>(),
        "the parts' frames, in order, are not every frame published once"
    );
    assert_eq!(sum["bytes"].as_u64(), Some(bytes_total));
    assert_eq!(sum["finished"], true);
    let said = store.lock().map(|l| l.iter().filter(|l| l.contains("closed after frame")).count()).unwrap_or(0);
    assert_eq!(said, parts.len() - 1, "each part's close is said");

    let again = std::process::Command::new(&twinsync).args(split).output().expect("record runs");
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(!again.status.success(), "a second recorder overwrote the parts");
    assert!(err.contains("long-000.mcap exists") && err.contains("never overwritten"), "{err}");
}
