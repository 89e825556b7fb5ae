//! Constrained reinforcement learning for the co-design: KC-TD3 on candle.

pub mod actor_export;
pub mod checkpoint;
pub mod event_learning;
pub mod kctd3;
pub mod nets;
pub mod optim;
pub mod relu;
pub mod replay;
