//! The twin's page: an HTTP server on the twin's host (loopback by default) that serves the
//! three.js twin and drives it over a WebSocket (`/ws`) with every pose the twin streams.
//!
//! Threads, none of them the twin's: an acceptor, one per connection (bounded), and a hub that
//! turns poses into the page's messages ([`view`]) and hands each client its own bounded queue.
//! The twin only offers poses to a bounded channel: a slow or stuck page loses poses (counted),
//! never delays the twin.
//!
//! What a browser on the twin's host may do with it: only a page of this server's own origin
//! (or of an origin configured in `[twin] http-origins`) may open `/ws` — a browser sends the
//! page's `Origin` with every WebSocket handshake, so any other website open in it is refused
//! (403) and cannot read the poses; requests must name the server by a loopback name or its
//! own address (no DNS rebinding). One client (an address) holds at most
//! [`MAX_CONNECTIONS_PER_CLIENT`] of the [`MAX_CONNECTIONS`] connections, so a page that opens
//! many cannot lock another out; a request head has [`HEAD_TIMEOUT`] to arrive, and a page that
//! stops reading is dropped after [`WRITE_TIMEOUT`].

pub mod assets;
pub mod view;

use crate::viewer::Pose;
use crossbeam::channel::{bounded, Receiver, Sender, TrySendError};
use std::io::{Read, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering::Relaxed};
use std::sync::Arc;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

/// Connections at once (pages and plain downloads).
pub const MAX_CONNECTIONS: usize = 16;
/// Connections at once from one address.
pub const MAX_CONNECTIONS_PER_CLIENT: usize = 4;
/// A request head must be whole within this long.
pub const HEAD_TIMEOUT: Duration = Duration::from_secs(5);
/// A page that takes nothing for this long is dropped.
pub const WRITE_TIMEOUT: Duration = Duration::from_secs(5);
/// Poses waiting for the hub.
const POSE_QUEUE: usize = 4096;
/// Messages waiting for one page.
const CLIENT_QUEUE: usize = 1024;
/// Bytes of an HTTP request head we read at most.
const MAX_HEAD: usize = 8192;

/// Counters of the page server.
#[derive(Debug, Default)]
pub struct WebCounters {
    /// Poses the twin offered.
    pub poses_offered: AtomicU64,
    /// Poses lost because the hub was behind.
    pub poses_dropped: AtomicU64,
    /// Messages not sent to a page because its queue was full.
    pub messages_dropped: AtomicU64,
    /// Requests refused (bad head, unknown path, wrong host, too many connections).
    pub requests_refused: AtomicU64,
    /// WebSocket handshakes refused because their `Origin` is another site's.
    pub origins_refused: AtomicU64,
    /// Connections refused because their client already held its share.
    pub client_limit_refused: AtomicU64,
    /// Pages connected now.
    pub pages: AtomicUsize,
    connections: AtomicUsize,
    per_client: std::sync::Mutex<std::collections::HashMap<std::net::IpAddr, usize>>,
}

impl WebCounters {
    /// Takes one of `ip`'s connection slots, if it has one left.
    fn take_slot(&self, ip: std::net::IpAddr) -> bool {
        let Ok(mut m) = self.per_client.lock() else { return false };
        let n = m.entry(ip).or_insert(0);
        if *n >= MAX_CONNECTIONS_PER_CLIENT {
            return false;
        }
        *n += 1;
        true
    }

    fn give_slot(&self, ip: std::net::IpAddr) {
        if let Ok(mut m) = self.per_client.lock() {
            if let Some(n) = m.get_mut(&ip) {
                *n = n.saturating_sub(1);
                if *n == 0 {
                    m.remove(&ip);
                }
            }
        }
    }
}

/// The twin's side of the page server: offer it every pose.
#[derive(Debug, Clone)]
pub struct PoseTap {
    tx: Sender<Pose>,
    counters: Arc<WebCounters>,
}

