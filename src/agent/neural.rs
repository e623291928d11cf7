//! Neural agents: a trained [`DrivingModel`](crate::model::DrivingModel) (TAT, GRU or
//! CILRS) driving from the synthesised sensors, as Transfuser's agent does: the
//! waypoints it predicts go through TAT.md's PID controller; CILRS's controls are
//! applied as they are. The model runs every `run_every` ticks (Transfuser: every
//! second tick, its LiDAR delivering a forward half sweep every other frame), the
//! controller every tick on the latest waypoints.
//!
//! A model directory holds `config.json` and `model.safetensors` (`tat-sumo train`
//! writes them) and `rig.json`, the sensor rig it was trained with — the runner
//! renders the sensors with that rig, so the agent sees what training saw.
//!
//! A failed forward pass or a non-finite output is an [`AgentError`]: the runner
//! brakes the ego and counts it; nothing panics.

use super::{Agent, AgentError, AgentInput, AgentOutput, RouteContext, Sensors};
use crate::control::{Control, WaypointController};
use crate::geom::Point2;
use crate::model::config::DecoderKind;
use crate::model::{DrivingModel, Mode, ModelInputs, Prediction};
use crate::sensors::SensorRig;
use crate::units::MetersPerSecond;
use candle_core::{Device, Tensor};
use std::path::{Path, PathBuf};

/// The file beside the weights naming the rig the model was trained with.
pub const RIG_FILE: &str = "rig.json";

