//! Scripted events along a route: a pedestrian stepping out mid-block in front of the
//! ego, a vehicle running a red light across the ego's junction, a leading vehicle
//! braking hard, oncoming traffic on an unprotected left turn.
//!
//! What happens where is data ([`ScenarioSpec`]): `<scenario>` elements inside a
//! `<route>` of a leaderboard route file (the leaderboard's parser ignores them), or
//! a separate scenario file of the same shape (see [`parse_scenarios`]), or chosen
//! by the seeded generator [`place_events`]. An [`EventRunner`] per route turns the
//! specs into SUMO actors, tick by tick, as the ego's progress along the dense route
//! reaches each trigger.
//!
//! ```xml
//! <routes>
//!   <route id="3" town="town05">
//!     <waypoint x="427.4" y="704.8" z="0.0"/>
//!     <waypoint x="194.5" y="704.8" z="0.0"/>
//!     <scenario kind="pedestrian_crossing" at_m="40" ahead_m="30"/>
//!     <scenario kind="hard_braking_leader" at_m="120" ahead_m="22" decel="8"/>
//!   </route>
//! </routes>
//! ```
//!
//! Placement is a pure function of (net, planned route, spec): where each actor
//! appears does not depend on time or on SUMO; only when actors are inserted depends
//! on the ego's progress and its speed (estimated from the progress). Actor ids
//! start with [`ACTOR_PREFIX`] (`scn_`).
//!
//! Frames and units: the net's frame, metres, seconds, m/s; `at_m`/`trigger_s` are
//! arc lengths along [`PlannedRoute::dense`].

use super::PlannedRoute;
use crate::geom::{Point2, Vector2};
use crate::net::{Connection, Direction, EdgeFunction, EdgeId, JunctionId, LaneId, Net, VClass};
use crate::traci::vehicle::{AddVehicle, KeepRoute};
use crate::traci::{person, route, vehicle, Batch, Handle};
use crate::units::Radians;
use rand::seq::SliceRandom;
use rand::SeedableRng;
use std::collections::{BTreeMap, VecDeque};
use std::fmt::Write as _;
use std::path::Path;

/// Every actor an [`EventRunner`] spawns has an id starting with this.
pub const ACTOR_PREFIX: &str = "scn_";

/// Whether a SUMO id belongs to a scripted-event actor.
pub fn is_event_actor(id: &str) -> bool {
    id.starts_with(ACTOR_PREFIX)
}

/// What kind of scripted event.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum EventKind {
    /// A pedestrian walks from the sidewalk across the carriageway, mid-block, in
    /// front of the ego (`pedestrian_crossing`).
    PedestrianCrossing,
    /// A vehicle on a crossing approach runs its red light through the junction the
    /// ego crosses next, timed to arrive as the ego does (`red_light_runner`).
    RedLightRunner,
    /// A vehicle inserted ahead of the ego on its lane at its speed brakes hard to a
    /// stop (`hard_braking_leader`).
    HardBrakingLeader,
    /// Vehicles on the opposing approach of a junction where the route turns left go
    /// straight, timed to arrive with the ego (`oncoming_left_turn`).
    OncomingLeftTurn,
}

impl EventKind {
    pub const ALL: [EventKind; 4] = [
        EventKind::PedestrianCrossing,
        EventKind::RedLightRunner,
        EventKind::HardBrakingLeader,
        EventKind::OncomingLeftTurn,
    ];

    /// The name used in files.
    pub fn name(self) -> &'static str {
        match self {
            EventKind::PedestrianCrossing => "pedestrian_crossing",
            EventKind::RedLightRunner => "red_light_runner",
            EventKind::HardBrakingLeader => "hard_braking_leader",
            EventKind::OncomingLeftTurn => "oncoming_left_turn",
        }
    }

    pub fn from_name(name: &str) -> Option<EventKind> {
        EventKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The attributes (besides `kind` and `at_m`) a `<scenario>` of this kind may have.
    pub fn attributes(self) -> &'static [&'static str] {
        match self {
            EventKind::PedestrianCrossing => &["ahead_m", "speed", "lead_s", "side"],
            EventKind::RedLightRunner => &["speed", "lead_s", "side"],
            EventKind::HardBrakingLeader => {
                &["ahead_m", "speed", "brake_after_s", "decel", "hold_s"]
            }
            EventKind::OncomingLeftTurn => &["speed", "lead_s", "count", "headway_s"],
        }
    }

    fn short(self) -> &'static str {
        match self {
            EventKind::PedestrianCrossing => "ped",
            EventKind::RedLightRunner => "runner",
            EventKind::HardBrakingLeader => "braker",
            EventKind::OncomingLeftTurn => "oncoming",
        }
    }
}

impl std::fmt::Display for EventKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which side, seen from the ego driving along its route.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    Right,
    Left,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }
}

/// The knobs of an event; which ones a kind reads is [`EventKind::attributes`], the
/// rest keep their defaults ([`EventParams::defaults`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventParams {
    /// Pedestrian: how far past the trigger (along the route) the walker crosses the
    /// ego's lane (35); hard braker: how far past the trigger it is inserted (22).
    /// Metres.
    pub ahead_m: f64,
    /// The actor's speed, m/s (walker 1.4; runner 12; oncoming 10; braker: 0 = the
    /// ego's speed at the trigger).
    pub speed: f64,
    /// How many seconds before the ego the actor reaches the conflict point
    /// (pedestrian: the ego's lane centre, 0.5, so it is in the ego's path when the
    /// ego gets there; runner: its stop line vs the ego's, 1.0; first oncoming
    /// vehicle: 0). The walker waits on the sidewalk when it is early; an actor that
    /// cannot make it in time starts at once.
    pub lead_s: f64,
    /// Pedestrian: the sidewalk it starts from; runner: the approach it comes from
    /// (always the left where the ego turns right).
    pub side: Side,
    /// Hard braker: seconds after insertion before it brakes.
    pub brake_after_s: f64,
    /// Hard braker: deceleration, m/s² (SUMO's deceleration limit is lifted for it).
    pub decel: f64,
    /// Hard braker: seconds it stays stopped before driving on.
    pub hold_s: f64,
    /// Oncoming: number of vehicles.
    pub count: u32,
    /// Oncoming: seconds between them.
    pub headway_s: f64,
}

