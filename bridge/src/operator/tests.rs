use super::*;
use crate::crypto::Psk;
use std::net::SocketAddr;

const MS: u64 = 1_000_000;

fn key() -> Psk {
    Psk::from_bytes([9; 32])
}

fn addr(port: u16) -> SocketAddr {
    SocketAddr::from(([127, 0, 0, 1], port))
}

fn pose(sent_ns: u64, enabled: bool) -> OperatorPose {
    OperatorPose { sent_ns, position: [0.4, 0.1, 0.5], orientation: [1.0, 0.0, 0.0, 0.0], enabled }
}

/// A sender and a receiver talking through a recorder of everything the sender sent.
struct Pair {
    tx: Sender,
    rx: Receiver,
    from: SocketAddr,
    /// The sender's clock minus the receiver's, ns.
    skew: i64,
    sent: Vec<Vec<u8>>,
}

impl Pair {
    fn new(port: u16, skew: i64, now: u64) -> Self {
        let tx = Sender::new(key(), (now as i64 + skew) as u64).expect("random");
        let rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
        Self { tx, rx, from: addr(port), skew, sent: Vec::new() }
    }

    fn sender_now(&self, now: u64) -> u64 {
        (now as i64 + self.skew) as u64
    }

    /// Delivers a sender's datagram at `now` (receiver clock), the answer back the same instant.
    fn deliver(&mut self, d: Vec<u8>, now: u64) -> Option<Event> {
        self.sent.push(d.clone());
        let (reply, event) = self.rx.handle(&d, self.from, now);
        if let Some(r) = reply {
            let t = self.sender_now(now);
            if let Ok((Some(back), _)) = self.tx.handle(&r, t) {
                self.deliver(back, now);
            }
        }
        event
    }

    fn connect(&mut self, now: u64) {
        let t = self.sender_now(now);
        let hello = self.tx.poll(t).expect("seal").expect("a Hello is due");
        self.deliver(hello, now);
        assert!(self.tx.is_streaming(), "the handshake finishes in one round trip");
    }

    fn send(&mut self, now: u64, enabled: bool) -> Option<Event> {
        let t = self.sender_now(now);
        let d = self.tx.seal_pose(&pose(t, enabled)).expect("seal").expect("streaming");
        self.deliver(d, now)
    }
}

#[test]
fn a_handshake_keeps_nothing_until_the_cookie_comes_back_and_a_pose_then_crosses() {
    let mut tx = Sender::new(key(), 1_000).expect("random");
    let mut rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    assert_eq!(tx.seal_pose(&pose(1_000, true)).expect("seal"), None, "no pose before the stream is kept");
    let hello = tx.poll(1_000).expect("seal").expect("Hello");
    let (challenge, event) = rx.handle(&hello, addr(1), 1_000);
    let challenge = challenge.expect("a challenge");
    assert_eq!(event, None);
    assert!(challenge.len() <= hello.len(), "{} > {}", challenge.len(), hello.len());
    assert_eq!(rx.stream_count(), 0, "a Hello allocates nothing");
    let (confirm, _) = tx.handle(&challenge, 1_500).expect("a genuine challenge");
    let (accept, event) = rx.handle(&confirm.expect("a confirm"), addr(1), 2_000);
    assert!(matches!(event, Some(Event::StreamUp { rtt_ns: 1_000, offset_ns: 0, .. })), "{event:?}");
    let (_, event) = tx.handle(&accept.expect("accept"), 2_100).expect("a genuine accept");
    assert!(matches!(event, Some(SenderEvent::Accepted { max_age_ns: 50_000_000, .. })), "{event:?}");
    let d = tx.seal_pose(&pose(2_200, true)).expect("seal").expect("streaming");
    assert_eq!(d.len(), DATAGRAM_LEN);
    let (_, event) = rx.handle(&d, addr(1), 2_300);
    match event {
        Some(Event::OwnerChanged { pose: p, made_ns: 2_200, previous: None, .. }) => assert_eq!(p, pose(2_200, true)),
        other => panic!("the first enabled pose takes the arm: {other:?}"),
    }
    assert_eq!(rx.handle(&d, addr(1), 2_400).1, None, "the same datagram again");
    assert_eq!(rx.counters().drops.get(DropReason::Replayed), 1);
}

