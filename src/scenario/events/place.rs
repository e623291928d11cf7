//! Where an event's actors go ([`Placement`]), worked out from the net and the route
//! alone by the event's kind ([`place`]); the helpers on the dense route the kinds
//! share (a point at an arc length, the junctions the route enters).
//!
//! Frames and units: the net's frame, metres; arc lengths (`*_s`) along
//! [`PlannedRoute::dense`]; lane positions in metres from the lane's start.

use super::{EventKind, ScenarioSpec};
use crate::geom::Point2;
use crate::net::{Connection, EdgeFunction, JunctionId, LaneId, Net};
use crate::scenario::PlannedRoute;
use crate::units::Radians;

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

/// Work out where `spec`'s actors go on `route` (its kind's
/// [`ScriptedEvent::place`](super::ScriptedEvent::place), once the route has points
/// and the trigger is on it).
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
    spec.kind.script().place(net, route, spec).map_err(err)
}

/// The index of the first dense point at or past arc length `s` (the last point past
/// the route's end).
pub(super) fn dense_index(route: &PlannedRoute, s: f64) -> usize {
    route
        .dense
        .partition_point(|d| d.s < s)
        .min(route.dense.len().saturating_sub(1))
}

/// `a - b` wrapped to (-π, π], radians.
pub(super) fn angle_diff(a: f64, b: f64) -> f64 {
    Radians(a - b).wrapped().0
}

/// A lane's ENU yaw at its end (the stop line), radians.
pub(super) fn lane_heading_end(net: &Net, lane: LaneId) -> f64 {
    let sh = &net.lane(lane).shape;
    sh.yaw_at(sh.length())
}

/// A place where the dense route enters a junction.
#[derive(Clone, Copy, Debug)]
pub struct JunctionEntry<'n> {
    /// Arc length of the first dense point inside the junction, metres.
    pub s: f64,
    pub junction: JunctionId,
    /// The connection the route takes through it.
    pub conn: &'n Connection,
}

/// Every place the dense route goes from a normal edge into a junction, in route
/// order.
pub(super) fn junction_entries<'n>(net: &'n Net, route: &PlannedRoute) -> Vec<JunctionEntry<'n>> {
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
