//! Forged, replayed, truncated, oversized and random datagrams at both endpoints while a real
//! session runs: none is accepted, every one is counted by its reason, and the real session's
//! load and error are what the offline environment gives without them. The proxy also sends
//! 2 % of the real datagrams twice each way: the second copies are replays, and are counted so.

use agent::env::{CodesignEnv, EnvConfig};
use bridge::crypto::{Direction, Psk};
use bridge::wire::{Body, FeedbackMode, Header, Hello, MsgType, Probe, HEADER_LEN};
use codesign::channel::{ChannelConfig, DelayModel, LossModel};
use codesign::predict::KalmanCa;
use codesign::sampling::SegmentPlan;
use codesign::twin::TwinConfig;
use std::net::{SocketAddr, UdpSocket};
use std::time::Duration;
use system_tests::live::{
    disturbed_slots, live_segments, means, read_json, recorded_frames, scratch, session_file, Addresses, Session,
};

const SEED: u64 = 4;

fn datagram(kind: MsgType, session: u64, seq: u64, body_len: usize) -> Vec<u8> {
    let mut d = Header { kind, session_id: session, seq }.encode().to_vec();
    d.extend((0..body_len).map(|i| (i * 7 + 3) as u8));
    d
}

fn send_many(sock: &UdpSocket, to: SocketAddr, d: &[u8], n: usize) {
    for _ in 0..n {
        let _ = sock.send_to(d, to);
        std::thread::sleep(Duration::from_micros(300));
    }
}

