//! The driving models in candle (see `paper/TAT.md`): configs first.
//!
//! - [`config`]: [`ModelConfig`] and its presets `paper` and `compact`.

pub mod config;
mod error;

pub use config::{
    Activation, BackboneKind, DecoderKind, FeatureFusion, MemoryPe, ModelConfig, PRESETS,
};
pub use error::ModelError;
