//! The simulated Franka Emika Panda world of twinsync: a plain, deterministic library that
//! depends only on `franka-facts`, the arm's own facts.
//!
//! - [`world`]: the arm behind its motion generators, with the Panda's limits and reflexes (both
//!   from `franka-facts`, as are its kinematics); [`gravity`]: the measured torques' model;
//! - [`operator`], [`replay`]: motion sources (the star-drawing operator, recorded trajectories);
//! - [`clock`]: the virtual clock and real-time pacing; [`faults`]: fault injection;
//! - [`fci`]: the arm's network interface (FCI protocol version 5, its wire format from
//!   `franka-facts`) served by the simulated arm.
//!
//! # Examples
//! ```
//! use sim_backend::{operator::{star_session, StarConfig}, targets::Target, world::{Command, SimConfig, SimPanda}};
//! let stream = star_session(1, &StarConfig { duration_s: 1.0, ..StarConfig::default() })?;
//! let mut arm = SimPanda::new(SimConfig { start_q_rad: stream.start_q_rad, ..SimConfig::default() });
//! arm.step(Some(&Command::JointPositions(stream.start_q_rad)));
//! assert!(arm.state().reflex.is_none());
//! assert!(matches!(stream.targets[0].target, Target::Joint(_)));
//! # Ok::<(), franka_facts::kinematics::IkError>(())
//! ```
#![warn(missing_docs)]

pub mod clock;
pub mod faults;
pub mod fci;
pub mod gravity;
pub mod operator;
pub mod replay;
pub mod series;
pub mod targets;
pub mod world;
