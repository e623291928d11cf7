//! The leaderboard 1.0 criteria, each a small stateful struct updated once per tick
//! from a [`World`], and [`RouteCriteria`], the bundle a runner drives.
//!
//! Each criterion ports one scenario_runner `atomic_criteria.py` test (branch
//! `leaderboard-1.0`); constants keep their source names. Where the leaderboard
//! relies on CARLA things SUMO nets lack, the SUMO stand-in is defined here:
//!
//! - **Route points' forward vectors**: CARLA takes the map lane's forward vector at
//!   each dense route point; here it is the dense point's own direction of travel
//!   ([`DensePoint::yaw`](crate::scenario::DensePoint)), which follows the same lanes.
//! - **Collisions with actors** (CARLA's collision sensor): the ego's box overlaps an
//!   actor's box (separating-axis test on the two oriented rectangles). Vehicles and
//!   bicycles are CARLA `vehicle.*` actors, pedestrians `walker.pedestrian.*`; the
//!   message's `type=` is that prefix and the SUMO type id, `id=` the SUMO id.
//! - **Collisions with the layout** (`static.*` in CARLA: curbs, buildings, poles):
//!   SUMO nets have no such meshes, so the paved road is the union of the surfaces of
//!   the lanes a car may use (normal and internal edges; a lane's surface is every
//!   point within `width/2` of its centre line) and of the junction outlines. A
//!   layout collision is an ego corner more than [`LAYOUT_MARGIN`] outside the paved
//!   road: it has mounted a curb (the corner is on a sidewalk, crossing or walking
//!   area: `type=static.curb`) or left the road entirely (`type=static.terrain`,
//!   where CARLA towns have buildings, fences and vegetation). The margin stands
//!   for the shoulder a wheel can cross before touching a curb. The hit is the tick a
//!   corner leaves the paved road; staying off it is the same hit until all four
//!   corners are back (CARLA's sensor reports impacts, and driving off the lanes is
//!   what outside-route-lanes scores), and the leaderboard's latching applies on top. CARLA drops hits
//!   on meshes typed `sidewalk`, but its sidewalks carry curbs, poles and props the
//!   ego does hit; SUMO's carry nothing, so the curb itself counts. Like CARLA's map
//!   mesh (actor id 0) these are never latched by id, only by location.
//! - **Red lights**: the stop line of a signalised link is the end of its incoming
//!   (normal) lane, across the lane's width. The infraction: the ego's front-bumper
//!   centre crosses that line, heading with the lane, while the link's state in
//!   [`World::lights`] is `r` (red only: yellow, SUMO's red-yellow `u` and green
//!   are not infractions, as in CARLA where only `Red` counts). The link is the
//!   connection from that lane whose internal (`via`) or outgoing lane is on the
//!   route, else the one whose internal lane passes nearest to a point
//!   [`RED_LIGHT_LOOKAHEAD`] ahead of the bumper. As in the leaderboard, a light
//!   is not counted twice in a row (`_last_red_light_id`).
//! - **Stop signs**: SUMO marks stop-controlled links by their state: `s` (minor
//!   road at a `priority_stop` junction) and `w` (every approach of an `allway_stop`),
//!   checked on the shipped `town07`. Each incoming lane with such a link carries a
//!   stop sign whose trigger area is its last [`STOP_TRIGGER_LENGTH`] metres; the
//!   ego is affected by it while its centre is on the lane, heading with it, within
//!   the trigger area or the [`STOP_WAYPOINTS_AHEAD`] × [`WAYPOINT_STEP`] metres
//!   before it (CARLA looks 20 waypoints ahead). A stop is made when the speed falls
//!   below [`SPEED_THRESHOLD`] while affected; leaving the influence after entering
//!   the trigger area without a stop is an infraction (`id=` is the lane's id).
//! - **Outside route lanes**: CARLA's Driving lanes are the lanes a car may use, on
//!   normal and internal edges; "in a junction" means on an internal lane.
//!
//! Units: metres, seconds of simulation time, m/s; frame: the net's (ENU).

use super::penalty::{Infraction, InfractionKind, LeaderboardVersion};
use super::py_location;
use super::record::{RouteMeta, RouteRecord, RouteStatus};
use crate::geom::{crosses_forward, point_in_polygon, polygons_overlap, Aabb, Point2, Vector2};
use crate::net::{ConnectionId, EdgeFunction, Lane, LaneId, Net, TlsId, VClass};
use crate::scenario::PlannedRoute;
use crate::units::{Meters, MetersPerSecond, Percent, Seconds};
use crate::world::{ActorKind, LinkState, World};
use std::collections::BTreeSet;

