//! What twinsync knows of the Franka Emika Panda itself, apart from any simulation of it: the
//! simulator (`sim-backend`) and rt-core's adapter for the real arm both build on these, and the
//! 1 kHz tick needs nothing else of the arm.
//!
//! - [`limits`]: the published joint and Cartesian limits, the home pose, libfranka's margins;
//! - [`kinematics`]: the DH forward kinematics, Jacobian and inverse kinematics, [`kinematics::Pose`];
//! - [`model`]: the Panda or the FR3: each one's limits, protocol and kinematic URDF;
//! - [`reflex`]: the reflex errors the arm reports, with their stable integer codes;
//! - [`fci_wire`]: the byte layout of the arm's network interface (FCI protocol 5, the Panda's,
//!   and 10, the FR3's);
//! - [`clock`]: the one monotonic clock.
//!
//! # Examples
//! ```
//! use franka_facts::{kinematics::forward, limits::{within_position_limits, Q_HOME_RAD}, Reflex};
//! assert!(within_position_limits(&Q_HOME_RAD));
//! assert!(forward(&Q_HOME_RAD).translation.z > 0.4);
//! assert_eq!(Reflex::try_from(Reflex::JointVelocityViolation.code()), Ok(Reflex::JointVelocityViolation));
//! ```
#![warn(missing_docs)]

pub mod clock;
pub mod fci_wire;
pub mod kinematics;
pub mod limits;
pub mod model;
pub mod reflex;

pub use reflex::Reflex;
