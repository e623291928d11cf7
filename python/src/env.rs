//! One route driven from Python, tick by tick: [`Env`] owns the net, the planned
//! route, the sensors' scene and a [`SteppedEpisode`] per `reset`. The Gymnasium
//! environment (`tat_sumo.DrivingEnv`) turns what it returns into numpy arrays,
//! rewards and `terminated`/`truncated`.
//!
//! The episode is the one `tat-sumo eval` drives for the same route and seed: the
//! same traffic default (the leaderboard's density scaled to the net), the same
//! scripted events (pinned in the route file, else placed per km with eval's seed),
//! the same SUMO settings, the route's position as its index.

use crate::{anyhow_error, input_error, SimulationError};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyDict, PyList};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tat_sumo::agent::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use tat_sumo::control::Control;
use tat_sumo::net::Net;
use tat_sumo::provision::WorkDir;
use tat_sumo::scenario::events::{place_events, ScenarioMap};
use tat_sumo::scenario::{plan_route, PlanOptions, PlannedRoute, RouteSpec};
use tat_sumo::score::{Infraction, LeaderboardVersion};
use tat_sumo::sensors::{Observation, Sensing, SensorRig, Sensors};
use tat_sumo::sim::{
    EpisodeConfig, EpisodeOutcome, StepAction, StepError, StepSetup, StepView, Stepped,
    SteppedEpisode, TrafficConfig,
};

/// How often a wait in Rust looks for Ctrl-C.
const SIGNAL_POLL: Duration = Duration::from_millis(50);

struct Inner {
    net: Arc<Net>,
    spec: RouteSpec,
    plan: Arc<PlannedRoute>,
    index: usize,
    base: EpisodeConfig,
    pinned: ScenarioMap,
    events_per_km: f64,
    sensors: Sensors,
    rig: SensorRig,
    episode: Option<SteppedEpisode>,
    /// The episodes' SUMO inputs; removed with the env.
    _work: WorkDir,
}

/// One route of a route file, stepped from Python.
#[pyclass(module = "tat_sumo._native")]
pub struct Env {
    inner: Mutex<Inner>,
}

impl Inner {
    fn setup(&self, seed: u64) -> StepSetup {
        let mut cfg = self.base.clone();
        cfg.seed = seed;
        let events = match self.pinned.get(&self.spec.id) {
            Some(p) => p.clone(),
            None => place_events(
                &self.net,
                &self.plan,
                tat_sumo::eval::batch::event_seed(seed, self.index),
                self.events_per_km,
            ),
        };
        StepSetup {
            net: self.net.clone(),
            spec: self.spec.clone(),
            plan: self.plan.clone(),
            cfg,
            index: self.index,
            events,
            sensors: self.sensors,
            rig: self.rig.clone(),
        }
    }
}

fn step_error(e: StepError) -> PyErr {
    match e {
        StepError::Episode(e) => SimulationError::new_err(crate::chain(&e)),
        StepError::NotAwaiting(why) => PyRuntimeError::new_err(format!(
            "step() out of turn: {why}; call reset() to start an episode"
        )),
        StepError::Gone => SimulationError::new_err(e.to_string()),
    }
}

/// Wait for the episode's next view or end, detached from Python, checking for
/// Ctrl-C between waits; on Ctrl-C the episode (and its SUMO) is closed first.
fn wait(py: Python<'_>, ep: &mut SteppedEpisode) -> PyResult<Stepped> {
    loop {
        match py.detach(|| ep.next(SIGNAL_POLL)) {
            Ok(Some(s)) => return Ok(s),
            Ok(None) => {
                if let Err(e) = py.check_signals() {
                    py.detach(|| ep.close());
                    return Err(e);
                }
            }
            Err(e) => return Err(step_error(e)),
        }
    }
}

fn infraction_dict<'py>(py: Python<'py>, i: &Infraction) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", i.kind.key())?;
    d.set_item("message", &i.message)?;
    d.set_item("time", i.time)?;
    d.set_item("location", (i.location[0], i.location[1], i.location[2]))?;
    // The factor it multiplies the infraction penalty by (1 for those that only
    // end the route).
    let f = LeaderboardVersion::V1_0.penalties().factor(i).0;
    d.set_item("penalty", f)?;
    Ok(d)
}

fn infraction_list<'py>(py: Python<'py>, all: &[Infraction]) -> PyResult<Bound<'py, PyList>> {
    let l = PyList::empty(py);
    for i in all {
        l.append(infraction_dict(py, i)?)?;
    }
    Ok(l)
}

/// A sensor's bytes, when it was rendered.
type Buffer<'py> = Option<Bound<'py, PyByteArray>>;

