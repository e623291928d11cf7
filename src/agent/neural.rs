//! Neural agents: a trained [`DrivingModel`] (TAT, GRU or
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

use super::AgentKind;
use super::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use crate::control::{Control, WaypointController};
use crate::geom::Point2;
use crate::model::config::DecoderKind;
use crate::model::{DrivingModel, Mode, ModelInputs, Prediction};
use crate::sensors::Sensors;
use crate::sensors::{SensorRig, RIG_FILE};
use crate::units::MetersPerSecond;
use crate::world::World;
use candle_core::{Device, Tensor};
use std::path::Path;

/// What stops a model directory from becoming an agent.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error("model {dir}")]
    Model {
        dir: String,
        source: Box<crate::model::ModelError>,
    },
    #[error("{path}: {found}, but the model's config.json expects {expected}")]
    RigMismatch {
        path: String,
        found: String,
        expected: String,
    },
    #[error("{path}: the sensor rig the model was trained with")]
    Rig {
        path: String,
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}

/// Transfuser 2022's creep controller (`submission_agent.py`): a model without a
/// speed input that stands still sees much the same scene tick after tick and may
/// never start again (the inertia problem). After `stuck_s` at a standstill the ego
/// is driven at `speed` for `duration_s`, steered by the waypoints, unless the LiDAR
/// sees an obstacle in the box just ahead — then it brakes.
///
/// Transfuser counts 1100/2 agent steps at 10 Hz and creeps 30/2 of them: 55 s and
/// 1.5 s. Its safety box is 0–3 m ahead of the LiDAR, ±1.066 m to the side and
/// 0.5–1.45 m above the road; here it is read from the BEV's obstacle channel
/// (anything above 0.2 m), which the agent has at every tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Creep {
    pub stuck_s: f64,
    pub duration_s: f64,
    /// m/s
    pub speed: f64,
    /// Below this speed (m/s) the ego counts as standing.
    pub standstill_below: f64,
    pub box_ahead_m: f64,
    pub box_half_width_m: f64,
}

impl Default for Creep {
    fn default() -> Self {
        Creep {
            stuck_s: 55.0,
            duration_s: 1.5,
            speed: 4.0,
            standstill_below: 0.1,
            box_ahead_m: 3.0,
            box_half_width_m: 1.066,
        }
    }
}

/// Where the creep controller is: standing since, creeping until (simulation time).
#[derive(Clone, Copy, Debug, Default)]
struct CreepState {
    standing_since: Option<f64>,
    creeping_until: Option<f64>,
}

impl CreepState {
    /// Whether the creep drives at `time` (s) with the ego at `speed` (m/s): it
    /// starts after `stuck_s` at a standstill and lasts `duration_s`.
    fn step(&mut self, c: &Creep, time: f64, speed: f64) -> bool {
        if let Some(until) = self.creeping_until {
            if time < until {
                return true;
            }
            self.creeping_until = None;
        }
        if speed >= c.standstill_below {
            self.standing_since = None;
            return false;
        }
        let since = *self.standing_since.get_or_insert(time);
        if time - since >= c.stuck_s {
            self.standing_since = None;
            self.creeping_until = Some(time + c.duration_s);
            return true;
        }
        false
    }
}

/// Whether the BEV's obstacle channel (1) has a return in the creep's safety box.
fn obstacle_in_box(bev: &crate::sensors::Bev, cfg: &crate::sensors::BevConfig, c: &Creep) -> bool {
    // Sample the box at half a pixel, so that every pixel it touches is looked at.
    let step = 0.5 / cfg.pixels_per_meter.max(1e-3);
    let nx = (c.box_ahead_m / step).ceil() as usize;
    let ny = (2.0 * c.box_half_width_m / step).ceil() as usize;
    (0..=nx).any(|i| {
        (0..=ny).any(|j| {
            let x = (i as f64 * step).min(c.box_ahead_m);
            let y = (-c.box_half_width_m + j as f64 * step).min(c.box_half_width_m);
            cfg.pixel(x, y)
                .is_some_and(|(r, col)| r < bev.rows && col < bev.cols && bev.at(1, r, col) > 0.0)
        })
    })
}

