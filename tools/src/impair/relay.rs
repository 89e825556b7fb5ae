//! The proxy's logic without its sockets: what happens to each datagram (its fate from the
//! seeded channel, the partition, the rate limit, reordering, duplication, the bound on what is
//! held), when each held one is due, and the counts. [`super::run`] is the I/O around it.

use super::{DirectionCounts, Extras, ProxySettings, ProxySummary, MAX_SOURCES};
use codesign::channel::{feedback_seed, Channel, Fate};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BinaryHeap;
use std::net::SocketAddr;

/// A datagram held until its release time.
#[derive(Debug, PartialEq, Eq)]
pub struct Held {
    /// When it is due, ns.
    pub at_ns: u64,
    order: u64,
    /// Device to twin (true) or back.
    pub forward: bool,
    /// A sample (forward) or feedback datagram (backward).
    pub is_data: bool,
    /// The device it comes from or goes to.
    pub device: SocketAddr,
    /// Its bytes.
    pub bytes: Vec<u8>,
}

impl Ord for Held {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        // a min-heap on release time, then arrival order
        o.at_ns.cmp(&self.at_ns).then(o.order.cmp(&self.order))
    }
}

impl PartialOrd for Held {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

#[derive(Debug)]
struct Direction {
    data: Channel,
    control: Channel,
    extras: Extras,
    rng: ChaCha8Rng,
    tokens: f64,
    last_refill_ns: u64,
    counts: DirectionCounts,
}

impl Direction {
    fn new(s: &ProxySettings, data_seed: u64, control_seed: u64, extras: Extras, rng_seed: u64, now: u64) -> Self {
        Self {
            data: Channel::new(s.channel, data_seed),
            control: Channel::new(s.channel, control_seed),
            extras,
            rng: ChaCha8Rng::seed_from_u64(rng_seed),
            tokens: extras.rate_pps.max(1.0),
            last_refill_ns: now,
            counts: DirectionCounts::default(),
        }
    }

    fn fate(&mut self, forward: bool, is_data: bool) -> Fate {
        match (forward, is_data) {
            (true, true) => self.data.forward_fate(),
            (true, false) => self.control.forward_fate(),
            (false, true) => self.data.feedback_fate(),
            (false, false) => self.control.feedback_fate(),
        }
    }

    fn rate_ok(&mut self, now: u64) -> bool {
        if self.extras.rate_pps <= 0.0 {
            return true;
        }
        let dt = now.saturating_sub(self.last_refill_ns) as f64 / 1e9;
        self.last_refill_ns = now;
        self.tokens = (self.tokens + dt * self.extras.rate_pps).min(self.extras.rate_pps.max(1.0));
        if self.tokens >= 1.0 {
            self.tokens -= 1.0;
            true
        } else {
            false
        }
    }
}

/// The message type byte of a twinsync datagram (None for anything else).
fn msg_type(d: &[u8]) -> Option<u8> {
    (d.len() > 3 && d[..3] == [b'T', b'S', bridge::wire::VERSION]).then(|| d[3])
}

/// What the relay makes of a datagram from a source address on the device side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A device already relayed for.
    Known,
    /// A new device: the I/O opens its upstream socket.
    New,
    /// A new address when [`MAX_SOURCES`] are relayed for already: dropped and counted.
    Refused,
}

/// The proxy's state: both directions' channels, counts and held datagrams, the partition.
#[derive(Debug)]
pub struct Relay {
    fwd: Direction,
    back: Direction,
    held: BinaryHeap<Held>,
    order: u64,
    max_in_flight: usize,
    sources: Vec<SocketAddr>,
    sources_refused: u64,
    packets: u64,
    start_ns: u64,
    seed: u64,
    /// (when the partition started, datagrams dropped by it before), while one is on
    cut: Option<(u64, u64)>,
    partitions: u64,
    partitioned_ns: u64,
}

impl Relay {
    /// A relay for `s`, started at `now` (ns).
    pub fn new(s: &ProxySettings, now: u64) -> Self {
        let seed = s.seed;
        Self {
            fwd: Direction::new(
                s,
                seed,
                seed ^ 0x5151_0000_c0c0_0001,
                s.forward_extras,
                seed ^ 0x00e1_7a5e_0000_0001,
                now,
            ),
            back: Direction::new(
                s,
                feedback_seed(seed),
                seed ^ 0x5151_0000_c0c0_0002,
                s.backward_extras,
                seed ^ 0x00e1_7a5e_0000_0002,
                now,
            ),
            held: BinaryHeap::new(),
            order: 0,
            max_in_flight: s.max_in_flight,
            sources: Vec::new(),
            sources_refused: 0,
            packets: 0,
            start_ns: now,
            seed,
            cut: None,
            partitions: 0,
            partitioned_ns: 0,
        }
    }

