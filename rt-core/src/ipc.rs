//! iceoryx2 services of twinsync: names, settings shared by every process, dead-node cleanup,
//! and the ports the tick uses.
//!
//! Every service has safe overflow on and publishers use `DiscardData`, so a slow, stalled or
//! killed subscriber can never stall the tick. Service names start with a prefix (default
//! `twinsync`) so parallel tests and sessions never collide.

use crate::frames::{JointFrame, RtStats, TeleopTarget};
use crate::link::{LinkFeedback, LinkStats, SamplingPlan, TwinPrediction};
use crate::ports::{FrameSink, PublishError, TargetInput};
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::Subscriber;
use iceoryx2::prelude::PortFactory as _;
use iceoryx2::prelude::*;
use iceoryx2::service::port_factory::publish_subscribe::PortFactory;

/// Most frames a subscriber can buffer.
pub const FRAME_BUFFER_MAX: usize = 1024;

/// A failure to set up IPC (not on the real-time path).
#[derive(Debug, thiserror::Error)]
#[error("iceoryx2: cannot {action} `{name}`: {detail}")]
pub struct IpcError {
    /// What was attempted.
    pub action: &'static str,
    /// Service or node name.
    pub name: String,
    /// iceoryx2's error.
    pub detail: String,
}

fn err(action: &'static str, name: &str, e: impl core::fmt::Debug) -> IpcError {
    IpcError { action, name: name.to_string(), detail: format!("{e:?}") }
}

/// The service names of one twinsync deployment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ServiceNames {
    prefix: String,
}

impl ServiceNames {
    /// Names under `prefix` (e.g. `twinsync`, or a per-test prefix).
    pub fn new(prefix: &str) -> Self {
        Self { prefix: prefix.trim_end_matches('/').to_string() }
    }

    /// The prefix.
    pub fn prefix(&self) -> &str {
        &self.prefix
    }

    /// Joint frames, 1 kHz, from rt-core.
    pub fn joint_frames(&self) -> String {
        format!("{}/rt/joint_frames", self.prefix)
    }

    /// Operator targets, to rt-core.
    pub fn teleop_targets(&self) -> String {
        format!("{}/rt/teleop_targets", self.prefix)
    }

    /// Loop health, about 1 Hz, from rt-core.
    pub fn rt_stats(&self) -> String {
        format!("{}/rt/stats", self.prefix)
    }

    /// Sampling plans, from the agent to the bridge device.
    pub fn sampling_plans(&self) -> String {
        format!("{}/link/plans", self.prefix)
    }

    /// What the bridge sent and what the twin reported, from the bridge device to the agent.
    pub fn link_feedback(&self) -> String {
        format!("{}/link/feedback", self.prefix)
    }

    /// The twin's predictions (feedback mode `predictions`), from the bridge device to the agent.
    pub fn twin_predictions(&self) -> String {
        format!("{}/link/predictions", self.prefix)
    }

    /// The link's health, 20 Hz, from the bridge device.
    pub fn link_stats(&self) -> String {
        format!("{}/link/stats", self.prefix)
    }

    /// Samples the twin accepted, from the twin endpoint (when it publishes them).
    pub fn sample_arrivals(&self) -> String {
        format!("{}/twin/arrivals", self.prefix)
    }
}

impl Default for ServiceNames {
    fn default() -> Self {
        Self::new("twinsync")
    }
}

/// Removes what dead nodes (killed processes) left behind; returns how many were cleaned.
pub fn cleanup_dead_nodes() -> usize {
    let mut cleaned = 0;
    let _ = Node::<ipc::Service>::list(Config::global_config(), |state| {
        if let NodeState::<ipc::Service>::Dead(view) = state {
            if view.try_remove_stale_resources().is_ok() {
                cleaned += 1;
            }
        }
        CallbackProgression::Continue
    });
    cleaned
}

/// A node for this thread (iceoryx2's `ipc::Service` is single-threaded), after cleaning up
/// dead nodes. Signal handling stays with the application.
pub fn create_node(name: &str) -> Result<Node<ipc::Service>, IpcError> {
    cleanup_dead_nodes();
    let node_name: NodeName = name.try_into().map_err(|e| err("name node", name, e))?;
    NodeBuilder::new()
        .name(&node_name)
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<ipc::Service>()
        .map_err(|e| err("create node", name, e))
}

fn service_name(name: &str) -> Result<ServiceName, IpcError> {
    name.try_into().map_err(|e| err("name service", name, e))
}

/// Capacities of one service. Every twinsync service also has safe overflow on and room for 32
/// nodes, so every process opens it with the same settings.
struct Capacity {
    publishers: usize,
    subscribers: usize,
    history: usize,
    buffer: usize,
}