// RouteCompletionTest
/// Route points checked past the current one each tick (RouteCompletionTest).
pub const WINDOWS_SIZE: usize = 2;
/// The ego must be this close to the last route point to complete it, metres.
pub const DISTANCE_THRESHOLD: Meters = Meters(10.0);
/// Route completion above which reaching the end completes the route, percent.
pub const COMPLETION_THRESHOLD_PCT: Percent = Percent(99.0);

// CollisionTest
/// A hit on the same actor id within this time is ignored, seconds.
pub const MAX_ID_TIME: Seconds = Seconds(5.0);
/// A hit within this distance of a registered collision is ignored, metres.
pub const MIN_AREA_OF_COLLISION: Meters = Meters(3.0);
/// Registered collision locations are forgotten beyond this distance, metres.
pub const MAX_AREA_OF_COLLISION: Meters = Meters(5.0);
/// How far an ego corner may stick out of the paved road before it hits the
/// layout (a SUMO stand-in, see the module docs), metres.
pub const LAYOUT_MARGIN: Meters = Meters(0.5);

// OutsideRouteLanesTest
/// Distance beyond half the lane width still counted as inside the lane, metres.
pub const ALLOWED_OUT_DISTANCE: Meters = Meters(1.3);
/// Heading against the lane beyond this after a junction is the wrong lane, degrees.
pub const MAX_ALLOWED_VEHICLE_ANGLE: f64 = 120.0;
/// A change of lane direction beyond this between ticks toggles the wrong lane, degrees.
pub const MAX_ALLOWED_WAYPOINT_ANGLE: f64 = 150.0;
/// Route points checked past the current one each tick (OutsideRouteLanesTest).
pub const OUTSIDE_LANES_WINDOWS_SIZE: usize = 3;

// InRouteTest
/// Farther than this from the route ends it at once (`offroad_max`), metres.
pub const OFFROAD_MAX: Meters = Meters(30.0);
/// Beyond this the advanced route counts as driven off route (`offroad_min`), metres.
pub const OFFROAD_MIN: Meters = Meters(OFFROAD_MAX.0 / 2.0);
/// Off-route share of the route that ends it, percent.
pub const MAX_ROUTE_PERCENTAGE: Percent = Percent(30.0);
/// Route points checked past the current one each tick (InRouteTest).
pub const IN_ROUTE_WINDOWS_SIZE: usize = 5;

// ActorSpeedAboveThresholdTest, RunningStopTest
/// Below this speed the ego is stopped, m/s.
pub const SPEED_THRESHOLD: MetersPerSecond = MetersPerSecond(0.1);
/// Stopped longer than this is blocked, seconds.
pub const BELOW_THRESHOLD_MAX_TIME: Seconds = Seconds(180.0);
/// Lane waypoints looked ahead for a stop sign (RunningStopTest).
pub const STOP_WAYPOINTS_AHEAD: usize = 20;
/// Spacing of those waypoints, metres.
pub const WAYPOINT_STEP: Meters = Meters(1.0);
/// Length of a stop sign's trigger area at the end of its lane (SUMO stand-in for
/// CARLA's trigger volume), metres.
pub const STOP_TRIGGER_LENGTH: Meters = Meters(4.0);

// Red light (SUMO stand-in)
/// Where the link taken through a junction is looked for, metres ahead of the bumper.
pub const RED_LIGHT_LOOKAHEAD: Meters = Meters(3.0);

// Route timeout (route_scenario.py)
/// Seconds of game time given per metre of dense route.
pub const SECONDS_GIVEN_PER_METERS: f64 = 0.8;
/// Seconds of game time given on top.
pub const INITIAL_SECONDS_DELAY: Seconds = Seconds(5.0);

/// The route timeout of a dense route of `length`: `int(0.8 · length + 5)` seconds.
pub fn route_timeout(length: Meters) -> Seconds {
    Seconds((SECONDS_GIVEN_PER_METERS * length.0 + INITIAL_SECONDS_DELAY.0).trunc())
}

fn ego_location(world: &World) -> [f64; 3] {
    [world.ego.pose.x, world.ego.pose.y, 0.0]
}

fn forward(yaw: f64) -> Vector2 {
    Vector2::new(yaw.cos(), yaw.sin())
}

fn infraction(kind: InfractionKind, message: String, location: [f64; 3], time: f64) -> Infraction {
    Infraction {
        kind,
        message,
        location,
        time,
        percentage: None,
    }
}