#[test]
fn regression_a_capture_replayed_after_the_receiver_restarts_opens_nothing_and_moves_nothing() {
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    for k in 1..=200 {
        assert!(p.send(k * 8 * MS, true).is_some(), "pose {k}");
    }
    let capture = std::mem::take(&mut p.sent);
    assert!(capture.len() > 200);
    // the receiver restarts (a new process: a new cookie secret); the capture arrives again,
    // promptly and in order, with the sender's times as fresh as can be (same clock, replayed
    // at the times they were first sent)
    let mut restarted = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    let mut retries = 0;
    for (i, d) in capture.iter().enumerate() {
        let now = i as u64 * 8 * MS;
        let (reply, event) = restarted.handle(d, p.from, now);
        assert_eq!(event, None, "datagram {i} did something");
        if reply.as_ref().is_some_and(|r| Header::parse(r).is_ok_and(|h| h.kind == Kind::Retry)) {
            retries += 1;
        }
    }
    let c = restarted.counters();
    assert_eq!((c.streams_opened, c.poses, c.commands), (0, 0, 0), "{c:?}");
    assert_eq!(c.drops.get(DropReason::BadTag), 1, "the Confirm's cookie is not the new receiver's");
    assert_eq!(c.drops.get(DropReason::UnknownSession), 200, "every pose");
    assert_eq!(c.challenges, 1, "the Hello gets a challenge, and nothing else");
    assert!(retries <= 20, "the unauthenticated answers are budgeted (10 a second, 1.6 s): {retries}");
    assert_eq!(restarted.stream_count(), 0);
}

#[test]
fn a_replayed_confirm_keeps_nothing_new_and_expires_with_its_cookie() {
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    let confirm = p.sent[1].clone();
    let (again, event) = p.rx.handle(&confirm, p.from, 10 * MS);
    assert!(again.is_some() && event.is_none(), "a lost Accept is answered again, nothing new kept");
    assert_eq!(p.rx.counters().confirms_repeated, 1);
    assert_eq!(p.rx.handle(&confirm, p.from, 2_000 * MS), (None, None));
    assert_eq!(p.rx.counters().drops.get(DropReason::Stale), 1, "the cookie expired");
    assert_eq!(p.rx.handle(&confirm, addr(2), 10 * MS), (None, None));
    assert_eq!(p.rx.counters().drops.get(DropReason::BadTag), 1, "the cookie is for another address");
    assert_eq!(p.rx.counters().streams_opened, 1);
}

#[test]
fn a_pose_overtaken_by_a_newer_datagram_is_stale_and_again_a_replay() {
    // a relay holds some poses while the stream's later datagrams pass: the late ones are
    // authentic and unseen, so stale (late), not replays; the same datagram again is a replay
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    let older = p.tx.seal_pose(&pose(10 * MS, true)).expect("seal").expect("pose");
    let newer = p.tx.seal_pose(&pose(18 * MS, true)).expect("seal").expect("pose");
    assert!(p.rx.handle(&newer, p.from, 20 * MS).1.is_some(), "the newer pose is taken");
    assert_eq!(p.rx.handle(&older, p.from, 21 * MS).1, None);
    assert_eq!(p.rx.counters().drops.get(DropReason::Stale), 1, "overtaken: stale");
    assert_eq!(p.rx.handle(&older, p.from, 22 * MS).1, None);
    assert_eq!(p.rx.counters().drops.get(DropReason::Replayed), 1, "seen before: a replay");
}

#[test]
fn a_pose_held_back_past_max_age_is_stale_and_time_only_moves_forward() {
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    assert!(p.send(10 * MS, true).is_some());
    // a relay holds the next poses and releases them 2 s later: every one is stale
    let held: Vec<_> =
        (2..=20).map(|k| p.tx.seal_pose(&pose(k * 8 * MS, true)).expect("seal").expect("pose")).collect();
    for (i, d) in held.iter().enumerate() {
        let (_, e) = p.rx.handle(d, p.from, 2_000 * MS + i as u64 * MS);
        assert_eq!(e, None, "held pose {i}");
    }
    assert_eq!(p.rx.counters().drops.get(DropReason::Stale), held.len() as u64);
    // a pose whose time does not move forward (a sender with the key can make one) is stale
    let t = 2_100 * MS;
    let a = p.tx.seal_pose(&pose(t, true)).expect("seal").expect("pose");
    let b = p.tx.seal_pose(&pose(t, true)).expect("seal").expect("pose");
    assert!(p.rx.handle(&a, p.from, t).1.is_some());
    assert_eq!(p.rx.handle(&b, p.from, t).1, None);
    // and one from too far ahead of our clock is malformed
    let c = p.tx.seal_pose(&pose(t + 60 * MS, true)).expect("seal").expect("pose");
    assert_eq!(p.rx.handle(&c, p.from, t).1, None);
    assert_eq!(p.rx.counters().drops.get(DropReason::Malformed), 1);
}

