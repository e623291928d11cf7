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
use crate::control::{ControllerConfig, WaypointController};
use crate::geom::{distance_to_polygon, Point2, Pose2, Vector2};
use crate::net::{Direction, EdgeFunction, Net, StepKind};
use crate::scenario::PlannedRoute;
use crate::sensors::Sensors;
use crate::units::{MetersPerSecond, Radians};
use crate::world::{ActorKind, LinkState, World};

/// The expert's constants. `Default` is tuned for the tat-sumo towns (urban, 20 Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExpertConfig {
    /// Cruise speed cap, m/s; lane speed limits apply below it.
    pub cruise_speed_m_s: f64,
    /// Largest lateral acceleration in curves, m/s²: `v ≤ √(a · R)`.
    pub max_lateral_accel_m_s2: f64,
    /// Half-window of the route used to estimate curvature, metres.
    pub curvature_window_m: f64,
    /// Speed cap on junction-internal lanes that turn (left, right, U-turn), m/s.
    pub turn_speed_m_s: f64,
    /// Comfortable deceleration of every stopping profile, m/s².
    pub comfort_decel_m_s2: f64,
    /// The hardest deceleration the expert counts on when deciding whether it can
    /// still stop for a red light or a yield before the line, m/s². Beyond it, it
    /// goes on (stopping would leave it in the junction).
    pub hard_decel_m_s2: f64,
    /// Acceleration the planned waypoints assume, m/s² (the vehicle model reaches
    /// about 2.2 m/s² at the controller's 0.75 throttle cap).
    pub plan_accel_m_s2: f64,
    /// Deceleration limit of the planned waypoints, m/s² (the vehicle's full brake).
    pub plan_decel_m_s2: f64,
    /// Time between waypoints, seconds (the controller assumes 0.5 s).
    pub waypoint_dt_s: f64,
    /// How many waypoints to emit.
    pub num_waypoints: usize,
    /// Integration step of the planned trajectory, seconds.
    pub plan_step_s: f64,
    /// The corridor's half width is the ego's half width plus this, metres.
    pub corridor_margin_m: f64,
    /// The corridor reaches at least this far ahead of the ego's centre, metres...
    pub lookahead_min_m: f64,
    /// ... and at least this many seconds at the current speed plus the stopping
    /// distance, seconds.
    pub lookahead_time_s: f64,
    /// Actors farther than this from the ego are ignored, metres.
    pub detection_radius_m: f64,
    /// Standstill gap kept behind a vehicle (ego front to its rear), metres.
    pub vehicle_gap_m: f64,
    /// Time gap added to the standstill gap, seconds × ego speed.
    pub time_gap_s: f64,
    /// Gap kept to a pedestrian or bicycle in the corridor, metres.
    pub pedestrian_gap_m: f64,
    /// How far ahead pedestrians' and bicycles' paths are predicted, seconds.
    pub pedestrian_predict_s: f64,
    /// How far ahead crossing vehicles' paths are predicted, seconds.
    pub vehicle_predict_s: f64,
    /// Step of those predictions, seconds.
    pub predict_step_s: f64,
    /// A vehicle whose heading differs from the route's by more than this is
    /// crossing (its path is predicted); less, it is a leader, degrees.
    pub crossing_heading_deg: f64,
    /// Actors slower than this are taken as standing (no prediction), m/s.
    pub moving_speed_m_s: f64,
    /// The ego's front bumper stops this far before a stop line, metres.
    pub stop_line_margin_m: f64,
    /// Below this speed the ego has stopped (the leaderboard's stop-sign test), m/s.
    pub stopped_speed_m_s: f64,
    /// Wait this long at a stop sign after stopping, seconds.
    pub stop_sign_wait_s: f64,
    /// The stop at a stop sign counts when the ego's centre is within this of its
    /// stop point, metres.
    pub stop_sign_zone_m: f64,
    /// Yield to a vehicle that reaches the junction within this time, seconds.
    pub yield_time_gap_s: f64,
    /// Vehicles farther than this from the junction are not yielded to, metres.
    pub yield_radius_m: f64,
    /// Vehicles slower than this are not yielded to (they wait themselves), m/s.
    pub yield_min_speed_m_s: f64,
    /// A left turn yields to vehicles whose heading is within this of the
    /// opposite of the ego's approach (oncoming), degrees.
    pub oncoming_heading_deg: f64,
    /// After waiting this long at one yield line, only vehicles inside the
    /// junction still hold the ego (so it is never blocked for good), seconds.
    pub yield_max_wait_s: f64,
    /// The projection onto the route searches this many dense points ahead of the
    /// last one.
    pub projection_window: usize,
    /// The waypoint controller (Transfuser's PID).
    pub controller: ControllerConfig,
}

