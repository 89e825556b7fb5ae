//! `link-bench`: the bridge's costs on loopback, each beside a reference in the same run.
//!
//! 1. **Sample to twin**: a reading seen by the bridge device to the sample decrypted and accepted
//!    by the bridge twin (the real `DeviceLink` and `TwinEndpoint`, handshake and probe included),
//!    against a bare UDP datagram of the same size sent and received the same way; the two
//!    alternate in rounds so the VM's slow minutes hit both alike.
//! 2. **Sealing**: ChaCha20-Poly1305 seal and open of a sample's body, per datagram.
//! 3. **Capacity**: N sessions each sending every slot (1000 samples a second) to one twin
//!    endpoint; from the sample's sending to the feedback of the segment it completed, p50/p99,
//!    and whether every sample was taken in — for growing N, to see where it bends.
//! 4. **Viewers' cost**: 8 such sessions, the twin's read-to-feedback latency with three viewers
//!    attached (two pose-stream listeners, as Unity and the recorder, and the twin's page with a
//!    WebSocket client, as a browser) against none, alternated in rounds.
//! 5. **A flood**: the same 8 sessions while a sender without the key floods the twin with junk,
//!    well-formed but unauthenticated samples and forged handshakes (50,000 datagrams a second by
//!    default), against no flood, alternated; the sessions' p99 and the process's memory.

use bridge::crypto::{Direction, Psk};
use bridge::device::link::{now_ns, DMax, DeviceLink, LinkConfig, Phase};
use bridge::twin::{TwinEndpoint, TwinSettings};
use bridge::wire::{Body, FeedbackMode, Header, Hello, MsgType, Sample};
use clap::Parser;
use serde_json::json;
use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::Arc;
use std::time::Duration;
use tools::latency::{histogram, summarise_ns};

/// Benchmarks the bridge on loopback.
#[derive(Debug, Parser)]
struct Args {
    /// Seconds of each latency round.
    #[arg(long, default_value_t = 3)]
    round_seconds: u64,
    /// Rounds of each (bridge and bare UDP, alternated).
    #[arg(long, default_value_t = 4)]
    rounds: u32,
    /// Session counts of the capacity test.
    #[arg(long, value_delimiter = ',', default_value = "1,8,16,32,64,96,128")]
    sessions: Vec<usize>,
    /// Seconds of each capacity step.
    #[arg(long, default_value_t = 4)]
    capacity_seconds: u64,
    /// Rounds of the viewers' cost (none, then three viewers, alternated).
    #[arg(long, default_value_t = 4)]
    viewer_rounds: u32,
    /// Rounds of the flood (none, then the flood, alternated).
    #[arg(long, default_value_t = 4)]
    flood_rounds: u32,
    /// Datagrams a second of the flood.
    #[arg(long, default_value_t = 50_000)]
    flood_rate: u64,
    /// The flood's senders (calm and flooded rounds alike) under the normal scheduler, as before
    /// (default: SCHED_FIFO 50, so the flood on their CPU never holds a stamped sample).
    #[arg(long = "flood-senders-normal", action = clap::ArgAction::SetFalse)]
    fifo_senders: bool,
    /// Run only the flood (5.) and write only it to --json.
    #[arg(long)]
    flood_only: bool,
    /// Write the results here.
    #[arg(long)]
    json: Option<std::path::PathBuf>,
}

fn pin(cpu: usize) {
    // SAFETY: a cpu_set_t we own, for this thread; a failure leaves the thread unpinned.
    unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        libc::CPU_SET(cpu, &mut set);
        libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set);
    }
}

/// The calling thread's scheduler: SCHED_FIFO at `priority`, or the normal one (None).
fn sched(priority: Option<i32>) {
    let (policy, p) = priority.map_or((libc::SCHED_OTHER, 0), |p| (libc::SCHED_FIFO, p));
    let param = libc::sched_param { sched_priority: p };
    // SAFETY: this thread's own scheduling parameters; a failure (not root) leaves them as they were.
    unsafe { libc::pthread_setschedparam(libc::pthread_self(), policy, &param) };
}

