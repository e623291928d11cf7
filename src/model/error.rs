//! What can go wrong building, running, saving or loading a model: every error names
//! the file, the input or the config field at fault and what was expected.

use std::path::PathBuf;

/// An error of the `model` module.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A tensor operation failed inside candle (out of memory, a device error, or a
    /// shape the checks before it did not catch).
    #[error("tensor operation failed")]
    Candle(#[from] candle_core::Error),
    /// The configuration is inconsistent (a width not divisible by the head count, an
    /// input size the trunks cannot reduce to the fusion anchors, ...).
    #[error("invalid model config: {field}: {problem}")]
    Config { field: String, problem: String },
    /// An input tensor has the wrong shape or dtype, or a value out of range.
    #[error("input {name}: expected {expected}, found {found}")]
    Input {
        name: &'static str,
        expected: String,
        found: String,
    },
    /// An input this model needs was not given (the LiDAR BEV for the Transfuser
    /// backbone, the speed and command for CILRS, ...).
    #[error("input {name} is required by the {model} model")]
    MissingInput {
        name: &'static str,
        model: &'static str,
    },
    /// A file could not be read or written.
    #[error("cannot access {}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A config JSON file is malformed or holds unknown fields.
    #[error("{}: not a valid model config", path.display())]
    ConfigFile {
        path: PathBuf,
        #[source]
        source: serde_json::Error,
    },
    /// A safetensors file could not be parsed.
    #[error("{}: not a readable safetensors file", path.display())]
    WeightsFile {
        path: PathBuf,
        #[source]
        source: candle_core::Error,
    },
    /// The tensors in a weights file do not match the model's parameters by name.
    #[error("{}: weights do not match the model: {}", path.display(), describe_keys(missing, unexpected))]
    Keys {
        path: PathBuf,
        /// Parameters of the model that the file lacks.
        missing: Vec<String>,
        /// Tensors of the file that the model has no parameter for.
        unexpected: Vec<String>,
    },
    /// A tensor of a weights file has another shape than the model's parameter.
    #[error("{}: tensor {name:?} has shape {found:?}, the model expects {expected:?}", path.display())]
    Shape {
        path: PathBuf,
        name: String,
        expected: Vec<usize>,
        found: Vec<usize>,
    },
}

impl ModelError {
    pub(crate) fn config(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Self::Config {
            field: field.into(),
            problem: problem.into(),
        }
    }
}

/// "missing 2 (a, b); unexpected 1 (c)", listing at most a handful of names per kind
/// so that a file from another architecture does not print hundreds of lines.
fn describe_keys(missing: &[String], unexpected: &[String]) -> String {
    const SHOWN: usize = 8;
    let list = |keys: &[String]| {
        let mut s = keys
            .iter()
            .take(SHOWN)
            .map(String::as_str)
            .collect::<Vec<_>>()
            .join(", ");
        if keys.len() > SHOWN {
            s.push_str(&format!(", … {} more", keys.len() - SHOWN));
        }
        s
    };
    let mut parts = Vec::new();
    if !missing.is_empty() {
        parts.push(format!("missing {} ({})", missing.len(), list(missing)));
    }
    if !unexpected.is_empty() {
        parts.push(format!(
            "unexpected {} ({})",
            unexpected.len(),
            list(unexpected)
        ));
    }
    parts.join("; ")
}