impl PoseTap {
    /// Offers one pose; never blocks.
    pub fn offer(&self, p: &Pose) {
        self.counters.poses_offered.fetch_add(1, Relaxed);
        if let Err(TrySendError::Full(_)) = self.tx.try_send(*p) {
            self.counters.poses_dropped.fetch_add(1, Relaxed);
        }
    }
}

/// A running page server.
#[derive(Debug)]
pub struct WebServer {
    /// Where it listens.
    pub addr: SocketAddr,
    /// Hand this to the twin.
    pub tap: PoseTap,
    /// Its counters.
    pub counters: Arc<WebCounters>,
}

/// Why the page server could not start.
#[derive(Debug, thiserror::Error)]
pub enum WebError {
    /// The listening socket.
    #[error("cannot serve the twin's page on {addr}: {source}")]
    Listen {
        /// Address.
        addr: SocketAddr,
        /// Cause.
        source: std::io::Error,
    },
    /// A thread.
    #[error("cannot start the twin page's threads: {0}")]
    Thread(std::io::Error),
}

fn unix_ms() -> f64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map_or(0.0, |d| d.as_secs_f64() * 1e3)
}

/// Starts the server on `addr`; pages of `origins` (e.g. `http://twin.lab:8080`) may open the
/// WebSocket besides the server's own; `log` gets one line per event an operator should know.
pub fn start(
    addr: SocketAddr,
    origins: Vec<String>,
    log: Arc<dyn Fn(&str) + Send + Sync>,
) -> Result<WebServer, WebError> {
    let origins: Arc<[String]> = origins.into();
    let listener = TcpListener::bind(addr).map_err(|source| WebError::Listen { addr, source })?;
    let local = listener.local_addr().map_err(|source| WebError::Listen { addr, source })?;
    let counters = Arc::new(WebCounters::default());
    let (pose_tx, pose_rx) = bounded::<Pose>(POSE_QUEUE);
    let (join_tx, join_rx) = bounded::<Sender<Arc<str>>>(MAX_CONNECTIONS);
    let c = counters.clone();
    std::thread::Builder::new()
        .name("twin-web-hub".into())
        .spawn(move || hub(&pose_rx, &join_rx, &c))
        .map_err(WebError::Thread)?;
    let c = counters.clone();
    std::thread::Builder::new()
        .name("twin-web-accept".into())
        .spawn(move || {
            for stream in listener.incoming().flatten() {
                let busy = |mut s: TcpStream| {
                    c.requests_refused.fetch_add(1, Relaxed);
                    // refused at once: what the client does with the answer cannot hold a slot
                    let _ = s.set_write_timeout(Some(Duration::from_millis(100)));
                    let _ = s.write_all(
                        b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
                    );
                };
                let Ok(peer) = stream.peer_addr() else { continue };
                if !c.take_slot(peer.ip()) {
                    c.client_limit_refused.fetch_add(1, Relaxed);
                    busy(stream);
                    continue;
                }
                if c.connections.fetch_add(1, Relaxed) >= MAX_CONNECTIONS {
                    c.connections.fetch_sub(1, Relaxed);
                    c.give_slot(peer.ip());
                    busy(stream);
                    continue;
                }
                let (c2, join, log, origins) = (c.clone(), join_tx.clone(), log.clone(), origins.clone());
                let spawned = std::thread::Builder::new().name("twin-web-conn".into()).spawn(move || {
                    serve(stream, local, &origins, &join, &c2, &*log);
                    c2.connections.fetch_sub(1, Relaxed);
                    c2.give_slot(peer.ip());
                });
                if spawned.is_err() {
                    c.connections.fetch_sub(1, Relaxed);
                    c.give_slot(peer.ip());
                }
            }
        })
        .map_err(WebError::Thread)?;
    Ok(WebServer { addr: local, tap: PoseTap { tx: pose_tx, counters: counters.clone() }, counters })
}

