//! An episode stepped from outside: the caller (a Gymnasium environment in Python)
//! sends one action per tick and gets the next tick's view back, while the episode
//! runs the same loop as every other ([`run_episode_observed`]: the same tick order,
//! criteria, sensors, vehicle model and SUMO messages) on a thread of its own.
//!
//! The loop is not turned inside out: the thread drives the episode with an agent
//! ([`Outside`]) whose every `run_step` sends the tick's view out and waits for the
//! action, and with an observer that reads the criteria before it (route completion
//! and the infractions so far). Both run on the episode's thread, so SUMO is started
//! from the thread that lives as long as the episode (its `PR_SET_PDEATHSIG` follows
//! that thread) and dies with it.
//!
//! Dropping a [`SteppedEpisode`] stops it: the stop flag is set, the action channel
//! closes, the episode ends before its next tick and SUMO is killed and reaped before
//! the drop returns.
//!
//! Frames: the view's target point is in the ego frame (x forward, y left, metres);
//! waypoints sent as actions are too. Steering is positive to the left.

use super::episode::{run_episode_observed, EpisodeConfig, EpisodeError, EpisodeOutcome};
use super::observer::{TickObserver, TickView};
use crate::agent::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use crate::control::{Control, WaypointController};
use crate::geom::{Point2, Pose2};
use crate::net::Net;
use crate::scenario::events::ScenarioSpec;
use crate::scenario::route_planner::RoadOption;
use crate::scenario::{PlannedRoute, RouteSpec};
use crate::score::{Infraction, RouteCriteria};
use crate::sensors::{CameraFrame, Observation, SensorRig, Sensors};
use crate::units::{MetersPerSecond, Percent, Seconds};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, SyncSender};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Duration;

/// What the caller decides for one tick.
#[derive(Clone, Debug, PartialEq)]
pub enum StepAction {
    /// Steer, throttle, brake as they are (clipped to their ranges).
    Control(Control),
    /// Waypoints in the ego frame (0.5 s apart), driven by the project's PID
    /// controller ([`WaypointController`]), as a neural agent's are.
    Waypoints(Vec<Point2>),
}

/// One tick as the caller sees it, before it decides.
#[derive(Clone, Debug)]
pub struct StepView {
    /// Ticks since the ego started driving (20 per second).
    pub tick: u64,
    /// Simulation time.
    pub time: Seconds,
    pub speed: MetersPerSecond,
    /// The route planner's target point (ego frame) and command.
    pub target: Point2,
    pub command: RoadOption,
    /// The sensors asked for, rendered with the episode's rig. The camera's RGB
    /// only: its depth and semantic images are left empty (not copied out).
    pub observation: Observation,
    /// The ego's pose (net frame): for logs, not for agents that should not know it.
    pub ego: Pose2,
    /// Route completion so far.
    pub route_completion: Percent,
    /// Every infraction so far, in order.
    pub infractions: Vec<Infraction>,
}

/// What a step gave.
#[derive(Debug)]
pub enum Stepped {
    /// The route goes on: decide the next action.
    Running(Box<StepView>),
    /// The route ended (as the leaderboard ends it); its record and what it found.
    Ended(Box<EpisodeOutcome>),
}

