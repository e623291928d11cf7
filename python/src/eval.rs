//! `tat-sumo eval` from Python: the same command line (parsed by the same clap
//! definitions, so a flag means the same and a bad one is refused with the same
//! words), the same batch runner, the same results.json, summary.md and PNGs. The
//! agent is a built-in one (`--agent ...`) or a Python object behind [`PyAgent`],
//! which hands each tick's sensors to the package's leaderboard adapter
//! (`tat_sumo.leaderboard`) and takes the control it returns.
//!
//! Ctrl-C and a Python agent's exception end the batch the same way: a stop flag
//! ends every episode in progress before its next tick, nothing is recorded for
//! them (the routes finished before are kept, `resume=True` continues), SUMO is
//! killed, then the exception is raised — the agent's own, with its traceback.

use crate::{anyhow_error, input_error};
use clap::Parser;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tat_sumo::agent::{Agent, AgentError, AgentInput, AgentOutput, AgentSpec, RouteContext};
use tat_sumo::cli::{Cli, Command};
use tat_sumo::control::Control;
use tat_sumo::sensors::{SensorRig, Sensors};

/// The first Python exception of a batch, kept until the batch has stopped.
type Failure = Arc<Mutex<Option<PyErr>>>;

/// A Python agent as the batch runner sees it. Its Python side (`adapter`) has
/// `reset(route_id)` and `step(frame, timestamp, rgb, rgb_shape, bev, bev_shape,
/// speed, target, command) -> (steer, throttle, brake)` in CARLA's convention.
struct PyAgent {
    name: String,
    adapter: Py<PyAny>,
    sensors: Sensors,
    rig: SensorRig,
    failure: Failure,
    stop: Arc<AtomicBool>,
    frame: u64,
}

impl PyAgent {
    fn fail(&self, e: PyErr) -> AgentError {
        let message = e.to_string();
        let mut f = self.failure.lock().unwrap_or_else(|e| e.into_inner());
        if f.is_none() {
            *f = Some(e);
        }
        self.stop.store(true, Ordering::SeqCst);
        AgentError {
            agent: self.name.clone(),
            message,
        }
    }
}

impl Agent for PyAgent {
    fn name(&self) -> &str {
        &self.name
    }

    fn sensors(&self) -> Sensors {
        self.sensors
    }

    fn rig(&self) -> Option<SensorRig> {
        Some(self.rig.clone())
    }

    fn reset(&mut self, route: &RouteContext<'_>) {
        self.frame = 0;
        let r = Python::attach(|py| {
            self.adapter
                .call_method1(py, "reset", (route.route.id.clone(),))
                .map(drop)
        });
        if let Err(e) = r {
            self.fail(e);
        }
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        if self.stop.load(Ordering::SeqCst) {
            return Ok(AgentOutput::new(Control::STOP, Vec::new()));
        }
        let frame = self.frame;
        self.frame += 1;
        let obs = input.observation;
        let r = Python::attach(|py| -> PyResult<(f64, f64, f64)> {
            let cam = obs.and_then(|o| o.camera.as_ref());
            let rgb = cam.map(|c| PyBytes::new(py, &c.rgb));
            let rgb_shape = cam.map(|c| (c.height, c.width));
            let bev = obs.and_then(|o| o.bev.as_ref());
            let bev_bytes = bev.map(|b| {
                let v: Vec<u8> = b.data.iter().flat_map(|x| x.to_ne_bytes()).collect();
                PyBytes::new(py, &v)
            });
            let bev_shape = bev.map(|b| (b.rows, b.cols));
            let out = self.adapter.call_method1(
                py,
                "step",
                (
                    frame,
                    input.time.0,
                    rgb,
                    rgb_shape,
                    bev_bytes,
                    bev_shape,
                    input.speed.0,
                    (input.target.x, input.target.y),
                    input.command.value(),
                ),
            )?;
            out.extract::<(f64, f64, f64)>(py)
        });
        match r {
            // CARLA's steer is positive to the right, ours to the left.
            Ok((steer, throttle, brake)) => Ok(AgentOutput::new(
                Control::from_continuous(-steer, throttle, brake),
                Vec::new(),
            )),
            Err(e) => Err(self.fail(e)),
        }
    }
}