/// A car may drive on it: a lane of a normal or internal edge that admits cars.
fn is_driving_lane(net: &Net, l: &Lane) -> bool {
    matches!(
        net.edge(l.edge).function,
        EdgeFunction::Normal | EdgeFunction::Internal
    ) && l.allows(VClass::Passenger)
}

// ---------------------------------------------------------------------------------

/// RouteCompletionTest: progress along the dense route.
#[derive(Clone, Debug, Default)]
pub struct RouteCompletion {
    current: usize,
    percentage: f64,
    completed: bool,
}

impl RouteCompletion {
    /// Update; true on the tick the route is completed.
    pub fn tick(&mut self, world: &World, route: &PlannedRoute) -> bool {
        let pts = &route.dense;
        if self.completed || pts.is_empty() {
            return false;
        }
        let loc = world.ego.pose.position();
        let total = pts[pts.len() - 1].s;
        let end = (self.current + WINDOWS_SIZE + 1).min(pts.len());
        for (i, pt) in pts.iter().enumerate().take(end).skip(self.current) {
            if (loc - pt.p).dot(&forward(pt.yaw)) > 0.0 {
                self.current = i;
                self.percentage = if total > 0.0 {
                    100.0 * pt.s / total
                } else {
                    0.0
                };
            }
        }
        let target = pts[pts.len() - 1].p;
        if self.percentage > COMPLETION_THRESHOLD_PCT.0
            && (loc - target).norm() < DISTANCE_THRESHOLD.0
        {
            self.completed = true;
            self.percentage = 100.0;
            return true;
        }
        false
    }

    /// Route completion so far.
    pub fn percentage(&self) -> Percent {
        Percent(self.percentage)
    }

    /// Whether the destination was reached.
    pub fn completed(&self) -> bool {
        self.completed
    }

    /// Index of the last route point passed.
    pub fn current_index(&self) -> usize {
        self.current
    }
}

// ---------------------------------------------------------------------------------

/// The paved road of a net: car lanes and junction outlines (see the module docs).
#[derive(Clone, Debug)]
pub struct PavedArea {
    /// Junction outlines with their bounding boxes.
    junctions: Vec<(Vec<Point2>, Aabb)>,
    /// The widest lane's half width, metres (bounds the spatial query).
    max_half_width: f64,
}

/// Where a point is relative to the paved road.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ground {
    /// On a car lane (with the margin) or in a junction.
    Road,
    /// Off the road, on a sidewalk, crossing or walking area: a curb was mounted.
    Curb,
    /// Off every lane and junction.
    Terrain,
}

impl PavedArea {
    pub fn new(net: &Net) -> Self {
        let junctions = net
            .junctions()
            .iter()
            .filter(|j| !j.is_internal() && j.shape.len() >= 3)
            .map(|j| (j.shape.clone(), Aabb::around(&j.shape)))
            .collect();
        let max_half_width = net
            .lanes()
            .iter()
            .map(|l| l.width.0 / 2.0)
            .fold(0.0, f64::max);
        PavedArea {
            junctions,
            max_half_width,
        }
    }

    /// What `p` is on, with `margin` metres of slack beyond each car lane's edge.
    pub fn ground(&self, net: &Net, p: Point2, margin: f64) -> Ground {
        let reach = self.max_half_width + margin;
        let near = net.lanes_near(p, reach, |_| true);
        let on = |lp: &crate::net::LanePosition, m: f64| {
            lp.distance <= net.lane(lp.lane).width.0 / 2.0 + m
        };
        if near
            .iter()
            .any(|lp| is_driving_lane(net, net.lane(lp.lane)) && on(lp, margin))
        {
            return Ground::Road;
        }
        let in_junction = self
            .junctions
            .iter()
            .any(|(shape, bb)| bb.contains(p) && point_in_polygon(p, shape));
        if in_junction {
            return Ground::Road;
        }
        if near.iter().any(|lp| on(lp, 0.0)) {
            Ground::Curb
        } else {
            Ground::Terrain
        }
    }
}

/// CollisionTest: the ego's box against actors' boxes and the layout.
#[derive(Clone, Debug)]
pub struct Collisions {
    paved: PavedArea,
    last_id: Option<String>,
    collision_time: Option<f64>,
    registered: Vec<Point2>,
    /// Whether every ego corner was on the paved road at the last tick.
    on_road: bool,
}

