//! Saving and loading a model: its parameters as safetensors and its config as JSON
//! beside them, in one directory (`model.safetensors`, `config.json`).
//!
//! Loading is strict: every parameter of the model must be in the file with its
//! shape, and every tensor of the file must be a parameter, otherwise the error names
//! the file and the keys that are missing or unexpected. The one exception is
//! PyTorch's `*.num_batches_tracked` counter of batch norms, which this model does not
//! use (its momentum is fixed), so state dicts exported from PyTorch load as they are.
//! Both files are written to a temporary name and renamed, so an interrupted save
//! never leaves a half-written model where a good one was.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use candle_core::{Device, Var};
use candle_nn::VarMap;

use super::config::ModelConfig;
use super::driving::DrivingModel;
use super::ModelError;

/// The weights' file name inside a model directory.
pub const WEIGHTS_FILE: &str = "model.safetensors";
/// The config's file name inside a model directory.
pub const CONFIG_FILE: &str = "config.json";

/// Names of the batch norms' running statistics: stored with the weights, but not
/// trained by gradient.
fn is_buffer(name: &str) -> bool {
    name.ends_with(".running_mean") || name.ends_with(".running_var")
}

/// The parameters an optimiser should update, by name (batch-norm running statistics
/// left out), sorted by name so that optimisers see them in a stable order.
pub fn trainable_vars(varmap: &VarMap) -> Vec<(String, Var)> {
    let data = varmap.data().lock().unwrap_or_else(|e| e.into_inner());
    let sorted: BTreeMap<_, _> = data
        .iter()
        .filter(|(k, _)| !is_buffer(k))
        .map(|(k, v)| (k.clone(), v.clone()))
        .collect();
    sorted.into_iter().collect()
}

