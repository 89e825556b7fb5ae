//! `twinsync teleop` on the simulated Panda, driven over the operator pose stream by
//! `twinsync operator` (the star, 120 Hz, 3 s): every pose taken becomes rt-core's target, and
//! when the stream stops the arm holds (rt-core's watchdog) and the status line says so.

use system_tests::live::{bin, key, loopback, read_json, recorded_frames, scratch};
use system_tests::ChildLines;

#[test]
fn the_operator_stream_drives_the_arm_and_its_end_makes_the_arm_hold() {
    let dir = scratch("teleop");
    let key = key(&dir);
    let listen = format!("{}:47300", loopback("teleop"));
    let out = dir.join("session");
    let summary = dir.join("teleop.json");
    let twinsync = bin("twinsync");
    let mut teleop = ChildLines::spawn(
        twinsync.to_str().unwrap_or_default(),
        &[
            "teleop",
            "--listen",
            &listen,
            "--key",
            &key.display().to_string(),
            "--duration",
            "9s",
            "--out-dir",
            &out.display().to_string(),
            "--json",
            &summary.display().to_string(),
        ],
    );
    teleop.wait_for("the teleop input", |l| l.contains("listening for the operator stream"));
    let op = std::process::Command::new(&twinsync)
        .args(["operator", "--to", &listen, "--key", &key.display().to_string(), "--duration", "3s"])
        .args(["--json", &dir.join("operator.json").display().to_string()])
        .output()
        .expect("the operator runs");
    assert!(op.status.success(), "operator failed: {}", String::from_utf8_lossy(&op.stderr));
    teleop.wait_for("the arm holding", |l| l.contains("stopped: the arm holds"));
    teleop.wait_for("the summary", |l| l.contains("operator stream:"));
    let _ = teleop.child.wait();

    let sent = read_json(&dir.join("operator.json"))["sent"].as_u64().unwrap_or(0);
    let s = read_json(&summary);
    let rt = read_json(&out.join("rt.json"));
    assert!(sent >= 300, "{sent} poses sent in 3 s at 120 Hz");
    assert_eq!(s["operator"]["accepted"].as_u64(), Some(sent), "every pose over loopback is taken: {s}");
    assert_eq!(s["operator"]["publish_failures"], 0, "every pose was handed to rt-core");
    // the tick takes the newest target each cycle: two poses in one late cycle count once
    let taken = rt["targets_received"].as_u64().unwrap_or(0);
    assert!(taken <= sent && taken * 100 >= sent * 95, "rt-core took {taken} of {sent} poses");
    assert_eq!(rt["targets_rejected"], 0);
    assert!(rt["watchdog_trips"].as_u64().unwrap_or(0) >= 1, "the watchdog held the arm: {rt}");
    assert_eq!(s["operator"]["stops"], 1);

    // the arm moved while the stream ran, and stands still once it stopped
    let frames = recorded_frames(&out);
    let last = frames.last().map(|f| f.1).expect("frames");
    let moved = frames.iter().map(|f| (0..7).map(|j| (f.1[j] - last[j]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
    assert!(moved > 0.05, "the arm followed the star (moved {moved:.4} rad)");
    let tail = &frames[frames.len().saturating_sub(1500)..];
    let still = tail.iter().map(|f| (0..7).map(|j| (f.1[j] - last[j]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
    assert!(still < 1e-3, "the arm holds in the last 1.5 s (moved {still:.2e} rad)");
}
