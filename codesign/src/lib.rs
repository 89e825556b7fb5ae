//! The co-design core of Meng et al. (JSAC 2023), shared by the offline environment and the live
//! twin: segments and the sampling rule, the outage bound N_min, the channel, reconstruction,
//! predictors, the twin's receiver, and the tracking error; when the twin closes a segment
//! ([`assembler`]), what it shows slot by slot ([`display`]), and what the device knows of the
//! error and when ([`feedback`]); the ONNX models the predictors and the agent's actors are
//! ([`onnx`], run by tract).
//!
//! A library of its own so that the agent (the offline environment, the policies, training) and
//! the bridge (the live twin and the device) run the same rules, and the bridge links none of the
//! agent: no training stack, whatever else one cargo command builds.
#![warn(missing_docs)]

pub mod assembler;
pub mod channel;
pub mod choice;
pub mod display;
pub mod error;
pub mod feedback;
pub mod onnx;
pub mod onnx_predictor;
pub mod outage;
pub mod predict;
pub mod reconstruct;
pub mod sampling;
pub mod settings;
pub mod twin;
pub mod wire_cost;

/// Joints of the Panda (the paper used joint 1 only; twinsync tracks all seven).
pub const JOINTS: usize = 7;