impl EventParams {
    /// The defaults of a kind.
    pub fn defaults(kind: EventKind) -> EventParams {
        let base = EventParams {
            ahead_m: 30.0,
            speed: 1.4,
            lead_s: 2.0,
            side: Side::Right,
            brake_after_s: 3.0,
            decel: 8.0,
            hold_s: 4.0,
            count: 2,
            headway_s: 2.0,
        };
        match kind {
            EventKind::PedestrianCrossing => EventParams {
                ahead_m: 35.0,
                lead_s: 0.5,
                ..base
            },
            EventKind::RedLightRunner => EventParams {
                speed: 12.0,
                lead_s: 1.0,
                ..base
            },
            EventKind::HardBrakingLeader => EventParams {
                ahead_m: 22.0,
                speed: 0.0,
                ..base
            },
            EventKind::OncomingLeftTurn => EventParams {
                speed: 10.0,
                lead_s: 0.0,
                ..base
            },
        }
    }
}

/// One scripted event of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenarioSpec {
    pub kind: EventKind,
    /// Arc length along the dense route where it is set off (when the ego's route
    /// progress reaches it), metres (`at_m` in files).
    pub trigger_s: f64,
    pub params: EventParams,
}

impl ScenarioSpec {
    /// An event of `kind` at `trigger_s` with the kind's default parameters.
    pub fn new(kind: EventKind, trigger_s: f64) -> ScenarioSpec {
        ScenarioSpec {
            kind,
            trigger_s,
            params: EventParams::defaults(kind),
        }
    }

    /// The `<scenario .../>` element for this spec (only the kind's attributes).
    pub fn to_xml(&self) -> String {
        let p = &self.params;
        let mut s = format!(
            "<scenario kind=\"{}\" at_m=\"{}\"",
            self.kind.name(),
            fmt_num(self.trigger_s)
        );
        for a in self.kind.attributes() {
            let v = match *a {
                "ahead_m" => fmt_num(p.ahead_m),
                "speed" => fmt_num(p.speed),
                "lead_s" => fmt_num(p.lead_s),
                "side" => p.side.name().to_string(),
                "brake_after_s" => fmt_num(p.brake_after_s),
                "decel" => fmt_num(p.decel),
                "hold_s" => fmt_num(p.hold_s),
                "count" => p.count.to_string(),
                "headway_s" => fmt_num(p.headway_s),
                _ => continue,
            };
            let _ = write!(s, " {a}=\"{v}\"");
        }
        s.push_str("/>");
        s
    }
}

fn fmt_num(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    format!("{r}")
}

// --- files ---------------------------------------------------------------------------

/// A scenario file (or a route file's `<scenario>` elements) that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("cannot read {path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}:{line}:{col}: {msg}")]
    Invalid {
        path: String,
        line: u32,
        col: u32,
        msg: String,
    },
}

/// The events of each route, by route id (routes without events are absent).
pub type ScenarioMap = BTreeMap<String, Vec<ScenarioSpec>>;

/// Read the `<scenario>` elements of a route file or a scenario file.
pub fn read_scenarios(path: &Path) -> Result<ScenarioMap, ScenarioError> {
    let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
        path: path.display().to_string(),
        source,
    })?;
    parse_scenarios(&text, &path.display().to_string())
}

/// Parse the `<scenario>` children of every `<route id=..>` under the root element
/// (`<routes>` in a route file, `<scenarios>` in a scenario file; the route's other
/// children are ignored). `origin` names the text in errors, which give the line and
/// column of the offending element and the unknown kind or attribute.
///
/// ```xml
/// <scenarios>
///   <route id="0">
///     <scenario kind="red_light_runner" at_m="55" side="left" speed="12"/>
///     <scenario kind="oncoming_left_turn" at_m="180" count="3"/>
///   </route>
/// </scenarios>
/// ```
pub fn parse_scenarios(text: &str, origin: &str) -> Result<ScenarioMap, ScenarioError> {
    let invalid = |pos: roxmltree::TextPos, msg: String| ScenarioError::Invalid {
        path: origin.to_string(),
        line: pos.row,
        col: pos.col,
        msg,
    };
    let doc = roxmltree::Document::parse(text)
        .map_err(|e| invalid(e.pos(), format!("not well-formed XML: {e}")))?;
    let pos = |n: roxmltree::Node| doc.text_pos_at(n.range().start);
    let root = doc.root_element();
    if !matches!(root.tag_name().name(), "routes" | "scenarios") {
        return Err(invalid(
            pos(root),
            format!(
                "expected a <routes> or <scenarios> root element, found <{}>",
                root.tag_name().name()
            ),
        ));
    }
    let mut out = ScenarioMap::new();
    for r in root
        .children()
        .filter(|n| n.is_element() && n.has_tag_name("route"))
    {
        let id = r
            .attribute("id")
            .ok_or_else(|| invalid(pos(r), "<route>: missing attribute \"id\"".into()))?;
        for n in r
            .children()
            .filter(|n| n.is_element() && n.has_tag_name("scenario"))
        {
            let at = pos(n);
            let kind_name = n
                .attribute("kind")
                .ok_or_else(|| invalid(at, "<scenario>: missing attribute \"kind\"".to_string()))?;
            let kind = EventKind::from_name(kind_name).ok_or_else(|| {
                invalid(
                    at,
                    format!(
                        "<scenario>: unknown kind \"{kind_name}\" (expected one of {})",
                        EventKind::ALL.map(|k| k.name()).join(", ")
                    ),
                )
            })?;
            let mut spec = ScenarioSpec::new(kind, f64::NAN);
            for a in n.attributes() {
                let (name, v) = (a.name(), a.value());
                let num = || -> Result<f64, ScenarioError> {
                    match v.trim().parse::<f64>() {
                        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
                        _ => Err(invalid(
                            at,
                            format!(
                                "<scenario kind=\"{kind_name}\">: attribute {name}=\"{v}\" is not a non-negative number"
                            ),
                        )),
                    }
                };
                match name {
                    "kind" => {}
                    "at_m" => spec.trigger_s = num()?,
                    _ if !kind.attributes().contains(&name) => {
                        return Err(invalid(
                            at,
                            format!(
                                "<scenario kind=\"{kind_name}\">: unknown attribute \"{name}\" (expected at_m, {})",
                                kind.attributes().join(", ")
                            ),
                        ))
                    }
                    "ahead_m" => spec.params.ahead_m = num()?,
                    "speed" => spec.params.speed = num()?,
                    "lead_s" => spec.params.lead_s = num()?,
                    "brake_after_s" => spec.params.brake_after_s = num()?,
                    "decel" => {
                        spec.params.decel = num()?;
                        if spec.params.decel <= 0.0 {
                            return Err(invalid(
                                at,
                                format!("<scenario kind=\"{kind_name}\">: decel must be > 0"),
                            ));
                        }
                    }
                    "hold_s" => spec.params.hold_s = num()?,
                    "headway_s" => spec.params.headway_s = num()?,
                    "count" => {
                        spec.params.count = v.trim().parse().map_err(|_| {
                            invalid(
                                at,
                                format!("<scenario kind=\"{kind_name}\">: count=\"{v}\" is not a whole number"),
                            )
                        })?
                    }
                    "side" => {
                        spec.params.side = match v {
                            "right" => Side::Right,
                            "left" => Side::Left,
                            _ => {
                                return Err(invalid(
                                    at,
                                    format!("<scenario kind=\"{kind_name}\">: side=\"{v}\" (expected right or left)"),
                                ))
                            }
                        }
                    }
                    _ => unreachable!("every listed attribute is handled"),
                }
            }
            if spec.trigger_s.is_nan() {
                return Err(invalid(
                    at,
                    format!("<scenario kind=\"{kind_name}\">: missing attribute \"at_m\""),
                ));
            }
            out.entry(id.to_string()).or_default().push(spec);
        }
    }
    for v in out.values_mut() {
        v.sort_by(|a, b| a.trigger_s.total_cmp(&b.trigger_s));
    }
    Ok(out)
}

