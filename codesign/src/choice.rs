//! The one place a predictor kind becomes a predictor: [`PredictorChoice`], a kind with what it
//! needs (the loaded model of `mlp`), so that making one cannot fail and nothing falls back.

use crate::onnx_predictor::OnnxPredictor;
use crate::predict::{Hold, KalmanCa, LinearExtrapolation, Predictor, PredictorKind};

/// A predictor chosen: its kind and, for `mlp`, its loaded ONNX model.
#[derive(Debug, Clone)]
pub enum PredictorChoice {
    /// No prediction ([`Hold`]).
    Hold,
    /// Least-squares line ([`LinearExtrapolation::default`]).
    Linear,
    /// The tuned filter fed the received readings ([`KalmanCa::default`]).
    KalmanCa,
    /// The filter fed every rebuilt slot ([`KalmanCa::every_slot`]).
    KalmanEverySlot,
    /// The MLP (boxed: its plan is large, the other choices are nothing).
    Mlp(Box<OnnxPredictor>),
}

/// `mlp` chosen without a model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the mlp predictor needs an ONNX model")]
pub struct MlpNeedsModel;

impl PredictorChoice {
    /// `kind`, with `model` for `mlp` (another kind takes no model: it is not used).
    pub fn new(kind: PredictorKind, model: Option<OnnxPredictor>) -> Result<Self, MlpNeedsModel> {
        Ok(match kind {
            PredictorKind::Hold => Self::Hold,
            PredictorKind::Linear => Self::Linear,
            PredictorKind::KalmanCa => Self::KalmanCa,
            PredictorKind::KalmanEverySlot => Self::KalmanEverySlot,
            PredictorKind::Mlp => Self::Mlp(Box::new(model.ok_or(MlpNeedsModel)?)),
        })
    }

    /// The kind.
    pub fn kind(&self) -> PredictorKind {
        match self {
            Self::Hold => PredictorKind::Hold,
            Self::Linear => PredictorKind::Linear,
            Self::KalmanCa => PredictorKind::KalmanCa,
            Self::KalmanEverySlot => PredictorKind::KalmanEverySlot,
            Self::Mlp(_) => PredictorKind::Mlp,
        }
    }

    /// A fresh predictor of this choice.
    pub fn build(&self) -> Box<dyn Predictor> {
        match self {
            Self::Hold => Box::new(Hold),
            Self::Linear => Box::new(LinearExtrapolation::default()),
            Self::KalmanCa => Box::new(KalmanCa::default()),
            Self::KalmanEverySlot => Box::new(KalmanCa::every_slot()),
            Self::Mlp(m) => Box::new(OnnxPredictor::clone(m)),
        }
    }
}

/// Written as its kind (`"kalman-ca"`, `"mlp"`, ...).
impl serde::Serialize for PredictorChoice {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.kind().serialize(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_but_mlp_needs_no_model_and_mlp_without_one_is_an_error() {
        for k in [PredictorKind::Hold, PredictorKind::Linear, PredictorKind::KalmanCa, PredictorKind::KalmanEverySlot] {
            let c = PredictorChoice::new(k, None).expect("no model needed");
            assert_eq!(c.kind(), k);
        }
        assert_eq!(PredictorChoice::new(PredictorKind::Mlp, None).err(), Some(MlpNeedsModel));
        assert_eq!(PredictorChoice::new(PredictorKind::Hold, None).map(|c| c.build().name()).ok(), Some("hold"));
    }
}