impl Collisions {
    pub fn new(net: &Net) -> Self {
        Collisions {
            paved: PavedArea::new(net),
            last_id: None,
            collision_time: None,
            registered: Vec::new(),
            on_road: true,
        }
    }

    /// Update; the collisions registered this tick.
    pub fn tick(&mut self, world: &World, net: &Net) -> Vec<Infraction> {
        let ego = world.ego.corners();
        let loc = world.ego.pose.position();
        // The contacts a collision sensor would report this tick, actors by id.
        let mut contacts: Vec<(InfractionKind, String, String)> = Vec::new();
        for a in &world.actors {
            if polygons_overlap(&ego, &a.corners()) {
                let (kind, prefix) = match a.kind {
                    ActorKind::Vehicle | ActorKind::Bicycle => {
                        (InfractionKind::CollisionVehicle, "vehicle.")
                    }
                    ActorKind::Pedestrian => {
                        (InfractionKind::CollisionPedestrian, "walker.pedestrian.")
                    }
                };
                contacts.push((kind, format!("{prefix}{}", a.type_id), a.id.clone()));
            }
        }
        let mut worst = Ground::Road;
        for c in ego {
            match self.paved.ground(net, c, LAYOUT_MARGIN.0) {
                Ground::Road => {}
                Ground::Curb => {
                    if worst == Ground::Road {
                        worst = Ground::Curb;
                    }
                }
                Ground::Terrain => worst = Ground::Terrain,
            }
        }
        // A layout hit is the moment the ego leaves the paved road; staying off it
        // is the same hit (off-road driving is outside-route-lanes' business).
        let onset = self.on_road && worst != Ground::Road;
        self.on_road = worst == Ground::Road;
        match worst {
            _ if !onset => {}
            Ground::Road => {}
            Ground::Curb => contacts.push((
                InfractionKind::CollisionLayout,
                "static.curb".into(),
                "0".into(),
            )),
            Ground::Terrain => contacts.push((
                InfractionKind::CollisionLayout,
                "static.terrain".into(),
                "0".into(),
            )),
        }

        let mut out = Vec::new();
        for (kind, type_id, id) in contacts {
            if self.last_id.as_deref() == Some(id.as_str()) {
                continue;
            }
            if self
                .registered
                .iter()
                .any(|r| (loc - r).norm() <= MIN_AREA_OF_COLLISION.0)
            {
                continue;
            }
            let location = ego_location(world);
            out.push(infraction(
                kind,
                format!(
                    "Agent collided against object with type={type_id} and id={id} at {}",
                    py_location(location)
                ),
                location,
                world.time.0,
            ));
            self.collision_time = Some(world.time.0);
            self.registered.push(loc);
            // Number 0: static objects, never latched by id.
            if id != "0" {
                self.last_id = Some(id);
            }
        }

        // update(): forget far collisions and, after MAX_ID_TIME, the last id.
        self.registered
            .retain(|r| (loc - r).norm() <= MAX_AREA_OF_COLLISION.0);
        if let (Some(_), Some(t)) = (&self.last_id, self.collision_time) {
            if world.time.0 - t > MAX_ID_TIME.0 {
                self.last_id = None;
            }
        }
        out
    }
}

// ---------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct StopLine {
    /// Signalised connections leaving the lane.
    connections: Vec<ConnectionId>,
    /// Centre of the stop line (end of the lane's centre line).
    p: Point2,
    /// Lane direction at its end.
    dir: Vector2,
    half_width: f64,
}

/// RunningRedLightTest on SUMO stop lines (see the module docs).
#[derive(Clone, Debug)]
pub struct RedLights {
    lines: Vec<StopLine>,
    route_lanes: BTreeSet<LaneId>,
    prev_front: Option<Point2>,
    last_red_light: Option<TlsId>,
}

impl RedLights {
    pub fn new(net: &Net, route: &PlannedRoute) -> Self {
        let mut lines = Vec::new();
        for id in net.lane_ids() {
            let lane = net.lane(id);
            if net.edge(lane.edge).function != EdgeFunction::Normal {
                continue;
            }
            let connections: Vec<ConnectionId> = lane
                .outgoing
                .iter()
                .copied()
                .filter(|c| {
                    let c = net.connection(*c);
                    c.tls.is_some() && c.link_index.is_some()
                })
                .collect();
            if connections.is_empty() {
                continue;
            }
            let len = lane.shape.length();
            lines.push(StopLine {
                connections,
                p: lane.shape.point_at(len),
                dir: lane.shape.direction_at(len),
                half_width: lane.width.0 / 2.0,
            });
        }
        RedLights {
            lines,
            route_lanes: route.dense.iter().map(|d| d.lane).collect(),
            prev_front: None,
            last_red_light: None,
        }
    }

