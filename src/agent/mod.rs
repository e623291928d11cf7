//! Agents: what drives the ego. Every agent — the privileged expert, neural agents —
//! sits behind one [`Agent`] trait, so the runner needs no change for a new one.
//!
//! - [`expert`]: the privileged rule-based expert (route following, curve and
//!   junction speeds, gaps, pedestrians, lights, stop signs, yielding); its
//!   waypoints are the training targets.
//! - [`neural`]: trained models (TAT, GRU, CILRS) driving from the sensors.
//! - [`dagger`]: a learned agent driving with the expert beside it, labelling the
//!   states it visits (DAgger's data collection).
//! - [`AgentKind`], [`AgentSpec`], [`build`]: which agent a name means, and the one
//!   place that makes agents.
//!
//! The route planner giving target points and commands is `scenario`'s
//! ([`RoutePlanner`](crate::scenario::RoutePlanner)).
//!
//! Frames: an agent's waypoints and target point are in the **ego frame** (x forward,
//! y left, metres, origin at the ego's centre); the world it may see is in the net's
//! frame.

pub mod dagger;
pub mod expert;
mod kind;
pub mod neural;

pub use kind::{build, factory, AgentKind, AgentSpec, BuildError, MODEL_EVERY_TICKS};
pub use neural::HeadsUse;

use crate::control::Control;
use crate::geom::Point2;
use crate::net::Net;
use crate::scenario::{PlanPoint, PlannedRoute, RoadOption};
use crate::sensors::Sensors;
use crate::units::{MetersPerSecond, Seconds};
use crate::world::World;

/// What an agent is told when a route starts.
#[derive(Clone, Copy)]
pub struct RouteContext<'a> {
    pub net: &'a Net,
    /// The dense route (privileged agents only should look at more than `plan`).
    pub route: &'a PlannedRoute,
    /// The sparse plan every agent receives (the leaderboard's downsampled route).
    pub plan: &'a [PlanPoint],
}

/// One tick's input.
#[derive(Clone, Copy)]
pub struct AgentInput<'a> {
    /// Simulation time.
    pub time: Seconds,
    /// The ego's speed (the speedometer).
    pub speed: MetersPerSecond,
    /// The next target point of the route planner, ego frame (x forward, y left), m.
    pub target: Point2,
    /// The navigation command that goes with it.
    pub command: RoadOption,
    /// The world at this tick. Only agents whose [`Sensors::privileged`] is set may
    /// look beyond the ego's own state.
    pub world: &'a World,
    pub route: RouteContext<'a>,
    /// The synthesised sensors this tick, when the agent asked for any
    /// ([`Sensors::lidar`], [`Sensors::camera`]).
    pub observation: Option<&'a crate::sensors::Observation>,
}

/// One tick's output.
#[derive(Clone, Debug, PartialEq)]
pub struct AgentOutput {
    pub control: Control,
    /// The future waypoints the agent means to follow (ego frame, 0.5 s apart), if it
    /// predicts any: the expert's are the training targets.
    pub waypoints: Vec<Point2>,
    /// The privileged expert's reasons, logged with its frames; `None` for others.
    pub labels: Option<crate::dataset::ExpertLabels>,
    /// This tick's control came from a fallback controller (Transfuser 2022's creep),
    /// not from the agent's model: the episode blames red lights run just after on
    /// the fallback (`meta.fallback_red_lights` of the route's record).
    pub fallback: bool,
    /// What a model with driving-state heads read and who drove on it this tick
    /// (recordings show it); `None` for agents without heads.
    pub heads: Option<neural::HeadsReading>,
}

impl AgentOutput {
    /// A control and the waypoints it follows, without labels.
    pub fn new(control: Control, waypoints: Vec<Point2>) -> Self {
        AgentOutput {
            control,
            waypoints,
            labels: None,
            fallback: false,
            heads: None,
        }
    }

    /// The same, marked as a fallback controller's.
    pub fn from_fallback(mut self) -> Self {
        self.fallback = true;
        self
    }
}

/// An agent that failed this tick (a NaN, a failed forward pass). The runner brakes
/// the ego and records it; it never ends the batch.
#[derive(Debug, thiserror::Error)]
#[error("agent {agent}: {message}")]
pub struct AgentError {
    pub agent: String,
    pub message: String,
}

/// Anything that drives the ego.
pub trait Agent: Send {
    /// A short name (`expert`, `tat`, ...), used in logs and results.
    fn name(&self) -> &str;
    /// The sensors the runner must synthesise for it (the scene is built when any
    /// of them is rendered).
    fn sensors(&self) -> Sensors;
    /// The sensors it needs at the coming tick, whose world is `world` (a neural
    /// agent that runs its model every second tick needs none in between): the
    /// runner renders only these. Defaults to [`sensors`](Self::sensors).
    fn sensors_for(&self, _world: &World) -> Sensors {
        self.sensors()
    }
    /// The rig to synthesise them with (`None`: the default rig).
    fn rig(&self) -> Option<crate::sensors::SensorRig> {
        None
    }
    /// A new route begins.
    fn reset(&mut self, route: &RouteContext<'_>);
    /// Decide this tick's control.
    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError>;
    /// Wall time spent in model forward passes since the last [`reset`](Self::reset)
    /// (zero for agents without a model): what `bench loop` reports as the model stage.
    fn inference_time(&self) -> std::time::Duration {
        std::time::Duration::ZERO
    }
}