/// The camera's RGB bytes (H × W × 3) and the BEV's f32 bytes (2 × H × W, native
/// order), when rendered: written once, into fresh bytearrays that numpy wraps as
/// they are (writable, and never shared between two observations).
fn sensor_bytes<'py>(py: Python<'py>, obs: &Observation) -> PyResult<(Buffer<'py>, Buffer<'py>)> {
    let camera = match &obs.camera {
        Some(c) => Some(PyByteArray::new_with(py, c.rgb.len(), |buf| {
            buf.copy_from_slice(&c.rgb);
            Ok(())
        })?),
        None => None,
    };
    let bev = match &obs.bev {
        Some(b) => Some(PyByteArray::new_with(py, b.data.len() * 4, |buf| {
            for (out, v) in buf.chunks_exact_mut(4).zip(&b.data) {
                out.copy_from_slice(&v.to_ne_bytes());
            }
            Ok(())
        })?),
        None => None,
    };
    Ok((camera, bev))
}

fn view_dict<'py>(py: Python<'py>, v: &StepView) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("tick", v.tick)?;
    d.set_item("time", v.time.0)?;
    d.set_item("speed", v.speed.0)?;
    d.set_item("target", (v.target.x, v.target.y))?;
    d.set_item("command", v.command.value())?;
    let (camera, bev) = sensor_bytes(py, &v.observation)?;
    d.set_item("camera", camera)?;
    d.set_item("lidar", bev)?;
    d.set_item("ego", (v.ego.x, v.ego.y, v.ego.yaw))?;
    d.set_item("route_completion", v.route_completion.0)?;
    d.set_item("infractions", infraction_list(py, &v.infractions)?)?;
    Ok(d)
}

fn outcome_dict<'py>(py: Python<'py>, o: &EpisodeOutcome) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let r = &o.record;
    d.set_item("status", r.status.as_str())?;
    d.set_item("route_completion", r.scores.score_route.0)?;
    d.set_item("driving_score", r.scores.score_composed.0)?;
    d.set_item("infraction_penalty", r.scores.score_penalty.0)?;
    d.set_item("duration_game", r.meta.duration_game)?;
    d.set_item("infractions", infraction_list(py, &o.infractions)?)?;
    d.set_item(
        "record_json",
        serde_json::to_string(r).map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
    )?;
    d.set_item("ticks", o.stages.ticks)?;
    d.set_item("stages_ms", stages_dict(py, &o.stages)?)?;
    Ok(d)
}

/// Milliseconds per tick by stage (the loop's own accounting, `bench loop`'s).
fn stages_dict<'py>(
    py: Python<'py>,
    s: &tat_sumo::sim::StageTimes,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let per = |t: Duration| t.as_secs_f64() * 1e3 / s.ticks.max(1) as f64;
    for (name, t) in s.stages() {
        d.set_item(name, per(t))?;
    }
    d.set_item("tick", per(s.total))?;
    Ok(d)
}

/// Check a control from Python: finite numbers in range.
fn control(steer: f64, throttle: f64, brake: f64) -> PyResult<Control> {
    for (name, v, lo, hi) in [
        ("steer", steer, -1.0, 1.0),
        ("throttle", throttle, 0.0, 1.0),
        ("brake", brake, 0.0, 1.0),
    ] {
        if !v.is_finite() {
            return Err(PyValueError::new_err(format!(
                "action: {name} is {v}; expected a finite number in [{lo}, {hi}]"
            )));
        }
    }
    Ok(Control::from_continuous(steer, throttle, brake))
}

/// Replays a list of controls, one per tick, then brakes (the Rust loop's side of
/// the speed comparison).
struct Replay {
    controls: Vec<Control>,
    tick: usize,
    sensors: Sensors,
    rig: SensorRig,
}

impl Agent for Replay {
    fn name(&self) -> &str {
        "replay"
    }
    fn sensors(&self) -> Sensors {
        self.sensors
    }
    fn rig(&self) -> Option<SensorRig> {
        Some(self.rig.clone())
    }
    fn reset(&mut self, _route: &RouteContext<'_>) {
        self.tick = 0;
    }
    fn run_step(&mut self, _input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let c = self
            .controls
            .get(self.tick)
            .copied()
            .unwrap_or(Control::STOP);
        self.tick += 1;
        Ok(AgentOutput::new(c, Vec::new()))
    }
}