fn open_service<T: core::fmt::Debug + ZeroCopySend>(
    node: &Node<ipc::Service>,
    name: &str,
    c: Capacity,
) -> Result<PortFactory<ipc::Service, T, ()>, IpcError> {
    node.service_builder(&service_name(name)?)
        .publish_subscribe::<T>()
        .max_publishers(c.publishers)
        .max_subscribers(c.subscribers)
        .max_nodes(32)
        .history_size(c.history)
        .subscriber_max_buffer_size(c.buffer)
        .enable_safe_overflow(true)
        .open_or_create()
        .map_err(|e| err("open service", name, e))
}

/// The joint-frame service (created or opened with the settings every process shares).
pub fn joint_frame_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, JointFrame, ()>, IpcError> {
    let c = Capacity { publishers: 2, subscribers: 16, history: 0, buffer: FRAME_BUFFER_MAX };
    open_service(node, &names.joint_frames(), c)
}

/// The teleop-target service.
pub fn teleop_target_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, TeleopTarget, ()>, IpcError> {
    open_service(node, &names.teleop_targets(), Capacity { publishers: 4, subscribers: 4, history: 0, buffer: 16 })
}

/// The loop-health service; late subscribers get the last publication.
pub fn rt_stats_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, RtStats, ()>, IpcError> {
    open_service(node, &names.rt_stats(), Capacity { publishers: 2, subscribers: 16, history: 1, buffer: 4 })
}

/// The sampling-plan service.
pub fn sampling_plan_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, SamplingPlan, ()>, IpcError> {
    open_service(node, &names.sampling_plans(), Capacity { publishers: 2, subscribers: 8, history: 0, buffer: 256 })
}

/// The link-feedback service (a segment a millisecond at the Baseline: room for a second of it).
pub fn link_feedback_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, LinkFeedback, ()>, IpcError> {
    open_service(node, &names.link_feedback(), Capacity { publishers: 2, subscribers: 8, history: 0, buffer: 4096 })
}

/// The twin-prediction service.
pub fn twin_prediction_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, TwinPrediction, ()>, IpcError> {
    open_service(node, &names.twin_predictions(), Capacity { publishers: 2, subscribers: 8, history: 0, buffer: 256 })
}

/// The link-health service; late subscribers get the last publication.
pub fn link_stats_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, LinkStats, ()>, IpcError> {
    open_service(node, &names.link_stats(), Capacity { publishers: 2, subscribers: 16, history: 1, buffer: 16 })
}

/// The twin's accepted samples (a burst of sessions fits the buffer).
pub fn sample_arrival_service(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<PortFactory<ipc::Service, crate::link::SampleArrival, ()>, IpcError> {
    open_service(node, &names.sample_arrivals(), Capacity { publishers: 2, subscribers: 8, history: 0, buffer: 4096 })
}

/// A publisher of this crate's services (what [`publisher`] makes).
pub type IpcPublisher<T> = Publisher<ipc::Service, T, ()>;

/// A publisher that never blocks (`DiscardData`) on a service opened by `service`.
pub fn publisher<T: core::fmt::Debug + ZeroCopySend>(
    factory: &PortFactory<ipc::Service, T, ()>,
    name: &str,
) -> Result<Publisher<ipc::Service, T, ()>, IpcError> {
    factory
        .publisher_builder()
        .backpressure_strategy(BackpressureStrategy::DiscardData)
        .create()
        .map_err(|e| err("publish to", name, e))
}

/// A subscriber buffering up to `buffer` samples (at most the service's buffer).
pub fn subscriber<T: core::fmt::Debug + ZeroCopySend>(
    factory: &PortFactory<ipc::Service, T, ()>,
    name: &str,
    buffer: usize,
) -> Result<Subscriber<ipc::Service, T, ()>, IpcError> {
    let max = factory.static_config().subscriber_max_buffer_size();
    factory.subscriber_builder().buffer_size(buffer.clamp(1, max)).create().map_err(|e| err("subscribe to", name, e))
}

/// A subscriber to one of twinsync's services.
pub type IpcSubscriber<T> = Subscriber<ipc::Service, T, ()>;

/// What one [`drain`] took.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Drained {
    /// Messages handed on.
    pub received: usize,
    /// A receive failed, which ended the drain until the next poll: the caller counts it.
    pub failed: bool,
}

/// Hands up to `max` messages waiting on `sub` to `each`, oldest first. A failed receive ends
/// the drain and is said in the result, never swallowed. The one drain of every process that
/// polls iceoryx2 (the agent, the bridge device, the recorder).
pub fn drain<T: core::fmt::Debug + ZeroCopySend>(
    sub: &IpcSubscriber<T>,
    max: usize,
    mut each: impl FnMut(&T),
) -> Drained {
    let mut d = Drained::default();
    while d.received < max {
        match sub.receive() {
            Ok(Some(m)) => {
                d.received += 1;
                each(m.payload());
            }
            Ok(None) => break,
            Err(_) => {
                d.failed = true;
                break;
            }
        }
    }
    d
}

