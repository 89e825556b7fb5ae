//! The twin's viewers against a live session (rt-core on the simulated Panda, the bridge device,
//! the impairment proxy, the bridge twin): the C# receiver of the Unity package built with mono,
//! the twin's page in a real browser (Debian's chromium through playwright-core), and a Foxglove
//! live client of the recorder. Each is checked against the twin's own pose stream, received by
//! a reference viewer in the test.

use bridge::viewer::Pose;
use std::collections::{BTreeMap, HashMap};
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::process::Command;
use system_tests::live::{root, scratch, session_file, Addresses, Scratch, Session, Viewer, CALM_LINK};

const CHANNEL: &str = "forward = { delay-ms = 20, loss = 0.01 }\nbackward = { delay-ms = 20 }";

/// A session file whose twin streams to the reference viewer and to `more` viewers, with `twin`
/// lines added to its `[twin]` section.
fn viewers_session(test: &str, duration: &str, more: &[SocketAddr], twin: &str) -> (Scratch, PathBuf, Addresses) {
    let dir = scratch(test);
    let a = Addresses::new(test);
    let file = session_file(&dir, test, &a, duration, 3, CHANNEL, CALM_LINK, "");
    let text = std::fs::read_to_string(&file).expect("session file");
    let list: String = more.iter().map(|v| format!(", \"{v}\"")).collect();
    let text = text.replacen(
        &format!("viewers = [\"{}\"]", a.viewer),
        &format!("viewers = [\"{}\"{list}]\n{twin}", a.viewer),
        1,
    );
    std::fs::write(&file, text).expect("session file");
    (dir, file, a)
}

fn run(cmd: &mut Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("cannot run {what}: {e}"));
    assert!(
        out.status.success(),
        "{what} failed ({}): {}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn bits(q: &[f64; 7]) -> [u64; 7] {
    q.map(f64::to_bits)
}

// ---------------------------------------------------------------- C# (the Unity package)

/// Builds the Unity package's plain C# (protocol and receiver) and its console dump with mono.
fn build_csharp(dir: &Path) -> PathBuf {
    let unity = root().join("tools/unity");
    let exe = dir.join("PoseDump.exe");
    let mut cmd = Command::new("mcs");
    cmd.arg("-langversion:7").arg(format!("-out:{}", exe.display()));
    for f in ["Runtime/Protocol/Pose.cs", "Runtime/Protocol/PoseReceiver.cs", "Tests~/PoseDump.cs"] {
        cmd.arg(unity.join(f));
    }
    run(&mut cmd, "mcs (Debian's mono-mcs: apt-get install mono-mcs)");
    exe
}

/// One pose as PoseDump writes it: session, slot, twin time, shown bits, ghost (slot, bits), samples.
type DumpedPose = (u64, u64, u64, Option<[u64; 7]>, Option<(u64, [u64; 7])>, u64);

/// One line of PoseDump: the pose, every angle as its bits.
fn parse_dump_line(l: &str) -> Option<DumpedPose> {
    let f: Vec<&str> = l.split(' ').collect();
    if f.len() != 7 {
        return None;
    }
    let angles = |s: &str| -> Option<Option<[u64; 7]>> {
        if s == "-" {
            return Some(None);
        }
        let v: Vec<u64> = s.split(',').map(|h| u64::from_str_radix(h, 16)).collect::<Result<_, _>>().ok()?;
        Some(Some(v.try_into().ok()?))
    };
    let ghost = match (f[4], angles(f[5])?) {
        ("-", None) => None,
        (slot, Some(q)) => Some((slot.parse().ok()?, q)),
        _ => return None,
    };
    Some((
        u64::from_str_radix(f[0], 16).ok()?,
        f[1].parse().ok()?,
        f[2].parse().ok()?,
        angles(f[3])?,
        ghost,
        f[6].parse().ok()?,
    ))
}

