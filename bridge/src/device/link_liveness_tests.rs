//! The link's liveness against a real twin endpoint on loopback: no heartbeat while the twin is
//! heard, and a dead twin reported within the budget (the test's one thread runs both ends, so
//! a stall of this host stalls both, and the time it took is kept beside each figure).

use super::probing_tests::twin;
use super::*;
use crate::twin::TwinEndpoint;
use std::time::Instant;

const MS: u64 = 1_000_000;

/// The defaults of a session file: heartbeat 150 ms, silence 250 ms, feedback interval 100 ms.
fn device(tw: &TwinEndpoint<codesign::predict::KalmanCa, fn() -> codesign::predict::KalmanCa>) -> DeviceLink {
    let cfg = LinkConfig {
        twin: tw.local_addr().expect("twin address"),
        bind: ([127, 0, 0, 1], 0).into(),
        d_max: DMax::Fixed(50_000),
        outage: 1e-3,
        n_min: Some(2),
        probes: 16,
        probe_interval: Duration::from_millis(1),
        heartbeat: Duration::from_millis(150),
        clock_refresh: Duration::from_secs(2),
        twin_silence: Duration::from_millis(250),
        feedback_interval: Duration::from_millis(100),
        feedback: FeedbackMode::Report,
        redundancy: 2,
    };
    DeviceLink::new(cfg, Psk::from_bytes([9; 32])).expect("bind the device")
}

/// Runs both ends for `d` (the twin only while `twin_alive`), polling each 1 ms; the events
/// and the longest gap between two rounds (this host's stall).
fn run(
    link: &mut DeviceLink,
    tw: &mut TwinEndpoint<codesign::predict::KalmanCa, fn() -> codesign::predict::KalmanCa>,
    d: Duration,
    twin_alive: bool,
    until: impl Fn(&[LinkEvent]) -> bool,
) -> (Vec<LinkEvent>, u64) {
    let (mut all, mut events) = (Vec::new(), Vec::new());
    let (end, mut last, mut gap) = (Instant::now() + d, now_ns(), 0);
    while Instant::now() < end {
        let now = now_ns();
        gap = gap.max(now - last);
        last = now;
        if twin_alive {
            tw.receive(64);
            tw.tick(now_ns(), &mut |_| {});
        }
        link.poll(now_ns(), &mut events);
        all.append(&mut events);
        if until(&all) {
            break;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    (all, gap)
}

#[test]
fn no_heartbeat_while_the_twin_is_heard_and_a_dead_twin_is_reported_within_the_budget() {
    let mut tw = twin(Psk::from_bytes([9; 32]));
    let mut link = device(&tw);
    let (ev, _) = run(&mut link, &mut tw, Duration::from_secs(10), true, |e| {
        e.iter().any(|e| matches!(e, LinkEvent::SessionUp { .. }))
    });
    assert_eq!(link.phase(), Phase::Up, "{ev:?}");
    // a second of an idle session: the twin's keepalive each 100 ms is the heartbeat; the
    // device probes only if it missed one (a stall of this host past the 50 ms between them)
    let probes_at = |l: &DeviceLink| l.counters().sent.datagrams[2];
    let heard_at = |l: &DeviceLink| l.counters().received.datagrams[1];
    let (p0, h0) = (probes_at(&link), heard_at(&link));
    let (_, gap) = run(&mut link, &mut tw, Duration::from_secs(1), true, |_| false);
    let (probes, heard) = (probes_at(&link) - p0, heard_at(&link) - h0);
    assert!((8..=11).contains(&heard) || gap > 50 * MS, "{heard} feedback datagrams in 1 s (longest gap {gap} ns)");
    assert!(probes == 0 || gap > 50 * MS, "{probes} probes while the twin was heard (longest gap {gap} ns)");
    // the twin dies: reported once 250 ms passed since it was last heard, never later than
    // 250 ms after it died (it was heard before); one probe asked it at 150 ms
    let died = now_ns();
    let p0 = probes_at(&link);
    let (ev, gap) = run(&mut link, &mut tw, Duration::from_secs(2), false, |e| {
        e.iter().any(|e| matches!(e, LinkEvent::TwinSilent { .. }))
    });
    let took = now_ns() - died;
    let silent_us = ev
        .iter()
        .find_map(|e| match e {
            LinkEvent::TwinSilent { silent_us } => Some(*silent_us),
            _ => None,
        })
        .expect("the dead twin is reported");
    assert!(silent_us >= 250_000, "reported after {silent_us} µs of silence");
    assert!(took <= 250 * MS + gap + 2 * MS, "reported {took} ns after the twin died (longest gap {gap} ns)");
    assert!(probes_at(&link) - p0 == 1 || gap > 50 * MS, "{} probes of the silent twin", probes_at(&link) - p0);
}