    /// Update; the red light run this tick, if any.
    pub fn tick(&mut self, world: &World, net: &Net) -> Option<Infraction> {
        let fwd = world.ego.pose.forward();
        let front = world.ego.pose.position() + fwd * (world.ego.length / 2.0);
        let prev = self.prev_front.replace(front)?;
        let step = (front - prev).norm();
        for line in &self.lines {
            if (front - line.p).norm() > step + line.half_width + 1.0 {
                continue;
            }
            if fwd.dot(&line.dir) <= 0.0
                || !crosses_forward(prev, front, line.p, line.dir, line.half_width)
            {
                continue;
            }
            let conn = self.link_taken(net, line, front + fwd * RED_LIGHT_LOOKAHEAD.0);
            let c = net.connection(conn);
            let (Some(tls), Some(index)) = (c.tls, c.link_index) else {
                continue;
            };
            let tls_name = &net.traffic_light(tls).id;
            if world.link_state(tls_name, index) != Some(LinkState::Red) {
                continue;
            }
            if self.last_red_light == Some(tls) {
                continue;
            }
            self.last_red_light = Some(tls);
            let location = [line.p.x, line.p.y, 0.0];
            return Some(infraction(
                InfractionKind::RedLight,
                format!(
                    "Agent ran a red light {tls_name} at {}",
                    py_location(location)
                ),
                location,
                world.time.0,
            ));
        }
        None
    }

    fn link_taken(&self, net: &Net, line: &StopLine, ahead: Point2) -> ConnectionId {
        let on_route = line.connections.iter().copied().find(|c| {
            let c = net.connection(*c);
            c.via.is_some_and(|v| self.route_lanes.contains(&v))
                || self.route_lanes.contains(&c.to_lane)
        });
        on_route.unwrap_or_else(|| {
            *line
                .connections
                .iter()
                .min_by(|x, y| {
                    let d = |c: &ConnectionId| {
                        let c = net.connection(*c);
                        net.project_onto(c.via.unwrap_or(c.to_lane), ahead).distance
                    };
                    d(x).total_cmp(&d(y))
                })
                .expect("a stop line has a connection")
        })
    }
}

// ---------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct StopApproach {
    lane: LaneId,
    end: Point2,
}

/// RunningStopTest on SUMO's stop-controlled links (see the module docs).
#[derive(Clone, Debug)]
pub struct StopSigns {
    approaches: Vec<StopApproach>,
    target: Option<usize>,
    stop_completed: bool,
    affected: bool,
}

/// Where the ego is relative to one stop sign.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StopZone {
    Outside,
    Influence,
    Trigger,
}

impl StopSigns {
    pub fn new(net: &Net) -> Self {
        let approaches = net
            .lane_ids()
            .filter(|&id| {
                let lane = net.lane(id);
                net.edge(lane.edge).function == EdgeFunction::Normal
                    && net
                        .outgoing(id)
                        .any(|c| c.tls.is_none() && c.state.is_stop_sign())
            })
            .map(|id| {
                let shape = &net.lane(id).shape;
                StopApproach {
                    lane: id,
                    end: shape.point_at(shape.length()),
                }
            })
            .collect();
        StopSigns {
            approaches,
            target: None,
            stop_completed: false,
            affected: false,
        }
    }

    fn zone(&self, net: &Net, world: &World, i: usize) -> StopZone {
        let a = &self.approaches[i];
        let lane = net.lane(a.lane);
        let p = world.ego.pose.position();
        let reach = STOP_TRIGGER_LENGTH.0 + STOP_WAYPOINTS_AHEAD as f64 * WAYPOINT_STEP.0;
        if (p - a.end).norm() > reach + lane.width.0 {
            return StopZone::Outside;
        }
        let lp = net.project_onto(a.lane, p);
        let dir = lane.shape.direction_at(lane.shape_s(lp.s));
        if lp.distance > lane.width.0 / 2.0 || world.ego.pose.forward().dot(&dir) <= 0.0 {
            return StopZone::Outside;
        }
        let to_end = lane.shape.length() - lane.shape_s(lp.s);
        if to_end <= STOP_TRIGGER_LENGTH.0 {
            StopZone::Trigger
        } else if to_end <= reach {
            StopZone::Influence
        } else {
            StopZone::Outside
        }
    }