    /// Datagrams taken in so far, both ways (a refused source's included).
    pub fn packets(&self) -> u64 {
        self.packets
    }

    /// When the relay started, ns.
    pub fn start_ns(&self) -> u64 {
        self.start_ns
    }

    /// The partition switch read at `now`: a line to say when it starts or ends.
    pub fn on_partition(&mut self, on: bool, now: u64) -> Option<String> {
        match (on, self.cut) {
            (true, None) => {
                self.partitions += 1;
                self.cut = Some((now, self.fwd.counts.partitioned + self.back.counts.partitioned));
                Some("partition: the link between the device and the twin is cut both ways".into())
            }
            (false, Some((from, before))) => {
                self.partitioned_ns += now - from;
                let dropped = self.fwd.counts.partitioned + self.back.counts.partitioned - before;
                self.cut = None;
                Some(format!(
                    "partition over after {:.1} s: {dropped} datagrams were dropped by it; relaying again",
                    (now - from) as f64 / 1e9
                ))
            }
            _ => None,
        }
    }

    /// A datagram arrived on the device side from `from`: is it relayed, and for a new device?
    pub fn on_source(&mut self, from: SocketAddr) -> Source {
        self.packets += 1;
        if self.sources.contains(&from) {
            Source::Known
        } else if self.sources.len() >= MAX_SOURCES {
            self.sources_refused += 1;
            Source::Refused
        } else {
            self.sources.push(from);
            Source::New
        }
    }

    /// A datagram from the device (`forward`) or from the twin for `device`, at `now`: its fate
    /// drawn, then dropped (counted) or held until it is due. A datagram from the twin is counted
    /// here; one from the device was counted by [`Relay::on_source`].
    pub fn on_datagram(&mut self, forward: bool, device: SocketAddr, bytes: &[u8], now: u64) {
        if !forward {
            self.packets += 1;
        }
        let cut = self.cut.is_some();
        let dir = if forward { &mut self.fwd } else { &mut self.back };
        dir.counts.received += 1;
        let kind = msg_type(bytes);
        let is_data = if forward {
            kind == Some(bridge::wire::MsgType::Sample as u8)
        } else {
            kind == Some(bridge::wire::MsgType::Feedback as u8)
        };
        if is_data {
            dir.counts.data += 1;
        }
        if cut {
            // a partition: dropped, none held for later
            dir.counts.partitioned += 1;
            dir.counts.data_partitioned += u64::from(is_data);
            return;
        }
        let fate = dir.fate(forward, is_data);
        if fate.lost {
            dir.counts.lost += 1;
            dir.counts.data_lost += u64::from(is_data);
            return;
        }
        if !dir.rate_ok(now) {
            dir.counts.rate_dropped += 1;
            return;
        }
        let mut delay_ns = (fate.delay_ms.max(0.0) * 1e6) as u64;
        if dir.extras.reorder > 0.0 && dir.rng.gen::<f64>() < dir.extras.reorder {
            dir.counts.reordered += 1;
            delay_ns += (dir.extras.reorder_ms * 1e6) as u64;
        }
        let copies = if dir.extras.duplicate > 0.0 && dir.rng.gen::<f64>() < dir.extras.duplicate {
            dir.counts.duplicated += 1;
            let handshake = [bridge::wire::MsgType::Hello as u8, bridge::wire::MsgType::HelloAck as u8];
            if !kind.is_some_and(|k| handshake.contains(&k)) {
                dir.counts.duplicated_session += 1;
            }
            2
        } else {
            1
        };
        for _ in 0..copies {
            if self.held.len() >= self.max_in_flight {
                dir.counts.overflow_dropped += 1;
                return;
            }
            self.order += 1;
            self.held.push(Held {
                at_ns: now + delay_ns,
                order: self.order,
                forward,
                is_data,
                device,
                bytes: bytes.to_vec(),
            });
        }
    }

