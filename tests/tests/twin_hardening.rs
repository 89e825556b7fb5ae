//! The twin's side against the security review of 2026-12-23, on a real `bridge twin` process:
//! Hellos captured from genuine handshakes and replayed after the twin restarted keep nothing
//! (its memory flat, no session, never more bytes out than in), and its page's `/ws` refuses a
//! cross-origin WebSocket and shares its slots fairly between clients.

use bridge::wire::{Body, FeedbackMode, Header, Hello, MsgType};
use std::net::{Ipv4Addr, SocketAddr, TcpStream, UdpSocket};
use std::path::Path;
use std::time::Duration;
use system_tests::live::{bin, key, loopback, read_json, scratch};
use system_tests::ChildLines;

fn twin(dir: &Path, name: &str, listen: SocketAddr, key: &Path, extra: &[&str]) -> (ChildLines, std::path::PathBuf) {
    let json = dir.join(format!("{name}.json"));
    let (listen, key, j) = (listen.to_string(), key.display().to_string(), json.display().to_string());
    let mut args = vec!["twin", "--listen", &listen, "--key-file", &key, "--duration", "30s", "--json", &j];
    args.extend(extra);
    let lines = ChildLines::spawn(bin("bridge").to_str().unwrap_or_default(), &args);
    lines.wait_for("the twin listening", |l| l.contains("listening on"));
    (lines, json)
}

/// Stops the twin (SIGINT, as Ctrl-C) and reads its summary.
fn stop(mut t: ChildLines, json: &Path) -> serde_json::Value {
    // SAFETY: kill(2) on our own child's pid, with a valid signal number.
    unsafe { libc::kill(t.child.id() as i32, libc::SIGINT) };
    let _ = t.child.wait();
    read_json(json)
}

/// The process's resident memory, bytes.
fn rss(pid: u32) -> u64 {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("status");
    let kb =
        s.lines().find_map(|l| l.strip_prefix("VmRSS:")).and_then(|v| v.split_whitespace().next()?.parse::<u64>().ok());
    kb.expect("VmRSS") * 1024
}

