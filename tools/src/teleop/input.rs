//! The teleop input: the operator stream's receiver on a socket of its own, turning what it
//! accepts into rt-core's targets. [`TeleopInput`] is the logic without the socket or the clock
//! (a datagram in, the answer, the target and the lines out); [`spawn_input`] is its thread.

use bridge::crypto::Psk;
use bridge::operator::{Event, Receiver, ReceiverSettings};
use franka_facts::kinematics::{pose_to_array, Pose};
use rt_core::frames::TeleopTarget;
use std::collections::BTreeMap;
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering::Relaxed};
use std::sync::mpsc;
use std::sync::Arc;
use std::time::Duration;

/// An alarm (a refused stream) is said again at most this often while it lasts, ns.
const ALARM_EVERY_NS: u64 = 1_000_000_000;

/// The teleop input as it ran.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct InputSummary {
    /// Where it listened.
    pub listen: String,
    /// Poses accepted (authenticated, fresh, in order), whoever sent them.
    pub accepted: u64,
    /// Of those, the ones handed to rt-core as targets (the owner's, enable held).
    pub commands: u64,
    /// Holds handed to rt-core (the owner released its enable switch).
    pub holds: u64,
    /// Poses of a stream that did not own the arm, refused (each an alarm).
    pub refused_not_owner: u64,
    /// Poses too old on arrival (older than `max-age`), refused.
    pub stale: u64,
    /// Datagrams dropped, by reason.
    pub drops: BTreeMap<String, u64>,
    /// Handshakes that kept a stream.
    pub streams_opened: u64,
    /// Hellos answered with a stateless challenge.
    pub challenges: u64,
    /// Times the arm changed owner.
    pub ownership_changes: u64,
    /// Times the stream stopped (nothing for 100 ms) while rt-core ran.
    pub stops: u64,
    /// Targets iceoryx2 could not take.
    pub publish_failures: u64,
    /// Answers the socket could not send.
    pub send_errors: u64,
}

/// What one datagram made.
#[derive(Debug, Default)]
pub struct Step {
    /// The answer, to the datagram's sender.
    pub reply: Option<Vec<u8>>,
    /// The target for rt-core.
    pub target: Option<TeleopTarget>,
    /// Lines for the log (and the status line, the recording).
    pub lines: Vec<String>,
}

/// The teleop input's logic.
#[derive(Debug)]
pub struct TeleopInput {
    rx: Receiver,
    seq: u64,
    live_until_ns: Option<u64>,
    holding: bool,
    alarm_said_ns: Option<u64>,
    stale_said: u64,
    stops: u64,
}

fn id(s: u64) -> String {
    format!("{s:016x}")
}

impl TeleopInput {
    /// An input for streams under `psk`.
    pub fn new(psk: Psk, s: ReceiverSettings) -> Result<Self, bridge::crypto::RandomError> {
        Ok(Self {
            rx: Receiver::new(psk, s)?,
            seq: 0,
            live_until_ns: None,
            holding: false,
            alarm_said_ns: None,
            stale_said: 0,
            stops: 0,
        })
    }

    fn target_at(&mut self, p: &bridge::operator::OperatorPose, made_ns: u64) -> TeleopTarget {
        let [x, y, z, w] = p.orientation;
        let rot = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
        let pose = Pose::from_parts(nalgebra::Translation3::new(p.position[0], p.position[1], p.position[2]), rot);
        self.seq += 1;
        TeleopTarget::cartesian(self.seq, made_ns, pose_to_array(&pose))
    }

    /// One datagram from `from` at `now_ns` (`CLOCK_MONOTONIC`, rt-core's clock).
    pub fn on_datagram(&mut self, d: &[u8], from: SocketAddr, now_ns: u64) -> Step {
        let (reply, event) = self.rx.handle(d, from, now_ns);
        let mut step = Step { reply, ..Step::default() };
        match event {
            None => {}
            Some(Event::StreamUp { stream_id, peer, offset_ns, rtt_ns }) => step.lines.push(format!(
                "operator stream {} from {peer}: handshake done (its clock {:+.3} ms from ours, round trip {:.3} ms)",
                id(stream_id),
                offset_ns as f64 / 1e6,
                rtt_ns as f64 / 1e6
            )),
            Some(Event::OwnerChanged { stream_id, previous, pose, made_ns }) => {
                step.lines.push(match previous {
                    None => format!("operator stream {} owns the arm: the arm follows", id(stream_id)),
                    Some(p) => format!(
                        "operator stream {} owns the arm (stream {} was silent past the owner time-out): the arm follows",
                        id(stream_id),
                        id(p)
                    ),
                });
                step.target = Some(self.target_at(&pose, made_ns));
                self.follow(now_ns, &mut step, true);
            }
            Some(Event::Command { pose, made_ns, .. }) => {
                step.target = Some(self.target_at(&pose, made_ns));
                self.follow(now_ns, &mut step, false);
            }
            Some(Event::Hold { stream_id, made_ns }) => {
                self.seq += 1;
                step.target = Some(TeleopTarget::hold(self.seq, made_ns));
                if !self.holding {
                    self.holding = true;
                    step.lines
                        .push(format!("operator stream {} released its enable switch: the arm holds", id(stream_id)));
                }
                self.live_until_ns = Some(now_ns + super::STOPPED_AFTER.as_nanos() as u64);
            }
            // said at most once every ALARM_EVERY_NS (counted every time)
            Some(Event::Refused { stream_id, owner })
                if self.alarm_said_ns.is_none_or(|t| now_ns.saturating_sub(t) >= ALARM_EVERY_NS) =>
            {
                self.alarm_said_ns = Some(now_ns);
                let why = match owner {
                    Some(o) => format!("stream {} owns the arm", id(o)),
                    None => "its enable switch must be released and pressed again to take the arm".into(),
                };
                step.lines.push(format!(
                    "ALARM: operator stream {} refused: {why} ({} poses refused so far)",
                    id(stream_id),
                    self.rx.counters().refused_not_owner
                ));
            }
            Some(Event::Refused { .. }) => {}
        }
        step
    }