/// The number of trainable scalars.
pub fn parameter_count(varmap: &VarMap) -> usize {
    trainable_vars(varmap)
        .iter()
        .map(|(_, v)| v.elem_count())
        .sum()
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> ModelError + '_ {
    move |source| ModelError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// `path` with `.tmp` appended, in the same directory (so the rename is atomic).
fn temp_beside(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    path.with_file_name(name)
}

/// Writes the config as pretty JSON.
pub fn write_config(path: &Path, config: &ModelConfig) -> Result<(), ModelError> {
    let json = serde_json::to_string_pretty(config).map_err(|source| ModelError::ConfigFile {
        path: path.to_path_buf(),
        source,
    })?;
    let tmp = temp_beside(path);
    std::fs::write(&tmp, json + "\n").map_err(io_err(&tmp))?;
    std::fs::rename(&tmp, path).map_err(io_err(path))
}

/// Reads and validates a config JSON file.
pub fn read_config(path: &Path) -> Result<ModelConfig, ModelError> {
    let text = std::fs::read_to_string(path).map_err(io_err(path))?;
    let config: ModelConfig =
        serde_json::from_str(&text).map_err(|source| ModelError::ConfigFile {
            path: path.to_path_buf(),
            source,
        })?;
    config.validate()?;
    Ok(config)
}

/// Writes every variable of `varmap` to a safetensors file.
pub fn save_weights(path: &Path, varmap: &VarMap) -> Result<(), ModelError> {
    let tmp = temp_beside(path);
    varmap
        .save(&tmp)
        .map_err(|source| ModelError::WeightsFile {
            path: tmp.clone(),
            source,
        })?;
    std::fs::rename(&tmp, path).map_err(io_err(path))
}

/// Writes every variable of `varmap` to a safetensors file with the trained
/// parameters in half precision (f16) and the batch norms' running statistics in
/// f32 — for shipping a model in git at half the size; [`load_weights`] converts
/// back to the model's dtype. Running variances stay f32 because small ones would
/// fall into f16's subnormal range, where relative precision is lost.
pub fn save_weights_f16(path: &Path, varmap: &VarMap) -> Result<(), ModelError> {
    let tmp = temp_beside(path);
    let wrap = |source| ModelError::WeightsFile {
        path: tmp.clone(),
        source,
    };
    let tensors = {
        let data = varmap.data().lock().unwrap_or_else(|e| e.into_inner());
        let mut out = std::collections::HashMap::new();
        for (name, var) in data.iter() {
            let dtype = if is_buffer(name) {
                candle_core::DType::F32
            } else {
                candle_core::DType::F16
            };
            out.insert(name.clone(), var.as_tensor().to_dtype(dtype).map_err(wrap)?);
        }
        out
    };
    candle_core::safetensors::save(&tensors, &tmp).map_err(wrap)?;
    std::fs::rename(&tmp, path).map_err(io_err(path))
}

/// Sets every variable of `varmap` from a safetensors file whose keys match exactly
/// (see the module docs); values are converted to each variable's dtype and device.
pub fn load_weights(path: &Path, varmap: &VarMap) -> Result<(), ModelError> {
    load_weights_but(path, varmap, None)
}

/// [`load_weights`], except that the variables named under `fresh` (`heads`: parts
/// the file's model did not have) may be missing from the file and then keep their
/// initial values. A fine-tune that adds the driving-state heads starts from a model
/// without them this way.
pub fn load_weights_but(
    path: &Path,
    varmap: &VarMap,
    fresh: Option<&str>,
) -> Result<(), ModelError> {
    let is_fresh = |name: &str| {
        fresh.is_some_and(|f| {
            name.strip_prefix(f)
                .is_some_and(|rest| rest.starts_with('.'))
        })
    };
    let data = varmap.data().lock().unwrap_or_else(|e| e.into_inner());
    let device = data
        .values()
        .next()
        .map(|v| v.device().clone())
        .unwrap_or(Device::Cpu);
    let tensors = candle_core::safetensors::load(path, &device).map_err(|source| {
        ModelError::WeightsFile {
            path: path.to_path_buf(),
            source,
        }
    })?;
    let in_file: BTreeSet<&str> = tensors
        .keys()
        .map(String::as_str)
        .filter(|k| !k.ends_with("num_batches_tracked"))
        .collect();
    let in_model: BTreeSet<&str> = data.keys().map(String::as_str).collect();
    let missing: Vec<String> = in_model
        .difference(&in_file)
        .filter(|s| !is_fresh(s))
        .map(|s| s.to_string())
        .collect();
    let unexpected: Vec<String> = in_file
        .difference(&in_model)
        .map(|s| s.to_string())
        .collect();
    if !missing.is_empty() || !unexpected.is_empty() {
        return Err(ModelError::Keys {
            path: path.to_path_buf(),
            missing,
            unexpected,
        });
    }
    // Check every shape before setting anything, so a failed load changes nothing;
    // in name order, so that the error is the same every time.
    let sorted: BTreeMap<&String, &Var> = data
        .iter()
        .filter(|(n, _)| tensors.contains_key(*n))
        .collect();
    for (name, var) in sorted {
        let t = &tensors[name];
        if t.dims() != var.dims() {
            return Err(ModelError::Shape {
                path: path.to_path_buf(),
                name: name.clone(),
                expected: var.dims().to_vec(),
                found: t.dims().to_vec(),
            });
        }
    }
    for (name, var) in data.iter().filter(|(n, _)| tensors.contains_key(*n)) {
        var.set(
            &tensors[name]
                .to_dtype(var.dtype())?
                .to_device(var.device())?,
        )?;
    }
    Ok(())
}

/// Saves a model directory: `dir/config.json` and `dir/model.safetensors` (the
/// directory is created if needed).
pub fn save(dir: &Path, config: &ModelConfig, varmap: &VarMap) -> Result<(), ModelError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    write_config(&dir.join(CONFIG_FILE), config)?;
    save_weights(&dir.join(WEIGHTS_FILE), varmap)
}

/// Loads a model directory written by [`save`] (or by a PyTorch export with the same
/// names): the model, ready for [`Mode::Eval`](super::Mode::Eval), and the store
/// holding its parameters (to train on from there).
pub fn load(dir: &Path, device: &Device) -> Result<(DrivingModel, VarMap), ModelError> {
    let config = read_config(&dir.join(CONFIG_FILE))?;
    let (model, varmap) = DrivingModel::init(&config, device, 0)?;
    load_weights(&dir.join(WEIGHTS_FILE), &varmap)?;
    Ok((model, varmap))
}
