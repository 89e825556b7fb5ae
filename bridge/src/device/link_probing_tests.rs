//! The path's measurement at session start against a real twin endpoint on loopback, with this
//! host stalling the device (the test's thread sleeps, as a stalled VM does: the device and
//! the twin both stop).

use super::*;
use crate::twin::{TwinEndpoint, TwinSettings};
use codesign::twin::TwinConfig;

/// A twin endpoint on loopback (the liveness tests' too).
pub(super) fn twin(psk: Psk) -> TwinEndpoint<codesign::predict::KalmanCa, fn() -> codesign::predict::KalmanCa> {
    let s = TwinSettings {
        listen: ([127, 0, 0, 1], 0).into(),
        twin: TwinConfig::default(),
        viewers: Vec::new(),
        pose_period: Duration::from_millis(10),
        max_sessions: 4,
        session_timeout: Duration::from_secs(5),
        duration: None,
        arrivals_prefix: None,
        http: None,
        http_origins: Vec::new(),
    };
    TwinEndpoint::bind(s, psk, codesign::predict::KalmanCa::default as fn() -> _).expect("bind the twin")
}

/// Opens a session, D_max's margin `margin_ms`, with `stalls` stalls of `stall` of the device
/// while it probes (one in each of the first `stalls` measurements, after its fourth probe);
/// the events the device gave.
fn open_with_stalls(stalls: u32, stall: Duration, margin_ms: f64) -> Vec<LinkEvent> {
    let key = [9u8; 32];
    let mut tw = twin(Psk::from_bytes(key));
    let cfg = LinkConfig {
        twin: tw.local_addr().expect("twin address"),
        bind: ([127, 0, 0, 1], 0).into(),
        d_max: DMax::Probe { percentile: 99.0, margin_ms },
        outage: 1e-3,
        n_min: Some(2),
        probes: 32,
        probe_interval: Duration::from_millis(1),
        heartbeat: Duration::from_millis(20),
        clock_refresh: Duration::from_secs(2),
        twin_silence: Duration::from_secs(5),
        feedback_interval: Duration::ZERO,
        feedback: FeedbackMode::Report,
        redundancy: 1,
    };
    let mut link = DeviceLink::new(cfg, Psk::from_bytes(key)).expect("bind the device");
    let (mut events, mut all) = (Vec::new(), Vec::new());
    let (mut stalled_in, end) = (0, std::time::Instant::now() + Duration::from_secs(10));
    while std::time::Instant::now() < end {
        link.poll(now_ns(), &mut events);
        let up = events.iter().any(|e| matches!(e, LinkEvent::SessionUp { .. }));
        all.append(&mut events);
        if up {
            return all;
        }
        // the stall comes between the device's probe and the twin's receipt of it: the probe's
        // one-way delay holds it, as it would hold a stall of the whole VM
        if link.phase == Phase::Probing
            && link.probe_attempts > stalled_in
            && stalled_in < stalls
            && link.probes_sent_in_phase == 4
        {
            stalled_in = link.probe_attempts;
            std::thread::sleep(stall);
        }
        tw.receive(64);
        tw.tick(now_ns(), &mut |_| {});
        std::thread::sleep(Duration::from_micros(200));
    }
    panic!("no session within 10 s: {all:?}");
}

fn session_up(events: &[LinkEvent]) -> (u64, u64, u32) {
    events
        .iter()
        .find_map(|e| match e {
            LinkEvent::SessionUp { d_max_us, host_stall_us, attempts, .. } => {
                Some((*d_max_us, *host_stall_us, *attempts))
            }
            _ => None,
        })
        .expect("the session is up")
}

/// The measurements made again, (stall µs, attempt); each for a stall past 10 ms (the floor, and
/// the margin where it is 10 ms; this VM's own stalls may add to the test's).
fn redone(events: &[LinkEvent]) -> Vec<(u64, u32)> {
    let r: Vec<_> = events
        .iter()
        .filter_map(|e| match e {
            LinkEvent::ProbeDisturbed { stalled_us, attempt } => Some((*stalled_us, *attempt)),
            _ => None,
        })
        .collect();
    assert!(r.iter().all(|(us, _)| *us > 10_000), "made again only for stalls past 10 ms: {r:?}");
    r
}

#[test]
fn a_stall_of_this_host_while_the_path_is_measured_is_measured_again_and_kept_out_of_d_max() {
    let ev = open_with_stalls(1, Duration::from_millis(40), 10.0);
    let r = redone(&ev);
    assert!(!r.is_empty() && r[0].0 >= 40_000 && r[0].1 == 2, "{ev:?}");
    let (d_max_us, host_stall_us, attempts) = session_up(&ev);
    assert_eq!(attempts as usize, 1 + r.len());
    if host_stall_us == 0 {
        // loopback's delay and the 10 ms margin; the 40 ms the host took are not in it
        assert!(d_max_us < 40_000, "D_max {d_max_us} µs");
    }
}

#[test]
fn a_host_that_stalls_every_measurement_gets_the_last_taken_as_it_is_and_said() {
    let ev = open_with_stalls(PROBE_ATTEMPTS, Duration::from_millis(40), 10.0);
    assert_eq!(redone(&ev).len() as u32, PROBE_ATTEMPTS - 1, "{ev:?}");
    let (d_max_us, host_stall_us, attempts) = session_up(&ev);
    assert_eq!(attempts, PROBE_ATTEMPTS);
    assert!(host_stall_us >= 40_000, "the stall of the measurement taken: {host_stall_us} µs");
    // the stall delayed a probe on its way: it is in D_max, as said
    assert!(d_max_us >= 40_000, "D_max {d_max_us} µs");
}

#[test]
fn a_stall_shorter_than_the_floor_is_not_measured_again_even_past_the_margin() {
    // 5 ms: past the default 2 ms margin, short of the 10 ms floor
    let ev = open_with_stalls(1, Duration::from_millis(5), 2.0);
    let r = redone(&ev);
    assert_eq!(session_up(&ev).2 as usize, 1 + r.len());
}
