//! The twin's model settings from the session file's `[twin]` section: reconstruction, horizon
//! and predictor. The twin endpoint and the device's re-run of it read the same section, so both
//! run the same twin.

use crate::codesign::onnx_predictor::OnnxPredictor;
use crate::codesign::predict::{Predictor, PredictorKind};
use crate::codesign::reconstruct::Reconstruction;
use crate::codesign::twin::TwinConfig;
use rt_core::config::ConfigError;
use rt_core::session_config::TwinSection;

/// The twin's model, validated (an `mlp` model is loaded once here).
#[derive(Debug, Clone)]
pub struct TwinModel {
    /// Reconstruction and horizon.
    pub cfg: TwinConfig,
    /// Which predictor.
    pub predictor: PredictorKind,
    /// The ONNX model of `mlp`.
    pub model: Option<OnnxPredictor>,
}

fn invalid(key: &'static str, message: impl Into<String>) -> ConfigError {
    ConfigError::Invalid { key, message: message.into() }
}

impl TwinModel {
    /// From `[twin]`.
    pub fn from_section(s: &TwinSection) -> Result<Self, ConfigError> {
        let predictor: PredictorKind = match &s.predictor {
            Some(p) => p.parse().map_err(|m: String| invalid("twin.predictor", m))?,
            None => PredictorKind::KalmanCa,
        };
        let reconstruction = match s.reconstruction.as_deref() {
            None | Some("linear") => Reconstruction::Linear,
            Some("zero-order-hold") => Reconstruction::ZeroOrderHold,
            Some("cubic") => Reconstruction::Cubic,
            Some(other) => {
                return Err(invalid("twin.reconstruction", format!("`{other}`: use linear, zero-order-hold or cubic")))
            }
        };
        let horizon = s.horizon_slots.unwrap_or(250);
        if !(1..=4096).contains(&horizon) {
            return Err(invalid("twin.horizon-slots", format!("must be within 1..=4096, got {horizon}")));
        }
        let model = match (predictor, &s.model) {
            (PredictorKind::Mlp, Some(path)) => {
                Some(OnnxPredictor::load(path).map_err(|e| invalid("twin.model", e.to_string()))?)
            }
            (PredictorKind::Mlp, None) => return Err(invalid("twin.model", "the mlp predictor needs `model`")),
            _ => None,
        };
        Ok(Self { cfg: TwinConfig { reconstruction, horizon_slots: horizon as usize }, predictor, model })
    }

    /// A fresh predictor of this kind.
    pub fn predictor(&self) -> Box<dyn Predictor> {
        // from_section guarantees the model for mlp
        self.predictor.build(self.model.as_ref()).unwrap_or_else(|_| Box::new(crate::codesign::predict::Hold))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_errors_name_their_key() {
        let m = TwinModel::from_section(&TwinSection::default()).expect("defaults");
        assert_eq!(m.predictor, PredictorKind::KalmanCa);
        assert_eq!(m.cfg, TwinConfig::default());
        let bad = TwinSection { predictor: Some("oracle".into()), ..TwinSection::default() };
        assert!(matches!(TwinModel::from_section(&bad), Err(ConfigError::Invalid { key: "twin.predictor", .. })));
        let bad = TwinSection { predictor: Some("mlp".into()), ..TwinSection::default() };
        assert!(matches!(TwinModel::from_section(&bad), Err(ConfigError::Invalid { key: "twin.model", .. })));
    }
}