/// Whether the rig renders what the model takes: the camera at its image size, the
/// BEV at its LiDAR size (when it uses LiDAR). `Err((found, expected))` otherwise — a
/// model fed other shapes would fail every tick and be scored "blocked".
fn check_rig(rig: &SensorRig, cfg: &crate::model::ModelConfig) -> Result<(), (String, String)> {
    let (w, h) = (rig.camera.width as usize, rig.camera.height as usize);
    if (w, h) != (cfg.image.width, cfg.image.height) {
        return Err((
            format!("a {w}×{h} camera"),
            format!("{}×{} images", cfg.image.width, cfg.image.height),
        ));
    }
    let (rows, cols) = rig.bev.shape();
    if cfg.uses_lidar() && (rows, cols) != (cfg.lidar.height, cfg.lidar.width) {
        return Err((
            format!("a {rows}×{cols} BEV"),
            format!("{}×{} LiDAR inputs", cfg.lidar.height, cfg.lidar.width),
        ));
    }
    Ok(())
}

/// What the driving-state heads said at the last forward (past the paper; see
/// [`crate::model::state_head`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DrivingState {
    /// The speed the ego should drive at, m/s: the classes' speeds weighted by their
    /// probabilities; 0 when the standstill class is the likeliest.
    pub speed: Option<f64>,
    /// The light head's probability that a light ahead says stop.
    pub light_stop: Option<f64>,
}

impl DrivingState {
    /// Above this probability the light head's "stop" is obeyed.
    pub const STOP_ABOVE: f64 = 0.5;

    fn from_logits(
        logits: &crate::model::state_head::StateLogits,
        classes: &[f64],
    ) -> candle_core::Result<DrivingState> {
        let probs = |t: &Tensor| -> candle_core::Result<Vec<f64>> {
            candle_nn::ops::softmax(t, 1)?
                .flatten_all()?
                .to_dtype(candle_core::DType::F64)?
                .to_vec1::<f64>()
        };
        let speed = match &logits.speed {
            Some(t) => {
                let p = probs(t)?;
                let likeliest = (0..p.len()).max_by(|&a, &b| p[a].total_cmp(&p[b]));
                Some(if likeliest == Some(0) {
                    0.0
                } else {
                    p.iter().zip(classes).map(|(p, c)| p * c).sum()
                })
            }
            None => None,
        };
        let light_stop = match &logits.light {
            Some(t) => probs(t)?.get(1).copied(),
            None => None,
        };
        Ok(DrivingState { speed, light_stop })
    }

    /// Whether the light head says stop.
    pub fn stop_for_light(&self) -> bool {
        self.light_stop.is_some_and(|p| p > Self::STOP_ABOVE)
    }
}

/// How a model with driving-state heads drives (`--heads`; models without heads
/// ignore it).
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    clap::ValueEnum,
    serde::Serialize,
    serde::Deserialize,
)]
#[serde(rename_all = "kebab-case")]
pub enum HeadsUse {
    /// The speed head gives the speed (0 at a predicted red), the waypoints the path
    /// (TransFuser++'s way); the creep yields to a predicted red.
    #[default]
    Drive,
    /// The waypoints drive, as without heads; the light head only holds the creep
    /// back at a predicted red. A light head that mistakes green for red then costs
    /// a creep, not a standstill.
    Gate,
    /// The speed head alone gives the speed (its standstill class holds the
    /// expert's stops at red too), the waypoints the path; the light head only holds
    /// the creep back. A light head unsure between several lamps in view then costs
    /// no standstill.
    Speed,
}

/// What drives the ego at a tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Driver {
    /// The creep controller (Transfuser 2022's fallback).
    Creep,
    /// The heads' speed, m/s, along the waypoints' path.
    HeadsSpeed(f64),
    /// The waypoints alone (TAT.md's PID).
    Waypoints,
}

impl std::fmt::Display for Driver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Driver::Creep => write!(f, "creep"),
            Driver::HeadsSpeed(v) => write!(f, "heads' speed {v:.1} m/s"),
            Driver::Waypoints => write!(f, "waypoints"),
        }
    }
}