fn key() -> Psk {
    Psk::from_bytes([0x5a; 32])
}

fn twin_settings(listen: SocketAddr) -> TwinSettings {
    TwinSettings {
        listen,
        twin: codesign::twin::TwinConfig::default(),
        viewers: Vec::new(),
        pose_period: Duration::from_millis(10),
        max_sessions: 1024,
        session_timeout: Duration::from_secs(30),
        duration: None,
        arrivals_prefix: None,
        http: None,
        http_origins: Vec::new(),
    }
}

type Hist = hdrhistogram::Histogram<u64>;
type TwinOutcome = (bridge::twin::TwinSummary, Vec<(Hist, Hist)>, Vec<i64>);

/// Runs a twin endpoint on `cpu` until `stop`; returns its summary and its sessions' sample ages.
fn spawn_twin(listen: SocketAddr, cpu: usize, stop: Arc<AtomicBool>) -> std::thread::JoinHandle<TwinOutcome> {
    spawn_twin_with(twin_settings(listen), None, cpu, stop)
}

/// The same with these settings, and the twin's page attached when given.
fn spawn_twin_with(
    settings: TwinSettings,
    page: Option<bridge::web::PoseTap>,
    cpu: usize,
    stop: Arc<AtomicBool>,
) -> std::thread::JoinHandle<TwinOutcome> {
    std::thread::spawn(move || {
        pin(cpu);
        let mut ep =
            TwinEndpoint::bind(settings, key(), codesign::predict::KalmanCa::default).unwrap_or_else(|e| panic!("{e}"));
        if let Some(tap) = page {
            ep.attach_web(tap);
        }
        let start = now_ns();
        while !stop.load(Relaxed) {
            ep.receive(4096);
            ep.tick(now_ns(), &mut |_| {});
            let into = now_ns() % 1_000_000;
            ep.wait(Duration::from_nanos(1_000_000 - into));
        }
        (ep.summary((now_ns() - start) as f64 / 1e9), ep.sample_age_histograms(), ep.offsets_ns())
    })
}

/// One round of the bridge: a device link to a fresh twin, a sample a millisecond, each stamped
/// with the moment it is handed to the link; the twin records its age on acceptance.
fn bridge_round(port: u16, seconds: u64) -> (Hist, Hist, u64, i64) {
    let listen: SocketAddr = ([127, 0, 0, 1], port).into();
    let stop = Arc::new(AtomicBool::new(false));
    let twin = spawn_twin(listen, 1, stop.clone());
    std::thread::sleep(Duration::from_millis(100));
    pin(0);
    let cfg = LinkConfig {
        twin: listen,
        bind: ([127, 0, 0, 1], 0).into(),
        d_max: DMax::Fixed(50_000),
        outage: 1e-5,
        n_min: Some(2),
        probes: 16,
        probe_interval: Duration::from_millis(2),
        heartbeat: Duration::from_millis(20),
        clock_refresh: Duration::from_secs(2),
        twin_silence: Duration::from_millis(500),
        feedback_interval: Duration::ZERO,
        feedback: FeedbackMode::Report,
        redundancy: 4,
    };
    let mut link = DeviceLink::new(cfg, key()).unwrap_or_else(|e| panic!("device socket: {e}"));
    let mut events = Vec::new();
    let deadline = now_ns() + 5_000_000_000;
    while link.phase() != Phase::Up && now_ns() < deadline {
        link.poll(now_ns(), &mut events);
        std::thread::sleep(Duration::from_micros(200));
    }
    assert_eq!(link.phase(), Phase::Up, "the bench's session never came up");
    let n = seconds * 1000;
    let t0 = now_ns();
    for i in 0..n {
        let due = t0 + i * 1_000_000;
        // the device's loop: poll the link while waiting (the real one sleeps 100 µs between
        // polls), so the probes' answers are timed as they would be
        while now_ns() < due {
            link.poll(now_ns(), &mut events);
            events.clear();
            std::thread::sleep(Duration::from_micros(50));
        }
        let seen = now_ns();
        let slot = t0 / 1_000_000 + i;
        link.set_slot_ref(slot, seen);
        link.send_sample(Sample {
            slot,
            stamp_ns: seen,
            segment_id: (i / 100) as u32,
            w: 100,
            n: 100,
            index: (i % 100) as u16,
            d_max_us: 0,
            q: [0.1 + i as f32 * 1e-4; 7],
        });
        link.poll(now_ns(), &mut events);
        events.clear();
    }
    std::thread::sleep(Duration::from_millis(100));
    stop.store(true, Relaxed);
    let (sum, ages, offsets) = twin.join().unwrap_or_else(|_| panic!("twin thread"));
    let (mut h, mut one) = (histogram(), histogram());
    for (a, b) in &ages {
        let _ = h.add(a);
        let _ = one.add(b);
    }
    (h, one, sum.sessions.iter().map(|s| s.counters.samples_accepted).sum(), offsets.first().copied().unwrap_or(0))
}