impl Default for ExpertConfig {
    fn default() -> Self {
        Self {
            cruise_speed_m_s: 6.0,
            max_lateral_accel_m_s2: 2.0,
            curvature_window_m: 3.0,
            turn_speed_m_s: 4.0,
            comfort_decel_m_s2: 3.5,
            hard_decel_m_s2: 6.0,
            plan_accel_m_s2: 2.0,
            plan_decel_m_s2: 8.0,
            waypoint_dt_s: 0.5,
            num_waypoints: 4,
            plan_step_s: 0.05,
            corridor_margin_m: 0.5,
            lookahead_min_m: 40.0,
            lookahead_time_s: 3.0,
            detection_radius_m: 60.0,
            vehicle_gap_m: 4.0,
            time_gap_s: 1.0,
            pedestrian_gap_m: 3.0,
            pedestrian_predict_s: 3.0,
            vehicle_predict_s: 2.0,
            predict_step_s: 0.25,
            crossing_heading_deg: 30.0,
            moving_speed_m_s: 0.2,
            stop_line_margin_m: 1.0,
            stopped_speed_m_s: 0.1,
            stop_sign_wait_s: 1.0,
            stop_sign_zone_m: 3.0,
            yield_time_gap_s: 4.0,
            yield_radius_m: 50.0,
            yield_min_speed_m_s: 1.0,
            oncoming_heading_deg: 45.0,
            yield_max_wait_s: 20.0,
            projection_window: 20,
            controller: ControllerConfig::default(),
        }
    }
}

/// Why the expert is slowing down this tick (the binding hazard of its profile).
#[derive(Clone, Debug, PartialEq)]
pub enum Hazard {
    /// A vehicle on the corridor ahead (leader or crossing); its id.
    Vehicle(String),
    /// A pedestrian or bicycle in, or about to enter, the corridor; its id.
    Pedestrian(String),
    /// A red (or red-yellow) light; the traffic light id.
    RedLight(String),
    /// A yellow light it can still stop for; the traffic light id.
    YellowLight(String),
    /// A stop sign not yet served.
    StopSign,
    /// Waiting for traffic with priority at a minor link or left turn.
    Yield,
}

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

/// How a connection on the route is controlled.
#[derive(Clone, Debug, PartialEq)]
enum Rule {
    /// A traffic-light link; `fallback` is the net's state for when the light is
    /// unknown.
    Light {
        tls: String,
        link: u32,
        fallback: LinkState,
    },
    /// An unsignalised link with the net's state.
    Sign(LinkState),
}

/// A junction entry on the route: where its stop line is and what governs it.
#[derive(Clone, Debug)]
struct Crossing {
    /// Arc length of the stop line (end of the approach lane), metres.
    s_line: f64,
    rule: Rule,
    dir: Direction,
    /// The junction's outline (or a square around its centre when it has none).
    shape: Vec<Point2>,
    centre: Point2,
    /// Route direction at the stop line, ENU radians.
    approach_yaw: f64,
}

/// What the expert keeps of a route.
#[derive(Clone, Debug)]
struct RouteCache {
    pts: Vec<Point2>,
    s: Vec<f64>,
    yaw: Vec<f64>,
    /// Static speed limit per point, with the deceleration look-ahead baked in.
    v_static: Vec<f64>,
    crossings: Vec<Crossing>,
}