/// A scenario file for these events (readable by [`parse_scenarios`]).
pub fn scenarios_xml(map: &ScenarioMap) -> String {
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scenarios>\n");
    for (id, specs) in map {
        let _ = writeln!(s, "  <route id=\"{}\">", xml_escape(id));
        for sp in specs {
            let _ = writeln!(s, "    {}", sp.to_xml());
        }
        s.push_str("  </route>\n");
    }
    s.push_str("</scenarios>\n");
    s
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

// --- placement -----------------------------------------------------------------------

/// Where an event's actors go, worked out from the net and the route alone.
#[derive(Clone, Debug, PartialEq)]
pub enum Placement {
    /// The walker starts at `start` on the sidewalk lane `edge`/`pos` and walks in a
    /// straight line to `end`; `conflict` is where it crosses the ego's lane centre
    /// (at route arc length `conflict_s`).
    Walker {
        edge: String,
        pos: f64,
        start: Point2,
        end: Point2,
        conflict: Point2,
        conflict_s: f64,
    },
    /// Vehicles approach `junction` on `lanes` (the k-th vehicle takes
    /// `lanes[k % len]`) and drive `edges`; the ego enters the junction at route arc
    /// length `entry_s`; `ego_link` is the (traffic light, link index) of the ego's
    /// connection, where controlled.
    Approach {
        junction: String,
        entry_s: f64,
        lanes: Vec<ApproachLane>,
        edges: Vec<String>,
        ego_link: Option<(String, u32)>,
    },
    /// The leader is inserted on `lane` at `pos` (route arc length `insert_s`) and
    /// drives `edges` (the rest of the ego's route).
    Leader {
        lane: String,
        lane_index: u32,
        pos: f64,
        insert_s: f64,
        edges: Vec<String>,
    },
}

impl Placement {
    /// The route arc length past which the event makes no sense any more (the ego
    /// is there).
    pub fn anchor_s(&self) -> f64 {
        match self {
            Placement::Walker { conflict_s, .. } => *conflict_s,
            Placement::Approach { entry_s, .. } => *entry_s,
            Placement::Leader { insert_s, .. } => *insert_s,
        }
    }

    /// A point to show the event at (a map marker).
    pub fn point(&self, route: &PlannedRoute) -> Point2 {
        match self {
            Placement::Walker { conflict, .. } => *conflict,
            _ => route.dense[dense_index(route, self.anchor_s())].p,
        }
    }
}

/// A lane an approaching event vehicle starts on.
#[derive(Clone, Debug, PartialEq)]
pub struct ApproachLane {
    /// SUMO lane id.
    pub id: String,
    pub index: u32,
    /// Lane length (its end is the stop line), metres.
    pub length: f64,
    /// (traffic light, link index) of its connection through the junction.
    pub link: Option<(String, u32)>,
}

/// Why an event cannot be placed on a route.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("route {route}: {kind} at {at_m:.1} m: {why}")]
pub struct PlaceError {
    pub route: String,
    pub kind: EventKind,
    pub at_m: f64,
    pub why: String,
}

/// How far past the trigger a junction event looks for its junction, metres.
pub const JUNCTION_SEARCH_M: f64 = 200.0;

fn dense_index(route: &PlannedRoute, s: f64) -> usize {
    route
        .dense
        .partition_point(|d| d.s < s)
        .min(route.dense.len().saturating_sub(1))
}

fn angle_diff(a: f64, b: f64) -> f64 {
    Radians(a - b).wrapped().0
}

fn lane_heading_end(net: &Net, lane: LaneId) -> f64 {
    let sh = &net.lane(lane).shape;
    sh.yaw_at(sh.length())
}

/// A place where the dense route enters a junction.
#[derive(Clone, Copy, Debug)]
struct JunctionEntry<'n> {
    s: f64,
    junction: JunctionId,
    conn: &'n Connection,
}

