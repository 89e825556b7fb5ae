//! The tick never allocates: a counting global allocator watches the real-time thread over
//! 10,000 ticks after warm-up (dora-rs and copper-rs guard their hot paths the same way).
//!
//! The whole loop is counted: the simulated arm's cycle, the tick, the rate limiter and the sink.
//! iceoryx2's own publish makes one small heap allocation per loan (its single-threaded `Rc`
//! around the loaned chunk's shared state); that test measures and pins it separately.

mod common;
use rt_core::backend::{RobotBackend, RobotState, Tick, TickOutput, TickTiming};
use rt_core::frame_log::{QueueSink, WhenFull};
use rt_core::ipc::{self, IpcFrameSink, IpcTargets, ServiceNames};
use rt_core::ports::{FrameSink, MemorySink, NullSink, StreamTargets, TargetInput};
use rt_core::sim::{SimBackend, SimBackendConfig};
use rt_core::stats::TickShared;
use rt_core::tick::{ControlTick, TickConfig};
use sim_backend::world::SimConfig;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering::Relaxed};
use std::sync::Arc;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
    static BYTES: Cell<u64> = const { Cell::new(0) };
}
static ANY: AtomicU64 = AtomicU64::new(0);

// SAFETY: forwards to the system allocator; the bookkeeping touches only const-initialised
// thread-locals, which never allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCS.with(|a| a.set(a.get() + 1));
            BYTES.with(|b| b.set(b.get() + layout.size() as u64));
            ANY.fetch_add(1, Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCS.with(|a| a.set(a.get() + 1));
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

const WARMUP: u64 = 1_000;
const MEASURED: u64 = 10_000;

/// Wraps a tick and counts this thread's allocations from tick WARMUP to WARMUP + MEASURED,
/// including the backend's work between ticks.
struct Watch<T: Tick> {
    inner: T,
    n: u64,
}

impl<T: Tick> Tick for Watch<T> {
    fn on_state(&mut self, state: &RobotState, timing: &TickTiming) -> TickOutput {
        if self.n == WARMUP {
            ALLOCS.with(|a| a.set(0));
            BYTES.with(|b| b.set(0));
            COUNTING.with(|c| c.set(true));
        }
        let out = self.inner.on_state(state, timing);
        self.n += 1;
        if self.n == WARMUP + MEASURED {
            COUNTING.with(|c| c.set(false));
        }
        out
    }
}

/// Allocations (count, bytes) over the measured window of a virtual-clock run.
fn count<S: FrameSink, I: TargetInput>(sink: S, input: I, start_q: [f64; 7]) -> (u64, u64) {
    let cfg = TickConfig { duration_ns: (WARMUP + MEASURED) * 1_000_000, ..TickConfig::default() };
    let tick = ControlTick::new(cfg, sink, input, TickShared::new(), Arc::new(AtomicBool::new(false)));
    let mut watch = Watch { inner: tick, n: 0 };
    let mut backend = SimBackend::new(SimBackendConfig {
        world: SimConfig { start_q_rad: start_q, ..SimConfig::default() },
        ..SimBackendConfig::default()
    });
    let report = backend.run(&mut watch).expect("clean run");
    assert_eq!(report.states_delivered, WARMUP + MEASURED);
    (ALLOCS.with(Cell::get), BYTES.with(Cell::get))
}

#[test]
fn the_loop_never_allocates_in_joint_mode() {
    let stream =
        motion::operator::star_session(2, &motion::operator::StarConfig { duration_s: 12.0, ..Default::default() })
            .expect("star");
    let (n, bytes) = count(
        MemorySink::with_capacity((WARMUP + MEASURED) as usize),
        StreamTargets::new(stream.cursor()),
        stream.start_q_rad,
    );
    assert_eq!((n, bytes), (0, 0), "the joint-mode loop allocated {n} times ({bytes} bytes) in {MEASURED} ticks");
}

#[test]
fn the_loop_never_allocates_into_the_recordings_queue_even_when_it_is_full() {
    // `--record` on the real-time clock: the frames go to the writer's queue. Nobody drains it
    // here, so after 4,096 frames every push finds it full and is counted.
    let stream =
        motion::operator::star_session(3, &motion::operator::StarConfig { duration_s: 12.0, ..Default::default() })
            .expect("star");
    let (sink, queue) = QueueSink::new(4096, WhenFull::Count);
    let probe = sink.clone();
    let (n, bytes) = count(sink, StreamTargets::new(stream.cursor()), stream.start_q_rad);
    assert_eq!((n, bytes), (0, 0), "the loop with the recording's queue allocated {n} times ({bytes} bytes)");
    assert_eq!(queue.len(), 4096);
    assert_eq!(probe.dropped(), WARMUP + MEASURED - 4096);
}

#[test]
fn the_loop_never_allocates_in_cartesian_mode() {
    let r = motion::replay::load_ee_path_replay(&common::testdata("unimore-symbol17-rec0-6s.csv"), &Default::default())
        .expect("path");
    let (n, bytes) = count(NullSink, StreamTargets::new(r.stream.cursor()), r.stream.start_q_rad);
    assert_eq!((n, bytes), (0, 0), "the Cartesian-mode loop allocated {n} times ({bytes} bytes) in {MEASURED} ticks");
}

#[test]
fn iceoryx2_publish_costs_one_small_allocation_per_frame_and_nothing_else_allocates() {
    let names = ServiceNames::new(&format!("test-alloc-{}", std::process::id()));
    let node = ipc::create_node("alloc-test").expect("node");
    let sink = IpcFrameSink::new(&node, &names).expect("publisher");
    let targets = IpcTargets::new(&node, &names).expect("subscriber");
    let _reader = ipc::frame_subscriber(&node, &names, 16).expect("a subscriber, so frames are delivered");
    let (n, bytes) = count(sink, targets, franka_facts::limits::Q_HOME_RAD);
    // One `Rc` per loan inside iceoryx2 (SampleMutUninit's shared chunk state); `send_copy` loans
    // the same way, so it cannot avoid it. glibc serves it from the thread cache: no lock, no
    // syscall. If this starts failing because iceoryx2 stopped allocating, celebrate and update
    // docs/benchmarks.md.
    assert_eq!(n, MEASURED, "allocations in {MEASURED} published ticks ({bytes} bytes)");
    assert!(bytes / n <= 64, "{} bytes per allocation", bytes / n);
}