#[test]
fn the_unity_packages_csharp_receiver_decodes_every_pose_the_twin_sent_bit_for_bit() {
    let test = "live_viewers_csharp";
    let ip = system_tests::live::loopback(test);
    let cs = SocketAddr::from((ip, 47103));
    let (dir, file, a) = viewers_session(test, "8s", &[cs], "");
    let exe = build_csharp(&dir);
    let self_test = run(Command::new("mono").arg(&exe).arg("--self-test"), "the C# receiver's self-test");
    assert!(self_test.contains("self-test: ok"), "{self_test}");

    let reference = Viewer::listen(a.viewer);
    let mut s = Session::start(&file, &dir);
    let dump = dir.join("csharp-poses.txt");
    let mut mono = system_tests::ChildLines::spawn(
        "mono",
        &[&exe.display().to_string(), &ip.to_string(), "47103", "10", &dump.display().to_string()],
    );
    mono.wait_for("the C# receiver listening", |l| l.contains("listening on"));
    s.run_rt_core();
    Session::wait_exit(&mut mono);
    s.stop();

    let text = std::fs::read_to_string(&dump).expect("the C# receiver's output");
    let summary = text.lines().last().unwrap_or_default().to_string();
    assert!(summary.starts_with("summary received="), "{summary}");
    assert!(summary.contains("malformed=0"), "{summary}");
    let got: Vec<_> = text.lines().filter(|l| !l.starts_with("summary")).map(|l| (l, parse_dump_line(l))).collect();
    for (l, p) in &got {
        assert!(p.is_some(), "the C# receiver wrote a line the test cannot read: {l}");
    }
    let got: Vec<_> = got.into_iter().filter_map(|(_, p)| p).collect();
    let sent = reference.poses();
    let by_key: HashMap<(u64, u64, u64), &Pose> =
        sent.iter().map(|p| ((p.session_id, p.slot, p.twin_time_ns), p)).collect();
    assert!(got.len() >= 500, "the C# receiver decoded only {} poses in 10 s", got.len());
    let (mut with_shown, mut with_ghost) = (0, 0);
    for (session, slot, twin_ns, shown, ghost, samples) in &got {
        let p = by_key
            .get(&(*session, *slot, *twin_ns))
            .unwrap_or_else(|| panic!("C# decoded a pose the twin never sent: session {session:016x} slot {slot}"));
        assert_eq!(*shown, p.shown.as_ref().map(bits), "shown angles of slot {slot}");
        assert_eq!(*ghost, p.ghost.map(|(s, q)| (s, bits(&q))), "ghost of slot {slot}");
        assert_eq!(*samples, p.samples_accepted, "samples of slot {slot}");
        with_shown += usize::from(shown.is_some());
        with_ghost += usize::from(ghost.is_some());
    }
    assert!(with_shown > got.len() / 2 && with_ghost > got.len() / 2, "{with_shown} shown, {with_ghost} ghosts");
    // and none of what the twin sent while it listened is missing
    let (t0, t1) = (got.iter().map(|g| g.2).min().unwrap_or(0), got.iter().map(|g| g.2).max().unwrap_or(0));
    let window = sent.iter().filter(|p| (t0..=t1).contains(&p.twin_time_ns)).count();
    assert_eq!(
        got.len(),
        window,
        "the twin sent {window} poses while the C# receiver listened, it decoded {}",
        got.len()
    );
    println!("C# receiver: {} poses decoded bit for bit, {summary}", got.len());
}

// ---------------------------------------------------------------- the browser page

fn web_dir() -> PathBuf {
    root().join("bridge/web")
}