    /// The arm follows the owner again: say so when it did not (a hold or a stop before).
    fn follow(&mut self, now_ns: u64, step: &mut Step, announced: bool) {
        if self.holding {
            step.lines.push("the operator's enable switch is held again: the arm follows".into());
        } else if self.live_until_ns.is_none() && !announced {
            step.lines.push("the operator stream is live again: the arm follows".into());
        }
        self.holding = false;
        self.live_until_ns = Some(now_ns + super::STOPPED_AFTER.as_nanos() as u64);
    }

    /// Time passing: the clock probes due (to send) and what to say (a stream that stopped, stale
    /// poses refused).
    pub fn on_tick(&mut self, now_ns: u64, out: &mut Vec<(SocketAddr, Vec<u8>)>) -> Vec<String> {
        self.rx.poll(now_ns, out);
        let mut lines = Vec::new();
        if self.live_until_ns.is_some_and(|t| now_ns > t) {
            self.live_until_ns = None;
            self.holding = false;
            self.stops += 1;
            lines.push("the operator stream stopped: the arm holds (rt-core's watchdog)".into());
        }
        let stale = self.rx.counters().drops.get(bridge::drops::DropReason::Stale);
        if stale > self.stale_said && self.alarm_said_ns.is_none_or(|t| now_ns.saturating_sub(t) >= ALARM_EVERY_NS) {
            lines.push(format!(
                "warning: {} operator datagrams refused as stale so far (older than max-age on arrival)",
                stale
            ));
            self.stale_said = stale;
            self.alarm_said_ns = Some(now_ns);
        }
        lines
    }

    /// Who owns the arm.
    pub fn owner(&self) -> Option<u64> {
        self.rx.owner()
    }

    /// The summary so far.
    pub fn summary(&self, listen: &str) -> InputSummary {
        let c = self.rx.counters();
        InputSummary {
            listen: listen.to_string(),
            accepted: c.poses,
            commands: c.commands,
            holds: c.holds,
            refused_not_owner: c.refused_not_owner,
            stale: c.drops.get(bridge::drops::DropReason::Stale),
            drops: rt_core::link::DROP_REASON_NAMES.iter().zip(c.drops.0).map(|(n, v)| (n.to_string(), v)).collect(),
            streams_opened: c.streams_opened,
            challenges: c.challenges,
            ownership_changes: c.ownership_changes,
            stops: self.stops,
            publish_failures: 0,
            send_errors: 0,
        }
    }
}