/// Run `work` on a thread of its own, detached from Python, looking for Ctrl-C every
/// 50 ms; on Ctrl-C set `stop`, wait for `work` to end, and return the interrupt.
fn run_interruptible<T: Send>(
    py: Python<'_>,
    stop: &Arc<AtomicBool>,
    work: impl FnOnce() -> T + Send,
) -> PyResult<T> {
    py.detach(|| {
        std::thread::scope(|s| {
            let h = s.spawn(work);
            let mut interrupt = None;
            while !h.is_finished() {
                std::thread::sleep(Duration::from_millis(50));
                if interrupt.is_none() {
                    if let Err(e) = Python::attach(|py| py.check_signals()) {
                        stop.store(true, Ordering::SeqCst);
                        interrupt = Some(e);
                    }
                }
            }
            let out = h.join().map_err(|_| {
                pyo3::exceptions::PyRuntimeError::new_err("the evaluation's thread panicked")
            })?;
            match interrupt {
                Some(e) => Err(e),
                None => Ok(out),
            }
        })
    })
}

fn parse_eval(argv: Vec<String>) -> PyResult<tat_sumo::cli::eval::EvalArgs> {
    let cli =
        Cli::try_parse_from(argv).map_err(|e| PyValueError::new_err(e.render().to_string()))?;
    match cli.command {
        Command::Eval(args) => Ok(args),
        _ => Err(PyValueError::new_err("expected an `eval` command line")),
    }
}

/// `tat-sumo eval` with `argv` (`["tat-sumo", "eval", ...]`); with `adapter_factory`
/// (a callable making a Python agent's adapter, one per route) that agent drives,
/// named `agent_name` in the results, seeing `rig_json`'s camera and/or LiDAR.
/// Returns the path of results.json.
#[pyfunction]
#[pyo3(signature = (argv, adapter_factory=None, agent_name=None, rig_json=None, camera=false, lidar=false))]
pub fn evaluate(
    py: Python<'_>,
    argv: Vec<String>,
    adapter_factory: Option<Py<PyAny>>,
    agent_name: Option<String>,
    rig_json: Option<String>,
    camera: bool,
    lidar: bool,
) -> PyResult<String> {
    let args = parse_eval(argv)?;
    let stop = Arc::new(AtomicBool::new(false));
    let failure: Failure = Arc::new(Mutex::new(None));
    let results = args.out.join("results.json").display().to_string();
    let outcome = match adapter_factory {
        None => {
            let spec = args.agent.spec();
            let make = tat_sumo::agent::factory(spec.clone()).map_err(|e| input_error(&e))?;
            let model = spec.model_dir();
            run_interruptible(py, &stop, || {
                tat_sumo::cli::eval::eval_with(&args, &make, model, Some(stop.clone()))
            })?
        }
        Some(factory) => {
            let rig: SensorRig = match &rig_json {
                Some(j) => serde_json::from_str(j)
                    .map_err(|e| PyValueError::new_err(format!("rig: {e}")))?,
                None => SensorRig::default(),
            };
            let sensors = Sensors {
                privileged: false,
                lidar,
                camera,
            };
            let name = agent_name.unwrap_or_else(|| "python".into());
            let (stop2, failure2) = (stop.clone(), failure.clone());
            let make = move || -> Box<dyn Agent> {
                let adapter = Python::attach(|py| factory.call0(py));
                let adapter = match adapter {
                    Ok(a) => a,
                    Err(e) => {
                        let mut f = failure2.lock().unwrap_or_else(|e| e.into_inner());
                        if f.is_none() {
                            *f = Some(e);
                        }
                        stop2.store(true, Ordering::SeqCst);
                        Python::attach(|py| py.None())
                    }
                };
                Box::new(PyAgent {
                    name: name.clone(),
                    adapter,
                    sensors,
                    rig: rig.clone(),
                    failure: failure2.clone(),
                    stop: stop2.clone(),
                    frame: 0,
                })
            };
            run_interruptible(py, &stop, || {
                tat_sumo::cli::eval::eval_with(&args, &make, None, Some(stop.clone()))
            })?
        }
    };
    if let Some(e) = failure.lock().unwrap_or_else(|e| e.into_inner()).take() {
        return Err(e);
    }
    outcome.map_err(|e| anyhow_error(&e))?;
    Ok(results)
}

/// Build the built-in agent `kind` (with `model`, `creep`) once, to refuse a bad
/// model folder when the Python object is made rather than when it first drives.
#[pyfunction]
#[pyo3(signature = (kind, model=None, creep=true))]
pub fn check_agent(py: Python<'_>, kind: &str, model: Option<String>, creep: bool) -> PyResult<()> {
    use clap::ValueEnum;
    let kind = tat_sumo::agent::AgentKind::from_str(kind, false).map_err(|_| {
        PyValueError::new_err(format!(
            "agent: unknown kind {kind:?} (expected expert, tat, tat-ct, tat-rt, tet, gru or cilrs)"
        ))
    })?;
    let spec = AgentSpec {
        kind,
        model: model.map(Into::into),
        creep,
        ..AgentSpec::new(kind)
    };
    py.detach(|| tat_sumo::agent::build(&spec).map(drop))
        .map_err(|e| input_error(&e))
}