/// What keeps a stepped episode from going on.
#[derive(Debug, thiserror::Error)]
pub enum StepError {
    /// The episode could not start (no SUMO, a net SUMO refuses, ...).
    #[error(transparent)]
    Episode(#[from] EpisodeError),
    /// An action when none is awaited (before the first view, after the end).
    #[error("the episode awaits no action ({0})")]
    NotAwaiting(&'static str),
    /// The episode's thread ended without a word (it panicked).
    #[error("the episode's thread ended unexpectedly")]
    Gone,
}

/// Everything an episode needs, owned (the thread keeps it).
pub struct StepSetup {
    pub net: Arc<Net>,
    pub spec: RouteSpec,
    pub plan: Arc<PlannedRoute>,
    /// The episode's settings; its `sensing` should be set (built once per net and
    /// rig) when sensors are asked for, or each episode builds the scene anew. Its
    /// `stop` is replaced by the stepped episode's own.
    pub cfg: EpisodeConfig,
    /// The record index (the route's position in its file).
    pub index: usize,
    pub events: Vec<ScenarioSpec>,
    /// The sensors rendered at every tick.
    pub sensors: Sensors,
    /// The rig they are rendered with (when `cfg.sensing` is not given).
    pub rig: SensorRig,
}

/// A message from the episode's thread.
enum Msg {
    View(Box<StepView>),
    Ended(Box<EpisodeOutcome>),
    Failed(EpisodeError),
}

/// The criteria's numbers of the tick being decided, from the observer to the agent
/// (both on the episode's thread).
#[derive(Default)]
struct Scores {
    route_completion: Percent,
    infractions: Vec<Infraction>,
}

/// An episode stepped from outside (see the module docs).
pub struct SteppedEpisode {
    actions: Option<SyncSender<StepAction>>,
    msgs: Receiver<Msg>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
    /// Whether a view was handed out whose action has not been sent.
    awaiting: bool,
    ended: bool,
}

impl SteppedEpisode {
    /// Start the episode on a thread of its own (SUMO starts there); the first view
    /// comes from [`next`](Self::next).
    pub fn begin(setup: StepSetup) -> std::io::Result<SteppedEpisode> {
        let (action_tx, action_rx) = mpsc::sync_channel::<StepAction>(1);
        let (msg_tx, msg_rx) = mpsc::sync_channel::<Msg>(1);
        let stop = Arc::new(AtomicBool::new(false));
        let thread_stop = stop.clone();
        let thread = std::thread::Builder::new()
            .name("tat-sumo-stepped".into())
            .spawn(move || run(setup, thread_stop, action_rx, msg_tx))?;
        Ok(SteppedEpisode {
            actions: Some(action_tx),
            msgs: msg_rx,
            stop,
            thread: Some(thread),
            awaiting: false,
            ended: false,
        })
    }

    /// The next view or the end, waiting at most `timeout` (`Ok(None)`: not yet, ask
    /// again — a host checks for Ctrl-C between the waits).
    pub fn next(&mut self, timeout: Duration) -> Result<Option<Stepped>, StepError> {
        if self.ended {
            return Err(StepError::NotAwaiting("the route has ended"));
        }
        if self.awaiting {
            return Err(StepError::NotAwaiting(
                "a view was handed out: send its action first",
            ));
        }
        match self.msgs.recv_timeout(timeout) {
            Ok(Msg::View(v)) => {
                self.awaiting = true;
                Ok(Some(Stepped::Running(v)))
            }
            Ok(Msg::Ended(o)) => {
                self.ended = true;
                Ok(Some(Stepped::Ended(o)))
            }
            Ok(Msg::Failed(e)) => {
                self.ended = true;
                Err(StepError::Episode(e))
            }
            Err(RecvTimeoutError::Timeout) => Ok(None),
            Err(RecvTimeoutError::Disconnected) => {
                self.ended = true;
                Err(StepError::Gone)
            }
        }
    }

    /// The action for the view [`next`](Self::next) handed out.
    pub fn act(&mut self, action: StepAction) -> Result<(), StepError> {
        if !self.awaiting {
            return Err(StepError::NotAwaiting(
                "no view was handed out since the last action",
            ));
        }
        let tx = self.actions.as_ref().ok_or(StepError::Gone)?;
        tx.send(action).map_err(|_| StepError::Gone)?;
        self.awaiting = false;
        Ok(())
    }

    /// Whether the route has ended (or failed).
    pub fn has_ended(&self) -> bool {
        self.ended
    }

    /// Stop the episode and wait until its thread (and SUMO) are gone.
    pub fn close(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        self.actions = None;
        // The thread may be blocked sending a message nobody reads: read them.
        while self.msgs.try_recv().is_ok() {}
        if let Some(t) = self.thread.take() {
            while !t.is_finished() {
                while self.msgs.try_recv().is_ok() {}
                std::thread::sleep(Duration::from_millis(1));
            }
            let _ = t.join();
        }
        self.ended = true;
    }
}

impl Drop for SteppedEpisode {
    fn drop(&mut self) {
        self.close();
    }
}

/// The episode's thread: drive the route with the outside agent, then say how it
/// ended (a stopped episode says nothing: nobody listens).
fn run(
    setup: StepSetup,
    stop: Arc<AtomicBool>,
    actions: Receiver<StepAction>,
    msgs: SyncSender<Msg>,
) {
    let StepSetup {
        net,
        spec,
        plan,
        mut cfg,
        index,
        events,
        sensors,
        rig,
    } = setup;
    cfg.stop = Some(stop.clone());
    let scores = Arc::new(Mutex::new(Scores::default()));
    let mut agent = Outside {
        sensors,
        rig,
        actions,
        msgs: msgs.clone(),
        scores: scores.clone(),
        stop: stop.clone(),
        controller: WaypointController::default(),
        tick: 0,
    };
    let mut observer = ScoreTap { scores };
    let rt = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(rt) => rt,
        Err(e) => {
            let _ = msgs.send(Msg::Failed(EpisodeError::Io {
                dir: "tokio runtime".into(),
                source: e,
            }));
            return;
        }
    };
    let out = rt.block_on(run_episode_observed(
        &net,
        &spec,
        &plan,
        &mut agent,
        &cfg,
        index,
        &events,
        &mut observer,
    ));
    let msg = match out {
        Ok(o) => Msg::Ended(Box::new(o)),
        Err(EpisodeError::Stopped) => return,
        Err(e) => Msg::Failed(e),
    };
    if !stop.load(Ordering::SeqCst) {
        let _ = msgs.send(msg);
    }
}

/// The agent the episode's thread drives with: each tick's view goes out, the
/// action comes back.
struct Outside {
    sensors: Sensors,
    rig: SensorRig,
    actions: Receiver<StepAction>,
    msgs: SyncSender<Msg>,
    scores: Arc<Mutex<Scores>>,
    stop: Arc<AtomicBool>,
    controller: WaypointController,
    tick: u64,
}

impl Agent for Outside {
    fn name(&self) -> &str {
        "outside"
    }