/// The teleop input: takes the operator stream on `listen` and publishes what it accepts as
/// `TeleopTarget`s under `service_prefix`, until `stop`. Its lines go to `lines`.
pub fn spawn_input(
    listen: String,
    key: PathBuf,
    settings: ReceiverSettings,
    service_prefix: String,
    stop: Arc<AtomicBool>,
    lines: mpsc::Sender<(&'static str, String)>,
) -> anyhow::Result<std::thread::JoinHandle<InputSummary>> {
    let psk = bridge::keyfile::load(&key)?;
    let mut input = TeleopInput::new(psk, settings)?;
    let sock =
        UdpSocket::bind(&listen).map_err(|e| anyhow::anyhow!("cannot listen for the operator on {listen}: {e}"))?;
    // short: the clock probes and the stop are looked at between datagrams
    sock.set_read_timeout(Some(Duration::from_millis(5)))?;
    let say = move |l: String| {
        // the launcher's line channel ends only when the launcher does: nothing left to tell
        let _ = lines.send(("operator", l));
    };
    say(format!(
        "listening for the operator stream on {listen} (poses older than {} ms refused, owner time-out {} ms)",
        settings.max_age_ns / 1_000_000,
        settings.owner_timeout_ns / 1_000_000
    ));
    Ok(std::thread::spawn(move || {
        let names = rt_core::ipc::ServiceNames::new(&service_prefix);
        let publisher = rt_core::ipc::create_node("twinsync-teleop")
            .and_then(|node| rt_core::ipc::target_publisher(&node, &names).map(|p| (node, p)));
        let (_node, publisher) = match publisher {
            Ok(p) => p,
            Err(e) => {
                say(format!("error: cannot publish targets: {e}"));
                return input.summary(&listen);
            }
        };
        let (mut publish_failures, mut send_errors) = (0u64, 0u64);
        let mut buf = [0u8; 2048];
        let mut out = Vec::new();
        while !stop.load(Relaxed) {
            if let Ok((n, from)) = sock.recv_from(&mut buf) {
                let step = input.on_datagram(&buf[..n], from, franka_facts::clock::monotonic_ns());
                if let Some(t) = step.target {
                    if rt_core::ipc::send_copy(&publisher, t).is_err() {
                        publish_failures += 1;
                    }
                }
                if let Some(r) = step.reply {
                    if sock.send_to(&r, from).is_err() {
                        send_errors += 1;
                    }
                }
                step.lines.into_iter().for_each(&say);
            }
            for l in input.on_tick(franka_facts::clock::monotonic_ns(), &mut out) {
                say(l);
            }
            for (to, d) in out.drain(..) {
                if sock.send_to(&d, to).is_err() {
                    send_errors += 1;
                }
            }
        }
        InputSummary { publish_failures, send_errors, ..input.summary(&listen) }
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use bridge::operator::{OperatorPose, Sender};

    const MS: u64 = 1_000_000;

    fn pose(t: u64, enabled: bool) -> OperatorPose {
        OperatorPose { sent_ns: t, position: [0.4, 0.0, 0.5], orientation: [0.0, 0.0, 0.0, 1.0], enabled }
    }

    fn connect(input: &mut TeleopInput, from: SocketAddr, now: u64) -> Sender {
        let mut tx = Sender::new(Psk::from_bytes([3; 32]), now).expect("random");
        let hello = tx.poll(now).expect("seal").expect("hello");
        let challenge = input.on_datagram(&hello, from, now).reply.expect("challenge");
        let confirm = tx.handle(&challenge, now).expect("genuine").0.expect("confirm");
        let accept = input.on_datagram(&confirm, from, now).reply.expect("accept");
        tx.handle(&accept, now).expect("genuine");
        tx
    }

    #[test]
    fn the_owners_poses_become_targets_on_rt_cores_clock_a_release_a_hold_and_a_rival_an_alarm() {
        let mut input = TeleopInput::new(Psk::from_bytes([3; 32]), ReceiverSettings::default()).expect("random");
        let (a_addr, b_addr) = ("127.0.0.1:1".parse().expect("addr"), "127.0.0.1:2".parse().expect("addr"));
        let mut a = connect(&mut input, a_addr, 0);
        let mut b = connect(&mut input, b_addr, 0);
        let d = a.seal_pose(&pose(10 * MS, true)).expect("seal").expect("pose");
        let s = input.on_datagram(&d, a_addr, 12 * MS);
        let t = s.target.expect("a target");
        assert_eq!(t.stamp_ns, 10 * MS, "stamped with the sender's time, not the arrival");
        assert_eq!(t.mode, rt_core::frames::TargetMode::Cartesian as u32);
        assert!(s.lines.iter().any(|l| l.contains("owns the arm: the arm follows")), "{:?}", s.lines);
        let d = b.seal_pose(&pose(13 * MS, true)).expect("seal").expect("pose");
        let s = input.on_datagram(&d, b_addr, 14 * MS);
        assert!(s.target.is_none(), "a rival moves nothing");
        assert!(s.lines.iter().any(|l| l.starts_with("ALARM: operator stream")), "{:?}", s.lines);
        let d = a.seal_pose(&pose(20 * MS, false)).expect("seal").expect("pose");
        let s = input.on_datagram(&d, a_addr, 21 * MS);
        assert_eq!(s.target.map(|t| t.mode), Some(rt_core::frames::TargetMode::Hold as u32));
        assert!(s.lines.iter().any(|l| l.contains("released its enable switch: the arm holds")));
        let mut out = Vec::new();
        let lines = input.on_tick(200 * MS, &mut out);
        assert!(lines.iter().any(|l| l.contains("stopped: the arm holds")), "{lines:?}");
        let sum = input.summary("x");
        assert_eq!((sum.accepted, sum.commands, sum.holds, sum.refused_not_owner, sum.stops), (3, 1, 1, 1, 1));
        assert_eq!(sum.streams_opened, 2);
    }
}