    /// Update; the stop run this tick, if any.
    pub fn tick(&mut self, world: &World, net: &Net) -> Option<Infraction> {
        let Some(t) = self.target else {
            self.target =
                (0..self.approaches.len()).find(|&i| self.zone(net, world, i) != StopZone::Outside);
            return None;
        };
        if !self.stop_completed && world.ego.speed.abs() < SPEED_THRESHOLD.0 {
            self.stop_completed = true;
        }
        let zone = self.zone(net, world, t);
        if !self.affected && zone == StopZone::Trigger {
            self.affected = true;
        }
        if zone != StopZone::Outside {
            return None;
        }
        let ran = !self.stop_completed && self.affected;
        self.target = None;
        self.stop_completed = false;
        self.affected = false;
        if !ran {
            return None;
        }
        let a = &self.approaches[t];
        let location = [a.end.x, a.end.y, 0.0];
        Some(infraction(
            InfractionKind::StopSign,
            format!(
                "Agent ran a stop with id={} at {}",
                net.lane(a.lane).id,
                py_location(location)
            ),
            location,
            world.time.0,
        ))
    }
}

// ---------------------------------------------------------------------------------

/// OutsideRouteLanesTest: share of the completed route driven off every car lane or
/// against its direction.
#[derive(Clone, Debug, Default)]
pub struct OutsideRouteLanes {
    current: usize,
    total_distance: f64,
    wrong_distance: f64,
    outside_lane_active: bool,
    wrong_lane_active: bool,
    last_lane: Option<LaneId>,
    /// The previous tick's nearest lane: in a junction, and its yaw (degrees).
    pre: Option<(bool, f64)>,
}

impl OutsideRouteLanes {
    /// Update the outside/wrong-lane state and the distance bookkeeping.
    pub fn tick(&mut self, world: &World, net: &Net, route: &PlannedRoute) {
        let loc = world.ego.pose.position();
        let nearest = net.nearest_lane(loc, 50.0, |l| is_driving_lane(net, l));
        match nearest {
            None => self.outside_lane_active = true,
            Some(lp) => {
                let lane = net.lane(lp.lane);
                self.outside_lane_active =
                    lp.distance > lane.width.0 / 2.0 + ALLOWED_OUT_DISTANCE.0;
                let in_junction = net.edge(lane.edge).function == EdgeFunction::Internal;
                let yaw_wp = lane.shape.yaw_at(lane.shape_s(lp.s)).to_degrees();
                let (pre_junction, pre_yaw) = self.pre.unwrap_or((in_junction, yaw_wp));
                if in_junction {
                    self.wrong_lane_active = false;
                } else if self.last_lane != Some(lp.lane) {
                    if pre_junction {
                        let yaw_actor = world.ego.pose.yaw.to_degrees();
                        let angle = (yaw_wp - yaw_actor).rem_euclid(360.0);
                        // Wrong unless within MAX_ALLOWED_VEHICLE_ANGLE of the lane either way.
                        self.wrong_lane_active = (MAX_ALLOWED_VEHICLE_ANGLE
                            ..=360.0 - MAX_ALLOWED_VEHICLE_ANGLE)
                            .contains(&angle);
                    } else {
                        let angle = (pre_yaw - yaw_wp).rem_euclid(360.0);
                        if (MAX_ALLOWED_WAYPOINT_ANGLE..=360.0 - MAX_ALLOWED_WAYPOINT_ANGLE)
                            .contains(&angle)
                        {
                            self.wrong_lane_active = !self.wrong_lane_active;
                        }
                    }
                }
                self.last_lane = Some(lp.lane);
                self.pre = Some((in_junction, yaw_wp));
            }
        }

        let pts = &route.dense;
        let end = (self.current + OUTSIDE_LANES_WINDOWS_SIZE + 1).min(pts.len());
        for i in self.current + 1..end {
            if (loc - pts[i].p).dot(&forward(pts[i].yaw)) > 0.0 {
                let d = (pts[self.current].p - pts[i].p).norm();
                self.total_distance += d;
                if self.outside_lane_active || self.wrong_lane_active {
                    self.wrong_distance += d;
                }
                self.current = i;
            }
        }
    }

    /// Whether the ego is outside every car lane or on a lane against its direction now.
    pub fn active(&self) -> bool {
        self.outside_lane_active || self.wrong_lane_active
    }

    /// Metres of route passed so far, and of those, metres passed outside.
    pub fn distances(&self) -> (f64, f64) {
        (self.total_distance, self.wrong_distance)
    }