/// The hub: poses in, one message per pose to every page, the session list twice a second.
fn hub(poses: &Receiver<Pose>, joins: &Receiver<Sender<Arc<str>>>, c: &WebCounters) {
    let mut views = view::Views::default();
    let mut pages: Vec<Sender<Arc<str>>> = Vec::new();
    let start = std::time::Instant::now();
    let mut last_list = Duration::ZERO;
    let mut known = 0usize;
    let broadcast = |pages: &mut Vec<Sender<Arc<str>>>, m: Arc<str>| {
        pages.retain(|p| match p.try_send(m.clone()) {
            Ok(()) => true,
            Err(TrySendError::Full(_)) => {
                c.messages_dropped.fetch_add(1, Relaxed);
                true
            }
            Err(TrySendError::Disconnected(_)) => false,
        });
    };
    loop {
        while let Ok(page) = joins.try_recv() {
            let hello = serde_json::json!({"t": "hello", "version": 1});
            let _ = page.try_send(Arc::from(hello.to_string()));
            let _ = page.try_send(Arc::from(views.list().to_string()));
            pages.push(page);
        }
        match poses.recv_timeout(Duration::from_millis(100)) {
            Ok(p) => {
                let now = start.elapsed().as_nanos() as u64;
                let m = views.on_pose(&p, now, unix_ms());
                broadcast(&mut pages, Arc::from(m.to_string()));
            }
            Err(crossbeam::channel::RecvTimeoutError::Timeout) => {}
            Err(crossbeam::channel::RecvTimeoutError::Disconnected) => return,
        }
        let now = start.elapsed();
        let changed = views.expire(now.as_nanos() as u64) || views.len() != known;
        if changed || now - last_list >= Duration::from_millis(500) {
            known = views.len();
            last_list = now;
            broadcast(&mut pages, Arc::from(views.list().to_string()));
        }
        c.pages.store(pages.len(), Relaxed);
    }
}

/// What the server reads of a request head.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Head {
    path: String,
    host: Option<String>,
    origin: Option<String>,
}

/// The request line's path and the `Host` and `Origin` headers, if the head is a GET.
fn parse_head(head: &[u8]) -> Result<Head, &'static str> {
    let text = std::str::from_utf8(head).map_err(|_| "not text")?;
    let mut lines = text.split("\r\n");
    let mut first = lines.next().ok_or("empty")?.split(' ');
    let (method, path) = (first.next().ok_or("no method")?, first.next().ok_or("no path")?);
    if method != "GET" {
        return Err("only GET");
    }
    let (mut host, mut origin) = (None, None);
    for l in lines {
        if let Some((k, v)) = l.split_once(':') {
            if k.eq_ignore_ascii_case("host") {
                host = Some(v.trim().to_string());
            } else if k.eq_ignore_ascii_case("origin") {
                origin = Some(v.trim().to_string());
            }
        }
    }
    Ok(Head { path: path.to_string(), host, origin })
}

/// Whether a WebSocket handshake's `Origin` may read the poses: absent (not a browser: a
/// program that could send any header anyway), this server's own origin, or one configured.
fn origin_allowed(origin: Option<&str>, host: Option<&str>, configured: &[String]) -> bool {
    match origin {
        None => true,
        Some(o) => {
            host.is_some_and(|h| o.eq_ignore_ascii_case(&format!("http://{h}")))
                || configured.iter().any(|c| c.trim_end_matches('/').eq_ignore_ascii_case(o))
        }
    }
}

/// A page may only be asked for by the name it is served under (or a loopback name): a page
/// elsewhere cannot reach it through a rebound DNS name.
fn host_allowed(host: Option<&str>, local: SocketAddr) -> bool {
    let Some(h) = host else { return false };
    let name = match h.rsplit_once(':') {
        Some((n, p)) if p.chars().all(|c| c.is_ascii_digit()) => n,
        _ => h,
    };
    let name = name.trim_start_matches('[').trim_end_matches(']');
    name == "localhost" || name.parse::<std::net::IpAddr>().is_ok_and(|ip| ip.is_loopback() || ip == local.ip())
}