#[pymethods]
impl Env {
    /// Load `routes` (and its net: `net`, else the `town` of its first route), plan
    /// route `route_index` (or the route whose id is `route_id`), build the sensors'
    /// scene for `rig_json` (the schema of rig.json; the default rig when `None`).
    #[new]
    #[pyo3(signature = (routes, route_index=None, route_id=None, net=None, rig_json=None, camera=true, lidar=true, vehicles=None, pedestrians=None, no_traffic=false, events_per_km=4.0, carla_coords=false))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        routes: PathBuf,
        route_index: Option<usize>,
        route_id: Option<String>,
        net: Option<String>,
        rig_json: Option<String>,
        camera: bool,
        lidar: bool,
        vehicles: Option<usize>,
        pedestrians: Option<usize>,
        no_traffic: bool,
        events_per_km: f64,
        carla_coords: bool,
    ) -> PyResult<Env> {
        if !events_per_km.is_finite() || events_per_km < 0.0 {
            return Err(PyValueError::new_err(format!(
                "events_per_km = {events_per_km}: expected a finite number of at least 0"
            )));
        }
        let rig: SensorRig = match &rig_json {
            Some(j) => {
                serde_json::from_str(j).map_err(|e| PyValueError::new_err(format!("rig: {e}")))?
            }
            None => SensorRig::default(),
        };
        if camera && (rig.camera.width == 0 || rig.camera.height == 0) {
            return Err(PyValueError::new_err(
                "rig: the camera's width and height must be at least 1",
            ));
        }
        if !routes.is_file() {
            return Err(pyo3::exceptions::PyFileNotFoundError::new_err(format!(
                "routes: no route file {}",
                routes.display()
            )));
        }
        py.detach(move || {
            let (net_path, net_model, file) =
                tat_sumo::cli::routes::load(&routes, net.as_deref(), carla_coords)
                    .map_err(|e| anyhow_error(&e))?;
            let index = match (route_index, &route_id) {
                (_, Some(id)) => file
                    .routes
                    .iter()
                    .position(|r| &r.id == id)
                    .ok_or_else(|| {
                        let ids: Vec<&str> = file.routes.iter().map(|r| r.id.as_str()).collect();
                        PyValueError::new_err(format!(
                            "route: {} has no route with id {id:?} (its ids: {})",
                            routes.display(),
                            ids.join(", ")
                        ))
                    })?,
                (Some(i), None) if i < file.routes.len() => i,
                (Some(i), None) => {
                    return Err(PyValueError::new_err(format!(
                        "route: {} holds {} routes; index {i} is past its end",
                        routes.display(),
                        file.routes.len()
                    )))
                }
                (None, None) => 0,
            };
            let spec = file.routes[index].clone();
            let plan = plan_route(&net_model, &spec, &PlanOptions::default()).map_err(|e| {
                // The planner's message names the route and the keypoint.
                PyValueError::new_err(format!(
                    "{}:{}: {}",
                    routes.display(),
                    spec.line,
                    crate::chain(&e)
                ))
            })?;
            let pinned =
                tat_sumo::scenario::events::read_scenarios(&routes).map_err(|e| input_error(&e))?;
            let work = WorkDir::new("python-env")
                .map_err(|e| PyRuntimeError::new_err(format!("a work folder: {e}")))?;
            let mut base = EpisodeConfig::new(net_path, work.path().to_path_buf());
            base.traffic = if no_traffic {
                None
            } else {
                let density = TrafficConfig::leaderboard_density(&net_model);
                let vehicles = vehicles.unwrap_or(density.vehicles);
                Some(TrafficConfig {
                    vehicles,
                    pedestrians: pedestrians.unwrap_or(vehicles / 2),
                })
            };
            // Python turns Ctrl-C into an exception: SUMO must not get it as well
            // (the episode ends it when the exception is raised).
            base.own_process_group = true;
            let sensors = Sensors {
                privileged: false,
                lidar,
                camera,
            };
            if sensors.any_rendered() {
                base.sensing = Some(Arc::new(Sensing::new(
                    &net_model,
                    &Default::default(),
                    rig.clone(),
                )));
            }
            Ok(Env {
                inner: Mutex::new(Inner {
                    net: Arc::new(net_model),
                    spec,
                    plan: Arc::new(plan),
                    index,
                    base,
                    pinned,
                    events_per_km,
                    sensors,
                    rig,
                    episode: None,
                    _work: work,
                }),
            })
        })
    }

    /// Start an episode seeded `seed` (SUMO's seed, the traffic's and the scripted
    /// events', as `eval --seed`); closes the one before. Returns the first view.
    fn reset<'py>(&self, py: Python<'py>, seed: u64) -> PyResult<Bound<'py, PyDict>> {
        let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(mut old) = inner.episode.take() {
            py.detach(|| old.close());
        }
        let setup = inner.setup(seed);
        let mut ep = SteppedEpisode::begin(setup)
            .map_err(|e| PyRuntimeError::new_err(format!("the episode's thread: {e}")))?;
        match wait(py, &mut ep)? {
            Stepped::Running(v) => {
                inner.episode = Some(ep);
                view_dict(py, &v)
            }
            Stepped::Ended(o) => Err(SimulationError::new_err(format!(
                "the route ended before its first tick ({})",
                o.record.status
            ))),
        }
    }

    /// One tick with a control: steer in [-1, 1] (positive left), throttle and
    /// brake in [0, 1] (Transfuser's mapping: a brake under 0.05 is none, a
    /// throttle above the brake cancels it). Returns `(False, view)` while the route
    /// goes on, `(True, outcome)` when it ended.
    fn step_control<'py>(
        &self,
        py: Python<'py>,
        steer: f64,
        throttle: f64,
        brake: f64,
    ) -> PyResult<(bool, Bound<'py, PyDict>)> {
        let c = control(steer, throttle, brake)?;
        self.step(py, StepAction::Control(c))
    }

    /// One tick with waypoints (ego frame, x forward, y left, metres, 0.5 s apart)
    /// driven by the project's PID controller.
    fn step_waypoints<'py>(
        &self,
        py: Python<'py>,
        points: Vec<(f64, f64)>,
    ) -> PyResult<(bool, Bound<'py, PyDict>)> {
        if points.is_empty() {
            return Err(PyValueError::new_err(
                "action: no waypoints; expected at least one (x, y) point",
            ));
        }
        if let Some((k, p)) = points
            .iter()
            .enumerate()
            .find(|(_, p)| !(p.0.is_finite() && p.1.is_finite()))
        {
            return Err(PyValueError::new_err(format!(
                "action: waypoint {k} is ({}, {}); expected finite metres",
                p.0, p.1
            )));
        }
        let w = points
            .into_iter()
            .map(|(x, y)| tat_sumo::geom::Point2::new(x, y))
            .collect();
        self.step(py, StepAction::Waypoints(w))
    }

    /// End the episode now (SUMO is killed and reaped before this returns).
    fn close(&self, py: Python<'_>) {
        let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(mut ep) = inner.episode.take() {
            py.detach(|| ep.close());
        }
    }

    /// Drive the same route in the Rust loop alone (no Python per tick), seeded
    /// `seed`, with `controls` (steer, throttle, brake as `step_control` takes them)
    /// one per tick, braking after them: the same episode a Python run with those
    /// actions drove. Returns the outcome (with the loop's ms per tick by stage) and
    /// the wall seconds of the whole episode.
    fn replay<'py>(
        &self,
        py: Python<'py>,
        seed: u64,
        controls: Vec<(f64, f64, f64)>,
    ) -> PyResult<(Bound<'py, PyDict>, f64)> {
        let controls = controls
            .into_iter()
            .map(|(s, t, b)| control(s, t, b))
            .collect::<PyResult<Vec<_>>>()?;
        let setup = {
            let inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
            inner.setup(seed)
        };
        let (outcome, wall) = py
            .detach(move || {
                let rt = tokio::runtime::Builder::new_current_thread()
                    .enable_all()
                    .build()
                    .map_err(|e| e.to_string())?;
                let mut agent = Replay {
                    controls,
                    tick: 0,
                    sensors: setup.sensors,
                    rig: setup.rig.clone(),
                };
                let t = std::time::Instant::now();
                let o = rt
                    .block_on(tat_sumo::sim::run_episode(
                        &setup.net,
                        &setup.spec,
                        &setup.plan,
                        &mut agent,
                        &setup.cfg,
                        setup.index,
                        &setup.events,
                    ))
                    .map_err(|e| crate::chain(&e))?;
                Ok::<_, String>((o, t.elapsed().as_secs_f64()))
            })
            .map_err(SimulationError::new_err)?;
        Ok((outcome_dict(py, &outcome)?, wall))
    }

    /// The camera's (height, width) and the BEV's (rows, cols) in this rig.
    #[getter]
    fn shapes(&self) -> ((u32, u32), (usize, usize)) {
        let inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        (
            (inner.rig.camera.height, inner.rig.camera.width),
            inner.rig.bev.shape(),
        )
    }

    /// The route's id, its position in the file, its dense length (m) and its
    /// timeout (s of game time).
    #[getter]
    fn route(&self) -> (String, usize, f64, f64) {
        let inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        (
            inner.spec.id.clone(),
            inner.index,
            inner.plan.length.0,
            tat_sumo::score::criteria::route_timeout(inner.plan.length).0,
        )
    }
}

impl Env {
    fn step<'py>(
        &self,
        py: Python<'py>,
        action: StepAction,
    ) -> PyResult<(bool, Bound<'py, PyDict>)> {
        let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
        let Some(ep) = inner.episode.as_mut() else {
            return Err(PyRuntimeError::new_err(
                "step() before reset(): call reset() to start an episode",
            ));
        };
        if ep.has_ended() {
            return Err(PyRuntimeError::new_err(
                "step() after the episode ended: call reset() to start another",
            ));
        }
        ep.act(action).map_err(step_error)?;
        match wait(py, ep)? {
            Stepped::Running(v) => Ok((false, view_dict(py, &v)?)),
            Stepped::Ended(o) => Ok((true, outcome_dict(py, &o)?)),
        }
    }
}