/// One round of bare UDP: the same size, the same sending, a receiver thread stamping arrival.
fn raw_round(port: u16, seconds: u64, size: usize) -> hdrhistogram::Histogram<u64> {
    let listen: SocketAddr = ([127, 0, 0, 1], port).into();
    let rx = UdpSocket::bind(listen).unwrap_or_else(|e| panic!("{e}"));
    let n = seconds * 1000;
    let receiver = std::thread::spawn(move || {
        pin(1);
        let mut h = histogram();
        let mut buf = [0u8; 2048];
        let _ = rx.set_read_timeout(Some(Duration::from_secs(2)));
        for _ in 0..n {
            let Ok(len) = rx.recv(&mut buf) else { break };
            let now = now_ns();
            if len >= 8 {
                let mut b = [0u8; 8];
                b.copy_from_slice(&buf[..8]);
                let _ = h.record(now.saturating_sub(u64::from_le_bytes(b)).max(1));
            }
        }
        h
    });
    pin(0);
    let tx = UdpSocket::bind("127.0.0.1:0").unwrap_or_else(|e| panic!("{e}"));
    let mut d = vec![0u8; size];
    let t0 = now_ns();
    for i in 0..n {
        let due = t0 + i * 1_000_000;
        while now_ns() < due {
            std::thread::sleep(Duration::from_micros(50));
        }
        d[..8].copy_from_slice(&now_ns().to_le_bytes());
        let _ = tx.send_to(&d, listen);
    }
    receiver.join().unwrap_or_else(|_| panic!("receiver"))
}

/// ns per seal and per open of a sample (median of 11 batches of 20,000).
fn sealing() -> (f64, f64) {
    let keys = key().session(1, &[1; 32], &[2; 32]);
    let body = Body::Sample(Sample {
        slot: 1,
        stamp_ns: 1,
        segment_id: 1,
        w: 70,
        n: 2,
        index: 0,
        d_max_us: 50_000,
        q: [0.5; 7],
    })
    .encode();
    let mut seal = Vec::new();
    let mut open = Vec::new();
    for b in 0..11u64 {
        let t = now_ns();
        let mut last = Vec::new();
        for i in 0..20_000u64 {
            let h = Header { kind: MsgType::Sample, session_id: 1, seq: b * 20_000 + i + 1 };
            last = keys.seal(Direction::DeviceToTwin, &h, &body).unwrap_or_else(|e| panic!("{e}"));
        }
        seal.push((now_ns() - t) as f64 / 20_000.0);
        let h = Header::parse(&last).unwrap_or_else(|r| panic!("{r:?}"));
        let t = now_ns();
        for _ in 0..20_000 {
            let _ = std::hint::black_box(keys.open(Direction::DeviceToTwin, &h, &last));
        }
        open.push((now_ns() - t) as f64 / 20_000.0);
    }
    seal.sort_by(f64::total_cmp);
    open.sort_by(f64::total_cmp);
    (seal[5], open[5])
}