fn respond(s: &mut TcpStream, status: &str, content_type: &str, body: &[u8]) {
    let head = format!(
        "HTTP/1.1 {status}\r\nContent-Type: {content_type}\r\nContent-Length: {}\r\nCache-Control: no-store\r\n\
         X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
        body.len()
    );
    let _ = s.write_all(head.as_bytes()).and_then(|()| s.write_all(body));
}

/// One connection: a file, or the page's WebSocket.
fn serve(
    mut s: TcpStream,
    local: SocketAddr,
    origins: &[String],
    join: &Sender<Sender<Arc<str>>>,
    c: &WebCounters,
    log: &dyn Fn(&str),
) {
    // a socket whose time-outs cannot be set could hold its slot for ever: refused
    if s.set_read_timeout(Some(HEAD_TIMEOUT)).and_then(|()| s.set_write_timeout(Some(WRITE_TIMEOUT))).is_err() {
        c.requests_refused.fetch_add(1, Relaxed);
        return;
    }
    // only latency: without it the page's messages wait for Nagle's timer
    let _ = s.set_nodelay(true);
    // peek until the head is complete, so the WebSocket handshake can read it again; a head
    // that arrives in pieces gets the read time-out (5 s) to come whole
    let mut head = vec![0u8; MAX_HEAD];
    let Some(end) = peek_head(&mut s, &mut head, c) else { return };
    let Head { path, host, origin } = match parse_head(&head[..end]) {
        Ok(x) => x,
        Err(why) => {
            c.requests_refused.fetch_add(1, Relaxed);
            let _ = s.read(&mut head[..end]);
            return respond(&mut s, "400 Bad Request", "text/plain", why.as_bytes());
        }
    };
    if !host_allowed(host.as_deref(), local) {
        c.requests_refused.fetch_add(1, Relaxed);
        let _ = s.read(&mut head[..end]);
        return respond(&mut s, "421 Misdirected Request", "text/plain", b"ask for this page by a loopback address");
    }
    if path != "/ws" {
        let _ = s.read(&mut head[..end]);
        return match assets::find(&path) {
            Some(a) => respond(&mut s, "200 OK", a.content_type, a.body),
            None => {
                c.requests_refused.fetch_add(1, Relaxed);
                respond(&mut s, "404 Not Found", "text/plain", b"not found")
            }
        };
    }
    if !origin_allowed(origin.as_deref(), host.as_deref(), origins) {
        c.origins_refused.fetch_add(1, Relaxed);
        c.requests_refused.fetch_add(1, Relaxed);
        let _ = s.read(&mut head[..end]);
        log(&format!(
            "warning: a WebSocket from the page of {} refused: only this server's own pages may read the twin",
            origin.as_deref().unwrap_or("?")
        ));
        return respond(&mut s, "403 Forbidden", "text/plain", b"this origin may not read the twin");
    }
    let Ok(mut ws) = tungstenite::accept(s) else {
        c.requests_refused.fetch_add(1, Relaxed);
        return;
    };
    let (tx, rx) = bounded::<Arc<str>>(CLIENT_QUEUE);
    if join.send(tx).is_err() {
        return;
    }
    log("a page connected");
    send_poses(&mut ws, &rx);
    log("a page disconnected");
}