/// A heads model's tick: what its heads said at the last forward and who drove on it
/// ([`AgentOutput::heads`]). Shown as two lines, as recordings print it.
#[derive(Clone, Debug, PartialEq)]
pub struct HeadsReading {
    pub state: DrivingState,
    pub driver: Driver,
}

impl std::fmt::Display for HeadsReading {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut said = Vec::new();
        if let Some(v) = self.state.speed {
            said.push(format!("speed {v:.1} m/s"));
        }
        if let Some(p) = self.state.light_stop {
            said.push(format!("light stop {p:.2}"));
        }
        writeln!(f, "heads: {}", said.join(", "))?;
        write!(f, "driver: {}", self.driver)
    }
}

impl HeadsUse {
    /// Who drives, given the heads' latest outputs; `creep_due` (which advances the
    /// creep's clock) is asked only when a creep may drive: never past a predicted red.
    fn driver(self, state: Option<&DrivingState>, creep_due: impl FnOnce() -> bool) -> Driver {
        let red = state.is_some_and(DrivingState::stop_for_light);
        if !red && creep_due() {
            return Driver::Creep;
        }
        match (self, state) {
            (HeadsUse::Drive, Some(_)) if red => Driver::HeadsSpeed(0.0),
            (HeadsUse::Drive | HeadsUse::Speed, Some(DrivingState { speed: Some(v), .. })) => {
                Driver::HeadsSpeed(*v)
            }
            _ => Driver::Waypoints,
        }
    }
}

/// The path the heads' speed is driven along: the waypoints, unless the first two
/// lie within [`HEADS_MIN_PATH_M`] of the ego, as when the waypoint decoder says
/// "stand" while the speed head says "go" (the start after a stop, the very case the
/// heads are for). The aim point of such bunched waypoints is a few centimetres from
/// the ego and its angle is noise, so the ego then heads for the route's target
/// point (ego frame), which the model sees too. Waypoints that are unusable for the
/// controller (too few, non-finite) are kept, so that it stops.
fn heads_path(waypoints: &[Point2], target: Point2) -> Vec<Point2> {
    let bunched = waypoints.len() >= 2
        && waypoints[1].coords.norm() < HEADS_MIN_PATH_M
        && waypoints[..2]
            .iter()
            .all(|w| w.x.is_finite() && w.y.is_finite());
    let dir = target.coords.try_normalize(1e-6);
    match dir {
        Some(d) if bunched && target.x > 0.0 => {
            vec![Point2::from(d), Point2::from(2.0 * d)]
        }
        _ => waypoints.to_vec(),
    }
}

/// The second waypoint (1 s ahead) closer than this to the ego, metres, is no path
/// for [`heads_path`]: the slowest moving speed class (2 m/s) puts the expert's
/// second waypoint ~2 m ahead.
const HEADS_MIN_PATH_M: f64 = 0.5;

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
    creep: Option<Creep>,
    creep_state: CreepState,
    heads_use: HeadsUse,
    /// The heads' latest outputs (models with driving-state heads).
    state: Option<DrivingState>,
    /// Wall time in [`infer`](Self::infer) since the last reset.
    inference: std::time::Duration,
    /// A one-thread pool the forward runs in: beside SUMO a batch-1 forward is
    /// faster on the calling thread alone than split over the global pool, whose
    /// second thread waits for a core SUMO holds (`bench loop`: 5.1 against 8.1 ms a
    /// tick on 2 cores). `None` if the pool could not be made (the global pool then).
    pool: Option<std::sync::Arc<rayon::ThreadPool>>,
}

impl NeuralAgent {
    /// Load the model in `dir` as an agent of `kind`; the model runs every
    /// `run_every` ticks.
    pub fn load(kind: AgentKind, dir: &Path, run_every: u64) -> Result<NeuralAgent, LoadError> {
        let device = Device::Cpu;
        let model_err = |source| LoadError::Model {
            dir: dir.display().to_string(),
            source: Box::new(source),
        };
        let (mut model, _vars) = crate::model::load(dir, &device).map_err(model_err)?;
        // The agent only infers: its batch norms go into the convolutions.
        model.fold_batch_norms().map_err(model_err)?;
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
        check_rig(&rig, model.config()).map_err(|(found, expected)| LoadError::RigMismatch {
            path: rig_path.display().to_string(),
            found,
            expected,
        })?;
        Ok(NeuralAgent {
            name: kind.name().to_string(),
            model,
            rig,
            controller: WaypointController::default(),
            run_every: run_every.max(1),
            tick: 0,
            waypoints: Vec::new(),
            cilrs_control: None,
            device,
            creep: None,
            creep_state: CreepState::default(),
            heads_use: HeadsUse::default(),
            state: None,
            inference: std::time::Duration::ZERO,
            pool: rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .build()
                .ok()
                .map(std::sync::Arc::new),
        })
    }

