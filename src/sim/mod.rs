//! One episode: SUMO with background traffic, the ego owned by tat-sumo (agent →
//! controller → kinematic bicycle → moveToXY), the world snapshot, the leaderboard
//! criteria, tick by tick at 20 Hz; the scripted-event runner ([`events`]), which turns
//! the commands of `scenario::events` into TraCI calls.
//!
//! Tick order (one TraCI message per tick; SUMO runs the step after the message's
//! other commands): read the world left by the previous step → criteria → the sensors
//! the agent asks for this tick → agent → observer → vehicle model → queue the ego's
//! placement (and scripted events) → step. [`Episode`] holds these steps as methods,
//! [`EgoLink`] the ego's TraCI steps, [`StageTimes`] the wall time of each stage.
//! Observers ([`TickObserver`]) see every tick: the training-data log
//! (`dataset::FrameLogger`) and recordings (`draw::Recording`) plug in here.
//! [`SteppedEpisode`] runs the same loop stepped from outside, one action per tick
//! (the Python package's Gymnasium environment).

mod ego;
mod episode;
pub mod events;
mod observer;
mod snapshot;
mod stepped;

pub use ego::EgoLink;
pub use episode::{
    route_seed, run_episode, run_episode_observed, EgoSpec, Episode, EpisodeConfig, EpisodeError,
    EpisodeOutcome, StageTimes, TrafficConfig, CONTEXT_RANGE_M, EGO_ID, EGO_MATCH_THRESHOLD_M,
};
pub use events::{Event, EventRunner, EventState};
pub use observer::{sensor_seed, NoObserver, TickObserver, TickView};
pub use snapshot::{world_from_subscriptions, CONTEXT_VARS_PERSON, CONTEXT_VARS_VEHICLE};
pub use stepped::{StepAction, StepError, StepSetup, StepView, Stepped, SteppedEpisode};
