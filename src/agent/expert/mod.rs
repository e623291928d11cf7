//! The privileged expert: a rule-based driver that sees the dense route, every actor
//! and every light state, and drives through the same [`WaypointController`] and
//! vehicle model as every other agent. Its predicted waypoints are the training
//! targets.
//!
//! Each tick it
//! 1. projects the ego onto the dense route (nearest point within a window ahead of
//!    the last projection; progress never goes backwards);
//! 2. builds a **target-speed profile** along the route ahead: a static part
//!    computed once per route (cruise speed, lane speed limits, `v ≤ √(a_lat·R)` in
//!    curves, a cap on turning junction lanes, a stop at the route's end, all with
//!    a comfortable-deceleration look-ahead) and a dynamic part, a stopping profile
//!    `v ≤ √(v_obs² + 2·b·(s_stop − s))` to the nearest hazard:
//!    - a leading vehicle whose box lies on the route corridor ahead (gap
//!      [`ExpertConfig::vehicle_gap_m`] + [`ExpertConfig::time_gap_s`] × speed);
//!    - a pedestrian, bicycle or crossing vehicle whose box now or predicted at
//!      constant velocity over the next seconds enters the corridor;
//!    - the stop line of the next traffic-lit connection when its light is red, or
//!      yellow and the ego can still stop comfortably;
//!    - stop signs (`s`, `w` links): a full stop at the line, a wait, then go when
//!      the junction is clear;
//!    - yielding on minor links (`m`, `=`, blinking `o`) to any crossing traffic and
//!      on unprotected left turns (green `g`) to oncoming traffic;
//! 3. integrates that profile from the ego's speed (with acceleration limits) along
//!    the dense route and emits the positions at t = 0.5, 1.0, 1.5, 2.0 s in the ego
//!    frame (x forward, y left): where it stops, they bunch up at the stop point;
//! 4. hands them to its own [`WaypointController`] for the control.
//!
//! Deterministic: no randomness, no hash-ordered iteration.
//!
//! ```no_run
//! use tat_sumo::agent::expert::{ExpertAgent, ExpertConfig};
//! let agent = ExpertAgent::new(ExpertConfig::default());
//! ```

use super::{Agent, AgentError, AgentInput, AgentOutput, RouteContext};
use crate::control::WaypointController;
use crate::dataset::ExpertLabels;
use crate::geom::Point2;
use crate::sensors::Sensors;
use crate::units::MetersPerSecond;

mod config;
mod hazards;
mod profile;

pub use config::ExpertConfig;
pub use hazards::Hazard;
use hazards::RuleMemory;
use profile::RouteCache;

/// What the expert decided this tick, for logs, plots and tests.
#[derive(Clone, Debug, PartialEq)]
pub struct Decision {
    /// The ego's progress along the dense route, metres.
    pub s: f64,
    /// The ego's signed distance from the route's centre line (left positive), m.
    pub lateral: f64,
    /// The planned speed at the ego's position (after the hazards), m/s.
    pub target_speed: f64,
    /// The hazard binding the profile within the planning horizon, if any.
    pub hazard: Option<Hazard>,
    /// Where that hazard wants the ego's centre to stop, metres along the route.
    pub stop_s: Option<f64>,
}

/// The privileged rule-based expert. Construct with [`ExpertAgent::new`], then the
/// runner calls [`Agent::reset`] per route and [`Agent::run_step`] per tick.
#[derive(Clone, Debug)]
pub struct ExpertAgent {
    config: ExpertConfig,
    controller: WaypointController,
    route: Option<RouteCache>,
    /// Segment index of the last projection.
    seg: usize,
    /// Arc length of the last projection.
    s_ego: f64,
    started: bool,
    memory: RuleMemory,
    last: Option<Decision>,
}

impl ExpertAgent {
    pub fn new(config: ExpertConfig) -> Self {
        Self {
            config,
            controller: WaypointController::new(config.controller),
            route: None,
            seg: 0,
            s_ego: 0.0,
            started: false,
            memory: RuleMemory::default(),
            last: None,
        }
    }

    pub fn config(&self) -> &ExpertConfig {
        &self.config
    }

    /// What the last [`Agent::run_step`] decided.
    pub fn last_decision(&self) -> Option<&Decision> {
        self.last.as_ref()
    }

    /// The stop-line arc lengths of the junction entries on the current route, in
    /// route order (for plots and tests).
    pub fn stop_lines(&self) -> Vec<f64> {
        self.route
            .as_ref()
            .map(|r| r.crossings.iter().map(|c| c.s_line).collect())
            .unwrap_or_default()
    }

    fn error(&self, message: impl Into<String>) -> AgentError {
        AgentError {
            agent: "expert".into(),
            message: message.into(),
        }
    }

