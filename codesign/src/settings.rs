//! The twin's model settings (the session file's `[twin]` keys `predictor`, `model`,
//! `horizon-slots` and `reconstruction`): reconstruction, horizon and predictor. The twin
//! endpoint and the device's re-run of it read the same keys, so both run the same twin.

use crate::choice::PredictorChoice;
use crate::onnx_predictor::OnnxPredictor;
use crate::predict::{Predictor, PredictorKind};
use crate::reconstruct::Reconstruction;
use crate::twin::TwinConfig;
use std::path::Path;

/// The `[twin]` keys of the model, as the session file gave them (absent: the default).
#[derive(Debug, Clone, Copy, Default)]
pub struct ModelKeys<'a> {
    /// `predictor`.
    pub predictor: Option<&'a str>,
    /// `model` (the ONNX predictor of `mlp`).
    pub model: Option<&'a Path>,
    /// `horizon-slots`.
    pub horizon_slots: Option<u32>,
    /// `reconstruction`.
    pub reconstruction: Option<&'a str>,
}

/// A key of [`ModelKeys`] that cannot be used, named as the session file names it.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("invalid setting `{key}`: {message}")]
pub struct SettingError {
    /// The setting, e.g. `twin.predictor`.
    pub key: &'static str,
    /// Why.
    pub message: String,
}

fn invalid(key: &'static str, message: impl Into<String>) -> SettingError {
    SettingError { key, message: message.into() }
}

/// The twin's model, validated (an `mlp` model is loaded once here).
#[derive(Debug, Clone)]
pub struct TwinModel {
    /// Reconstruction and horizon.
    pub cfg: TwinConfig,
    /// Which predictor, with its model.
    pub choice: PredictorChoice,
}

impl TwinModel {
    /// From the `[twin]` keys.
    pub fn from_keys(k: &ModelKeys<'_>) -> Result<Self, SettingError> {
        let kind: PredictorKind = match k.predictor {
            Some(p) => p.parse().map_err(|m: String| invalid("twin.predictor", m))?,
            None => PredictorKind::KalmanCa,
        };
        let reconstruction = match k.reconstruction {
            None | Some("linear") => Reconstruction::Linear,
            Some("zero-order-hold") => Reconstruction::ZeroOrderHold,
            Some("cubic") => Reconstruction::Cubic,
            Some(other) => {
                return Err(invalid("twin.reconstruction", format!("`{other}`: use linear, zero-order-hold or cubic")))
            }
        };
        let horizon = k.horizon_slots.unwrap_or(250);
        if !(1..=4096).contains(&horizon) {
            return Err(invalid("twin.horizon-slots", format!("must be within 1..=4096, got {horizon}")));
        }
        let model = match (kind, k.model) {
            (PredictorKind::Mlp, Some(path)) => {
                Some(OnnxPredictor::load(path).map_err(|e| invalid("twin.model", e.to_string()))?)
            }
            _ => None,
        };
        let choice =
            PredictorChoice::new(kind, model).map_err(|_| invalid("twin.model", "the mlp predictor needs `model`"))?;
        Ok(Self { cfg: TwinConfig { reconstruction, horizon_slots: horizon as usize }, choice })
    }

    /// The default twin (every key absent).
    pub fn default_twin() -> Self {
        Self { cfg: TwinConfig::default(), choice: PredictorChoice::KalmanCa }
    }

    /// Which predictor.
    pub fn kind(&self) -> PredictorKind {
        self.choice.kind()
    }

    /// A fresh predictor of this kind.
    pub fn predictor(&self) -> Box<dyn Predictor> {
        self.choice.build()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_errors_name_their_key() {
        let m = TwinModel::from_keys(&ModelKeys::default()).expect("defaults");
        assert_eq!(m.kind(), PredictorKind::KalmanCa);
        assert_eq!(m.cfg, TwinConfig::default());
        assert_eq!(TwinModel::default_twin().kind(), m.kind());
        let bad = ModelKeys { predictor: Some("oracle"), ..ModelKeys::default() };
        assert!(matches!(TwinModel::from_keys(&bad), Err(SettingError { key: "twin.predictor", .. })));
        let bad = ModelKeys { predictor: Some("mlp"), ..ModelKeys::default() };
        assert!(matches!(TwinModel::from_keys(&bad), Err(SettingError { key: "twin.model", .. })));
        let bad = ModelKeys { horizon_slots: Some(0), ..ModelKeys::default() };
        let e = TwinModel::from_keys(&bad).expect_err("no horizon");
        assert_eq!(e.to_string(), "invalid setting `twin.horizon-slots`: must be within 1..=4096, got 0");
    }
}
