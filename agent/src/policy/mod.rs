//! Policies the live agent runs without the training stack: the action and state conventions of
//! the learned policy, the trained actor as ONNX (run by tract), and the deadband sender's decision.

pub mod action;
pub mod calibrate;
pub mod calibrate_bank;
pub mod calibrate_bound;
pub mod calibrate_controller;
pub mod deadband;
pub mod event_actor;
pub mod event_trigger;
pub mod onnx_actor;
pub mod what_if;
