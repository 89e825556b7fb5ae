//! The motion the arm is asked to make, whichever arm it is: a plain, deterministic library that
//! depends only on `franka-facts`, the arm's own facts. rt-core feeds it to the tick on the
//! simulated Panda and on the real arm alike; the agent trains on it; the teleoperation station
//! draws with it.
//!
//! - [`operator`]: the star-drawing operator of the paper's experiment (seeded);
//! - [`replay`]: recorded trajectories, as joint angles or as an end-effector path;
//! - [`series`]: reading a trajectory's CSV and putting it on the 1 ms grid;
//! - [`targets`]: the stream of timed targets the tick follows;
//! - [`noise`]: the one normal draw of every seeded source.
//!
//! # Examples
//! ```
//! use motion::{operator::{star_session, StarConfig}, targets::Target};
//! let stream = star_session(1, &StarConfig { duration_s: 1.0, ..StarConfig::default() })?;
//! assert!(matches!(stream.targets[0].target, Target::Joint(_)));
//! # Ok::<(), franka_facts::kinematics::IkError>(())
//! ```
#![warn(missing_docs)]

pub mod noise;
pub mod operator;
pub mod replay;
pub mod series;
pub mod targets;
