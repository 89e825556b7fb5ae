//! twinsync's agent: the offline environment built on the co-design core of Meng, She, Zhao and
//! De Martini (IEEE JSAC 2023) (the `codesign` crate); the policies (baselines, KC-TD3 and its
//! ablations, the event-triggered senders), the live agent, recorded training runs, and the
//! evaluation that builds the paper's Table II.
//!
//! The offline environment, the baselines and the trained actors run by tract build without the
//! training stack; KC-TD3 on candle, its recorded runs, the evaluation and predictor training are
//! behind the default-on feature `train`.
#![warn(missing_docs)]

pub mod atomic_file;
pub mod baselines;
pub mod env;
#[cfg(feature = "train")]
pub mod eval;
pub mod event_env;
pub mod live;
pub mod more_data;
pub mod pipe;
pub mod policy;
#[cfg(feature = "train")]
pub mod predictor_training;
#[cfg(feature = "train")]
pub mod rl;
#[cfg(feature = "train")]
pub mod runs;
pub mod sender_sim;
pub mod shipped_figures;
pub mod stats;
pub mod trajectory;