#[test]
fn a_sender_on_another_clock_is_judged_on_ours() {
    // the operator's host is 5 s ahead (and its poses 20 ms late on arrival): fresh
    let mut p = Pair::new(1, 5_000 * MS as i64, 100 * MS);
    p.connect(100 * MS);
    assert_eq!(p.rx.offset_ns(p.tx.stream_id()), Some(5_000 * MS as i64));
    let sent = p.sender_now(200 * MS);
    let d = p.tx.seal_pose(&pose(sent, true)).expect("seal").expect("pose");
    match p.rx.handle(&d, p.from, 220 * MS).1 {
        Some(Event::OwnerChanged { made_ns, .. }) => assert_eq!(made_ns, 200 * MS, "on the receiver's clock"),
        other => panic!("{other:?}"),
    }
    // the clock probe: answered, and a sample taken
    let mut out = Vec::new();
    p.rx.poll(2_000 * MS, &mut out);
    assert_eq!(out.len(), 1);
    let (reply, event) = p.tx.handle(&out[0].1, p.sender_now(2_000 * MS)).expect("a genuine sync");
    assert_eq!(event, Some(SenderEvent::Ownership(Ownership::Owner)));
    p.rx.handle(&reply.expect("a sync reply"), p.from, 2_000 * MS);
    assert_eq!(p.rx.counters().sync_samples, 1);
    assert_eq!(p.rx.offset_ns(p.tx.stream_id()), Some(5_000 * MS as i64));
    assert!(p.tx.handle(&out[0].1, p.sender_now(2_001 * MS)).is_err(), "a replayed sync");
}

#[test]
fn one_stream_owns_the_arm_until_it_falls_silent_and_another_raises_its_switch() {
    // both senders talk to one receiver (each Pair's own is swapped in for its turn)
    let mut rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    let mut a = Pair::new(1, 0, 0);
    let mut b = Pair::new(2, 0, 0);
    let run = |p: &mut Pair, rx: &mut Receiver, now: u64, enabled: Option<bool>| -> Option<Event> {
        std::mem::swap(&mut p.rx, rx);
        let e = match enabled {
            None => {
                p.connect(now);
                None
            }
            Some(on) => p.send(now, on),
        };
        std::mem::swap(&mut p.rx, rx);
        e
    };
    run(&mut a, &mut rx, 0, None);
    run(&mut b, &mut rx, 0, None);
    let (ida, idb) = (a.tx.stream_id(), b.tx.stream_id());
    assert!(matches!(run(&mut a, &mut rx, 10 * MS, Some(true)), Some(Event::OwnerChanged { previous: None, .. })));
    assert_eq!(rx.owner(), Some(ida));
    assert_eq!(run(&mut b, &mut rx, 11 * MS, Some(true)), Some(Event::Refused { stream_id: idb, owner: Some(ida) }));
    assert!(matches!(run(&mut a, &mut rx, 20 * MS, Some(true)), Some(Event::Command { .. })));
    // a releases its switch: a hold, and it still owns the arm
    assert!(matches!(run(&mut a, &mut rx, 30 * MS, Some(false)), Some(Event::Hold { .. })));
    assert!(matches!(run(&mut b, &mut rx, 31 * MS, Some(true)), Some(Event::Refused { .. })));
    // a falls silent; b keeps its switch held: no rise, still refused
    assert!(matches!(run(&mut b, &mut rx, 600 * MS, Some(true)), Some(Event::Refused { .. })));
    // b releases (a stream whose switch is released asks for nothing: no alarm) and raises
    // its switch again: it takes the arm
    assert_eq!(run(&mut b, &mut rx, 610 * MS, Some(false)), None);
    match run(&mut b, &mut rx, 620 * MS, Some(true)) {
        Some(Event::OwnerChanged { stream_id, previous, .. }) => assert_eq!((stream_id, previous), (idb, Some(ida))),
        other => panic!("{other:?}"),
    }
    // a comes back: refused now
    assert!(
        matches!(run(&mut a, &mut rx, 630 * MS, Some(true)), Some(Event::Refused { owner, .. }) if owner == Some(idb))
    );
    let c = rx.counters();
    assert_eq!((c.ownership_changes, c.holds), (2, 1));
    assert_eq!((c.refused_not_owner, c.idle), (4, 1));
}