#[test]
fn the_twins_page_follows_the_twins_stream_in_a_real_browser() {
    let test = "live_viewers_browser";
    let ip = system_tests::live::loopback(test);
    let http = SocketAddr::from((ip, 47110));
    let (dir, file, a) = viewers_session(test, "16s", &[], &format!("http = \"{http}\""));
    assert!(
        web_dir().join("node_modules/playwright-core").exists(),
        "the browser test drives chromium with playwright-core: run `npm ci` in bridge/web (and apt-get install chromium)"
    );
    let reference = Viewer::listen(a.viewer);
    let mut s = Session::start(&file, &dir);
    let rt = {
        let s2 =
            Session { twin: None, proxy: None, device: None, agent: None, file: s.file.clone(), dir: s.dir.clone() };
        std::thread::spawn(move || s2.run_rt_core())
    };
    // the page opens once the twin shows a pose (the arm's session is under way)
    let deadline = std::time::Instant::now() + system_tests::DEADLINE;
    while !reference.poses().iter().any(|p| p.shown.is_some()) {
        assert!(std::time::Instant::now() < deadline, "the twin showed no pose within {:?}", system_tests::DEADLINE);
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let (out, shot) = (dir.join("page.json"), dir.join("twin-page.png"));
    run(
        Command::new("node")
            .current_dir(web_dir())
            .arg("test/follow.mjs")
            .arg(format!("http://{http}/"))
            .arg("6")
            .arg(&out)
            .arg(&shot),
        "the browser (node test/follow.mjs)",
    );
    let _ = rt.join();
    s.stop();

    let page: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("page.json")).expect("json");
    assert_eq!(page["problems"], serde_json::json!([]), "the page reported errors");
    assert_eq!(page["webgl"], true, "the browser has no WebGL");
    let history = page["history"].as_array().expect("history");
    let sent = reference.poses();
    let by_slot: HashMap<(String, u64), &Pose> =
        sent.iter().map(|p| ((format!("{:016x}", p.session_id), p.slot), p)).collect();
    assert!(history.len() >= 300, "the page applied only {} poses in 6 s (100 Hz streamed)", history.len());
    let angles = |v: &serde_json::Value| -> Option<[u64; 7]> {
        let a = v.as_array()?;
        let q: Vec<u64> = a.iter().map(|x| x.as_f64().map(f64::to_bits)).collect::<Option<_>>()?;
        q.try_into().ok()
    };
    let session = history[0]["session"].as_str().unwrap_or_default().to_string();
    let mut slots = Vec::new();
    for h in history {
        let key = (h["session"].as_str().unwrap_or_default().to_string(), h["slot"].as_u64().unwrap_or(0));
        let p = by_slot.get(&key).unwrap_or_else(|| panic!("the page applied a pose the twin never streamed: {h}"));
        // tolerance: none. The page's model holds the very f64 the twin streamed
        assert_eq!(angles(&h["q"]), p.shown.as_ref().map(bits), "the page's joints at slot {}", key.1);
        assert_eq!(h["ghost_slot"].as_u64(), p.ghost.map(|g| g.0), "the ghost's slot at slot {}", key.1);
        assert_eq!(angles(&h["ghost"]), p.ghost.map(|g| bits(&g.1)), "the ghost's joints at slot {}", key.1);
        if key.0 == session {
            slots.push(key.1);
        }
    }
    // every pose of the session the twin streamed between the page's first and last is applied
    let (s0, s1) = (slots.iter().min().copied().unwrap_or(0), slots.iter().max().copied().unwrap_or(0));
    let streamed = sent
        .iter()
        .filter(|p| format!("{:016x}", p.session_id) == session && (s0..=s1).contains(&p.slot) && p.shown.is_some())
        .count();
    assert_eq!(slots.len(), streamed, "the twin streamed {streamed} poses, the page applied {}", slots.len());
    // staleness: how old the pose the page showed was when looked at (the page calls > 250 ms stale)
    let mut ages: Vec<f64> = page["samples"]
        .as_array()
        .expect("samples")
        .iter()
        .filter_map(|s| Some(s["at_unix_ms"].as_f64()? - s["applied"]["sent_unix_ms"].as_f64()?))
        .collect();
    ages.sort_by(f64::total_cmp);
    assert!(ages.len() >= 100, "only {} samples of the page", ages.len());
    let fresh = ages.iter().filter(|a| **a <= 250.0).count() as f64 / ages.len() as f64;
    let q = |f: f64| ages[((ages.len() - 1) as f64 * f) as usize];
    println!(
        "page: {} poses applied, bit for bit; age when looked at p50 {:.1} ms, p95 {:.1} ms, max {:.1} ms over {} looks; {} frames drawn",
        history.len(),
        q(0.5),
        q(0.95),
        ages[ages.len() - 1],
        ages.len(),
        page["frames"]
    );
    assert!(fresh >= 0.95, "the page was stale (> 250 ms) at {:.1} % of looks", 100.0 * (1.0 - fresh));
    assert!(page["errors"].as_u64().unwrap_or(0) > 0, "the page plotted no error point");
    assert!(page["loads"].as_u64().unwrap_or(0) > 0, "the page plotted no load point");
    let png = std::fs::read(&shot).expect("the screenshot");
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000, "the screenshot is not a picture");
    if let Ok(to) = std::env::var("TWINSYNC_PAGE_SCREENSHOT") {
        std::fs::copy(&shot, &to).expect("copy the screenshot");
    }
}

