//! Where frames go and where targets come from, as seen by the tick: small traits so the same
//! tick runs against iceoryx2 in production and against memory in tests.

use crate::frames::{FramesDigest, JointFrame, TeleopTarget};
use franka_facts::kinematics::pose_to_array;
use motion::targets::{Target, TargetCursor};

/// Why a frame was not published. `Copy`, no strings: produced on the real-time path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PublishError {
    /// No sample could be loaned (all in use).
    Loan,
    /// The sample could not be delivered.
    Send,
    /// A bounded sink is full.
    Full,
}

/// Receives every frame. Contract: RT-safe (no blocking, no locks, no logging).
pub trait FrameSink {
    /// Hands one frame on.
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError>;
}

/// Drops every frame.
#[derive(Debug, Default, Clone, Copy)]
pub struct NullSink;

impl FrameSink for NullSink {
    fn publish(&mut self, _frame: &JointFrame) -> Result<(), PublishError> {
        Ok(())
    }
}

/// Keeps frames in memory up to a capacity fixed at creation (never reallocates).
#[derive(Debug, Clone)]
pub struct MemorySink {
    frames: Vec<JointFrame>,
    dropped: u64,
}

impl MemorySink {
    /// A sink for up to `capacity` frames.
    pub fn with_capacity(capacity: usize) -> Self {
        Self { frames: Vec::with_capacity(capacity), dropped: 0 }
    }

    /// The frames kept.
    pub fn frames(&self) -> &[JointFrame] {
        &self.frames
    }

    /// Frames refused because the sink was full.
    pub fn dropped(&self) -> u64 {
        self.dropped
    }

    /// Takes the frames out.
    pub fn into_frames(self) -> Vec<JointFrame> {
        self.frames
    }
}

impl FrameSink for MemorySink {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        if self.frames.len() == self.frames.capacity() {
            self.dropped += 1;
            return Err(PublishError::Full);
        }
        self.frames.push(*frame);
        Ok(())
    }
}

/// Keeps only the digest of the frames (the virtual clock's: its sessions are compared by it).
#[derive(Debug, Clone, Copy, Default)]
pub struct DigestSink {
    digest: FramesDigest,
    frames: u64,
}

impl DigestSink {
    /// The digest of the frames so far, and how many there were.
    pub fn digest(&self) -> (u64, u64) {
        (self.digest.value(), self.frames)
    }
}

impl FrameSink for DigestSink {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        self.digest.add(frame);
        self.frames += 1;
        Ok(())
    }
}

/// Both sinks get every frame; the first error is reported.
impl<A: FrameSink, B: FrameSink> FrameSink for (A, B) {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        let a = self.0.publish(frame);
        let b = self.1.publish(frame);
        a.and(b)
    }
}

/// An optional sink: `None` takes every frame and keeps nothing.
impl<S: FrameSink> FrameSink for Option<S> {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        match self {
            Some(s) => s.publish(frame),
            None => Ok(()),
        }
    }
}

impl<S: FrameSink + ?Sized> FrameSink for &mut S {
    fn publish(&mut self, frame: &JointFrame) -> Result<(), PublishError> {
        (**self).publish(frame)
    }
}

/// The clock a [`TargetInput`]'s `stamp_ns` is on (the tick judges a target's age from it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StampClock {
    /// Session time, ns since the first tick (in-process sources).
    Elapsed,
    /// The host's `CLOCK_MONOTONIC` (targets from another process).
    Monotonic,
}

/// Supplies operator targets. Contract: RT-safe, never blocks.
pub trait TargetInput {
    /// The newest target that arrived since the last call, if any. `elapsed_ns` is the session
    /// time (ns since the first tick).
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget>;

    /// The clock of the targets' `stamp_ns`.
    fn stamp_clock(&self) -> StampClock {
        StampClock::Elapsed
    }

    /// Whether this input will never produce another target (a finished recording).
    fn exhausted(&self) -> bool {
        false
    }
}

/// No operator: the arm holds.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoTargets;

impl TargetInput for NoTargets {
    fn poll(&mut self, _elapsed_ns: u64) -> Option<TeleopTarget> {
        None
    }
}

/// Targets from a precomputed stream (operator or replay), issued on session time.
#[derive(Debug, Clone)]
pub struct StreamTargets<'a> {
    cursor: TargetCursor<'a>,
    seq: u64,
}

impl<'a> StreamTargets<'a> {
    /// Walks `cursor`.
    pub fn new(cursor: TargetCursor<'a>) -> Self {
        Self { cursor, seq: 0 }
    }
}

impl TargetInput for StreamTargets<'_> {
    fn poll(&mut self, elapsed_ns: u64) -> Option<TeleopTarget> {
        let t = self.cursor.poll(elapsed_ns)?;
        self.seq += 1;
        Some(match t.target {
            Target::Joint(q) => TeleopTarget::joint(self.seq, t.t_ns, q),
            Target::Cartesian(p) => TeleopTarget::cartesian(self.seq, t.t_ns, pose_to_array(&p)),
        })
    }

    fn exhausted(&self) -> bool {
        self.cursor.finished()
    }
}