/// Publishes one sample; a failure is returned, never waited on.
pub fn send_copy<T: core::fmt::Debug + ZeroCopySend + Copy>(
    publisher: &Publisher<ipc::Service, T, ()>,
    value: T,
) -> Result<(), PublishError> {
    let sample = publisher.loan_uninit().map_err(|_| PublishError::Loan)?;
    sample.write_payload(value).send().map(|_| ()).map_err(|_| PublishError::Send)
}

/// A subscriber to joint frames buffering up to `buffer` frames (at most [`FRAME_BUFFER_MAX`]).
pub fn frame_subscriber(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
    buffer: usize,
) -> Result<Subscriber<ipc::Service, JointFrame, ()>, IpcError> {
    joint_frame_service(node, names)?
        .subscriber_builder()
        .buffer_size(buffer.clamp(1, FRAME_BUFFER_MAX))
        .create()
        .map_err(|e| err("subscribe to", &names.joint_frames(), e))
}

/// A publisher of teleop targets (for operators, tools and tests).
pub fn target_publisher(
    node: &Node<ipc::Service>,
    names: &ServiceNames,
) -> Result<Publisher<ipc::Service, TeleopTarget, ()>, IpcError> {
    teleop_target_service(node, names)?
        .publisher_builder()
        .backpressure_strategy(BackpressureStrategy::DiscardData)
        .create()
        .map_err(|e| err("publish to", &names.teleop_targets(), e))
}

/// The tick's frame publisher: `loan_uninit` → `write_payload` → `send`, never blocking.
#[derive(Debug)]
pub struct IpcFrameSink {
    publisher: Publisher<ipc::Service, JointFrame, ()>,
}

impl IpcFrameSink {
    /// A publisher on the joint-frame service.
    pub fn new(node: &Node<ipc::Service>, names: &ServiceNames) -> Result<Self, IpcError> {
        let publisher = joint_frame_service(node, names)?
            .publisher_builder()
            .backpressure_strategy(BackpressureStrategy::DiscardData)
            .max_loaned_samples(2)
            .create()
            .map_err(|e| err("publish to", &names.joint_frames(), e))?;
        Ok(Self { publisher })
    }
}

impl FrameSink for IpcFrameSink {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        let sample = self.publisher.loan_uninit().map_err(|_| PublishError::Loan)?;
        sample.write_payload(*frame).send().map(|_| ()).map_err(|_| PublishError::Send)
    }
}

/// The tick's target input: drains the subscriber and keeps the newest target.
#[derive(Debug)]
pub struct IpcTargets {
    subscriber: Subscriber<ipc::Service, TeleopTarget, ()>,
    receive_errors: u64,
}

impl IpcTargets {
    /// A subscriber on the teleop-target service.
    pub fn new(node: &Node<ipc::Service>, names: &ServiceNames) -> Result<Self, IpcError> {
        let subscriber = teleop_target_service(node, names)?
            .subscriber_builder()
            .buffer_size(16)
            .create()
            .map_err(|e| err("subscribe to", &names.teleop_targets(), e))?;
        Ok(Self { subscriber, receive_errors: 0 })
    }

    /// Receives that failed (counted, never fatal).
    pub fn receive_errors(&self) -> u64 {
        self.receive_errors
    }
}

impl TargetInput for IpcTargets {
    fn stamp_clock(&self) -> crate::ports::StampClock {
        crate::ports::StampClock::Monotonic
    }

    fn poll(&mut self, _elapsed_ns: u64) -> Option<TeleopTarget> {
        let mut newest = None;
        loop {
            match self.subscriber.receive() {
                Ok(Some(sample)) => newest = Some(*sample.payload()),
                Ok(None) => return newest,
                Err(_) => {
                    self.receive_errors += 1;
                    return newest;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drain_hands_on_at_most_max_oldest_first_and_then_the_rest() {
        let names = ServiceNames::new(&format!("test-drain-{}", std::process::id()));
        let node = create_node("drain-test").expect("node");
        let service = link_stats_service(&node, &names).expect("service");
        let sub = subscriber(&service, &names.link_stats(), 16).expect("subscriber");
        let publisher = publisher(&service, &names.link_stats()).expect("publisher");
        for seq in 1..=5 {
            send_copy(&publisher, LinkStats { seq, ..LinkStats::default() }).expect("sent");
        }
        let mut seen = Vec::new();
        let first = drain(&sub, 3, |s| seen.push(s.seq));
        assert_eq!(first, Drained { received: 3, failed: false });
        let rest = drain(&sub, usize::MAX, |s| seen.push(s.seq));
        assert_eq!(rest, Drained { received: 2, failed: false });
        assert_eq!(seen, [1, 2, 3, 4, 5]);
        assert_eq!(drain(&sub, usize::MAX, |_| panic!("nothing is waiting")), Drained::default());
    }
}