// ---------------------------------------------------------------- Foxglove live

/// Every topic a session without an agent or log lines puts in its recording.
const LIVE_TOPICS: [&str; 11] = [
    "/robot_description",
    "/arm/joint_states",
    "/arm/commanded_joints",
    "/arm/frame_timing",
    "/arm/tf",
    "/twin/joint_states",
    "/twin/tf",
    "/twin/pose",
    "/link/feedback",
    "/link/stats",
    "/rt/stats",
];

#[test]
fn a_foxglove_client_receives_every_channel_of_the_recording_live() {
    use tungstenite::client::IntoClientRequest;
    let test = "live_viewers_foxglove";
    let ip = system_tests::live::loopback(test);
    let rec_viewer = SocketAddr::from((ip, 47104));
    let fox = SocketAddr::from((ip, 47111));
    let (dir, file, _a) = viewers_session(test, "8s", &[rec_viewer], "");
    let mcap_path = dir.join("rec.mcap");
    let mut recorder = system_tests::ChildLines::spawn(
        system_tests::live::bin("twinsync").to_str().unwrap_or_default(),
        &[
            "record",
            "--config",
            &file.display().to_string(),
            "--viewer",
            &rec_viewer.to_string(),
            "--out",
            &mcap_path.display().to_string(),
            "--foxglove",
            &fox.to_string(),
        ],
    );
    recorder.wait_for("foxglove live", |l| l.contains("foxglove live: ws://"));
    recorder.wait_for("recording", |l| l.contains("recording to"));

    let mut req = format!("ws://{fox}/").into_client_request().expect("request");
    req.headers_mut().insert("Sec-WebSocket-Protocol", "foxglove.sdk.v1".parse().expect("header"));
    let (mut ws, resp) = tungstenite::connect(req).expect("connect to the recorder's Foxglove server");
    assert_eq!(resp.headers().get("sec-websocket-protocol").and_then(|v| v.to_str().ok()), Some("foxglove.sdk.v1"));
    if let tungstenite::stream::MaybeTlsStream::Plain(s) = ws.get_mut() {
        s.set_read_timeout(Some(std::time::Duration::from_millis(200))).expect("timeout");
    }
    // serverInfo, then the channels
    let mut channels: BTreeMap<u64, (String, String, String)> = BTreeMap::new();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(20);
    while channels.len() < LIVE_TOPICS.len() && std::time::Instant::now() < deadline {
        if let Ok(tungstenite::Message::Text(t)) = ws.read() {
            let m: serde_json::Value = serde_json::from_str(&t).expect("json from the server");
            if m["op"] == "advertise" {
                for c in m["channels"].as_array().into_iter().flatten() {
                    let id = c["id"].as_u64().expect("channel id");
                    let s = |k: &str| c[k].as_str().unwrap_or_default().to_string();
                    channels.insert(id, (s("topic"), s("encoding"), s("schemaName")));
                }
            }
        }
    }
    for t in LIVE_TOPICS {
        let c = channels.values().find(|c| c.0 == t).unwrap_or_else(|| panic!("{t} is not advertised: {channels:?}"));
        assert_eq!(c.1, "json", "{t}'s encoding");
    }
    let subs: Vec<serde_json::Value> =
        channels.keys().map(|id| serde_json::json!({"id": *id as u32 + 1, "channelId": id})).collect();
    ws.send(tungstenite::Message::text(serde_json::json!({"op": "subscribe", "subscriptions": subs}).to_string()))
        .expect("subscribe");

    let s = Session::start(&file, &dir);
    let rt = {
        let s2 =
            Session { twin: None, proxy: None, device: None, agent: None, file: s.file.clone(), dir: s.dir.clone() };
        std::thread::spawn(move || s2.run_rt_core())
    };
    let mut live: BTreeMap<String, Vec<Vec<u8>>> = BTreeMap::new();
    let end = std::time::Instant::now() + std::time::Duration::from_secs(6);
    while std::time::Instant::now() < end {
        if let Ok(tungstenite::Message::Binary(b)) = ws.read() {
            // messageData: opcode 1, subscription id (u32), log time (u64), payload
            if b.len() >= 13 && b[0] == 1 {
                let sub = u32::from_le_bytes(b[1..5].try_into().expect("4 bytes"));
                if let Some((topic, _, _)) = channels.get(&(u64::from(sub) - 1)) {
                    live.entry(topic.clone()).or_default().push(b[13..].to_vec());
                }
            }
        }
    }
    let _ = rt.join();
    let mut s = s;
    s.stop();
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(recorder.child.id() as libc::pid_t, libc::SIGINT) };
    Session::wait_exit(&mut recorder);

    for t in LIVE_TOPICS {
        assert!(live.get(t).is_some_and(|v| !v.is_empty()), "no {t} message live; got {:?}", live.keys());
    }
    let description = String::from_utf8_lossy(&live["/robot_description"][0]).into_owned();
    assert!(description.contains("panda_joint7"), "the robot description is not the Panda's URDF");
    let js: serde_json::Value = serde_json::from_slice(&live["/twin/joint_states"][0]).expect("JointStates json");
    assert_eq!(js["joints"].as_array().map(Vec::len), Some(7), "{js}");
    let tf: serde_json::Value = serde_json::from_slice(&live["/twin/tf"][0]).expect("FrameTransforms json");
    assert!(tf["transforms"][0]["child_frame_id"].as_str().is_some_and(|c| c.starts_with("twin/")), "{tf}");
    // the very bytes the recording holds
    let bytes = std::fs::read(&mcap_path).expect("the recording");
    let mut recorded: HashMap<String, std::collections::HashSet<Vec<u8>>> = HashMap::new();
    for m in mcap::MessageStream::new(&bytes).expect("a valid MCAP file") {
        let m = m.expect("a message");
        recorded.entry(m.channel.topic.clone()).or_default().insert(m.data.to_vec());
    }
    // the link's counters as recorded: what arrived was reported, what was reported was sent;
    // between the last two is what was in flight, which is not lost
    let stats: Vec<serde_json::Value> = mcap::MessageStream::new(&bytes)
        .expect("a valid MCAP file")
        .filter_map(|m| m.ok().filter(|m| m.channel.topic == "/link/stats"))
        .map(|m| serde_json::from_slice(&m.data).expect("link stats json"))
        .collect();
    let mut in_flight = 0;
    for st in &stats {
        let n = |k: &str| st[k].as_u64().unwrap_or_else(|| panic!("{k} in {st}"));
        let (sent, reported, arrived) = (n("samples_sent"), n("samples_reported"), n("samples_arrived"));
        assert!(arrived <= reported && reported <= sent, "arrived {arrived}, reported {reported}, sent {sent}");
        in_flight += usize::from(sent > reported);
    }
    assert!(in_flight > 0, "no /link/stats of {} had a sample in flight", stats.len());
    let mut counts = Vec::new();
    for (t, msgs) in &live {
        let rec = recorded.get(t).unwrap_or_else(|| panic!("{t} is live but not in the recording"));
        let missing = msgs.iter().filter(|m| !rec.contains(*m)).count();
        // the robot description is sent again on subscribing: the same bytes
        assert_eq!(missing, 0, "{missing} of {} live {t} messages are not in the recording", msgs.len());
        counts.push(format!("{t} {}", msgs.len()));
    }
    println!("foxglove live: {}", counts.join(", "));
}