fn junction_entries<'n>(net: &'n Net, route: &PlannedRoute) -> Vec<JunctionEntry<'n>> {
    let mut out = Vec::new();
    for w in route.dense.windows(2) {
        let (a, b) = (w[0].lane, w[1].lane);
        if a == b {
            continue;
        }
        let ea = net.lane_edge(a);
        let eb = net.lane_edge(b);
        if ea.function != EdgeFunction::Normal || eb.function != EdgeFunction::Internal {
            continue;
        }
        let Some(conn) = net.outgoing(a).find(|c| c.via == Some(b)) else {
            continue;
        };
        let Some(junction) = eb.from else { continue };
        out.push(JunctionEntry {
            s: w[1].s,
            junction,
            conn,
        });
    }
    out
}

/// The incoming normal edges of a junction other than `except`, each with its heading
/// at the stop line, in the junction's `incLanes` order.
fn approaches(net: &Net, junction: JunctionId, except: EdgeId) -> Vec<(EdgeId, f64)> {
    let mut out: Vec<(EdgeId, f64)> = Vec::new();
    for &l in &net.junction(junction).inc_lanes {
        let e = net.lane(l).edge;
        if e == except
            || net.edge(e).function != EdgeFunction::Normal
            || out.iter().any(|(x, _)| *x == e)
        {
            continue;
        }
        out.push((e, lane_heading_end(net, l)));
    }
    out
}

/// Lanes of `edge` a passenger car may use with a straight connection onto a normal
/// edge, rightmost first, each with that connection.
fn straight_lanes(net: &Net, edge: EdgeId) -> Vec<(LaneId, &Connection)> {
    let mut out = Vec::new();
    for &l in &net.edge(edge).lanes {
        if !net.lane(l).allows(VClass::Passenger) {
            continue;
        }
        if let Some(c) = net.outgoing(l).find(|c| {
            c.dir == Direction::Straight
                && net.lane(c.to_lane).allows(VClass::Passenger)
                && net.lane_edge(c.to_lane).function == EdgeFunction::Normal
        }) {
            out.push((l, c));
        }
    }
    out
}

fn link_of(net: &Net, c: &Connection) -> Option<(String, u32)> {
    Some((
        net.traffic_light(c.tls?).id.clone(),
        c.link_index.unwrap_or(0),
    ))
}

/// Work out where `spec`'s actors go on `route`.
pub fn place(
    net: &Net,
    route: &PlannedRoute,
    spec: &ScenarioSpec,
) -> Result<Placement, PlaceError> {
    let err = |why: String| PlaceError {
        route: route.id.clone(),
        kind: spec.kind,
        at_m: spec.trigger_s,
        why,
    };
    if route.dense.is_empty() {
        return Err(err("the route is empty".into()));
    }
    if spec.trigger_s > route.length.0 {
        return Err(err(format!(
            "past the route's end ({:.1} m)",
            route.length.0
        )));
    }
    let p = &spec.params;
    match spec.kind {
        EventKind::PedestrianCrossing => {
            let s = spec.trigger_s + p.ahead_m;
            if s > route.length.0 {
                return Err(err(format!(
                    "the walker's place ({s:.1} m) is past the route's end"
                )));
            }
            let d = route.dense[dense_index(route, s)];
            let edge = net.lane_edge(d.lane);
            if edge.function != EdgeFunction::Normal {
                return Err(err(format!(
                    "the walker's place ({s:.1} m) is inside a junction"
                )));
            }
            // The sidewalk: lane 0 of the ego's edge (right), or of the opposite
            // edge (left).
            let reverse = net.edges().iter().position(|e| {
                e.function == EdgeFunction::Normal && e.from == edge.to && e.to == edge.from
            });
            let sidewalk_of = |e: &crate::net::Edge| {
                e.lanes
                    .first()
                    .copied()
                    .filter(|&l| net.lane(l).is_pedestrian_only())
            };
            let near = sidewalk_of(edge);
            let far = reverse.and_then(|i| sidewalk_of(&net.edges()[i]));
            let (from_lane, to_lane) = match p.side {
                Side::Right => (near, far),
                Side::Left => (far, near),
            };
            let Some(from_lane) = from_lane else {
                return Err(err(format!(
                    "no sidewalk on the {} of edge {} at {s:.1} m",
                    p.side.name(),
                    edge.id
                )));
            };
            let fp = net.project_onto(from_lane, d.p);
            let start = fp.foot;
            let dir: Vector2 = (d.p - start)
                .try_normalize(1e-9)
                .unwrap_or_else(|| Vector2::new(-d.yaw.sin(), d.yaw.cos()));
            let end = match to_lane {
                Some(l) => {
                    let g = net.project_onto(l, d.p).foot;
                    start + dir * (g - start).dot(&dir).max((d.p - start).norm() + 2.0)
                }
                None => {
                    let w: f64 = edge
                        .lanes
                        .iter()
                        .map(|&l| net.lane(l))
                        .filter(|l| !l.is_pedestrian_only())
                        .map(|l| l.width.0)
                        .sum();
                    start + dir * ((d.p - start).norm() + w + 1.0)
                }
            };
            Ok(Placement::Walker {
                edge: net.lane_edge(from_lane).id.clone(),
                pos: fp.s,
                start,
                end,
                conflict: d.p,
                conflict_s: d.s,
            })
        }
        EventKind::HardBrakingLeader => {
            let s = spec.trigger_s + p.ahead_m;
            if s > route.length.0 {
                return Err(err(format!(
                    "the leader's place ({s:.1} m) is past the route's end"
                )));
            }
            let k = dense_index(route, s);
            let d = route.dense[k];
            let lane = net.lane(d.lane);
            if net.edge(lane.edge).function != EdgeFunction::Normal {
                return Err(err(format!(
                    "the leader's place ({s:.1} m) is inside a junction"
                )));
            }
            let mut edges: Vec<String> = Vec::new();
            for q in &route.dense[k..] {
                let e = net.lane_edge(q.lane);
                if e.function == EdgeFunction::Normal && edges.last() != Some(&e.id) {
                    edges.push(e.id.clone());
                }
            }
            Ok(Placement::Leader {
                lane: lane.id.clone(),
                lane_index: lane.index,
                pos: net.project_onto(d.lane, d.p).s,
                insert_s: d.s,
                edges,
            })
        }
        EventKind::RedLightRunner | EventKind::OncomingLeftTurn => {
            let runner = spec.kind == EventKind::RedLightRunner;
            let mut why = Vec::new();
            for e in junction_entries(net, route) {
                if e.s < spec.trigger_s {
                    continue;
                }
                if e.s > spec.trigger_s + JUNCTION_SEARCH_M {
                    break;
                }
                let jid = &net.junction(e.junction).id;
                if runner && e.conn.tls.is_none() {
                    why.push(format!("{jid}: no traffic light"));
                    continue;
                }
                if !runner && !matches!(e.conn.dir, Direction::Left | Direction::PartLeft) {
                    why.push(format!("{jid}: the route does not turn left"));
                    continue;
                }
                let ego_edge = net.lane(e.conn.from_lane).edge;
                let ego_h = lane_heading_end(net, e.conn.from_lane);
                // A vehicle coming from the ego's right heads 90° left of the ego. One
                // from the right going straight does not cross a right-turning ego's
                // path: that one comes from the left.
                let side = match e.conn.dir {
                    Direction::Right | Direction::PartRight => Side::Left,
                    _ => p.side,
                };
                let want = if runner {
                    match side {
                        Side::Right => std::f64::consts::FRAC_PI_2,
                        Side::Left => -std::f64::consts::FRAC_PI_2,
                    }
                } else {
                    std::f64::consts::PI
                };
                let best = approaches(net, e.junction, ego_edge)
                    .into_iter()
                    .filter(|(_, h)| angle_diff(angle_diff(*h, ego_h), want).abs() < 0.6)
                    .map(|(a, _)| (a, straight_lanes(net, a)))
                    .find(|(_, ls)| !ls.is_empty());
                let Some((_, mut lanes)) = best else {
                    why.push(format!(
                        "{jid}: no {} approach going straight",
                        if runner { side.name() } else { "opposing" }
                    ));
                    continue;
                };
                if !runner {
                    // Oncoming traffic fills the lane nearest the turning ego first.
                    lanes.reverse();
                } else {
                    lanes.truncate(1);
                }
                let to_edge = net.lane_edge(lanes[0].1.to_lane).id.clone();
                let from_edge = net.lane_edge(lanes[0].0).id.clone();
                return Ok(Placement::Approach {
                    junction: jid.clone(),
                    entry_s: e.s,
                    lanes: lanes
                        .iter()
                        .map(|(l, c)| ApproachLane {
                            id: net.lane(*l).id.clone(),
                            index: net.lane(*l).index,
                            length: net.lane(*l).length.0,
                            link: link_of(net, c),
                        })
                        .collect(),
                    edges: vec![from_edge, to_edge],
                    ego_link: link_of(net, e.conn),
                });
            }
            Err(err(if why.is_empty() {
                format!("no junction within {JUNCTION_SEARCH_M} m past the trigger")
            } else {
                format!(
                    "no fitting junction within {JUNCTION_SEARCH_M} m: {}",
                    why.join("; ")
                )
            }))
        }
    }
}