#[test]
fn hellos_captured_from_real_handshakes_and_replayed_after_a_twin_restart_keep_nothing_and_get_less_back() {
    let test = "twin-hello-replay";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let psk = bridge::keyfile::load(&key).expect("the key");
    let listen = SocketAddr::from((ip, 47320));
    let device = UdpSocket::bind((ip, 0)).expect("the device's socket");
    device.set_read_timeout(Some(Duration::from_secs(5))).expect("time-out");

    // 64 genuine handshakes with the first twin, each Hello captured (without, then with, its cookie)
    let (first, first_json) = twin(&dir, "first", listen, &key, &[]);
    let (mut captured, mut buf) = (Vec::new(), [0u8; 2048]);
    for k in 0..64u64 {
        let mut cookie = [0u8; bridge::cookie::COOKIE_LEN];
        for round in 0..2 {
            let hello = Body::Hello(Hello {
                device_nonce: core::array::from_fn(|i| (k as u8).wrapping_mul(31).wrapping_add(i as u8)),
                device_time_ns: 1_000 + k,
                feedback: FeedbackMode::Report,
                redundancy: 1,
                cookie,
                feedback_interval_ms: 0,
            });
            let h = Header { kind: MsgType::Hello, session_id: 0x1000 + k, seq: 0 };
            let d = psk.handshake().seal(&h, &hello.encode()).expect("seal");
            device.send_to(&d, listen).expect("send");
            captured.push(d);
            let n = device.recv(&mut buf).expect("the twin answers");
            if round == 0 {
                let body = psk.handshake().open(&buf[..n]).expect("a sealed challenge");
                match Body::decode(MsgType::Challenge, &body) {
                    Ok(Body::Challenge(c)) => cookie = c.cookie,
                    other => panic!("not a challenge: {other:?}"),
                }
            }
        }
    }
    let s1 = stop(first, &first_json);
    assert_eq!(s1["sessions_opened"], 64, "the captured handshakes were genuine: {s1}");

    // the twin restarts; the capture is replayed from the device's address, 50 times over
    let (second, second_json) = twin(&dir, "second", listen, &key, &[]);
    device.set_nonblocking(true).expect("non-blocking");
    let pid = second.child.id();
    let (mut bytes_in, mut bytes_out, mut sent) = (0usize, 0usize, 0u64);
    let mut rss_after_warmup = 0;
    for round in 0..50 {
        for d in &captured {
            bytes_in += device.send_to(d, listen).expect("send");
            sent += 1;
            while let Ok(n) = device.recv(&mut buf) {
                bytes_out += n;
            }
        }
        if round == 1 {
            rss_after_warmup = rss(pid);
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    std::thread::sleep(Duration::from_millis(300));
    while let Ok(n) = device.recv(&mut buf) {
        bytes_out += n;
    }
    let grown = rss(pid).saturating_sub(rss_after_warmup);
    let s = stop(second, &second_json);
    assert_eq!(s["sessions_opened"], 0, "no session for a replayed Hello: {s}");
    assert_eq!(s["sessions"].as_array().map(Vec::len), Some(0), "{s}");
    let (challenges, dropped) = (
        s["challenges"].as_u64().unwrap_or(0),
        s["drops_total"].as_object().map_or(0, |m| m.values().filter_map(serde_json::Value::as_u64).sum::<u64>()),
    );
    assert_eq!(challenges + dropped, sent, "each replayed Hello answered statelessly or dropped, and counted: {s}");
    assert!(bytes_out <= bytes_in, "{bytes_out} bytes out for {bytes_in} replayed in");
    // a session was about 0.45 MB: 64 of them would be some 29 MB
    assert!(grown < 2 << 20, "the twin's memory grew {grown} bytes under {sent} replayed Hellos");
}

/// A TCP connection to `to` from the local address `from` (a second client on this host).
fn connect_from(from: Ipv4Addr, to: SocketAddr) -> TcpStream {
    use std::os::fd::FromRawFd;
    let sin = |a: Ipv4Addr, port: u16| libc::sockaddr_in {
        sin_family: libc::AF_INET as libc::sa_family_t,
        sin_port: port.to_be(),
        sin_addr: libc::in_addr { s_addr: u32::from(a).to_be() },
        sin_zero: [0; 8],
    };
    let SocketAddr::V4(to4) = to else { panic!("IPv4 only") };
    let len = std::mem::size_of::<libc::sockaddr_in>() as libc::socklen_t;
    // SAFETY: a fresh socket, bound and connected with valid sockaddr_in values of the given
    // length; its descriptor is handed to TcpStream, which owns and closes it.
    unsafe {
        let fd = libc::socket(libc::AF_INET, libc::SOCK_STREAM, 0);
        assert!(fd >= 0, "socket");
        let (a, b) = (sin(from, 0), sin(*to4.ip(), to4.port()));
        assert_eq!(libc::bind(fd, (&a as *const libc::sockaddr_in).cast(), len), 0, "bind {from}");
        assert_eq!(libc::connect(fd, (&b as *const libc::sockaddr_in).cast(), len), 0, "connect {to}");
        TcpStream::from_raw_fd(fd)
    }
}

type Ws = tungstenite::WebSocket<TcpStream>;

fn ws(stream: TcpStream, http: SocketAddr, origin: &str) -> Result<Ws, u16> {
    let req = tungstenite::http::Request::builder()
        .uri(format!("ws://{http}/ws"))
        .header("Host", http.to_string())
        .header("Origin", origin)
        .header("Connection", "Upgrade")
        .header("Upgrade", "websocket")
        .header("Sec-WebSocket-Version", "13")
        .header("Sec-WebSocket-Key", tungstenite::handshake::client::generate_key())
        .body(())
        .expect("request");
    match tungstenite::client::client(req, stream) {
        Ok((w, _)) => Ok(w),
        Err(tungstenite::HandshakeError::Failure(tungstenite::Error::Http(r))) => Err(r.status().as_u16()),
        Err(e) => panic!("not an HTTP answer: {e}"),
    }
}

#[test]
fn the_twins_page_refuses_a_cross_origin_websocket_and_one_client_cannot_hold_every_slot() {
    let test = "twin-page";
    let (dir, ip) = (scratch(test), loopback(test));
    let key = key(&dir);
    let http = SocketAddr::from((ip, 47331));
    let (t, json) = twin(&dir, "twin", SocketAddr::from((ip, 47330)), &key, &["--http", &http.to_string()]);
    let own = format!("http://{http}");
    let page = Ipv4Addr::new(127, 0, 0, 1);

    // any website open in a browser on this host: refused before the upgrade
    assert_eq!(ws(connect_from(page, http), http, "https://evil.example").err(), Some(403));
    assert_eq!(ws(connect_from(page, http), http, &format!("http://{ip}:47332")).err(), Some(403), "another port");
    // a page of the server's own origin that opens many connections gets its share, no more
    let mine: Vec<Ws> = (0..4).map(|_| ws(connect_from(page, http), http, &own).expect("a slot")).collect();
    for _ in 0..12 {
        assert_eq!(ws(connect_from(page, http), http, &own).err(), Some(503), "past this client's share");
    }
    // another client still gets in
    let other = ws(connect_from(Ipv4Addr::new(127, 0, 0, 2), http), http, &own).expect("another client's slot");
    drop(mine);
    drop(other);

    // a client that connects and sends nothing holds its slots only until the head time-out
    std::thread::sleep(Duration::from_millis(200));
    let idle: Vec<TcpStream> = (0..4).map(|_| connect_from(page, http)).collect();
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(ws(connect_from(page, http), http, &own).err(), Some(503), "four idle connections hold the share");
    std::thread::sleep(bridge::web::HEAD_TIMEOUT + Duration::from_secs(1));
    let back = ws(connect_from(page, http), http, &own).expect("the idle ones timed out");
    drop((idle, back));
    let _ = stop(t, &json);
}