/// A session of the capacity test's generator.
struct Gen {
    sock: UdpSocket,
    id: u64,
    keys: bridge::crypto::SessionKeys,
    seq: u64,
}

fn handshake(sock: &UdpSocket, twin: SocketAddr, id: u64) -> Option<bridge::crypto::SessionKeys> {
    let psk = key();
    let hs = psk.handshake();
    let nonce: [u8; 32] = bridge::crypto::random_bytes().ok()?;
    let mut cookie = [0u8; bridge::cookie::COOKIE_LEN];
    let _ = sock.set_read_timeout(Some(Duration::from_millis(500)));
    for _ in 0..10 {
        // the first Hello earns the twin's stateless challenge; the second carries its cookie back
        let hello = Body::Hello(Hello {
            device_nonce: nonce,
            device_time_ns: now_ns(),
            feedback: FeedbackMode::Report,
            redundancy: 4,
            cookie,
            feedback_interval_ms: 0,
        });
        let d = hs.seal(&Header { kind: MsgType::Hello, session_id: id, seq: 0 }, &hello.encode()).ok()?;
        let _ = sock.send_to(&d, twin);
        let mut buf = [0u8; 2048];
        if let Ok(n) = sock.recv(&mut buf) {
            let kind = Header::parse(&buf[..n]).ok()?.kind;
            let plain = hs.open(&buf[..n]).ok()?;
            match Body::decode(kind, &plain) {
                Ok(Body::Challenge(c)) => cookie = c.cookie,
                Ok(Body::HelloAck(a)) => return Some(psk.session(id, &nonce, &a.twin_nonce)),
                _ => {}
            }
        }
    }
    None
}

/// The viewers of the viewers' cost: two pose-stream listeners and a page client, each reading
/// until `stop`; returns their threads (poses or messages received).
fn attach_viewers(
    port: u16,
    stop: &Arc<AtomicBool>,
) -> (TwinSettings, bridge::web::PoseTap, Vec<std::thread::JoinHandle<u64>>) {
    let listen: SocketAddr = ([127, 0, 0, 1], port).into();
    let mut s = twin_settings(listen);
    let mut threads = Vec::new();
    for _ in 0..2 {
        let sock = UdpSocket::bind("127.0.0.1:0").unwrap_or_else(|e| panic!("viewer socket: {e}"));
        let _ = sock.set_read_timeout(Some(Duration::from_millis(100)));
        s.viewers.push(sock.local_addr().unwrap_or_else(|e| panic!("{e}")));
        let stop = stop.clone();
        threads.push(std::thread::spawn(move || {
            let (mut n, mut buf) = (0u64, [0u8; 256]);
            while !stop.load(Relaxed) {
                if sock.recv(&mut buf).is_ok() {
                    n += 1;
                }
            }
            n
        }));
    }
    let web = bridge::web::start(([127, 0, 0, 1], 0).into(), Vec::new(), Arc::new(|_: &str| {}))
        .unwrap_or_else(|e| panic!("the twin's page: {e}"));
    let url = format!("ws://{}/ws", web.addr);
    let stop2 = stop.clone();
    threads.push(std::thread::spawn(move || {
        let Ok((mut ws, _)) = tungstenite::connect(url.as_str()) else { return 0 };
        if let tungstenite::stream::MaybeTlsStream::Plain(t) = ws.get_mut() {
            let _ = t.set_read_timeout(Some(Duration::from_millis(100)));
        }
        let mut n = 0u64;
        while !stop2.load(Relaxed) {
            if let Ok(tungstenite::Message::Text(_)) = ws.read() {
                n += 1;
            }
        }
        n
    }));
    (s, web.tap, threads)
}

fn capacity(sessions: usize, seconds: u64, port: u16) -> serde_json::Value {
    capacity_with(sessions, seconds, port, Beside::Nothing, false)
}