    /// The next held datagram due at `now`, to be sent and then told to [`Relay::sent`]; one in
    /// flight when the link was cut is lost with it (counted) and never handed out.
    pub fn due(&mut self, now: u64) -> Option<Held> {
        while self.held.peek().is_some_and(|h| h.at_ns <= now) {
            let h = self.held.pop()?;
            if self.cut.is_some() {
                let dir = if h.forward { &mut self.fwd } else { &mut self.back };
                dir.counts.partitioned += 1;
                dir.counts.data_partitioned += u64::from(h.is_data);
                continue;
            }
            return Some(h);
        }
        None
    }

    /// What became of a datagram [`Relay::due`] handed out: sent, or the send failed (counted).
    pub fn sent(&mut self, h: &Held, ok: bool) {
        let dir = if h.forward { &mut self.fwd } else { &mut self.back };
        if ok {
            dir.counts.delivered += 1;
            dir.counts.data_delivered += u64::from(h.is_data);
        } else {
            dir.counts.send_failed += 1;
        }
    }

    /// How long the I/O may wait at `now` before the next release, ns (at most 1 ms).
    pub fn wait_ns(&self, now: u64) -> u64 {
        self.held.peek().map_or(1_000_000, |h| h.at_ns.saturating_sub(now).min(1_000_000))
    }