    fn sensors(&self) -> Sensors {
        self.sensors
    }

    fn rig(&self) -> Option<SensorRig> {
        Some(self.rig.clone())
    }

    fn reset(&mut self, _route: &RouteContext<'_>) {
        self.controller.reset();
        self.tick = 0;
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let (route_completion, infractions) = {
            let s = self.scores.lock().unwrap_or_else(|e| e.into_inner());
            (s.route_completion, s.infractions.clone())
        };
        let view = StepView {
            tick: self.tick,
            time: input.time,
            speed: input.speed,
            target: input.target,
            command: input.command,
            observation: input.observation.map(rgb_and_bev).unwrap_or_default(),
            ego: input.world.ego.pose,
            route_completion,
            infractions,
        };
        self.tick += 1;
        let action = match self.msgs.send(Msg::View(Box::new(view))) {
            Ok(()) => self.actions.recv().ok(),
            Err(_) => None,
        };
        match action {
            Some(StepAction::Control(c)) => Ok(AgentOutput::new(c.sanitized(), Vec::new())),
            Some(StepAction::Waypoints(w)) => {
                let c = self.controller.step(&w, input.speed);
                Ok(AgentOutput::new(c, w))
            }
            None => {
                // The caller let go: brake; the episode stops before the next tick.
                self.stop.store(true, Ordering::SeqCst);
                Ok(AgentOutput::new(Control::STOP, Vec::new()))
            }
        }
    }
}

/// What a view carries of a tick's sensors: the BEV and the camera's RGB (a tick's
/// depth and semantic images would double what is copied, and nobody outside reads
/// them).
fn rgb_and_bev(o: &Observation) -> Observation {
    Observation {
        bev: o.bev.clone(),
        camera: o.camera.as_ref().map(|c| CameraFrame {
            width: c.width,
            height: c.height,
            rgb: c.rgb.clone(),
            depth: Vec::new(),
            semantic: Vec::new(),
        }),
    }
}

/// Copies the criteria's numbers for the agent of the same tick.
struct ScoreTap {
    scores: Arc<Mutex<Scores>>,
}

impl TickObserver for ScoreTap {
    fn on_tick(&mut self, _view: &TickView<'_>) {}

    fn on_criteria(&mut self, criteria: &RouteCriteria<'_>) {
        let mut s = self.scores.lock().unwrap_or_else(|e| e.into_inner());
        s.route_completion = criteria.route_completion();
        if s.infractions.len() != criteria.infractions().len() {
            s.infractions = criteria.infractions().to_vec();
        }
    }
}