// --- the seeded generator ------------------------------------------------------------

/// Distance from the trigger to the junction entry for generated junction events, m.
pub const JUNCTION_APPROACH_M: f64 = 40.0;

/// Choose events along `route` where each kind makes sense, seeded (ChaCha8): about
/// `density` events per kilometre of route (at least one when `density > 0` and any
/// fits), never two whose stretches overlap, kinds taken in turn. Each spec carries
/// its kind's default parameters, and the side of a runner or a walker is drawn.
///
/// Where each kind fits (pedestrians and leaders from 20 m on, so the ego is under
/// way): a pedestrian mid-block (≥ 12 m from the lane's ends) on a
/// straight (< 10° over ±15 m) normal edge with a sidewalk beside the ego's lane; a
/// red-light runner [`JUNCTION_APPROACH_M`] before a traffic-lit junction the route
/// crosses with a crossing approach on the drawn side; a hard-braking leader on a
/// straight stretch of ≥ 60 m on one lane; oncoming traffic before a junction where
/// the route turns left across an opposing approach.
pub fn place_events(net: &Net, route: &PlannedRoute, seed: u64, density: f64) -> Vec<ScenarioSpec> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let len = route.length.0;
    if density <= 0.0 || route.dense.len() < 2 {
        return Vec::new();
    }
    let want = ((len / 1000.0 * density).round() as usize).max(1);
    // Candidates per kind: (spec, stretch start, stretch end).
    let mut cands: BTreeMap<EventKind, Vec<(ScenarioSpec, f64, f64)>> = BTreeMap::new();
    let straight = |from: f64, to: f64, one_lane: bool| -> bool {
        let (a, b) = (dense_index(route, from.max(0.0)), dense_index(route, to));
        let y0 = route.dense[a].yaw;
        let l0 = route.dense[a].lane;
        route.dense[a..=b].iter().all(|d| {
            angle_diff(d.yaw, y0).abs() < 10f64.to_radians()
                && net.lane_edge(d.lane).function == EdgeFunction::Normal
                && (!one_lane || d.lane == l0)
        })
    };
    let side = |rng: &mut rand_chacha::ChaCha8Rng| {
        if rand::Rng::gen_bool(rng, 0.5) {
            Side::Right
        } else {
            Side::Left
        }
    };
    // Pedestrians and leaders: every 5 m, from 20 m on (the ego is under way).
    let mut s = 20.0;
    while s < len {
        let mut sp = ScenarioSpec::new(EventKind::PedestrianCrossing, s);
        sp.params.side = side(&mut rng);
        let a = s + sp.params.ahead_m;
        let d = route.dense[dense_index(route, a.min(len))];
        let lane = net.lane(d.lane);
        let pos = net.project_onto(d.lane, d.p).s;
        if a + 15.0 < len
            && pos >= 12.0
            && pos <= lane.length.0 - 12.0
            && straight(a - 15.0, a + 15.0, false)
            && place(net, route, &sp).is_ok()
        {
            cands.entry(sp.kind).or_default().push((sp, s, a + 5.0));
        }
        let sp = ScenarioSpec::new(EventKind::HardBrakingLeader, s);
        let a = s + sp.params.ahead_m;
        if a + 40.0 < len && straight(s, a + 40.0, true) && place(net, route, &sp).is_ok() {
            cands.entry(sp.kind).or_default().push((sp, s, a + 40.0));
        }
        s += 5.0;
    }
    // Junction kinds: one candidate per junction entry.
    for e in junction_entries(net, route) {
        let t = e.s - JUNCTION_APPROACH_M;
        if t < 0.0 {
            continue;
        }
        for kind in [EventKind::RedLightRunner, EventKind::OncomingLeftTurn] {
            let mut sp = ScenarioSpec::new(kind, t);
            if kind == EventKind::RedLightRunner {
                sp.params.side = side(&mut rng);
            }
            let ok = match place(net, route, &sp) {
                Ok(Placement::Approach { entry_s, .. }) => (entry_s - e.s).abs() < 1e-9,
                _ => false,
            };
            if ok {
                cands.entry(kind).or_default().push((sp, t, e.s + 20.0));
            }
        }
    }
    for v in cands.values_mut() {
        v.shuffle(&mut rng);
    }
    let mut kinds: Vec<EventKind> = cands.keys().copied().collect();
    kinds.shuffle(&mut rng);
    let mut chosen: Vec<(ScenarioSpec, f64, f64)> = Vec::new();
    let mut progress = true;
    while chosen.len() < want && progress {
        progress = false;
        for k in &kinds {
            if chosen.len() >= want {
                break;
            }
            let list = cands.get_mut(k).expect("key from the map");
            while let Some(c) = list.pop() {
                if chosen.iter().all(|o| c.2 < o.1 || c.1 > o.2) {
                    chosen.push(c);
                    progress = true;
                    break;
                }
            }
        }
    }
    let mut out: Vec<ScenarioSpec> = chosen.into_iter().map(|c| c.0).collect();
    out.sort_by(|a, b| a.trigger_s.total_cmp(&b.trigger_s));
    out
}

