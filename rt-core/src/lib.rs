//! twinsync's hard real-time core.
//!
//! - [`frames`]: the IPC payloads (`JointFrame`, `TeleopTarget`, `RtStats`), defined once;
//! - [`backend`]: the contract (the backend owns the 1 kHz loop and calls the [`backend::Tick`]);
//! - `sim` (feature `sim`, on by default): the simulated Panda behind that contract; `franka`
//!   (feature `franka`): the Panda through libfranka-rs; `fr3` (feature `fr3`): the FR3
//!   through franka-rs; `arm`: what those two share. A build for the arm alone
//!   (`--no-default-features --features franka` or `fr3`) links no simulator; the motion
//!   sources it follows are the `motion` crate's either way;
//! - [`tick`]: the control tick; [`envelope`]: the workspace, jump and speed limits every target
//!   passes; [`limiter`]: rate limiting to the arm's limits;
//! - [`link`]: the agent's plans and the link's feedback and health, beside the frames;
//! - [`ipc`]: iceoryx2 services and ports; [`stats`]: loop statistics off the RT thread;
//! - [`rt`]: real-time setup; [`config`]: validated settings; [`session`]: a whole run;
//! - [`record`] and [`frame_log`]: `--record`'s frames CSV (written as the session runs).
//!
//! # Examples
//! A two-second star session on the virtual clock, frames kept in memory:
//! ```
//! use std::sync::{Arc, atomic::AtomicBool};
//! use rt_core::{backend::RobotBackend, ports::{MemorySink, StreamTargets}, sim::{SimBackend, SimBackendConfig},
//!     stats::TickShared, tick::{ControlTick, TickConfig}};
//! use motion::operator::{star_session, StarConfig};
//! let stream = star_session(1, &StarConfig { duration_s: 2.0, ..StarConfig::default() })?;
//! let cfg = TickConfig { duration_ns: 2_000_000_000, ..TickConfig::default() };
//! let mut tick = ControlTick::new(cfg, MemorySink::with_capacity(2000), StreamTargets::new(stream.cursor()),
//!     TickShared::new(), Arc::new(AtomicBool::new(false)));
//! let report = SimBackend::new(SimBackendConfig::default()).run(&mut tick)?;
//! assert_eq!(report.states_delivered, 2000);
//! assert_eq!(tick.sink().frames().len(), 2000);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

#[cfg(any(feature = "franka", feature = "fr3"))]
pub mod arm;
pub mod backend;
pub mod cli;
pub mod config;
pub mod envelope;
#[cfg(feature = "fr3")]
pub mod fr3;
pub mod frame_log;
pub mod frames;
#[cfg(feature = "franka")]
pub mod franka;
pub mod ipc;
pub mod limiter;
pub mod link;
pub mod ports;
pub mod record;
pub mod recording_source;
pub mod robot_config;
pub mod rt;
pub mod session;
pub mod session_config;
pub mod signals;
#[cfg(feature = "sim")]
pub mod sim;
pub mod stats;
pub mod tick;