    /// The route-end event, when any distance was driven outside.
    pub fn finish(&self, time: f64, location: [f64; 3]) -> Option<Infraction> {
        if self.wrong_distance <= 0.0 {
            return None;
        }
        let pct = self.wrong_distance / self.total_distance * 100.0;
        Some(Infraction {
            kind: InfractionKind::OutsideRouteLanes,
            message: format!(
                "Agent went outside its route lanes for about {} meters ({}% of the completed route)",
                super::py_float(super::py_round(self.wrong_distance, 3)),
                super::py_float(super::py_round(pct, 2))
            ),
            location,
            time,
            percentage: Some(Percent(pct)),
        })
    }
}

// ---------------------------------------------------------------------------------

/// InRouteTest: route deviation.
#[derive(Clone, Debug)]
pub struct InRoute {
    current: usize,
    out_route_distance: f64,
    in_safe_route: bool,
    failed: bool,
}

impl Default for InRoute {
    fn default() -> Self {
        InRoute {
            current: 0,
            out_route_distance: 0.0,
            in_safe_route: true,
            failed: false,
        }
    }
}

impl InRoute {
    /// Update; the deviation event on the tick the ego leaves the route.
    pub fn tick(&mut self, world: &World, route: &PlannedRoute) -> Option<Infraction> {
        let pts = &route.dense;
        if self.failed || pts.is_empty() {
            return None;
        }
        let loc = world.ego.pose.position();
        let end = (self.current + IN_ROUTE_WINDOWS_SIZE + 1).min(pts.len());
        let mut closest = self.current;
        let mut shortest = f64::INFINITY;
        for (i, pt) in pts.iter().enumerate().take(end).skip(self.current) {
            let d = (loc - pt.p).norm();
            if d <= shortest {
                closest = i;
                shortest = d;
            }
        }
        let mut off_route = true;
        if shortest < OFFROAD_MAX.0 {
            off_route = false;
            self.in_safe_route = shortest < OFFROAD_MIN.0;
        }
        if self.current != closest {
            let advanced = pts[closest].s - pts[self.current].s;
            if !self.in_safe_route {
                self.out_route_distance += advanced;
                let total = pts[pts.len() - 1].s;
                if total > 0.0 && 100.0 * self.out_route_distance / total > MAX_ROUTE_PERCENTAGE.0 {
                    off_route = true;
                }
            }
            self.current = closest;
        }
        if !off_route {
            return None;
        }
        self.failed = true;
        let location = ego_location(world);
        Some(infraction(
            InfractionKind::RouteDeviation,
            format!("Agent deviated from the route at {}", py_location(location)),
            location,
            world.time.0,
        ))
    }
}

/// ActorSpeedAboveThresholdTest: the ego stopped too long.
#[derive(Clone, Debug, Default)]
pub struct Blocked {
    time_last_valid_state: Option<f64>,
    failed: bool,
}

impl Blocked {
    /// Update; the blocked event on the tick the ego has been stopped for too long.
    pub fn tick(&mut self, world: &World) -> Option<Infraction> {
        if self.failed {
            return None;
        }
        match self.time_last_valid_state {
            Some(t) if world.ego.speed.abs() < SPEED_THRESHOLD.0 => {
                if world.time.0 - t > BELOW_THRESHOLD_MAX_TIME.0 {
                    self.failed = true;
                    let location = ego_location(world);
                    return Some(infraction(
                        InfractionKind::VehicleBlocked,
                        format!("Agent got blocked at {}", py_location(location)),
                        location,
                        world.time.0,
                    ));
                }
            }
            _ => self.time_last_valid_state = Some(world.time.0),
        }
        None
    }
}

// ---------------------------------------------------------------------------------

/// What one tick of [`RouteCriteria`] found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TickOutcome {
    /// Infractions registered this tick.
    pub infractions: Vec<Infraction>,
    /// Set when the route ends: `Completed`, or the failure that ends it (deviation,
    /// blocked, timeout). Once set it is repeated on every later tick.
    pub terminate: Option<RouteStatus>,
}

/// What the runner knows when a route ends that the criteria do not.
#[derive(Clone, Debug, PartialEq)]
pub struct FinishInfo {
    /// The record's index (route position × repetitions + repetition).
    pub index: usize,
    /// The route's keypoint polyline length (`RouteSpec::keypoint_length`), which the
    /// leaderboard records as `route_length` and uses for per-km rates.
    pub route_length: Meters,
    /// Wall-clock duration of the route.
    pub duration_system: Seconds,
    /// A crash that ended the route (`SimulationCrashed`, `AgentCrashed`, …).
    pub failure: Option<RouteStatus>,
}

