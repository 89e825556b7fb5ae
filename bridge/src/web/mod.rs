//! The twin's page: an HTTP server on the twin's host (loopback by default) that serves the
//! three.js twin and drives it over a WebSocket (`/ws`) with every pose the twin streams.
//!
//! Threads, none of them the twin's: an acceptor, one per connection (bounded), and a hub that
//! turns poses into the page's messages ([`view`]) and hands each client its own bounded queue.
//! The twin only offers poses to a bounded channel: a slow or stuck page loses poses (counted),
//! never delays the twin.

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
    /// Pages connected now.
    pub pages: AtomicUsize,
    connections: AtomicUsize,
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

/// Starts the server on `addr`; `log` gets one line per event an operator should know.
pub fn start(addr: SocketAddr, log: Arc<dyn Fn(&str) + Send + Sync>) -> Result<WebServer, WebError> {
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
                if c.connections.fetch_add(1, Relaxed) >= MAX_CONNECTIONS {
                    c.connections.fetch_sub(1, Relaxed);
                    c.requests_refused.fetch_add(1, Relaxed);
                    let mut s = stream;
                    let _ = s.write_all(
                        b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n",
                    );
                    continue;
                }
                let (c2, join, log) = (c.clone(), join_tx.clone(), log.clone());
                let spawned = std::thread::Builder::new().name("twin-web-conn".into()).spawn(move || {
                    serve(stream, local, &join, &c2, &*log);
                    c2.connections.fetch_sub(1, Relaxed);
                });
                if spawned.is_err() {
                    c.connections.fetch_sub(1, Relaxed);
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

/// The request line's path, if the head is a complete GET.
fn parse_head(head: &[u8]) -> Result<(String, Option<String>), &'static str> {
    let text = std::str::from_utf8(head).map_err(|_| "not text")?;
    let mut lines = text.split("\r\n");
    let mut first = lines.next().ok_or("empty")?.split(' ');
    let (method, path) = (first.next().ok_or("no method")?, first.next().ok_or("no path")?);
    if method != "GET" {
        return Err("only GET");
    }
    let host = lines.find_map(|l| {
        l.split_once(':').filter(|(k, _)| k.eq_ignore_ascii_case("host")).map(|(_, v)| v.trim().to_string())
    });
    Ok((path.to_string(), host))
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
fn serve(mut s: TcpStream, local: SocketAddr, join: &Sender<Sender<Arc<str>>>, c: &WebCounters, log: &dyn Fn(&str)) {
    let _ = s.set_read_timeout(Some(Duration::from_secs(5)));
    let _ = s.set_write_timeout(Some(Duration::from_secs(5)));
    let _ = s.set_nodelay(true);
    // peek until the head is complete, so the WebSocket handshake can read it again; a head
    // that arrives in pieces gets the read time-out (5 s) to come whole
    let mut head = vec![0u8; MAX_HEAD];
    let deadline = std::time::Instant::now() + Duration::from_secs(5);
    let end = loop {
        match s.peek(&mut head) {
            Ok(0) | Err(_) => return,
            Ok(n) => {
                if let Some(i) = head[..n].windows(4).position(|w| w == b"\r\n\r\n") {
                    break i + 4;
                }
                if n == MAX_HEAD || std::time::Instant::now() > deadline {
                    // too long, or the client stopped sending part-way
                    c.requests_refused.fetch_add(1, Relaxed);
                    return respond(&mut s, "431 Request Header Fields Too Large", "text/plain", b"");
                }
                // peek returns at once while the same partial head waits: poll for the rest
                std::thread::sleep(Duration::from_millis(5));
            }
        }
    };
    let (path, host) = match parse_head(&head[..end]) {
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
    let Ok(mut ws) = tungstenite::accept(s) else {
        c.requests_refused.fetch_add(1, Relaxed);
        return;
    };
    let (tx, rx) = bounded::<Arc<str>>(CLIENT_QUEUE);
    if join.send(tx).is_err() {
        return;
    }
    log("a page connected");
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
    log("a page disconnected");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_are_parsed_and_foreign_hosts_refused() {
        let local: SocketAddr = "127.0.0.5:8080".parse().expect("addr");
        let (p, h) = parse_head(b"GET /ws HTTP/1.1\r\nHost: 127.0.0.5:8080\r\n\r\n").expect("head");
        assert_eq!((p.as_str(), h.as_deref()), ("/ws", Some("127.0.0.5:8080")));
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
}
