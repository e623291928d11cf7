//! Watching an episode tick by tick: recordings and the training-data log plug in
//! here without the episode knowing about either. The training-data log
//! ([`FrameLogger`]) is fed from here, its file format is `dataset`'s; so is a
//! recording ([`Recording`]), whose pictures and files are `draw`'s.

use crate::agent::neural::Driver;
use crate::agent::AgentOutput;
use crate::control::Control;
use crate::dataset::{Frame, FrameLogger, FRAME_EVERY_TICKS};
use crate::draw::topdown::Overlay;
use crate::draw::Recording;
use crate::geom::Point2;
use crate::scenario::route_planner::RoadOption;
use crate::scenario::PlannedRoute;
use crate::score::{RouteCriteria, RouteRecord};
use crate::sensors::Observation;
use crate::sensors::Sensors;
use crate::world::World;

/// One tick as an observer sees it, after the agent decided.
#[derive(Clone, Copy)]
pub struct TickView<'a> {
    /// Ticks since the ego started driving (0-based; 20 per second).
    pub tick: u64,
    pub world: &'a World,
    /// The route planner's target point (ego frame) and command.
    pub target: Point2,
    pub command: RoadOption,
    /// The control applied (a stop when the agent failed).
    pub control: Control,
    /// What the agent returned; `None` when it failed this tick.
    pub output: Option<&'a AgentOutput>,
    /// The sensors synthesised this tick (for the agent or the observer).
    pub observation: Option<&'a Observation>,
    pub plan: &'a PlannedRoute,
    /// Index of the dense route point the ego has reached.
    pub progress: usize,
    /// The seed the tick's sensors were synthesised with.
    pub sensor_seed: u64,
}

/// Something that watches an episode.
pub trait TickObserver: Send {
    /// The sensors to synthesise at `tick` for the observer, beyond what the agent
    /// asks for.
    fn wants(&self, _tick: u64) -> Sensors {
        Sensors::default()
    }
    fn on_tick(&mut self, view: &TickView<'_>);
    /// The criteria have scored the tick's world (before the agent decides): route
    /// completion and the infractions so far, for an observer that reports them as
    /// they happen (a stepped episode's reward).
    fn on_criteria(&mut self, _criteria: &RouteCriteria<'_>) {}
    /// The route is over (its record is final).
    fn on_finish(&mut self, _record: &RouteRecord) {}
}

/// Watches nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoObserver;

impl TickObserver for NoObserver {
    fn on_tick(&mut self, _view: &TickView<'_>) {}
}

impl TickObserver for FrameLogger {
    fn on_tick(&mut self, view: &TickView<'_>) {
        if !view.tick.is_multiple_of(FRAME_EVERY_TICKS) {
            return;
        }
        self.push(Frame {
            route_id: self.route_id().to_string(),
            tick: view.tick,
            world: view.world.clone(),
            target: view.target,
            command: view.command,
            control: view.control,
            waypoints: view.output.map(|o| o.waypoints.clone()).unwrap_or_default(),
            sensor_seed: view.sensor_seed,
            digest: String::new(),
            expert: view.output.and_then(|o| o.labels.clone()),
        });
    }

    fn on_finish(&mut self, _record: &RouteRecord) {
        self.finish();
    }
}

/// Route points ahead of the ego that a recording's top-down view shows.
const RECORDED_ROUTE_POINTS: usize = 80;

impl TickObserver for Recording {
    fn wants(&self, tick: u64) -> Sensors {
        Recording::wants(self, tick)
    }

    fn on_tick(&mut self, view: &TickView<'_>) {
        if !self.records(view.tick) {
            return;
        }
        let ahead = &view.plan.dense[view.progress.min(view.plan.dense.len())..];
        let route: Vec<Point2> = ahead
            .iter()
            .take(RECORDED_ROUTE_POINTS)
            .map(|p| p.p)
            .collect();
        let mut caption = vec![format!(
            "{:.1} s, {:.1} m/s",
            view.world.time.0, view.world.ego.speed
        )];
        if let Some(o) = view.output {
            match &o.heads {
                Some(h) => caption.extend(h.to_string().lines().map(str::to_string)),
                None if o.fallback => caption.push(format!("driver: {}", Driver::Creep)),
                None => {}
            }
        }
        let overlay = Overlay {
            route: &route,
            target: Some(view.target),
            waypoints: view.output.map(|o| o.waypoints.as_slice()).unwrap_or(&[]),
            caption: &caption,
        };
        self.record(view.tick, view.world, view.observation, &overlay);
    }

    fn on_finish(&mut self, _record: &RouteRecord) {
        self.finish();
    }
}

/// The seed of the sensors at `tick` of an episode whose routes are seeded by
/// `route_seed` (the LiDAR's optional noise differs from tick to tick).
pub fn sensor_seed(route_seed: u64, tick: u64) -> u64 {
    route_seed ^ tick.wrapping_mul(0x9e37_79b9_7f4a_7c15)
}