/// What runs beside the sessions of a capacity round.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Beside {
    Nothing,
    /// Three viewers.
    Viewers,
    /// A flood of this many datagrams a second from a sender without the key.
    Flood(u64),
}

/// The process's resident memory, kB.
fn rss_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines().find(|l| l.starts_with("VmRSS:")).and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        })
        .unwrap_or(0)
}

/// Floods `twin` until `stop`, `rate` datagrams a second in 1 ms batches, cycling through junk
/// of any length, well-formed samples under no key (a session id of a real session among them)
/// and handshakes sealed under another key; returns how many it sent.
fn flood(twin: SocketAddr, rate: u64, real_ids: Vec<u64>, stop: Arc<AtomicBool>) -> std::thread::JoinHandle<u64> {
    std::thread::spawn(move || {
        // beside the sessions' sender, off the twin's CPU: an attacker elsewhere does not take
        // the twin's core (on this 2-core machine it has to take the senders'); under the normal
        // scheduler even when spawned from a SCHED_FIFO sender (threads inherit the policy)
        sched(None);
        pin(0);
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0xf100d);
        let socks: Vec<UdpSocket> = (0..16).filter_map(|_| UdpSocket::bind("127.0.0.1:0").ok()).collect();
        let wrong = Psk::from_bytes([0xa5; 32]).handshake();
        let per_ms = (rate / 1000).max(1);
        let (mut sent, mut k) = (0u64, 0u64);
        let t0 = now_ns();
        let mut buf = vec![0u8; 1200];
        while !stop.load(Relaxed) {
            for _ in 0..per_ms {
                let d: Vec<u8> = match k % 3 {
                    0 => {
                        let len = rng.gen_range(1..1200);
                        rng.fill(&mut buf[..len]);
                        buf[..len].to_vec()
                    }
                    1 => {
                        let id = if k % 2 == 0 {
                            real_ids.get(k as usize % real_ids.len().max(1)).copied().unwrap_or(1)
                        } else {
                            rng.gen()
                        };
                        let mut d = Header { kind: MsgType::Sample, session_id: id, seq: k }.encode().to_vec();
                        let mut body = [0u8; 74];
                        rng.fill(&mut body[..]);
                        d.extend_from_slice(&body);
                        d
                    }
                    _ => {
                        let hello = Body::Hello(Hello {
                            device_nonce: rng.gen(),
                            device_time_ns: now_ns(),
                            feedback: FeedbackMode::Report,
                            redundancy: 4,
                            cookie: [0; bridge::cookie::COOKIE_LEN],
                            feedback_interval_ms: 0,
                        });
                        wrong
                            .seal(&Header { kind: MsgType::Hello, session_id: rng.gen(), seq: 0 }, &hello.encode())
                            .unwrap_or_else(|e| panic!("{e}"))
                    }
                };
                if socks[(k % socks.len() as u64) as usize].send_to(&d, twin).is_ok() {
                    sent += 1;
                }
                k += 1;
            }
            let due = t0 + (sent / per_ms + 1) * 1_000_000;
            while now_ns() < due && !stop.load(Relaxed) {
                std::thread::sleep(Duration::from_micros(100));
            }
        }
        sent
    })
}