// --- execution -----------------------------------------------------------------------

/// One TraCI command an [`EventRunner`] wants sent (owned, so a tick's commands can
/// be inspected, compared and logged; [`Command::push`] queues it on a batch).
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    AddRoute {
        id: String,
        edges: Vec<String>,
    },
    /// vehicle.add on `route`, departing now on lane index `lane` at `pos` with `speed`.
    AddVehicle {
        id: String,
        route: String,
        lane: u32,
        pos: f64,
        speed: f64,
    },
    SetSpeed {
        id: String,
        speed: f64,
    },
    SetSpeedMode {
        id: String,
        mode: i32,
    },
    SetLaneChangeMode {
        id: String,
        mode: i32,
    },
    /// person.add (DEFAULT_PEDTYPE, departing now) plus a walking stage along `edge`
    /// (its position is then set every tick).
    AddPerson {
        id: String,
        edge: String,
        pos: f64,
        arrival: f64,
    },
    /// person.moveToXY, exact position (keepRoute 2), navigation heading.
    MovePerson {
        id: String,
        x: f64,
        y: f64,
        angle: f64,
    },
    RemovePerson {
        id: String,
    },
}

impl Command {
    /// The SUMO id of the object it acts on.
    pub fn id(&self) -> &str {
        match self {
            Command::AddRoute { id, .. }
            | Command::AddVehicle { id, .. }
            | Command::SetSpeed { id, .. }
            | Command::SetSpeedMode { id, .. }
            | Command::SetLaneChangeMode { id, .. }
            | Command::AddPerson { id, .. }
            | Command::MovePerson { id, .. }
            | Command::RemovePerson { id } => id,
        }
    }

    /// Queue it on `batch`; person.add queues two commands (the second handle is
    /// returned, the walking stage).
    pub fn push(&self, batch: &mut Batch<'_>) -> Handle<()> {
        match self {
            Command::AddRoute { id, edges } => batch.push(route::add(id, edges)),
            Command::AddVehicle {
                id,
                route,
                lane,
                pos,
                speed,
            } => {
                let (lane, pos, speed) =
                    (lane.to_string(), format!("{pos:.2}"), format!("{speed:.2}"));
                batch.push(vehicle::add(
                    id,
                    AddVehicle {
                        depart_lane: &lane,
                        depart_pos: &pos,
                        depart_speed: &speed,
                        ..AddVehicle::on_route(route)
                    },
                ))
            }
            Command::SetSpeed { id, speed } => batch.push(vehicle::set_speed(id, *speed)),
            Command::SetSpeedMode { id, mode } => batch.push(vehicle::set_speed_mode(id, *mode)),
            Command::SetLaneChangeMode { id, mode } => {
                batch.push(vehicle::set_lane_change_mode(id, *mode))
            }
            Command::AddPerson {
                id,
                edge,
                pos,
                arrival,
            } => {
                batch.push(person::add(
                    id,
                    edge,
                    *pos,
                    crate::traci::constants::DEPARTFLAG_NOW,
                    "DEFAULT_PEDTYPE",
                ));
                batch.push(person::append_walking_stage(
                    id,
                    std::slice::from_ref(edge),
                    *arrival,
                ))
            }
            Command::MovePerson { id, x, y, angle } => {
                batch.push(person::move_to_xy(id, *x, *y, *angle, KeepRoute::EXACT))
            }
            Command::RemovePerson { id } => batch.push(person::remove(id, 3)),
        }
    }
}

