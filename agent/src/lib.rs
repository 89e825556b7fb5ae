//! twinsync's agent: the co-design core of Meng, She, Zhao and De Martini (IEEE JSAC 2023) —
//! segments and sampling, the channel, reconstruction, predictors, the twin's receiver and the
//! tracking error — and the offline environment built on it; the policies (baselines, KC-TD3 and its
//! ablations), recorded training runs, and the evaluation that builds the paper's Table II.
//!
//! The co-design core, the offline environment, the baselines and the trained actor as ONNX build
//! without the training stack; KC-TD3 on candle, its recorded runs, the evaluation and predictor
//! training are behind the default-on feature `train` (the bridge links the core only).
#![warn(missing_docs)]

pub mod atomic_file;
pub mod baselines;
pub mod codesign;
pub mod env;
#[cfg(feature = "train")]
pub mod eval;
pub mod event_env;
pub mod live;
pub mod more_data;
pub mod onnx;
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
