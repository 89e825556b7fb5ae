//! The simulated Franka Emika Panda world of twinsync: a plain, deterministic library that
//! depends only on `franka-facts`, the arm's own facts.
//!
//! - [`world`]: the arm behind its motion generators, with the Panda's limits and reflexes (both
//!   from `franka-facts`, as are its kinematics); [`gravity`]: the measured torques' model;
//! - the motion it is asked to make is not here but in the `motion` crate, which the real arm's
//!   sessions use as well;
//! - [`clock`]: the virtual clock and real-time pacing; [`faults`]: fault injection;
//! - [`fci`]: the arm's network interface (FCI protocol version 5, its wire format from
//!   `franka-facts`) served by the simulated arm.
//!
//! # Examples
//! ```
//! use sim_backend::world::{Command, SimConfig, SimPanda};
//! let q = franka_facts::limits::Q_HOME_RAD;
//! let mut arm = SimPanda::new(SimConfig { start_q_rad: q, ..SimConfig::default() });
//! arm.step(Some(&Command::JointPositions(q)));
//! assert!(arm.state().reflex.is_none());
//! ```
#![warn(missing_docs)]

pub mod clock;
pub mod faults;
pub mod fci;
pub mod gravity;
pub mod world;