    /// Project `p` onto the route: nearest point within the window ahead of the
    /// last projection, never behind it. Returns (s, lateral).
    fn project(&mut self, p: Point2) -> (f64, f64) {
        let Some(r) = &self.route else {
            return (0.0, 0.0);
        };
        let n = r.len();
        let lo = self.seg.min(n - 2);
        let window = if self.started {
            self.config.projection_window
        } else {
            // First tick: the ego may start anywhere near the route's beginning.
            self.config.projection_window.max(60)
        };
        let hi = (lo + window).min(n - 2);
        let mut best = (f64::INFINITY, lo, 0.0, 0.0);
        for i in lo..=hi {
            let sp = crate::geom::project_on_segment(r.pts[i], r.pts[i + 1], p);
            if sp.distance < best.0 - 1e-9 {
                best = (
                    sp.distance,
                    i,
                    r.s[i] + sp.t * (r.s[i + 1] - r.s[i]),
                    sp.lateral,
                );
            }
        }
        let (_, i, s, lat) = best;
        self.started = true;
        if s >= self.s_ego {
            self.seg = i;
            self.s_ego = s;
        }
        (self.s_ego, lat)
    }
}

impl Default for ExpertAgent {
    fn default() -> Self {
        Self::new(ExpertConfig::default())
    }
}

impl Agent for ExpertAgent {
    fn name(&self) -> &str {
        "expert"
    }

    fn sensors(&self) -> Sensors {
        Sensors {
            privileged: true,
            ..Sensors::default()
        }
    }

    fn reset(&mut self, route: &RouteContext<'_>) {
        self.route = RouteCache::new(route.net, route.route, &self.config);
        self.controller.reset();
        self.seg = 0;
        self.s_ego = 0.0;
        self.started = false;
        self.memory = RuleMemory::default();
        self.last = None;
    }

    fn run_step(&mut self, input: &AgentInput<'_>) -> Result<AgentOutput, AgentError> {
        let cfg = self.config;
        if self.route.is_none() {
            return Err(self.error(
                "no route: reset was not called, or the dense route has fewer than 2 points",
            ));
        }
        let world = input.world;
        let pose = world.ego.pose;
        let speed = input.speed.0;
        if !(pose.x.is_finite() && pose.y.is_finite() && pose.yaw.is_finite()) {
            return Err(self.error(format!("non-finite ego pose {pose:?}")));
        }
        if !(speed.is_finite() && speed >= 0.0) {
            return Err(self.error(format!("invalid ego speed {speed}")));
        }

        let (s_ego, lateral) = self.project(pose.position());
        let obstacles = self.obstacles(world, input.time.0, speed);
        let r = self.route.as_ref().expect("checked above");
        let b = cfg.comfort_decel_m_s2;
        let end = r.end_s();

        // The profile at (s, t): static limits and each obstacle's stopping curve.
        let profile = |s: f64, t: f64, hint: usize| -> (f64, Option<usize>) {
            let mut v = r.static_speed_at(s, hint);
            let mut who = None;
            for (k, o) in obstacles.iter().enumerate() {
                let gap = o.s_stop + o.v * t - s;
                let vo = (o.v * o.v + 2.0 * b * gap).max(0.0).sqrt();
                let vo = if gap <= 0.0 { 0.0 } else { vo };
                if vo < v {
                    v = vo;
                    who = Some(k);
                }
            }
            (v, who)
        };
        let (target_now, binding) = profile(s_ego, 0.0, self.seg);
        // The hazard that binds anywhere in the planning horizon (for the log).
        let mut hazard = binding;

        // Integrate the plan.
        let dt = cfg.plan_step_s.max(1e-3);
        let per_wp = (cfg.waypoint_dt_s / dt).round().max(1.0) as usize;
        let n_steps = per_wp * cfg.num_waypoints;
        let (mut s, mut v) = (s_ego, speed);
        let mut hint = self.seg;
        let mut waypoints = Vec::with_capacity(cfg.num_waypoints);
        for k in 1..=n_steps {
            let t = k as f64 * dt;
            let (target, who) = profile(s, t, hint);
            if hazard.is_none() {
                hazard = who;
            }
            let v_new = target
                .min(v + cfg.plan_accel_m_s2 * dt)
                .max(v - cfg.plan_decel_m_s2 * dt)
                .max(0.0);
            let mut s_new = s + 0.5 * (v + v_new) * dt;
            v = v_new;
            // Never plan past a stop point or the route's end.
            let wall = obstacles
                .iter()
                .map(|o| o.s_stop + o.v * t)
                .fold(end, f64::min)
                .max(s);
            if s_new > wall {
                s_new = wall;
                v = v.min(target);
            }
            s = s_new;
            hint = r.segment_at(s, hint);
            if k % per_wp == 0 {
                let p = r.point_at(s, hint);
                waypoints.push(pose.world_to_ego(p));
            }
        }

        let control = self.controller.step(&waypoints, MetersPerSecond(speed));
        let labels = ExpertLabels {
            target_speed: target_now,
            hazard: hazard.map(|k| obstacles[k].hazard.kind()),
            light_stop_m: obstacles
                .iter()
                .filter(|o| matches!(o.hazard, Hazard::RedLight(_) | Hazard::YellowLight(_)))
                .map(|o| o.s_stop - s_ego)
                .reduce(f64::min),
        };
        self.last = Some(Decision {
            s: s_ego,
            lateral,
            target_speed: target_now,
            hazard: hazard.map(|k| obstacles[k].hazard.clone()),
            stop_s: hazard.map(|k| obstacles[k].s_stop),
        });
        Ok(AgentOutput {
            control,
            waypoints,
            labels: Some(labels),
            fallback: false,
            heads: None,
        })
    }
}

#[cfg(test)]
mod tests;