#[test]
fn streams_are_evicted_by_the_time_last_heard_never_the_live_owner() {
    let mut rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    let mut owner = Pair::new(1, 0, 0);
    std::mem::swap(&mut owner.rx, &mut rx);
    owner.connect(0);
    assert!(owner.send(MS, true).is_some());
    std::mem::swap(&mut owner.rx, &mut rx);
    let mut others: Vec<Pair> = Vec::new();
    for i in 0..MAX_STREAMS as u16 + 3 {
        let mut p = Pair::new(100 + i, 0, 0);
        std::mem::swap(&mut p.rx, &mut rx);
        let now = (10 + u64::from(i)) * MS;
        p.connect(now);
        p.send(now, false);
        std::mem::swap(&mut p.rx, &mut rx);
        others.push(p);
        // the owner keeps streaming, so it is never the one heard from longest ago... or evicted
        std::mem::swap(&mut owner.rx, &mut rx);
        owner.send(now + MS / 2, true);
        std::mem::swap(&mut owner.rx, &mut rx);
    }
    assert_eq!(rx.stream_count(), MAX_STREAMS);
    assert_eq!(rx.owner(), Some(owner.tx.stream_id()), "the owner kept its stream");
    assert_eq!(rx.counters().evicted, 4);
    // the newest others are still followed, the oldest were dropped
    std::mem::swap(&mut others[0].rx, &mut rx);
    assert_eq!(others[0].send(40 * MS, false), None, "evicted first: it was heard from longest ago");
    std::mem::swap(&mut others[0].rx, &mut rx);
    let last = others.len() - 1;
    std::mem::swap(&mut others[last].rx, &mut rx);
    others[last].send(41 * MS, false);
    std::mem::swap(&mut others[last].rx, &mut rx);
    assert_eq!(rx.counters().idle, MAX_STREAMS as u64 + 3 + 1, "the newest is still followed");
}

#[test]
fn after_a_restart_the_receivers_retry_makes_the_sender_handshake_again() {
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    let old = p.tx.stream_id();
    p.rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    let d = p.tx.seal_pose(&pose(10 * MS, true)).expect("seal").expect("pose");
    let (retry, _) = p.rx.handle(&d, p.from, 10 * MS);
    let retry = retry.expect("a retry");
    assert!(retry.len() < d.len());
    assert_eq!(p.tx.handle(&retry, 11 * MS).map(|r| r.1), Ok(Some(SenderEvent::Restarted)));
    assert_ne!(p.tx.stream_id(), old);
    p.connect(12 * MS);
    assert!(matches!(p.send(20 * MS, true), Some(Event::OwnerChanged { .. })));
    assert!(p.tx.handle(&retry, 21 * MS).is_err(), "a retry for the old stream is not ours");
}

#[test]
fn a_handshake_across_a_slow_path_is_refused_and_a_lost_datagram_is_retried() {
    let mut tx = Sender::new(key(), 0).expect("random");
    let mut rx = Receiver::new(key(), ReceiverSettings::default()).expect("random");
    let hello = tx.poll(0).expect("seal").expect("Hello");
    assert_eq!(tx.poll(100 * MS).expect("seal"), None, "not yet due again");
    let (challenge, _) = rx.handle(&hello, addr(1), 0);
    let (confirm, _) = tx.handle(&challenge.expect("challenge"), MS).expect("genuine");
    // the Confirm takes 150 ms: a 151 ms round trip is not believed
    assert_eq!(rx.handle(&confirm.expect("confirm"), addr(1), 151 * MS), (None, None));
    assert_eq!(rx.counters().drops.get(DropReason::Stale), 1);
    // the sender sends its Confirm again (a fresh nonce, the challenge's true arrival), which
    // arrives promptly: a 2 ms round trip
    assert_eq!(tx.poll(150 * MS).expect("seal"), None, "not due yet");
    let again = tx.poll(201 * MS).expect("seal").expect("the Confirm again");
    let (accept, event) = rx.handle(&again, addr(1), 202 * MS);
    assert!(matches!(event, Some(Event::StreamUp { rtt_ns: 2_000_000, .. })), "{event:?}");
    assert!(tx.handle(&accept.expect("accept"), 203 * MS).is_ok());
    assert!(tx.is_streaming());
}

#[test]
fn nonsense_under_the_key_is_malformed_and_nothing_decodes_into_a_wild_pose() {
    let mut p = Pair::new(1, 0, 0);
    p.connect(0);
    for junk in [vec![0u8; 10], vec![0xff; POSE_LEN], {
        let mut b = pose(5, true).encode();
        b[47] = 0x7f; // the second quaternion component ~1e300
        b
    }] {
        let d = p.tx.seal_bytes(&junk).expect("seal").expect("pose");
        assert_eq!(p.rx.handle(&d, p.from, MS).1, None);
    }
    assert_eq!(p.rx.counters().drops.get(DropReason::Malformed), 3);
    assert_eq!(p.rx.handle(b"TSOP\x01junk", p.from, MS), (None, None));
    assert_eq!(p.rx.handle(&[0u8; 1500], p.from, MS), (None, None));
    assert_eq!(p.rx.counters().drops.get(DropReason::WrongVersion), 1);
    assert_eq!(p.rx.counters().drops.get(DropReason::Oversized), 1);
}

/// The `operator_stream` fuzzer's seeds: a pose's plaintext (the target seals it) and a Hello.
#[test]
fn the_fuzz_seed_is_a_real_pose() {
    let p = pose(5, true).encode();
    assert_eq!(OperatorPose::decode(&p), Some(pose(5, true)));
    crate::fuzz_seeds::check("operator_stream/pose", &p);
}
