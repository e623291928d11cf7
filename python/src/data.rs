//! Training data and models for a PyTorch user: [`SampleSet`] renders a collected
//! dataset's frames on demand with the training augmentation (the library's
//! `train::SampleSet`, what `tat-sumo train` reads); [`Model`] loads a model folder
//! (config.json + model.safetensors, e.g. weights trained in PyTorch under the
//! candle model's parameter names) and runs its forward pass as a neural agent does.
//! Tensors cross as f32 bytes in native order; the package wraps them
//! in numpy arrays.

use crate::input_error;
use candle_core::{Device, Tensor};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use std::path::PathBuf;
use tat_sumo::model::{DrivingModel, Mode, ModelInputs, Prediction};
use tat_sumo::train::{SampleConfig, Split};

fn f32_bytes<'py>(py: Python<'py>, v: &[f32]) -> Bound<'py, PyBytes> {
    let b: Vec<u8> = v.iter().flat_map(|x| x.to_ne_bytes()).collect();
    PyBytes::new(py, &b)
}

fn f32_vec(name: &str, bytes: &[u8], expected: usize) -> PyResult<Vec<f32>> {
    if bytes.len() != expected * 4 {
        return Err(PyValueError::new_err(format!(
            "{name}: {} bytes, expected {expected} float32 values ({} bytes)",
            bytes.len(),
            expected * 4
        )));
    }
    Ok(bytes
        .chunks_exact(4)
        .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
        .collect())
}

/// The frames of collected datasets, rendered on demand.
#[pyclass(module = "tat_sumo._native")]
pub struct SampleSet {
    set: tat_sumo::train::SampleSet,
    image_px: u32,
    bev_px: u32,
}

#[pymethods]
impl SampleSet {
    #[new]
    #[pyo3(signature = (dirs, split="train", image_px=256, bev_px=256, augment_prob=0.5, augment_max_rotation_deg=10.0, augment_max_shift_m=1.0, validation_share=0.1))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        dirs: Vec<PathBuf>,
        split: &str,
        image_px: u32,
        bev_px: u32,
        augment_prob: f64,
        augment_max_rotation_deg: f64,
        augment_max_shift_m: f64,
        validation_share: f64,
    ) -> PyResult<SampleSet> {
        let split = match split {
            "train" => Split::Train,
            "validation" | "val" => Split::Validation,
            s => {
                return Err(PyValueError::new_err(format!(
                    "split: {s:?}; expected \"train\" or \"validation\""
                )))
            }
        };
        for (name, v, lo, hi) in [
            ("augment_prob", augment_prob, 0.0, 1.0),
            ("validation_share", validation_share, 0.0, 1.0),
            (
                "augment_max_rotation_deg",
                augment_max_rotation_deg,
                0.0,
                180.0,
            ),
            ("augment_max_shift_m", augment_max_shift_m, 0.0, 100.0),
        ] {
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(PyValueError::new_err(format!(
                    "{name} = {v}: expected a number in [{lo}, {hi}]"
                )));
            }
        }
        if image_px == 0 || bev_px == 0 {
            return Err(PyValueError::new_err(
                "image_px and bev_px must be at least 1",
            ));
        }
        if dirs.is_empty() {
            return Err(PyValueError::new_err("dirs: no dataset folder given"));
        }
        let cfg = SampleConfig {
            image_px,
            bev_px,
            augment_prob,
            augment_max_rotation_deg,
            augment_max_shift_m,
            validation_share,
            ..SampleConfig::default()
        };
        let set = py
            .detach(|| tat_sumo::train::SampleSet::open(&dirs, split, &cfg))
            .map_err(|e| input_error(&e))?;
        Ok(SampleSet {
            set,
            image_px,
            bev_px,
        })
    }

    fn __len__(&self) -> usize {
        self.set.len()
    }

    /// The rig samples are rendered with, as JSON.
    fn rig_json(&self) -> String {
        serde_json::to_string(self.set.rig()).unwrap_or_default()
    }

    /// Sample `i`: its sensors rendered now, moved first (seeded) when
    /// `augment_seed` is given, as `tat-sumo train` makes its training samples.
    #[pyo3(signature = (i, augment_seed=None))]
    fn sample<'py>(
        &self,
        py: Python<'py>,
        i: usize,
        augment_seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if i >= self.set.len() {
            return Err(PyIndexError::new_err(format!(
                "sample {i} of a set of {}",
                self.set.len()
            )));
        }
        let s = py.detach(|| self.set.sample(i, augment_seed));
        let (route, tick) = self.set.describe(i);
        let d = PyDict::new(py);
        let h = s.image.len() / 3 / self.image_px.max(1) as usize;
        d.set_item("image", f32_bytes(py, &s.image))?;
        d.set_item("image_shape", (3usize, h, self.image_px as usize))?;
        let side = self.bev_px as usize;
        d.set_item("lidar", f32_bytes(py, &s.bev))?;
        d.set_item("lidar_shape", (2usize, s.bev.len() / 2 / side.max(1), side))?;
        d.set_item("target_point", (s.target[0], s.target[1]))?;
        d.set_item(
            "waypoints",
            s.waypoints.iter().map(|w| (w[0], w[1])).collect::<Vec<_>>(),
        )?;
        d.set_item("command", s.command.value())?;
        d.set_item("speed", s.speed)?;
        d.set_item("control", (s.control[0], s.control[1], s.control[2]))?;
        d.set_item("route_id", route)?;
        d.set_item("tick", tick)?;
        Ok(d)
    }
}