/// One capacity round: `sessions` senders at 1 kHz each on CPU 0 for `seconds`, the twin on its
/// own thread, `beside` them. With `fifo_senders` the senders run at SCHED_FIFO 50, so that what
/// else runs on their CPU (the flood) only gets it while they sleep — as an attacker on another
/// host would take none of the device's CPU — and a sample is not held between its stamp and its
/// `sendto` by a time slice of the flood's.
fn capacity_with(sessions: usize, seconds: u64, port: u16, beside: Beside, fifo_senders: bool) -> serde_json::Value {
    let listen: SocketAddr = ([127, 0, 0, 1], port).into();
    let stop = Arc::new(AtomicBool::new(false));
    let viewer_stop = Arc::new(AtomicBool::new(false));
    let rss_before = rss_kb();
    let (twin, viewer_threads) = if beside == Beside::Viewers {
        let (s, tap, threads) = attach_viewers(port, &viewer_stop);
        (spawn_twin_with(s, Some(tap), 1, stop.clone()), threads)
    } else {
        (spawn_twin(listen, 1, stop.clone()), Vec::new())
    };
    std::thread::sleep(Duration::from_millis(100));
    pin(0);
    if fifo_senders {
        sched(Some(50));
    }
    let mut gens: Vec<Gen> = (0..sessions)
        .filter_map(|i| {
            let sock = UdpSocket::bind("127.0.0.1:0").ok()?;
            let id = 0x0bad_0000 + i as u64;
            let keys = handshake(&sock, listen, id)?;
            let _ = sock.set_nonblocking(true);
            Some(Gen { sock, id, keys, seq: 0 })
        })
        .collect();
    let flood_stop = Arc::new(AtomicBool::new(false));
    let flooder = match beside {
        Beside::Flood(rate) => Some(flood(listen, rate, gens.iter().map(|g| g.id).collect(), flood_stop.clone())),
        _ => None,
    };
    let n = seconds * 1000;
    let t0 = now_ns();
    let (mut sent, mut behind) = (0u64, 0u64);
    let mut buf = [0u8; 2048];
    for i in 0..n {
        let due = t0 + i * 1_000_000;
        if now_ns() > due + 1_000_000 {
            behind += 1;
        }
        while now_ns() < due {
            std::thread::sleep(Duration::from_micros(50));
        }
        for g in gens.iter_mut() {
            let now = now_ns();
            g.seq += 1;
            let s = Body::Sample(Sample {
                slot: t0 / 1_000_000 + i,
                stamp_ns: now,
                segment_id: (i / 100) as u32,
                w: 100,
                n: 100,
                index: (i % 100) as u16,
                d_max_us: 50_000,
                q: [0.1 + i as f32 * 1e-4; 7],
            });
            let d = g
                .keys
                .seal(
                    Direction::DeviceToTwin,
                    &Header { kind: MsgType::Sample, session_id: g.id, seq: g.seq },
                    &s.encode(),
                )
                .unwrap_or_else(|e| panic!("{e}"));
            if g.sock.send_to(&d, listen).is_ok() {
                sent += 1;
            }
            while g.sock.recv(&mut buf).is_ok() {} // the twin's feedback
        }
    }
    flood_stop.store(true, Relaxed);
    sched(None);
    let flooded = flooder.map(|f| f.join().unwrap_or(0));
    std::thread::sleep(Duration::from_millis(200));
    let rss_during = rss_kb();
    stop.store(true, Relaxed);
    let (sum, _, _) = twin.join().unwrap_or_else(|_| panic!("twin thread"));
    std::thread::sleep(Duration::from_millis(200));
    viewer_stop.store(true, Relaxed);
    let viewer_counts: Vec<u64> = viewer_threads.into_iter().map(|t| t.join().unwrap_or(0)).collect();
    let accepted: u64 = sum.sessions.iter().map(|s| s.counters.samples_accepted).sum();
    let closed: u64 = sum.sessions.iter().map(|s| s.counters.segments_closed).sum();
    json!({
        "sessions": gens.len(),
        "samples_sent": sent,
        "samples_accepted": accepted,
        "segments_closed": closed,
        "generator_late_ms": behind,
        "sample_to_feedback_us": sum.sample_to_feedback_us,
        "read_to_feedback_us": sum.arrival_to_feedback_us,
        "drops": sum.drops_total,
        "viewers_received": viewer_counts,
        "flood_sent": flooded,
        "drops_unattributed": sum.drops_unattributed,
        "rss_kb": {"before": rss_before, "at_end": rss_during},
    })
}

/// One quantile of one latency of every round.
fn pooled(rounds: &[serde_json::Value], key: &str, q: &str) -> Vec<f64> {
    rounds.iter().filter_map(|c| c[key][q].as_f64()).collect()
}