/// What stops a model directory from becoming an agent.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("model {dir}")]
    Model {
        dir: String,
        source: Box<crate::model::ModelError>,
    },
    #[error("{path}: the sensor rig the model was trained with")]
    Rig {
        path: String,
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

/// A trained model driving the ego.
pub struct NeuralAgent {
    name: String,
    model: DrivingModel,
    rig: SensorRig,
    controller: WaypointController,
    run_every: u64,
    tick: u64,
    waypoints: Vec<Point2>,
    cilrs_control: Option<Control>,
    device: Device,
}

impl NeuralAgent {
    /// Load the model in `dir` as the agent called `name`; the model runs every
    /// `run_every` ticks.
    pub fn load(name: &str, dir: &Path, run_every: u64) -> Result<NeuralAgent, LoadError> {
        let device = Device::Cpu;
        let (model, _vars) =
            crate::model::load(dir, &device).map_err(|source| LoadError::Model {
                dir: dir.display().to_string(),
                source: Box::new(source),
            })?;
        let rig_path = dir.join(RIG_FILE);
        let rig = match std::fs::read_to_string(&rig_path) {
            Ok(text) => serde_json::from_str(&text).map_err(|e| LoadError::Rig {
                path: rig_path.display().to_string(),
                source: Box::new(e),
            })?,
            Err(e) => {
                return Err(LoadError::Rig {
                    path: rig_path.display().to_string(),
                    source: Box::new(e),
                })
            }
        };
        Ok(NeuralAgent {
            name: name.to_string(),
            model,
            rig,
            controller: WaypointController::default(),
            run_every: run_every.max(1),
            tick: 0,
            waypoints: Vec::new(),
            cilrs_control: None,
            device,
        })
    }

    fn fail(&self, message: impl std::fmt::Display) -> AgentError {
        AgentError {
            agent: self.name.clone(),
            message: message.to_string(),
        }
    }

    /// Run the model on this tick's sensors.
    fn infer(&mut self, input: &AgentInput<'_>) -> Result<(), AgentError> {
        let obs = input
            .observation
            .ok_or_else(|| self.fail("no sensors were synthesised for it"))?;
        let cam = obs
            .camera
            .as_ref()
            .ok_or_else(|| self.fail("no camera image"))?;
        let (w, h) = (cam.width as usize, cam.height as usize);
        let n = w * h;
        let mut image = vec![0f32; 3 * n];
        for (p, px) in cam.rgb.chunks_exact(3).enumerate() {
            for c in 0..3 {
                image[c * n + p] = px[c] as f32 / 255.0;
            }
        }
        let t = |e: candle_core::Error| self.fail(e);
        let image = Tensor::from_vec(image, (1, 3, h, w), &self.device).map_err(t)?;
        let target = Tensor::from_vec(
            vec![input.target.x as f32, input.target.y as f32],
            (1, 2),
            &self.device,
        )
        .map_err(t)?;
        let speed = Tensor::from_vec(vec![input.speed as f32], 1, &self.device).map_err(t)?;
        let command_value = match input.command.value() {
            v if (1..=6).contains(&v) => v as f32,
            _ => 4.0,
        };
        let command = Tensor::from_vec(vec![command_value], 1, &self.device).map_err(t)?;
        let lidar = match &obs.bev {
            Some(b) => Some(
                Tensor::from_vec(b.data.clone(), (1, 2, b.rows, b.cols), &self.device)
                    .map_err(t)?,
            ),
            None => None,
        };
        let mut inputs = ModelInputs::new(&image)
            .target(&target)
            .speed(&speed)
            .command(&command);
        if let Some(l) = &lidar {
            inputs = inputs.lidar(l);
        }
        match self
            .model
            .forward(&inputs, Mode::Eval)
            .map_err(|e| self.fail(format!("{e:#}")))?
        {
            Prediction::Waypoints(wp) => {
                let v = wp
                    .flatten_all()
                    .and_then(|x| x.to_vec1::<f32>())
                    .map_err(t)?;
                if v.iter().any(|x| !x.is_finite()) {
                    return Err(self.fail("the model predicted a non-finite waypoint"));
                }
                self.waypoints = v
                    .chunks_exact(2)
                    .map(|p| Point2::new(p[0] as f64, p[1] as f64))
                    .collect();
            }
            Prediction::Controls(c) => {
                let one = |x: &Tensor| -> Result<f64, AgentError> {
                    let v = x
                        .flatten_all()
                        .and_then(|x| x.to_vec1::<f32>())
                        .map_err(t)?;
                    v.first()
                        .copied()
                        .filter(|x| x.is_finite())
                        .map(f64::from)
                        .ok_or_else(|| self.fail("the model predicted a non-finite control"))
                };
                // CILRS predicts CARLA's steer (positive right); ours is positive left.
                let (steer, throttle, brake) = (one(&c.steer)?, one(&c.throttle)?, one(&c.brake)?);
                self.cilrs_control = Some(Control::from_continuous(-steer, throttle, brake));
            }
        }
        Ok(())
    }
}

impl Agent for NeuralAgent {
    fn name(&self) -> &str {
        &self.name
    }

    fn sensors(&self) -> Sensors {
        Sensors {
            privileged: false,
            lidar: self.model.config().uses_lidar(),
            camera: true,
        }
    }

    fn rig(&self) -> Option<SensorRig> {
        Some(self.rig.clone())
    }

    fn reset(&mut self, _route: &RouteContext<'_>) {
        self.controller.reset();
        self.tick = 0;
        self.waypoints.clear();
        self.cilrs_control = None;
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let due = self.tick % self.run_every == 0
            || (self.waypoints.is_empty() && self.cilrs_control.is_none());
        self.tick += 1;
        if due {
            self.infer(input)?;
        }
        if self.model.config().decoder.kind == DecoderKind::Cilrs {
            return Ok(AgentOutput {
                control: self.cilrs_control.unwrap_or(Control::STOP),
                waypoints: Vec::new(),
            });
        }
        let control = self
            .controller
            .step(&self.waypoints, MetersPerSecond(input.speed));
        Ok(AgentOutput {
            control,
            waypoints: self.waypoints.clone(),
        })
    }
}

/// The default model directory of a neural agent name (`models/<name>`, with `tat`
/// meaning `models/tat-ct`).
pub fn default_model_dir(name: &str) -> PathBuf {
    let dir = if name == "tat" { "tat-ct" } else { name };
    crate::provision::project_root().join("models").join(dir)
}