/// All the leaderboard 1.0 criteria of one route, in the leaderboard's order.
#[derive(Clone, Debug)]
pub struct RouteCriteria<'a> {
    net: &'a Net,
    route: &'a PlannedRoute,
    version: LeaderboardVersion,
    timeout: Seconds,
    start_time: Option<f64>,
    last_time: f64,
    last_location: [f64; 3],
    collisions: Collisions,
    completion: RouteCompletion,
    outside: OutsideRouteLanes,
    red_lights: RedLights,
    stop_signs: StopSigns,
    in_route: InRoute,
    blocked: Blocked,
    events: Vec<Infraction>,
    terminated: Option<RouteStatus>,
}

impl<'a> RouteCriteria<'a> {
    /// Criteria for driving `route` on `net`, scored with leaderboard 1.0.
    pub fn new(net: &'a Net, route: &'a PlannedRoute) -> Self {
        RouteCriteria {
            net,
            route,
            version: LeaderboardVersion::V1_0,
            timeout: route_timeout(route.length),
            start_time: None,
            last_time: 0.0,
            last_location: [0.0; 3],
            collisions: Collisions::new(net),
            completion: RouteCompletion::default(),
            outside: OutsideRouteLanes::default(),
            red_lights: RedLights::new(net, route),
            stop_signs: StopSigns::new(net),
            in_route: InRoute::default(),
            blocked: Blocked::default(),
            events: Vec::new(),
            terminated: None,
        }
    }

    /// The route timeout, seconds of game time from the first tick.
    pub fn timeout(&self) -> Seconds {
        self.timeout
    }

    /// Route completion so far.
    pub fn route_completion(&self) -> Percent {
        self.completion.percentage()
    }

    /// Every infraction so far, in order.
    pub fn infractions(&self) -> &[Infraction] {
        &self.events
    }

    /// Game time since the first tick.
    pub fn elapsed(&self) -> Seconds {
        Seconds(self.start_time.map(|t| self.last_time - t).unwrap_or(0.0))
    }

    /// Update every criterion with this tick's world.
    pub fn tick(&mut self, world: &World) -> TickOutcome {
        if let Some(status) = &self.terminated {
            return TickOutcome {
                infractions: Vec::new(),
                terminate: Some(status.clone()),
            };
        }
        let start = *self.start_time.get_or_insert(world.time.0);
        self.last_time = world.time.0;
        self.last_location = ego_location(world);
        let (net, route) = (self.net, self.route);

        let mut new = self.collisions.tick(world, net);
        let completed = self.completion.tick(world, route);
        self.outside.tick(world, net, route);
        new.extend(self.red_lights.tick(world, net));
        new.extend(self.stop_signs.tick(world, net));
        let deviated = self.in_route.tick(world, route);
        let deviated_now = deviated.is_some();
        new.extend(deviated);
        let blocked = self.blocked.tick(world);
        let blocked_now = blocked.is_some();
        new.extend(blocked);
        let timed_out = world.time.0 - start > self.timeout.0;
        if timed_out {
            new.push(infraction(
                InfractionKind::RouteTimeout,
                "Route timeout.".into(),
                ego_location(world),
                world.time.0,
            ));
        }

        self.terminated = if completed {
            Some(RouteStatus::Completed)
        } else if deviated_now {
            Some(RouteStatus::Deviated)
        } else if blocked_now {
            Some(RouteStatus::Blocked)
        } else if timed_out {
            Some(RouteStatus::TimedOut)
        } else {
            None
        };
        self.events.extend(new.iter().cloned());
        TickOutcome {
            infractions: new,
            terminate: self.terminated.clone(),
        }
    }

    /// End the route: the outside-lanes event, the scores and the record.
    pub fn finish(mut self, info: FinishInfo) -> RouteRecord {
        self.events
            .extend(self.outside.finish(self.last_time, self.last_location));
        let meta = RouteMeta {
            duration_game: self.elapsed().0,
            duration_system: info.duration_system.0,
            route_length: info.route_length.0,
            fallback_red_lights: 0,
        };
        RouteRecord::from_events(
            info.index,
            &self.route.id,
            &self.events,
            self.completion.percentage(),
            self.completion.completed(),
            info.failure,
            meta,
            self.version,
        )
    }
}