#[test]
fn junk_forgeries_and_replays_at_both_endpoints_are_dropped_and_counted_and_change_nothing() {
    let test = "adversary";
    let dir = scratch(test);
    let a = Addresses::new(test);
    let channel = "forward = { delay-ms = 50, duplicate = 0.02 }\nbackward = { delay-ms = 50, duplicate = 0.02 }";
    let agent = "[agent]\npolicy = \"fixed\"\nw = 70\nn = 2\n";
    let file = session_file(&dir, test, &a, "12s", SEED, channel, "d-max-margin-ms = 10\ntwin-silence-ms = 300", agent);
    let mut s = Session::start(&file, &dir);
    let (device_addr, real_session) = s.device_identity();
    let mut agent = s.spawn_agent("agent.json");
    let (file2, dir2) = (s.file.clone(), s.dir.clone());
    let rt = std::thread::spawn(move || {
        Session { file: file2, dir: dir2, twin: None, proxy: None, device: None, agent: None }.run_rt_core()
    });
    std::thread::sleep(Duration::from_secs(2));

    let evil = UdpSocket::bind(SocketAddr::from((a.twin.ip(), 0))).expect("socket");
    // at the twin, unattributable: not ours, cut short, too long, another version, a forged
    // handshake, the real session's id from the wrong address, someone else's session
    let mut random = vec![0u8; 120];
    random.iter_mut().enumerate().for_each(|(i, b)| *b = (i as u8).wrapping_mul(151).wrapping_add(17));
    random[0] = 0;
    send_many(&evil, a.twin, &random, 50);
    send_many(&evil, a.twin, &[b'T', b'S', 1, 3, 0, 0, 0, 0, 0, 0], 50);
    send_many(&evil, a.twin, &datagram(MsgType::Sample, 1, 1, 1300 - HEADER_LEN), 50);
    let mut v1 = datagram(MsgType::Sample, 1, 1, 60);
    v1[2] = 1; // the protocol before the stateless challenge
    send_many(&evil, a.twin, &v1, 50);
    let wrong_key = Psk::from_bytes([0x42; 32]).handshake();
    let hello = Body::Hello(Hello {
        device_nonce: [9; 32],
        device_time_ns: 1,
        feedback: FeedbackMode::Report,
        redundancy: 4,
        cookie: [0; bridge::cookie::COOKIE_LEN],
        feedback_interval_ms: 0,
    });
    send_many(
        &evil,
        a.twin,
        &wrong_key.seal(&Header { kind: MsgType::Hello, session_id: 77, seq: 0 }, &hello.encode()).expect("seal"),
        50,
    );
    send_many(&evil, a.twin, &datagram(MsgType::Sample, real_session, 999_999, 74), 50);
    send_many(&evil, a.twin, &datagram(MsgType::Probe, 0xdead_beef, 1, 60), 20);

    // a session of our own with the right key: its replays and forgeries are its own drops
    let psk = bridge::keyfile::load(&dir.join("key")).expect("key");
    let hs = psk.handshake();
    let my_session = 0x5eed_0000_0000_0001u64;
    let my_nonce = [7u8; 32];
    let hello_with = |cookie| {
        hs.seal(
            &Header { kind: MsgType::Hello, session_id: my_session, seq: 0 },
            &Body::Hello(Hello {
                device_nonce: my_nonce,
                device_time_ns: 1,
                feedback: FeedbackMode::Report,
                redundancy: 4,
                cookie,
                feedback_interval_ms: 0,
            })
            .encode(),
        )
        .expect("seal")
    };
    evil.send_to(&hello_with([0; bridge::cookie::COOKIE_LEN]), a.twin).expect("send");
    evil.set_read_timeout(Some(Duration::from_secs(5))).expect("timeout");
    let mut buf = [0u8; 2048];
    let (n, _) = evil.recv_from(&mut buf).expect("a challenge");
    let Ok(Body::Challenge(c)) = Body::decode(MsgType::Challenge, &hs.open(&buf[..n]).expect("the challenge opens"))
    else {
        panic!("not a challenge")
    };
    let my_hello = hello_with(c.cookie);
    evil.send_to(&my_hello, a.twin).expect("send");
    let (n, _) = evil.recv_from(&mut buf).expect("a HelloAck");
    let ack = hs.open(&buf[..n]).expect("the ack opens");
    let Ok(Body::HelloAck(ack)) = Body::decode(MsgType::HelloAck, &ack) else { panic!("not an ack") };
    let keys = psk.session(my_session, &my_nonce, &ack.twin_nonce);
    let probe = Body::Probe(Probe { probe_id: 1, t1_ns: 1, offset_ns: 0, slot_ref: 0, stamp_ref_ns: 0, d_max_us: 0 });
    let h = Header { kind: MsgType::Probe, session_id: my_session, seq: 1 };
    let sealed = keys.seal(Direction::DeviceToTwin, &h, &probe.encode()).expect("seal");
    evil.send_to(&sealed, a.twin).expect("send");
    let _ = evil.recv_from(&mut buf); // its answer
    send_many(&evil, a.twin, &sealed, 10); // replayed
    evil.send_to(&my_hello, a.twin).expect("send"); // a handshake replayed once the session is in use
    let mut bad_tag = keys.seal(Direction::DeviceToTwin, &Header { seq: 2, ..h }, &probe.encode()).expect("seal");
    let last = bad_tag.len() - 1;
    bad_tag[last] ^= 1;
    send_many(&evil, a.twin, &bad_tag, 10);

    // at the device: not ours, cut short, too long, the real session's id from the wrong
    // address, and a device-to-twin type
    send_many(&evil, device_addr, &random, 50);
    send_many(&evil, device_addr, &[b'T', b'S', 1], 50);
    send_many(&evil, device_addr, &datagram(MsgType::Feedback, real_session, 5, 1300 - HEADER_LEN), 50);
    send_many(&evil, device_addr, &datagram(MsgType::Feedback, real_session, 5, 40), 50);
    send_many(&evil, device_addr, &datagram(MsgType::Sample, real_session, 5, 40), 20);

    let rt = rt.join().expect("rt-core");
    Session::wait_exit(&mut agent);
    if let Some(d) = s.device.as_mut() {
        Session::wait_exit(d);
    }
    s.stop();
    let (ag, dev, twin, proxy) = (
        read_json(&dir.join("agent.json")),
        read_json(&dir.join("device.json")),
        read_json(&dir.join("twin.json")),
        read_json(&dir.join("proxy.json")),
    );
    assert_eq!(rt["frames_published"], rt["ticks"]);
    let u = &twin["drops_unattributed"];
    eprintln!("twin, unattributed: {u}\ndevice: {}\nproxy: {} / {}", dev["drops"], proxy["forward"], proxy["backward"]);
    for (reason, n) in [
        ("wrong-version", 100),
        ("truncated", 50),
        ("oversized", 50),
        ("bad-tag", 50),
        ("unknown-session", 70),
        ("replayed", 1),
        ("stale", 0),
        ("malformed", 0),
    ] {
        assert_eq!(u[reason].as_u64(), Some(n), "twin {reason}: {u}");
    }
    let sessions = twin["sessions"].as_array().expect("sessions");
    let mine = sessions.iter().find(|x| x["session"] == format!("{my_session:016x}")).expect("our own session");
    assert_eq!(mine["drops"]["replayed"].as_u64(), Some(10), "{mine}");
    assert_eq!(mine["drops"]["bad-tag"].as_u64(), Some(10), "{mine}");
    assert_eq!(mine["counters"]["probes"].as_u64(), Some(1), "only the one real probe was taken: {mine}");
    let real = sessions.iter().find(|x| x["session"] == format!("{real_session:016x}")).expect("the real session");
    assert_eq!(
        real["drops"]["replayed"], proxy["forward"]["duplicated_session"],
        "the proxy's duplicates are replays: {real}"
    );
    for reason in ["bad-tag", "unknown-session", "malformed", "wrong-version"] {
        assert_eq!(real["drops"][reason].as_u64(), Some(0), "{real}");
    }
    let d = &dev["drops"];
    for (reason, n) in
        [("wrong-version", 50), ("truncated", 50), ("oversized", 50), ("unknown-session", 50), ("malformed", 20)]
    {
        assert_eq!(d[reason].as_u64(), Some(n), "device {reason}: {d}");
    }
    assert_eq!(d["replayed"], proxy["backward"]["duplicated"], "device: {d}");
    assert_eq!(d["bad-tag"].as_u64(), Some(0));

    // the real session ran as if none of it had happened: the offline environment on the same
    // frames, without loss (a duplicate changes nothing)
    let frames = recorded_frames(&dir);
    let segs = ag["segments"].as_array().expect("segments");
    let from = segs[0]["first_slot"].as_u64().expect("first");
    let to = segs.last().map(|x| x["first_slot"].as_u64().unwrap_or(0) + 70).expect("last");
    let span: Vec<_> = frames.iter().filter(|(sl, _, _)| (from..to).contains(sl)).collect();
    let traj: std::sync::Arc<[[f64; 7]]> = span.iter().map(|(_, q, _)| *q).collect::<Vec<_>>().into();
    let missing: Vec<bool> = span.iter().map(|(_, _, rec)| !rec).collect();
    let channel = ChannelConfig {
        forward: DelayModel::Constant { ms: 50.0 },
        feedback: DelayModel::Constant { ms: 50.0 },
        d_max_slots: (dev["d_max_us"].as_u64().expect("d_max") / 1000) as u32,
        loss: LossModel::None,
        feedback_loss: LossModel::None,
    };
    let cfg = EnvConfig { start_known: false, ..EnvConfig::new(channel, TwinConfig::default(), SEED) };
    let mut env = CodesignEnv::new(traj, cfg, KalmanCa::default()).with_missing(missing);
    let mut offline = Vec::new();
    while !env.done() {
        let st = env.step(SegmentPlan::new(70, 2).expect("plan"));
        offline.push((from + st.segment.start_slot, st.segment.plan.load(), st.cost));
    }
    let disturbed = disturbed_slots(&dir);
    let (_, live, _) = means(&disturbed, &live_segments(&ag), 100);
    let (_, offline, _) = means(&disturbed, &offline, 100);
    eprintln!("the real session: live error {live:.5e}, offline {offline:.5e}; load {}", ag["load"]);
    assert!((live - offline).abs() <= 0.1 * offline, "live {live} offline {offline}");
    // the plan held: every segment the agent planned is W = 70, n = 2. Those the bridge ran on its
    // default plan (n = W: the agent stalled past a plan's lead and the grace, as on a stalled
    // host) are not the plan's; they are said, and at most 1 % (as the live loop's tests hold)
    let (own, bridge): (Vec<_>, Vec<_>) = segs.iter().partition(|x| x["policy"].as_str() != Some("bridge-default"));
    eprintln!("{} segments planned, {} on the bridge's default plan; load {}", own.len(), bridge.len(), ag["load"]);
    assert!(own.iter().all(|x| x["w"].as_u64() == Some(70) && x["n"].as_u64() == Some(2)), "a plan other than 70/2");
    assert!(
        bridge.len() * 100 <= segs.len(),
        "{} of {} segments on the bridge's default plan",
        bridge.len(),
        segs.len()
    );
    if bridge.is_empty() {
        assert!((ag["load"].as_f64().unwrap_or(0.0) - 2.0 / 70.0).abs() < 1e-9);
    }
}
