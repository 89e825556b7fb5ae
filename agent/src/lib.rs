//! twinsync's agent: the co-design core of Meng, She, Zhao and De Martini (IEEE JSAC 2023) —
//! segments and sampling, the channel, reconstruction, predictors, the twin's receiver and the
//! tracking error — and the offline environment built on it; the policies (baselines, KC-TD3 and its
//! ablations), recorded training runs, and the evaluation that builds the paper's Table II.
#![warn(missing_docs)]

pub mod atomic_file;
pub mod baselines;
pub mod codesign;
pub mod env;
pub mod eval;
pub mod onnx;
pub mod predictor_training;
pub mod rl;
pub mod runs;
pub mod trajectory;