/// The median (NaN of none).
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        f64::NAN
    } else {
        v[v.len() / 2]
    }
}

/// 5. the flood, alternated with calm rounds.
fn flood_section(a: &Args, base: u16) -> serde_json::Value {
    let viewer_sessions = 8;
    let (mut calm, mut flooded) = (Vec::new(), Vec::new());
    for r in 0..a.flood_rounds {
        eprintln!(
            "link-bench: flood round {}/{}: none, then {} datagrams a second",
            r + 1,
            a.flood_rounds,
            a.flood_rate
        );
        let port = base + 80 + 2 * r as u16;
        calm.push(capacity_with(viewer_sessions, a.capacity_seconds, port, Beside::Nothing, a.fifo_senders));
        flooded.push(capacity_with(
            viewer_sessions,
            a.capacity_seconds,
            port + 1,
            Beside::Flood(a.flood_rate),
            a.fifo_senders,
        ));
    }
    let (s99_calm, s99_flood) = (
        median(pooled(&calm, "sample_to_feedback_us", "p99")),
        median(pooled(&flooded, "sample_to_feedback_us", "p99")),
    );
    let taken_all = flooded.iter().all(|c| c["samples_accepted"] == c["samples_sent"]);
    let rss_growth_kb: Vec<i64> = flooded
        .iter()
        .map(|c| c["rss_kb"]["at_end"].as_i64().unwrap_or(0) - c["rss_kb"]["before"].as_i64().unwrap_or(0))
        .collect();
    println!(
        "flood of {} datagrams a second, {viewer_sessions} sessions: sample -> feedback p99 {s99_calm:.1} us calm vs {s99_flood:.1} us flooded (ratio {:.2}; median of {} rounds), every sample taken: {taken_all}, memory growth per flooded round {rss_growth_kb:?} kB",
        a.flood_rate,
        s99_flood / s99_calm,
        a.flood_rounds
    );
    json!({"sessions": viewer_sessions, "rate_per_s": a.flood_rate, "senders_fifo": a.fifo_senders, "rounds_calm": calm, "rounds_flooded": flooded,
        "sample_to_feedback_p99_us": {"calm": s99_calm, "flooded": s99_flood, "ratio": s99_flood / s99_calm},
        "every_sample_taken": taken_all, "rss_growth_kb": rss_growth_kb,
        "note": "real sessions' sample sending to its feedback (the socket's queue included) with and without a flood from 16 sockets without the key: a third random junk, a third well-formed samples under no key (real session ids among them), a third handshakes sealed under another key; medians over rounds; memory: the bench process's VmRSS before the round and at its end"})
}