    /// Whether the model runs at the coming tick.
    fn due(&self) -> bool {
        self.tick.is_multiple_of(self.run_every)
            || (self.waypoints.is_empty() && self.cilrs_control.is_none())
    }

    /// With Transfuser 2022's creep controller (see [`Creep`]).
    pub fn with_creep(mut self, creep: Creep) -> Self {
        self.creep = Some(creep);
        self
    }

    /// Its heads (if the model has any) used this way.
    pub fn with_heads_use(mut self, heads_use: HeadsUse) -> Self {
        self.heads_use = heads_use;
        self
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
        let speed = Tensor::from_vec(vec![input.speed.0 as f32], 1, &self.device).map_err(t)?;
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
        let (prediction, logits) = self
            .model
            .forward_all(&inputs, Mode::Eval)
            .map_err(|e| self.fail(format!("{e:#}")))?;
        let state = match &logits {
            Some(l) => {
                let s = DrivingState::from_logits(l, &self.model.config().heads.speed_classes)
                    .map_err(t)?;
                if s.speed.is_some_and(|v| !v.is_finite())
                    || s.light_stop.is_some_and(|p| !p.is_finite())
                {
                    return Err(self.fail("the model's driving-state heads are not finite"));
                }
                Some(s)
            }
            None => None,
        };
        match prediction {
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
        self.state = state;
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
        self.creep_state = CreepState::default();
        self.state = None;
        self.inference = std::time::Duration::ZERO;
    }

    fn inference_time(&self) -> std::time::Duration {
        self.inference
    }

    fn sensors_for(&self, world: &World) -> Sensors {
        let all = self.sensors();
        if self.due() {
            return all;
        }
        // Between forwards only the creep looks at the sensors (the BEV's safety box),
        // on the ticks it drives: asked of a copy of its state, as run_step will.
        let creeps = self.creep.is_some_and(|c| {
            let mut probe = self.creep_state;
            probe.step(&c, world.time.0, world.ego.speed)
        });
        Sensors {
            lidar: all.lidar && creeps,
            ..Sensors::default()
        }
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let due = self.due();
        self.tick += 1;
        if due {
            let t = std::time::Instant::now();
            let r = match self.pool.clone() {
                Some(pool) => pool.install(|| self.infer(input)),
                None => self.infer(input),
            };
            self.inference += t.elapsed();
            r?;
        }
        if self.model.config().decoder.kind == DecoderKind::Cilrs {
            return Ok(AgentOutput::new(
                self.cilrs_control.unwrap_or(Control::STOP),
                Vec::new(),
            ));
        }
        let speed = input.speed;
        let (creep, creep_state) = (self.creep, &mut self.creep_state);
        let driver = self.heads_use.driver(self.state.as_ref(), || {
            creep.is_some_and(|c| creep_state.step(&c, input.time.0, speed.0))
        });
        let control = match (driver, creep) {
            (Driver::Creep, Some(c)) => {
                // An image-only model has no LiDAR to check the box with.
                let blocked = input
                    .observation
                    .and_then(|o| o.bev.as_ref())
                    .is_some_and(|bev| obstacle_in_box(bev, &self.rig.bev, &c));
                if blocked {
                    Control::STOP
                } else {
                    let mut u = self.controller.step_forced(
                        &self.waypoints,
                        speed,
                        MetersPerSecond(c.speed),
                    );
                    // Transfuser 2022 halves the steer while creeping.
                    u.steer *= 0.5;
                    u
                }
            }
            (Driver::HeadsSpeed(v), _) => {
                let path = heads_path(&self.waypoints, input.target);
                self.controller
                    .step_forced(&path, speed, MetersPerSecond(v))
            }
            _ => self.controller.step(&self.waypoints, speed),
        };
        let fallback = driver == Driver::Creep;
        let mut out = AgentOutput::new(control, self.waypoints.clone());
        out.heads = self
            .state
            .clone()
            .map(|state| HeadsReading { state, driver });
        Ok(if fallback { out.from_fallback() } else { out })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sensors::{Bev, BevConfig};

    #[test]
    fn creep_starts_after_the_stuck_time_lasts_its_duration_and_restarts_the_count() {
        let c = Creep::default();
        let mut st = CreepState::default();
        let dt = 0.05;
        let ticks = |t0: f64, t1: f64| {
            (0..)
                .map(move |k| t0 + k as f64 * dt)
                .take_while(move |&t| t < t1)
        };
        // Moving: never.
        assert!(ticks(0.0, 100.0).all(|t| !st.step(&c, t, 3.0)));
        // Standing from 100 s: nothing until 155 s, then 1.5 s of creep.
        assert!(ticks(100.0, 154.9).all(|t| !st.step(&c, t, 0.0)));
        let creeping: Vec<f64> = ticks(154.9, 160.0)
            .filter(|&t| st.step(&c, t, 0.0))
            .collect();
        let (first, last) = (creeping[0], *creeping.last().unwrap());
        assert!((first - 155.0).abs() < dt + 1e-9, "creep began at {first}");
        assert!(
            last < 156.5 + 1e-9 && last > 156.4 - 1e-9,
            "creep ended at {last}"
        );
        // Still standing after it: the next creep is another 55 s later.
        assert!(ticks(160.0, 211.0).all(|t| !st.step(&c, t, 0.0)));
        assert!(ticks(211.0, 212.0).any(|t| st.step(&c, t, 0.0)));
        // A moment of motion resets the count.
        let mut st = CreepState::default();
        assert!(ticks(0.0, 50.0).all(|t| !st.step(&c, t, 0.0)));
        assert!(!st.step(&c, 50.0, 1.0));
        assert!(ticks(50.05, 100.0).all(|t| !st.step(&c, t, 0.0)));
    }

    #[test]
    fn the_heads_speed_is_the_expected_class_speed_and_a_likely_standstill_stops() {
        use crate::model::state_head::StateLogits;
        let dev = Device::Cpu;
        let classes = [0.0, 2.0, 4.0, 6.0];
        let logits = |speed: [f32; 4], light: [f32; 2]| StateLogits {
            speed: Some(Tensor::from_vec(speed.to_vec(), (1, 4), &dev).unwrap()),
            light: Some(Tensor::from_vec(light.to_vec(), (1, 2), &dev).unwrap()),
        };
        // Mostly 6 m/s, a little 4: between them, nearer 6.
        let s = DrivingState::from_logits(&logits([-9.0, -9.0, 0.0, 2.0], [3.0, 0.0]), &classes)
            .unwrap();
        let v = s.speed.unwrap();
        assert!(v > 5.0 && v < 6.0, "{v}");
        assert!(!s.stop_for_light());
        // The standstill class the likeliest: stop, whatever the rest says.
        let s = DrivingState::from_logits(&logits([1.0, -9.0, 0.9, 0.9], [0.0, 3.0]), &classes)
            .unwrap();
        assert_eq!(s.speed, Some(0.0));
        assert!(s.stop_for_light());
        let p = s.light_stop.unwrap();
        assert!((p - 1.0 / (1.0 + (-3f64).exp())).abs() < 1e-6, "{p}");
    }

    #[test]
    fn heads_drive_gate_or_give_the_speed_and_no_creep_passes_a_predicted_red() {
        let state = |speed: f64, light_stop: f64| DrivingState {
            speed: Some(speed),
            light_stop: Some(light_stop),
        };
        let (red, green) = (state(4.0, 0.9), state(4.0, 0.1));
        let due = || true;
        let never = || false;
        let asked = std::cell::Cell::new(false);
        let watched = || {
            asked.set(true);
            true
        };
        for heads in [HeadsUse::Drive, HeadsUse::Gate, HeadsUse::Speed] {
            // At a predicted red the creep's clock is not even asked.
            assert_ne!(heads.driver(Some(&red), watched), Driver::Creep);
            assert!(!asked.get());
            assert_eq!(heads.driver(Some(&green), due), Driver::Creep);
            // Without heads (or a state yet) the waypoints drive, the creep as due.
            assert_eq!(heads.driver(None, never), Driver::Waypoints);
            assert_eq!(heads.driver(None, due), Driver::Creep);
        }
        assert_eq!(
            HeadsUse::Drive.driver(Some(&red), due),
            Driver::HeadsSpeed(0.0)
        );
        assert_eq!(
            HeadsUse::Drive.driver(Some(&green), never),
            Driver::HeadsSpeed(4.0)
        );
        assert_eq!(HeadsUse::Gate.driver(Some(&red), due), Driver::Waypoints);
        assert_eq!(
            HeadsUse::Gate.driver(Some(&green), never),
            Driver::Waypoints
        );
        // The speed head drives through a predicted red (its own class says stop there),
        // which holds only the creep back.
        assert_eq!(
            HeadsUse::Speed.driver(Some(&red), due),
            Driver::HeadsSpeed(4.0)
        );
        assert_eq!(
            HeadsUse::Speed.driver(Some(&state(0.0, 0.1)), never),
            Driver::HeadsSpeed(0.0)
        );
        // A light head alone (no speed head): a red stops the driving heads.
        let light_only = DrivingState {
            speed: None,
            light_stop: Some(0.9),
        };
        assert_eq!(
            HeadsUse::Drive.driver(Some(&light_only), due),
            Driver::HeadsSpeed(0.0)
        );
    }

    #[test]
    fn the_heads_drive_along_the_waypoints_or_toward_the_target_when_they_bunch() {
        let spread = [Point2::new(1.0, 0.1), Point2::new(2.0, 0.3)];
        let target = Point2::new(10.0, -10.0);
        assert_eq!(heads_path(&spread, target), spread.to_vec());
        // Bunched at the ego: toward the target point, 1 m and 2 m out.
        let bunched = [Point2::new(0.05, 0.01), Point2::new(0.1, 0.02)];
        let p = heads_path(&bunched, target);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((p[0] - Point2::new(h, -h)).norm() < 1e-12, "{p:?}");
        assert!(
            (p[1] - Point2::new(2.0 * h, -2.0 * h)).norm() < 1e-12,
            "{p:?}"
        );
        // A target behind the ego or at it is no direction: the waypoints stay.
        assert_eq!(
            heads_path(&bunched, Point2::new(-5.0, 1.0)),
            bunched.to_vec()
        );
        assert_eq!(heads_path(&bunched, Point2::origin()), bunched.to_vec());
        // Unusable waypoints stay unusable (the controller stops on them).
        let nan = [Point2::new(f64::NAN, 0.0), Point2::new(0.0, 0.0)];
        assert!(heads_path(&nan, target)[0].x.is_nan());
        assert!(heads_path(&[], target).is_empty());
    }

    #[test]
    fn the_safety_box_sees_obstacles_just_ahead_only() {
        let cfg = BevConfig::default();
        let (rows, cols) = cfg.shape();
        let with = |x: f64, y: f64, ch: usize| {
            let mut bev = Bev {
                rows,
                cols,
                data: vec![0.0; 2 * rows * cols],
            };
            let (r, c) = cfg.pixel(x, y).unwrap();
            bev.data[(ch * rows + r) * cols + c] = 0.2;
            bev
        };
        let c = Creep::default();
        assert!(obstacle_in_box(&with(2.0, 0.0, 1), &cfg, &c));
        assert!(obstacle_in_box(&with(0.1, -1.0, 1), &cfg, &c));
        assert!(
            !obstacle_in_box(&with(2.0, 0.0, 0), &cfg, &c),
            "ground is no obstacle"
        );
        assert!(
            !obstacle_in_box(&with(5.0, 0.0, 1), &cfg, &c),
            "too far ahead"
        );
        assert!(
            !obstacle_in_box(&with(2.0, 2.0, 1), &cfg, &c),
            "beside the lane"
        );
    }
}