impl RouteCache {
    fn new(net: &Net, route: &PlannedRoute, cfg: &ExpertConfig) -> Option<Self> {
        if route.dense.len() < 2 {
            return None;
        }
        let pts: Vec<Point2> = route.dense.iter().map(|d| d.p).collect();
        let s: Vec<f64> = route.dense.iter().map(|d| d.s).collect();
        let yaw: Vec<f64> = route.dense.iter().map(|d| d.yaw).collect();
        let n = pts.len();

        // Turning direction of each internal lane (via of some connection).
        let mut via_dir = std::collections::BTreeMap::new();
        for c in net.connections() {
            if let Some(v) = c.via {
                via_dir.entry(v).or_insert(c.dir);
            }
        }

        let mut v_static = vec![cfg.cruise_speed_m_s; n];
        let mut j0 = 0;
        let mut j1 = 0;
        for i in 0..n {
            let lane = net.lane(route.dense[i].lane);
            let mut v = cfg.cruise_speed_m_s.min(lane.speed.0);
            if net.edge(lane.edge).function == EdgeFunction::Internal {
                let turning = !matches!(
                    via_dir.get(&route.dense[i].lane),
                    Some(Direction::Straight) | None
                );
                if turning {
                    v = v.min(cfg.turn_speed_m_s);
                }
            }
            // Curvature over ±window.
            while s[i] - s[j0] > cfg.curvature_window_m && j0 < i {
                j0 += 1;
            }
            while j1 + 1 < n && s[j1] - s[i] < cfg.curvature_window_m {
                j1 += 1;
            }
            let span = s[j1.max(i)] - s[j0];
            if span > 1e-6 {
                // The last point's yaw repeats the last segment's; use the segment
                // directions only.
                let a = yaw[j0];
                let b = yaw[j1.min(n - 2).max(j0)];
                let kappa = Radians(b - a).wrapped().0.abs() / span;
                if kappa > 1e-6 {
                    v = v.min((cfg.max_lateral_accel_m_s2 / kappa).sqrt());
                }
            }
            v_static[i] = v;
        }
        v_static[n - 1] = 0.0;
        for i in (0..n - 1).rev() {
            let ds = (s[i + 1] - s[i]).max(0.0);
            let reach = (v_static[i + 1].powi(2) + 2.0 * cfg.comfort_decel_m_s2 * ds).sqrt();
            v_static[i] = v_static[i].min(reach);
        }

        // Junction entries: a normal lane followed by an internal lane.
        let mut crossings = Vec::new();
        for w in route.steps.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b.kind != StepKind::Follow {
                continue;
            }
            if net.lane_edge(a.lane).function != EdgeFunction::Normal
                || net.lane_edge(b.lane).function != EdgeFunction::Internal
            {
                continue;
            }
            let Some(conn) = net
                .outgoing(a.lane)
                .find(|c| c.via == Some(b.lane))
                .cloned()
            else {
                continue;
            };
            // The stop line: the first dense point on the internal lane, backed off
            // to the approach lane's end point.
            let Some(k) = route.dense.iter().position(|d| d.lane == b.lane) else {
                continue;
            };
            let end = net.lane(a.lane).point_at(net.lane(a.lane).length.0);
            let k0 = k.saturating_sub(1);
            let seg = pts[k] - pts[k0];
            let t = if seg.norm_squared() > 0.0 {
                ((end - pts[k0]).dot(&seg) / seg.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let s_line = s[k0] + t * (s[k] - s[k0]);
            let rule = match (conn.tls, conn.link_index) {
                (Some(tls), Some(link)) => Rule::Light {
                    tls: net.traffic_light(tls).id.clone(),
                    link,
                    fallback: conn.state,
                },
                _ => Rule::Sign(conn.state),
            };
            let junction = net.lane_edge(b.lane).from.map(|j| net.junction(j));
            let centre = junction.map(|j| j.position).unwrap_or(end);
            let shape = match junction {
                Some(j) if j.shape.len() >= 3 => j.shape.clone(),
                _ => {
                    let r = 8.0;
                    [(-r, -r), (r, -r), (r, r), (-r, r)]
                        .iter()
                        .map(|&(dx, dy)| centre + Vector2::new(dx, dy))
                        .collect()
                }
            };
            crossings.push(Crossing {
                s_line,
                rule,
                dir: conn.dir,
                shape,
                centre,
                approach_yaw: yaw[k0],
            });
        }
        Some(Self {
            pts,
            s,
            yaw,
            v_static,
            crossings,
        })
    }

    fn len(&self) -> usize {
        self.pts.len()
    }

    fn end_s(&self) -> f64 {
        self.s[self.len() - 1]
    }

    /// Index of the segment holding arc length `s` (from `hint` on).
    fn segment_at(&self, s: f64, hint: usize) -> usize {
        let mut i = hint.min(self.len() - 2);
        while i > 0 && self.s[i] > s {
            i -= 1;
        }
        while i + 2 < self.len() && self.s[i + 1] <= s {
            i += 1;
        }
        i
    }

    fn point_at(&self, s: f64, hint: usize) -> Point2 {
        let i = self.segment_at(s, hint);
        let ds = self.s[i + 1] - self.s[i];
        let t = if ds > 0.0 {
            ((s - self.s[i]) / ds).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.pts[i] + (self.pts[i + 1] - self.pts[i]) * t
    }

    fn static_speed_at(&self, s: f64, hint: usize) -> f64 {
        if s >= self.end_s() {
            return 0.0;
        }
        let i = self.segment_at(s, hint);
        self.v_static[i].min(self.v_static[i + 1])
    }
}

/// Something ahead the ego must stop for: its centre should stop at `s_stop`
/// (moving on at `v` along the route).
#[derive(Clone, Debug)]
struct Obstacle {
    s_stop: f64,
    v: f64,
    hazard: Hazard,
}

/// Per-route memory of the rules with state.
#[derive(Clone, Debug, Default)]
struct RuleMemory {
    /// Crossing indices whose stop sign has been served.
    stop_done: Vec<bool>,
    /// The crossing being stopped at and since when (simulation seconds).
    stopped_since: Option<(usize, f64)>,
    /// The crossing being yielded at and since when.
    yield_since: Option<(usize, f64)>,
    /// Crossings the ego decided to go through (yellow too close to stop).
    committed: Vec<bool>,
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

    /// The obstacles ahead this tick.
    fn obstacles(&mut self, world: &World, time: f64, speed: f64) -> Vec<Obstacle> {
        let cfg = self.config;
        let Some(r) = &self.route else {
            return Vec::new();
        };
        let ego = &world.ego;
        let half_len = ego.length / 2.0;
        let s_ego = self.s_ego;
        let stopping = speed * speed / (2.0 * cfg.comfort_decel_m_s2);
        let lookahead = cfg
            .lookahead_min_m
            .max(cfg.lookahead_time_s * speed + stopping);
        let s_far = s_ego + lookahead;
        let i_start = self.seg;
        let mut i_end = i_start;
        while i_end + 1 < r.len() && r.s[i_end] < s_far {
            i_end += 1;
        }
        let corridor = ego.width / 2.0 + cfg.corridor_margin_m;
        let mut out = Vec::new();

        // (a, b, f) Actors in or entering the corridor.
        let cos_cross = cfg.crossing_heading_deg.to_radians().cos();
        for a in &world.actors {
            let d = (a.pose.position() - ego.pose.position()).norm();
            if d > cfg.detection_radius_m.max(lookahead + 10.0) {
                continue;
            }
            let vulnerable = a.kind != ActorKind::Vehicle;
            let moving = a.speed > cfg.moving_speed_m_s;
            let horizon = if !moving {
                0.0
            } else if vulnerable {
                cfg.pedestrian_predict_s
            } else {
                cfg.vehicle_predict_s
            };
            let steps = (horizon / cfg.predict_step_s).round() as usize;
            let mut best: Option<(f64, f64)> = None; // (s_hit, v along)
            for k in 0..=steps {
                let t = k as f64 * cfg.predict_step_s;
                let pose = Pose2::new(
                    a.pose.x + a.pose.yaw.cos() * a.speed * t,
                    a.pose.y + a.pose.yaw.sin() * a.speed * t,
                    a.pose.yaw,
                );
                if let Some((s_hit, j)) = corridor_hit(r, i_start, i_end, s_ego, &pose, a, corridor)
                {
                    let cos = (a.pose.yaw - r.yaw[j]).cos();
                    // A vehicle along the route is a leader: only where it is now.
                    if k > 0 && !vulnerable && cos > cos_cross {
                        break;
                    }
                    let v_along = if k == 0 && !vulnerable && cos > cos_cross {
                        a.speed * cos
                    } else {
                        0.0
                    };
                    if best.is_none_or(|(s, _)| s_hit < s) {
                        best = Some((s_hit, v_along));
                    }
                    break;
                }
            }
            if let Some((s_hit, v)) = best {
                let (gap, hazard) = if vulnerable {
                    (cfg.pedestrian_gap_m, Hazard::Pedestrian(a.id.clone()))
                } else {
                    (
                        cfg.vehicle_gap_m + cfg.time_gap_s * speed,
                        Hazard::Vehicle(a.id.clone()),
                    )
                };
                out.push(Obstacle {
                    s_stop: s_hit - half_len - gap,
                    v,
                    hazard,
                });
            }
        }

        // (c, d, e) Junction entries ahead whose front bumper has not passed the line.
        let front = s_ego + half_len;
        let n_cross = r.crossings.len();
        if self.memory.stop_done.len() != n_cross {
            self.memory.stop_done = vec![false; n_cross];
            self.memory.committed = vec![false; n_cross];
        }
        for (ci, c) in r.crossings.iter().enumerate() {
            if c.s_line < front - 0.5 || c.s_line > s_far {
                continue;
            }
            let s_stop = c.s_line - half_len - cfg.stop_line_margin_m;
            let d = s_stop - s_ego;
            let can_stop_hard = d >= speed * speed / (2.0 * cfg.hard_decel_m_s2) - 0.5;
            let can_stop_comfort = d >= speed * speed / (2.0 * cfg.comfort_decel_m_s2);
            let state = match &c.rule {
                Rule::Light {
                    tls,
                    link,
                    fallback,
                } => world.link_state(tls, *link).unwrap_or(*fallback),
                Rule::Sign(st) => *st,
            };
            let tls_id = match &c.rule {
                Rule::Light { tls, .. } => tls.clone(),
                Rule::Sign(_) => String::new(),
            };
            match state {
                // Red (or red-yellow), unless too close to stop even hard or
                // committed on yellow: then going on is the lesser evil.
                LinkState::Red | LinkState::RedYellow
                    if can_stop_hard && !self.memory.committed[ci] =>
                {
                    out.push(Obstacle {
                        s_stop,
                        v: 0.0,
                        hazard: Hazard::RedLight(tls_id),
                    });
                }
                LinkState::YellowMinor | LinkState::YellowMajor => {
                    if self.memory.committed[ci] {
                    } else if can_stop_comfort {
                        out.push(Obstacle {
                            s_stop,
                            v: 0.0,
                            hazard: Hazard::YellowLight(tls_id),
                        });
                    } else if d < 5.0 || !can_stop_hard {
                        // Too close to stop comfortably: go through, and stay with it.
                        self.memory.committed[ci] = true;
                    } else {
                        out.push(Obstacle {
                            s_stop,
                            v: 0.0,
                            hazard: Hazard::YellowLight(tls_id),
                        });
                    }
                }
                LinkState::Stop | LinkState::AllwayStop => {
                    if self.memory.stop_done[ci] {
                        continue;
                    }
                    let here = (s_stop - s_ego).abs() <= cfg.stop_sign_zone_m
                        || (s_ego > s_stop && front < c.s_line + 0.5);
                    if speed >= cfg.stopped_speed_m_s {
                        // The wait counts from a standstill, uninterrupted.
                        if matches!(self.memory.stopped_since, Some((i, _)) if i == ci) {
                            self.memory.stopped_since = None;
                        }
                    } else if here {
                        let since = match self.memory.stopped_since {
                            Some((i, t0)) if i == ci => t0,
                            _ => {
                                self.memory.stopped_since = Some((ci, time));
                                time
                            }
                        };
                        if time - since >= cfg.stop_sign_wait_s
                            && !yield_conflict(c, world, &cfg, false, true)
                        {
                            self.memory.stop_done[ci] = true;
                            continue;
                        }
                    }
                    out.push(Obstacle {
                        s_stop,
                        v: 0.0,
                        hazard: Hazard::StopSign,
                    });
                }
                LinkState::GreenMinor
                | LinkState::Minor
                | LinkState::Equal
                | LinkState::OffBlinking => {
                    let left = matches!(
                        c.dir,
                        Direction::Left | Direction::PartLeft | Direction::Turn
                    );
                    if state == LinkState::GreenMinor && !left {
                        continue;
                    }
                    let waited = match self.memory.yield_since {
                        Some((i, t0)) if i == ci => time - t0,
                        _ => 0.0,
                    };
                    let approaching = waited < cfg.yield_max_wait_s;
                    let oncoming_only = state == LinkState::GreenMinor;
                    if can_stop_hard && yield_conflict(c, world, &cfg, oncoming_only, approaching) {
                        if speed < cfg.stopped_speed_m_s
                            && !matches!(self.memory.yield_since, Some((i, _)) if i == ci)
                        {
                            self.memory.yield_since = Some((ci, time));
                        }
                        out.push(Obstacle {
                            s_stop,
                            v: 0.0,
                            hazard: Hazard::Yield,
                        });
                    }
                }
                _ => {}
            }
        }
        out
    }
}

/// The first corridor point (from segment `i0` to `i1`, ahead of `s_ego`) that the
/// box of `a` at `pose` comes within `corridor` of: (arc length of the box's nearest
/// extent along the route there, point index).
fn corridor_hit(
    r: &RouteCache,
    i0: usize,
    i1: usize,
    s_ego: f64,
    pose: &Pose2,
    a: &crate::world::Actor,
    corridor: f64,
) -> Option<(f64, usize)> {
    let (hl, hw) = (a.length / 2.0, a.width / 2.0);
    let (c, f) = (pose.position(), pose.forward());
    let reach = hl.hypot(hw) + corridor;
    for j in i0..=i1 {
        if r.s[j] < s_ego {
            continue;
        }
        let q = r.pts[j];
        let dq = q - c;
        if dq.norm() > reach {
            continue;
        }
        let lx = dq.dot(&f);
        let ly = -dq.x * f.y + dq.y * f.x;
        let dx = (lx.abs() - hl).max(0.0);
        let dy = (ly.abs() - hw).max(0.0);
        if dx.hypot(dy) < corridor {
            // The box's nearest extent along the route direction at q.
            let dir = Vector2::new(r.yaw[j].cos(), r.yaw[j].sin());
            let corners = crate::world::box_corners(pose, a.length, a.width);
            let min_along = corners
                .iter()
                .map(|k| (k - q).dot(&dir))
                .fold(f64::INFINITY, f64::min);
            return Some((r.s[j] + min_along.min(0.0), j));
        }
    }
    None
}

/// Whether a vehicle with priority keeps the ego at crossing `c`: one approaching
/// the junction (when `approaching`) within the time gap, or one moving inside it;
/// vehicles going the ego's way are never counted; with `oncoming_only`, only
/// vehicles heading against the ego's approach.
fn yield_conflict(
    c: &Crossing,
    world: &World,
    cfg: &ExpertConfig,
    oncoming_only: bool,
    approaching: bool,
) -> bool {
    let cos_same = cfg.crossing_heading_deg.to_radians().cos();
    let cos_oncoming = -cfg.oncoming_heading_deg.to_radians().cos();
    let ego = world.ego.pose.position();
    for a in &world.actors {
        if a.kind == ActorKind::Pedestrian {
            continue;
        }
        let p = a.pose.position();
        if (p - c.centre).norm() > cfg.yield_radius_m + 30.0 {
            continue;
        }
        let cos = (a.pose.yaw - c.approach_yaw).cos();
        if cos > cos_same {
            continue;
        }
        if oncoming_only && cos > cos_oncoming {
            continue;
        }
        // Never yield to something behind the ego.
        let ego_fwd = Vector2::new(c.approach_yaw.cos(), c.approach_yaw.sin());
        if (p - ego).dot(&ego_fwd) < -2.0 && (p - ego).norm() < 15.0 {
            continue;
        }
        let dist = distance_to_polygon(&c.shape, p);
        if dist <= 0.0 {
            if a.speed > cfg.moving_speed_m_s * 2.5 {
                return true;
            }
            continue;
        }
        if !approaching || a.speed < cfg.yield_min_speed_m_s || dist > cfg.yield_radius_m {
            continue;
        }
        let to_c = c.centre - p;
        if to_c.norm() > 0.0 && to_c.normalize().dot(&a.pose.forward()) < 0.5 {
            continue;
        }
        if dist / a.speed < cfg.yield_time_gap_s {
            return true;
        }
    }
    false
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
        self.last = Some(Decision {
            s: s_ego,
            lateral,
            target_speed: target_now,
            hazard: hazard.map(|k| obstacles[k].hazard.clone()),
            stop_s: hazard.map(|k| obstacles[k].s_stop),
        });
        Ok(AgentOutput { control, waypoints })
    }
}

#[cfg(test)]
mod tests;