    /// The summary at `now`; a partition still on counts up to `now`.
    pub fn finish(mut self, now: u64) -> ProxySummary {
        if let Some((from, _)) = self.cut {
            self.partitioned_ns += now - from;
        }
        ProxySummary {
            forward: self.fwd.counts,
            backward: self.back.counts,
            devices: self.sources.len(),
            sources_refused: self.sources_refused,
            seconds: (now - self.start_ns) as f64 / 1e9,
            seed: self.seed,
            partitions: self.partitions,
            partitioned_s: self.partitioned_ns as f64 / 1e9,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rt_core::config::FileConfig;

    const MS: u64 = 1_000_000;

    fn settings(proxy: &str) -> ProxySettings {
        let t = format!("[proxy]\n{proxy}\n");
        ProxySettings::from_file_config(&FileConfig::parse(&t, std::path::Path::new("t.toml")).expect("toml"))
            .expect("valid")
    }

    fn datagram(kind: bridge::wire::MsgType) -> Vec<u8> {
        vec![b'T', b'S', bridge::wire::VERSION, kind as u8, 1, 2, 3]
    }

    fn device(port: u16) -> SocketAddr {
        SocketAddr::from(([127, 0, 0, 1], port))
    }

    /// Sends every datagram due at `now` successfully; returns how many.
    fn release(r: &mut Relay, now: u64) -> usize {
        let mut n = 0;
        while let Some(h) = r.due(now) {
            r.sent(&h, true);
            n += 1;
        }
        n
    }

    #[test]
    fn a_sample_is_held_for_its_delay_then_handed_out_and_counted_delivered() {
        let mut r = Relay::new(&settings("forward = { delay-ms = 10 }"), 0);
        assert_eq!(r.on_source(device(5000)), Source::New);
        r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 0);
        assert!(r.due(9 * MS).is_none(), "not before its delay");
        assert_eq!(r.wait_ns(9 * MS), MS);
        let h = r.due(10 * MS).expect("due at 10 ms");
        assert!(h.forward && h.is_data && h.device == device(5000));
        r.sent(&h, true);
        let s = r.finish(20 * MS);
        assert_eq!((s.forward.received, s.forward.data, s.forward.delivered, s.forward.data_delivered), (1, 1, 1, 1));
        assert_eq!((s.devices, s.backward.received), (1, 0));
    }

    #[test]
    fn samples_meet_the_fates_the_offline_channel_draws_for_the_same_seed() {
        let s = settings("seed = 7\nforward = { delay-ms = 30, loss = 0.2 }\nbackward = { delay-ms = 10, loss = 0.3 }");
        let mut r = Relay::new(&s, 0);
        let mut offline = Channel::new(s.channel, s.seed);
        let mut offline_back = Channel::new(s.channel, feedback_seed(s.seed));
        let (mut lost, mut lost_back) = (0, 0);
        for k in 0..500u64 {
            // a handshake datagram between samples draws from its own stream, never from theirs
            r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Hello), k * MS);
            r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), k * MS);
            r.on_datagram(false, device(5000), &datagram(bridge::wire::MsgType::Feedback), k * MS);
            lost += u64::from(offline.forward_fate().lost);
            lost_back += u64::from(offline_back.feedback_fate().lost);
        }
        let sum = r.finish(600 * MS);
        assert_eq!(sum.forward.data, 500);
        assert_eq!(sum.forward.data_lost, lost, "the samples lost are the offline channel's");
        assert_eq!(sum.backward.data_lost, lost_back, "the feedback lost is the offline channel's");
        assert!(lost > 50 && lost_back > 100, "the loss draws something: {lost}, {lost_back}");
    }

    #[test]
    fn a_partition_drops_both_ways_and_what_was_in_flight_then_says_how_many() {
        let mut r = Relay::new(&settings("forward = { delay-ms = 10 }"), 0);
        r.on_source(device(5000));
        r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 0);
        let line = r.on_partition(true, 5 * MS).expect("a line at the start");
        assert!(line.contains("cut both ways"), "{line}");
        assert!(r.on_partition(true, 6 * MS).is_none(), "said once");
        r.on_datagram(false, device(5000), &datagram(bridge::wire::MsgType::Feedback), 6 * MS);
        assert!(r.due(20 * MS).is_none(), "the one in flight is lost with the link");
        let line = r.on_partition(false, 2_005 * MS).expect("a line at the end");
        assert!(line.contains("after 2.0 s: 2 datagrams"), "{line}");
        let s = r.finish(3_000 * MS);
        assert_eq!((s.forward.partitioned, s.forward.data_partitioned, s.forward.delivered), (1, 1, 0));
        assert_eq!((s.backward.partitioned, s.backward.data_partitioned), (1, 1));
        assert_eq!(s.partitions, 1);
        assert!((s.partitioned_s - 2.0).abs() < 1e-9, "{}", s.partitioned_s);
    }

    #[test]
    fn a_partition_still_on_at_the_end_counts_up_to_it() {
        let mut r = Relay::new(&settings(""), 0);
        r.on_partition(true, MS);
        let s = r.finish(1_001 * MS);
        assert!((s.partitioned_s - 1.0).abs() < 1e-9, "{}", s.partitioned_s);
    }

    #[test]
    fn new_sources_beyond_the_bound_are_refused_and_counted() {
        let mut r = Relay::new(&settings(""), 0);
        for p in 0..MAX_SOURCES as u16 {
            assert_eq!(r.on_source(device(6000 + p)), Source::New);
        }
        assert_eq!(r.on_source(device(6000)), Source::Known);
        assert_eq!(r.on_source(device(9999)), Source::Refused);
        assert_eq!(r.packets(), MAX_SOURCES as u64 + 2);
        let s = r.finish(MS);
        assert_eq!((s.devices, s.sources_refused), (MAX_SOURCES, 1));
    }

    #[test]
    fn the_rate_limit_passes_its_burst_then_drops() {
        let mut r = Relay::new(&settings("forward = { rate-pps = 10 }"), 0);
        for _ in 0..25 {
            r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 0);
        }
        assert_eq!(release(&mut r, 0), 10);
        // a tenth of a second refills one
        r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 100 * MS);
        assert_eq!(release(&mut r, 100 * MS), 1);
        let s = r.finish(200 * MS);
        assert_eq!((s.forward.delivered, s.forward.rate_dropped), (11, 15));
    }

    #[test]
    fn what_is_held_is_bounded_and_the_rest_counted() {
        let mut r = Relay::new(&settings("max-in-flight = 16\nforward = { delay-ms = 50 }"), 0);
        for _ in 0..20 {
            r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 0);
        }
        assert_eq!(release(&mut r, 50 * MS), 16);
        assert_eq!(r.finish(60 * MS).forward.overflow_dropped, 4);
    }

    #[test]
    fn a_duplicated_session_datagram_is_held_twice_and_counted_apart_from_the_handshake() {
        let mut r = Relay::new(&settings("forward = { duplicate = 0.999999 }"), 0);
        r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Hello), 0);
        r.on_datagram(true, device(5000), &datagram(bridge::wire::MsgType::Sample), 0);
        assert_eq!(release(&mut r, 0), 4);
        let s = r.finish(MS);
        assert_eq!((s.forward.duplicated, s.forward.duplicated_session, s.forward.delivered), (2, 1, 4));
    }

    #[test]
    fn a_failed_send_is_counted_not_delivered() {
        let mut r = Relay::new(&settings(""), 0);
        r.on_datagram(false, device(5000), &datagram(bridge::wire::MsgType::Feedback), 0);
        let h = r.due(0).expect("due at once");
        r.sent(&h, false);
        let s = r.finish(MS);
        assert_eq!((s.backward.send_failed, s.backward.delivered, s.backward.data_delivered), (1, 0, 0));
    }
}