/// Where an event is in its life.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventState {
    /// Waiting for the ego to reach the trigger.
    Pending,
    /// Set off at this simulation time.
    Active { since: f64 },
    /// Finished (its actors drive on by themselves, or are gone).
    Done,
    /// Not run: the ego was already past the event's place when it reached the
    /// trigger.
    Skipped,
}

/// An actor still to be inserted.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Insert {
    at: f64,
    actor: usize,
    lane: u32,
    pos: f64,
    speed: f64,
}

/// One event of a runner: its spec, where it goes, its actors and its state.
#[derive(Clone, Debug)]
pub struct Event {
    pub spec: ScenarioSpec,
    pub placement: Placement,
    /// The SUMO ids of its actors (vehicles, or the walker), fixed in advance.
    pub actors: Vec<String>,
    pub state: EventState,
    /// The ego's speed assumed when it was set off, m/s.
    pub ego_speed: Option<f64>,
    inserts: Vec<Insert>,
    /// Walker: when it starts walking; braker: when it brakes.
    go_at: f64,
    /// Braker: its cruising speed; when it stopped.
    v0: f64,
    stopped_at: Option<f64>,
    braking: bool,
    /// When the event counts as done (junction kinds).
    end_at: f64,
}

/// The ego's speed assumed before two ticks of progress are known, m/s.
pub const DEFAULT_EGO_SPEED: f64 = 8.0;
/// The ego's speed estimate never goes below this when timing actors, m/s.
pub const MIN_EGO_SPEED: f64 = 2.0;
/// How long a junction event is followed after the ego's expected arrival, s.
const APPROACH_TAIL_S: f64 = 20.0;
/// Speed mode of a red-light runner: keep a safe gap to its leader and the
/// acceleration limits, ignore right of way and red lights (bits 0–2).
pub const RUNNER_SPEED_MODE: i32 = 7;
/// Speed mode of a braking leader while it brakes: SUMO's default without the
/// deceleration limit (bit 2 off).
pub const BRAKER_SPEED_MODE: i32 = 27;
const DEFAULT_SPEED_MODE: i32 = 31;
const DEFAULT_LANE_CHANGE_MODE: i32 = 1621;

/// Runs one route's events: created per route, called every tick before the step.
#[derive(Clone, Debug)]
pub struct EventRunner {
    events: Vec<Event>,
    /// (time, progress) over the last second, for the ego's speed.
    history: VecDeque<(f64, f64)>,
}

impl EventRunner {
    /// Place every spec on the route (an error names the event that does not fit).
    /// Actor ids are `scn_<route>_<event index>_<kind>[_<k>]`.
    pub fn new(
        net: &Net,
        route: &PlannedRoute,
        specs: &[ScenarioSpec],
    ) -> Result<EventRunner, PlaceError> {
        let rid: String = route
            .id
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        let mut events = Vec::with_capacity(specs.len());
        for (i, spec) in specs.iter().enumerate() {
            let placement = place(net, route, spec)?;
            let base = format!("{ACTOR_PREFIX}{rid}_{i}_{}", spec.kind.short());
            let actors = match spec.kind {
                EventKind::OncomingLeftTurn => (0..spec.params.count.max(1))
                    .map(|k| format!("{base}_{k}"))
                    .collect(),
                _ => vec![base],
            };
            events.push(Event {
                spec: *spec,
                placement,
                actors,
                state: EventState::Pending,
                ego_speed: None,
                inserts: Vec::new(),
                go_at: 0.0,
                v0: 0.0,
                stopped_at: None,
                braking: false,
                end_at: 0.0,
            });
        }
        Ok(EventRunner {
            events,
            history: VecDeque::new(),
        })
    }

    /// The events, in the order of the specs.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Whether any event is still to come or running.
    pub fn busy(&self) -> bool {
        self.events
            .iter()
            .any(|e| matches!(e.state, EventState::Pending | EventState::Active { .. }))
    }

    /// The ego's speed estimated from its progress over the last second, m/s.
    pub fn ego_speed(&self) -> Option<f64> {
        let (&(t0, s0), &(t1, s1)) = (self.history.front()?, self.history.back()?);
        (t1 - t0 > 1e-6).then(|| (s1 - s0) / (t1 - t0))
    }

    /// The commands for this tick: `ego_s` is the ego's progress along the dense
    /// route (metres), `time` the simulation time now, before the step. A pure
    /// function of the calls so far: the same calls give the same commands.
    pub fn commands(&mut self, ego_s: f64, time: f64) -> Vec<Command> {
        let dt = self
            .history
            .back()
            .map(|&(t, _)| time - t)
            .filter(|d| *d > 0.0)
            .unwrap_or(0.05);
        self.history.push_back((time, ego_s));
        while self
            .history
            .front()
            .is_some_and(|&(t, _)| time - t > 1.0 + 1e-9)
        {
            self.history.pop_front();
        }
        let ego_v = self.ego_speed().unwrap_or(DEFAULT_EGO_SPEED);
        let mut out = Vec::new();
        for ev in &mut self.events {
            ev.tick(ego_s, ego_v, time, dt, &mut out);
        }
        out
    }

    /// Queue this tick's commands on `batch` (call before `batch.step()`). The
    /// handles tell which were refused (a vehicle SUMO could not insert there, say);
    /// a refused event command need not end the episode.
    pub fn tick(&mut self, batch: &mut Batch<'_>, ego_s: f64, time: f64) -> Vec<Handle<()>> {
        self.commands(ego_s, time)
            .iter()
            .map(|c| c.push(batch))
            .collect()
    }
}

impl Event {
    fn tick(&mut self, ego_s: f64, ego_v: f64, time: f64, dt: f64, out: &mut Vec<Command>) {
        match self.state {
            EventState::Done | EventState::Skipped => {}
            EventState::Pending => {
                if ego_s < self.spec.trigger_s {
                    return;
                }
                if ego_s >= self.placement.anchor_s() {
                    tracing::info!(kind = %self.spec.kind, trigger_s = self.spec.trigger_s, ego_s, "scripted event skipped: the ego is past its place");
                    self.state = EventState::Skipped;
                    return;
                }
                let v = ego_v.max(MIN_EGO_SPEED);
                self.ego_speed = Some(v);
                self.state = EventState::Active { since: time };
                self.start(ego_s, v, time, out);
                self.run(time, time, dt, out);
            }
            EventState::Active { since } => self.run(since, time, dt, out),
        }
    }