/// Peeks until the request's head is complete (so the WebSocket handshake can read it again),
/// polling while it comes in pieces, for up to the head's time-out; its length, or `None` when
/// the connection ended or the head was refused (too long, or too slow).
fn peek_head(s: &mut TcpStream, head: &mut [u8], c: &WebCounters) -> Option<usize> {
    let deadline = std::time::Instant::now() + HEAD_TIMEOUT;
    loop {
        match s.peek(head) {
            Ok(0) | Err(_) => return None,
            Ok(n) => {
                if let Some(i) = head[..n].windows(4).position(|w| w == b"\r\n\r\n") {
                    return Some(i + 4);
                }
                if n == MAX_HEAD || std::time::Instant::now() > deadline {
                    // too long, or the client stopped sending part-way
                    c.requests_refused.fetch_add(1, Relaxed);
                    respond(s, "431 Request Header Fields Too Large", "text/plain", b"");
                    return None;
                }
                // peek returns at once while the same partial head waits: poll for the rest
                std::thread::sleep(Duration::from_millis(5));
            }
        }
    }
}

/// The page's stream: every pose message as it comes, a ping after a second of none, until the
/// page or the server goes.
fn send_poses(ws: &mut tungstenite::WebSocket<TcpStream>, rx: &Receiver<Arc<str>>) {
    loop {
        let msg = match rx.recv_timeout(Duration::from_secs(1)) {
            Ok(m) => tungstenite::Message::text(&*m),
            Err(crossbeam::channel::RecvTimeoutError::Timeout) => tungstenite::Message::Ping(Default::default()),
            Err(crossbeam::channel::RecvTimeoutError::Disconnected) => break,
        };
        if ws.send(msg).is_err() {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_are_parsed_and_foreign_hosts_refused() {
        let local: SocketAddr = "127.0.0.5:8080".parse().expect("addr");
        let head = parse_head(b"GET /ws HTTP/1.1\r\nHost: 127.0.0.5:8080\r\nOrigin: http://127.0.0.5:8080\r\n\r\n")
            .expect("head");
        assert_eq!((head.path.as_str(), head.host.as_deref()), ("/ws", Some("127.0.0.5:8080")));
        assert_eq!(head.origin.as_deref(), Some("http://127.0.0.5:8080"));
        let h = head.host;
        assert!(host_allowed(h.as_deref(), local));
        assert!(host_allowed(Some("localhost:8080"), local));
        assert!(host_allowed(Some("[::1]:8080"), local));
        assert!(!host_allowed(Some("evil.example:8080"), local));
        assert!(!host_allowed(None, local));
        assert!(parse_head(b"POST / HTTP/1.1\r\n\r\n").is_err());
        assert!(parse_head(&[0xff, 0xfe]).is_err());
        assert_eq!(assets::find("/?session=1").map(|a| a.path), Some("/"));
        assert!(assets::find("/../etc/passwd").is_none());
    }

    #[test]
    fn only_the_servers_own_pages_and_configured_origins_may_open_the_websocket() {
        let host = Some("127.0.0.5:8080");
        let mine = ["http://lab-twin:8080".to_string()];
        assert!(origin_allowed(Some("http://127.0.0.5:8080"), host, &[]));
        assert!(origin_allowed(None, host, &[]), "not a browser");
        assert!(!origin_allowed(Some("https://evil.example"), host, &[]));
        assert!(!origin_allowed(Some("http://127.0.0.5:8081"), host, &[]), "another port is another origin");
        assert!(!origin_allowed(Some("null"), host, &[]));
        assert!(origin_allowed(Some("http://lab-twin:8080"), host, &mine));
        assert!(!origin_allowed(Some("http://lab-twin:8080"), host, &[]));
    }

    #[test]
    fn one_client_holds_at_most_its_share_of_the_connections() {
        let c = WebCounters::default();
        let (a, b) = ("127.0.0.1".parse().expect("ip"), "127.0.0.2".parse().expect("ip"));
        for _ in 0..MAX_CONNECTIONS_PER_CLIENT {
            assert!(c.take_slot(a));
        }
        assert!(!c.take_slot(a), "its share is taken");
        assert!(c.take_slot(b), "another client still gets in");
        c.give_slot(a);
        assert!(c.take_slot(a), "a slot given back");
    }
}
