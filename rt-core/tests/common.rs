//! Helpers shared by rt-core's integration tests.
#![allow(dead_code)]

use rt_core::backend::{BackendError, RobotBackend, RunReport};
use rt_core::frames::JointFrame;
use rt_core::ports::{MemorySink, TargetInput};
use rt_core::sim::{SimBackend, SimBackendConfig};
use rt_core::stats::TickShared;
use rt_core::tick::{ControlTick, TickConfig};
use sim_backend::faults::FaultPlan;
use sim_backend::world::SimConfig;
use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

/// The project's test data folder.
pub fn testdata(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../testdata").join(name)
}

/// A fresh temporary folder for one test, removed when dropped: hold it as long as its files
/// are used.
#[must_use = "the folder is removed when this is dropped"]
pub fn temp_dir(test: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("rt-core-{test}-")).tempdir().expect("temp dir")
}

/// Result of a virtual-clock run.
#[derive(Debug)]
pub struct Run {
    pub frames: Vec<JointFrame>,
    pub result: Result<RunReport, BackendError>,
    pub shared: Arc<TickShared>,
}

/// Runs `ticks` ticks on the virtual clock from `start_q`, frames kept in memory.
pub fn run_virtual<I: TargetInput>(
    seed: u64,
    start_q: [f64; 7],
    ticks: u64,
    input: I,
    faults: FaultPlan,
    cfg: TickConfig,
) -> Run {
    let shared = TickShared::new();
    let cfg = TickConfig { duration_ns: ticks * 1_000_000, ..cfg };
    let mut tick = ControlTick::new(
        cfg,
        MemorySink::with_capacity(ticks as usize + 1),
        input,
        shared.clone(),
        Arc::new(AtomicBool::new(false)),
    );
    let mut backend = SimBackend::new(SimBackendConfig {
        world: SimConfig { seed, start_q_rad: start_q, ..SimConfig::default() },
        faults,
        ..SimBackendConfig::default()
    });
    let result = backend.run(&mut tick);
    Run { frames: tick.into_sink().into_frames(), result, shared }
}

/// The frames as one byte string.
pub fn bytes(frames: &[JointFrame]) -> Vec<u8> {
    frames.iter().flat_map(|f| f.to_bytes()).collect()
}