    /// Set off: insert what goes in now, schedule the rest.
    fn start(&mut self, ego_s: f64, ego_v: f64, time: f64, out: &mut Vec<Command>) {
        let p = self.spec.params;
        match &self.placement {
            Placement::Walker {
                edge,
                pos,
                start,
                conflict,
                conflict_s,
                ..
            } => {
                out.push(Command::AddPerson {
                    id: self.actors[0].clone(),
                    edge: edge.clone(),
                    pos: *pos,
                    arrival: pos + 1.0,
                });
                // Walk so as to reach the ego's lane centre lead_s before the ego.
                let ego_eta = (conflict_s - ego_s) / ego_v;
                let walk = (conflict - start).norm() / p.speed.max(0.1);
                self.go_at = time + (ego_eta - p.lead_s - walk).max(0.0);
            }
            Placement::Approach {
                entry_s,
                lanes,
                edges,
                ..
            } => {
                let ego_eta = (entry_s - ego_s) / ego_v;
                out.push(Command::AddRoute {
                    id: format!("{}_route", self.actors[0]),
                    edges: edges.clone(),
                });
                let v = p.speed.max(0.1);
                self.inserts.clear();
                for k in 0..self.actors.len() {
                    let lane = &lanes[k % lanes.len()];
                    // Seconds from now until its front reaches the stop line.
                    let arrive = (ego_eta - p.lead_s + k as f64 * p.headway_s).max(0.0);
                    let run = v * arrive;
                    let (at, pos) = if run <= lane.length {
                        (time, (lane.length - run).max(0.0))
                    } else {
                        (time + (run - lane.length) / v, 0.0)
                    };
                    self.inserts.push(Insert {
                        at,
                        actor: k,
                        lane: lane.index,
                        pos,
                        speed: v,
                    });
                }
                self.end_at = time + ego_eta + APPROACH_TAIL_S;
            }
            Placement::Leader {
                lane_index,
                pos,
                edges,
                ..
            } => {
                let v = if p.speed > 0.0 { p.speed } else { ego_v };
                self.v0 = v;
                self.go_at = time + p.brake_after_s;
                out.push(Command::AddRoute {
                    id: format!("{}_route", self.actors[0]),
                    edges: edges.clone(),
                });
                self.inserts = vec![Insert {
                    at: time,
                    actor: 0,
                    lane: *lane_index,
                    pos: *pos,
                    speed: v,
                }];
            }
        }
    }

    fn run(&mut self, since: f64, time: f64, dt: f64, out: &mut Vec<Command>) {
        let p = self.spec.params;
        // Due insertions.
        let runner = self.spec.kind == EventKind::RedLightRunner;
        let leader = self.spec.kind == EventKind::HardBrakingLeader;
        let mut rest = Vec::new();
        for ins in std::mem::take(&mut self.inserts) {
            if ins.at > time + 1e-9 {
                rest.push(ins);
                continue;
            }
            let id = self.actors[ins.actor].clone();
            out.push(Command::AddVehicle {
                id: id.clone(),
                route: format!("{}_route", self.actors[0]),
                lane: ins.lane,
                pos: ins.pos,
                speed: ins.speed,
            });
            if runner {
                out.push(Command::SetSpeedMode {
                    id: id.clone(),
                    mode: RUNNER_SPEED_MODE,
                });
            }
            if runner || leader {
                out.push(Command::SetLaneChangeMode {
                    id: id.clone(),
                    mode: 0,
                });
            }
            out.push(Command::SetSpeed {
                id,
                speed: ins.speed,
            });
        }
        self.inserts = rest;
        match &self.placement {
            Placement::Walker { start, end, .. } => {
                // The person departs in the step after it was added.
                if time <= since + 1e-9 {
                    return;
                }
                let len = (end - start).norm();
                let dir = (end - start) / len.max(1e-9);
                let d = (p.speed * (time + dt - self.go_at)).clamp(0.0, len);
                let id = self.actors[0].clone();
                if d >= len {
                    out.push(Command::RemovePerson { id });
                    self.state = EventState::Done;
                    return;
                }
                let q = start + dir * d;
                out.push(Command::MovePerson {
                    id,
                    x: q.x,
                    y: q.y,
                    angle: Radians(dir.y.atan2(dir.x)).to_nav_heading().0,
                });
            }
            Placement::Approach { .. } => {
                if self.inserts.is_empty() && time >= self.end_at {
                    self.state = EventState::Done;
                }
            }
            Placement::Leader { .. } => {
                if time + 1e-9 < self.go_at || time <= since + 1e-9 {
                    return;
                }
                let id = self.actors[0].clone();
                if let Some(t_stop) = self.stopped_at {
                    if time >= t_stop + p.hold_s {
                        out.push(Command::SetSpeed {
                            id: id.clone(),
                            speed: -1.0,
                        });
                        out.push(Command::SetSpeedMode {
                            id: id.clone(),
                            mode: DEFAULT_SPEED_MODE,
                        });
                        out.push(Command::SetLaneChangeMode {
                            id,
                            mode: DEFAULT_LANE_CHANGE_MODE,
                        });
                        self.state = EventState::Done;
                    }
                    return;
                }
                if !self.braking {
                    self.braking = true;
                    out.push(Command::SetSpeedMode {
                        id: id.clone(),
                        mode: BRAKER_SPEED_MODE,
                    });
                }
                let v = (self.v0 - p.decel * (time + dt - self.go_at)).max(0.0);
                out.push(Command::SetSpeed { id, speed: v });
                if v <= 0.0 {
                    self.stopped_at = Some(time + dt);
                }
            }
        }
    }
}