/// A trained model folder, ready to infer (batch norms folded, as an agent runs it).
#[pyclass(module = "tat_sumo._native")]
pub struct Model {
    model: DrivingModel,
}

#[pymethods]
impl Model {
    #[new]
    fn new(py: Python<'_>, dir: PathBuf) -> PyResult<Model> {
        let model = py
            .detach(|| {
                let (mut model, _vars) = tat_sumo::model::load(&dir, &Device::Cpu)?;
                model.fold_batch_norms()?;
                Ok::<_, tat_sumo::model::ModelError>(model)
            })
            .map_err(|e| input_error(&e))?;
        Ok(Model { model })
    }

    /// The model's config.json.
    fn config_json(&self) -> String {
        serde_json::to_string(self.model.config()).unwrap_or_default()
    }

    /// One forward pass of batch 1: `image` 3 × H × W RGB in [0, 1] and `lidar`
    /// 2 × H × W (float32 bytes, the config's sizes), the target point (ego frame),
    /// the command (1–6), the speed (m/s). Returns the waypoints `[(x, y), ...]`
    /// (ego frame) or CILRS's `(steer, throttle, brake)`.
    #[pyo3(signature = (image, lidar, target, command, speed))]
    fn forward(
        &self,
        py: Python<'_>,
        image: &[u8],
        lidar: Option<&[u8]>,
        target: (f32, f32),
        command: i64,
        speed: f32,
    ) -> PyResult<Vec<(f32, f32)>> {
        let cfg = self.model.config();
        let (h, w) = (cfg.image.height, cfg.image.width);
        let image = f32_vec("image", image, 3 * h * w)?;
        let lidar = match (lidar, cfg.uses_lidar()) {
            (Some(l), true) => Some(f32_vec(
                "lidar",
                l,
                cfg.lidar.channels * cfg.lidar.height * cfg.lidar.width,
            )?),
            (None, true) => {
                return Err(PyValueError::new_err(
                    "lidar: this model takes a LiDAR BEV; none given",
                ))
            }
            (_, false) => None,
        };
        if !(1..=6).contains(&command) {
            return Err(PyValueError::new_err(format!(
                "command: {command}; expected 1-6 (CARLA's RoadOption)"
            )));
        }
        let lidar_dims = (1, cfg.lidar.channels, cfg.lidar.height, cfg.lidar.width);
        py.detach(|| -> candle_core::Result<Result<Vec<(f32, f32)>, String>> {
            let d = Device::Cpu;
            let image = Tensor::from_vec(image, (1, 3, h, w), &d)?;
            let target = Tensor::from_vec(vec![target.0, target.1], (1, 2), &d)?;
            let speed = Tensor::from_vec(vec![speed], 1, &d)?;
            let command = Tensor::from_vec(vec![command as f32], 1, &d)?;
            let lidar = lidar
                .map(|l| Tensor::from_vec(l, lidar_dims, &d))
                .transpose()?;
            let mut inputs = ModelInputs::new(&image)
                .target(&target)
                .speed(&speed)
                .command(&command);
            if let Some(l) = &lidar {
                inputs = inputs.lidar(l);
            }
            let pred = match self.model.forward(&inputs, Mode::Eval) {
                Ok(p) => p,
                Err(e) => return Ok(Err(format!("{e:#}"))),
            };
            Ok(Ok(match pred {
                Prediction::Waypoints(wp) => {
                    let v = wp.flatten_all()?.to_vec1::<f32>()?;
                    v.chunks_exact(2).map(|p| (p[0], p[1])).collect()
                }
                Prediction::Controls(c) => {
                    let one = |t: &Tensor| -> candle_core::Result<f32> {
                        Ok(t.flatten_all()?
                            .to_vec1::<f32>()?
                            .first()
                            .copied()
                            .unwrap_or(f32::NAN))
                    };
                    vec![
                        (one(&c.steer)?, one(&c.throttle)?),
                        (one(&c.brake)?, one(&c.speed)?),
                    ]
                }
            }))
        })
        .map_err(|e| PyValueError::new_err(format!("forward: {e}")))?
        .map_err(|e| PyValueError::new_err(format!("forward: {e}")))
    }
}