fn main() -> anyhow::Result<()> {
    let a = Args::parse();
    let base = 47_800 + (std::process::id() % 100) as u16 * 10;
    if a.flood_only {
        let f = flood_section(&a, base);
        if let Some(p) = &a.json {
            std::fs::write(p, serde_json::to_string_pretty(&json!({"flood": f}))?)?;
        }
        return Ok(());
    }
    // 1. latency, alternated
    let (mut bridge_h, mut one_h, mut raw_h) = (histogram(), histogram(), histogram());
    let (mut accepted, mut offsets) = (0, Vec::new());
    for r in 0..a.rounds {
        eprintln!("link-bench: round {}/{}: bridge, then bare UDP", r + 1, a.rounds);
        let (h, one, n, off) = bridge_round(base + 2 * r as u16, a.round_seconds);
        accepted += n;
        offsets.push(off);
        bridge_h.add(&h).ok();
        one_h.add(&one).ok();
        raw_h.add(raw_round(base + 2 * r as u16 + 1, a.round_seconds, 94)).ok();
    }
    let (b, o, r) = (summarise_ns(&bridge_h), summarise_ns(&one_h), summarise_ns(&raw_h));
    println!("sample to twin (seen by the device -> accepted by the twin), {accepted} samples:");
    println!("  bridge    p50 {:8.1} us  p99 {:8.1} us  (one clock)", o.p50, o.p99);
    println!(
        "  bridge    p50 {:8.1} us  p99 {:8.1} us  (as the twin sees it: the probed offset {offsets:?} ns taken out)",
        b.p50, b.p99
    );
    println!("  bare UDP  p50 {:8.1} us  p99 {:8.1} us  (94-byte datagrams, the same sending)", r.p50, r.p99);
    println!("  difference p50 {:+.1} us, ratio {:.2}", o.p50 - r.p50, o.p50 / r.p50);
    // 2. sealing
    let (seal, open) = sealing();
    println!("ChaCha20-Poly1305 on a sample: seal {seal:.0} ns, open {open:.0} ns");
    // 3. capacity
    let mut cap = Vec::new();
    for (i, n) in a.sessions.iter().enumerate() {
        let c = capacity(*n, a.capacity_seconds, base + 50 + i as u16);
        println!(
            "capacity {:>4} sessions: {} of {} samples taken, sample -> feedback p50 {} us p99 {} us",
            n,
            c["samples_accepted"],
            c["samples_sent"],
            c["sample_to_feedback_us"]["p50"],
            c["sample_to_feedback_us"]["p99"]
        );
        cap.push(c);
    }
    // 4. the viewers' cost, alternated
    let viewer_sessions = 8;
    let (mut none_rounds, mut three_rounds) = (Vec::new(), Vec::new());
    for r in 0..a.viewer_rounds {
        eprintln!("link-bench: viewers round {}/{}: none, then three", r + 1, a.viewer_rounds);
        let port = base + 70 + 2 * r as u16;
        none_rounds.push(capacity_with(viewer_sessions, a.capacity_seconds, port, Beside::Nothing, false));
        three_rounds.push(capacity_with(viewer_sessions, a.capacity_seconds, port + 1, Beside::Viewers, false));
    }
    let (p99_none, p99_three) = (
        median(pooled(&none_rounds, "read_to_feedback_us", "p99")),
        median(pooled(&three_rounds, "read_to_feedback_us", "p99")),
    );
    let (p50_none, p50_three) = (
        median(pooled(&none_rounds, "read_to_feedback_us", "p50")),
        median(pooled(&three_rounds, "read_to_feedback_us", "p50")),
    );
    println!(
        "viewers' cost, {viewer_sessions} sessions: read -> feedback p50 {p50_none:.1} us vs {p50_three:.1} us, p99 {p99_none:.1} us vs {p99_three:.1} us (none vs three; median of {} rounds), p99 ratio {:.2}",
        a.viewer_rounds,
        p99_three / p99_none
    );
    let flood_json = flood_section(&a, base);
    if let Some(p) = a.json {
        let out = json!({
            "sample_to_twin": {"bridge_one_clock_us": o, "bridge_offset_taken_out_us": b, "probed_offsets_ns": offsets,
                "bare_udp_us": r, "samples": accepted, "rounds": a.rounds, "round_seconds": a.round_seconds,
                "note": "bridge: seen by the device (stamped) to accepted by the twin, on one clock and with the device's probed offset taken out; bare UDP: one-way of a 94-byte datagram, the same sending and receiving threads"},
            "sealing_ns": {"seal": seal, "open": open},
            "capacity": cap,
            "viewers_cost": {"sessions": viewer_sessions, "rounds_without": none_rounds, "rounds_with_three": three_rounds,
                "read_to_feedback_p50_us": {"none": p50_none, "three": p50_three},
                "read_to_feedback_p99_us": {"none": p99_none, "three": p99_three, "ratio": p99_three / p99_none},
                "note": "the twin's datagram read to the feedback it sent, per round; medians over rounds; three viewers: two pose-stream UDP listeners and the twin's page with one WebSocket client; rounds alternate none / three"},
            "flood": flood_json,
        });
        std::fs::write(p, serde_json::to_string_pretty(&out)?)?;
    }
    Ok(())
}
