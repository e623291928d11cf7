//! The road network read from any SUMO `.net.xml` (or `.net.xml.gz`): typed ids,
//! edges and lanes with shapes, widths and permissions, junctions, connections with
//! their traffic-light link indices, traffic-light programs, roundabouts; a spatial
//! index over lane segments; routing on the lane graph and the edge graph.
//!
//! Units: metres, metres per second, seconds. Frame: the net's own x/y (ENU, metres),
//! i.e. after netconvert applied `netOffset` — the frame TraCI positions are in.
//! Positions along a lane (`s`, `pos`) are in the lane's `length` (SUMO's lane
//! positions), which may differ a little from the length of its drawn shape; see
//! [`Lane::shape_s`].
//!
//! Reading follows SUMO's semantics as sumolib implements them (what an edge
//! `function` means, lane defaults, `allow`/`disallow`), but every element is kept:
//! internal, crossing and walking-area edges are in the tables, marked by
//! [`EdgeFunction`]. Iteration order is file order everywhere and lookups by string
//! id go through `BTreeMap`s, so nothing depends on hash order.
//!
//! ```no_run
//! use tat_sumo::net::{Net, VClass};
//! use tat_sumo::geom::Point2;
//! let net = Net::from_file("sumo-nets/town05.net.xml")?;
//! let a = net.nearest_lane(Point2::new(10.0, 20.0), 5.0, |l| l.allows(VClass::Passenger)).unwrap();
//! let b = net.lane_by_id("E3_0").unwrap();
//! let route = net.route_lanes(a.lane, a.s, b, 12.0, &Default::default()).unwrap();
//! println!("{} m over {} lanes", route.length.0, route.steps.len());
//! let line = route.polyline(&net); // lane centre lines, joined
//! # Ok::<(), tat_sumo::net::NetError>(())
//! ```

pub mod build;
mod error;
mod ids;
mod info;
mod parse;
mod route;
mod spatial;
mod vclass;

pub use error::{NetError, ParseError, Problem};
pub use ids::{ConnectionId, EdgeId, JunctionId, LaneId, Named, NetObject, TlsId};
pub use info::NetInfo;
pub use route::{EdgeRoute, LaneRoute, RouteOptions, RouteStep, StepKind};
pub use spatial::LanePosition;
pub use vclass::{admits, VClass, VClassSet};

use crate::file_error::FileError;
use crate::geom::{Point2, PolyLine};
use crate::units::{Meters, MetersPerSecond, Seconds};
use crate::world::LinkState;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The `<location>` element: how the net's frame relates to the source data.
#[derive(Clone, Debug, PartialEq)]
pub struct Location {
    /// What netconvert added to the source coordinates (`netOffset`), metres.
    pub net_offset: [f64; 2],
    /// Bounding box of the net in its own frame: `[xmin, ymin, xmax, ymax]`.
    pub conv_boundary: [f64; 4],
    /// Bounding box in the source frame (metres or degrees, as the source had it).
    pub orig_boundary: [f64; 4],
    /// The proj.4 string, or `"!"` for none.
    pub proj_parameter: String,
}

/// What kind of edge (`function` attribute; absent means normal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum EdgeFunction {
    /// A road (no `function`).
    Normal,
    /// A path through a junction (`:J_0`).
    Internal,
    /// A pedestrian crossing over a road at a junction.
    Crossing,
    /// A pedestrian area joining sidewalks and crossings at a junction.
    WalkingArea,
    /// A macroscopic connector (district source/sink).
    Connector,
}

/// One `<edge>`.
#[derive(Clone, Debug)]
pub struct Edge {
    /// SUMO id.
    pub id: String,
    pub function: EdgeFunction,
    /// Start junction (`from`); for internal, crossing and walking-area edges, the
    /// junction they lie in.
    pub from: Option<JunctionId>,
    /// End junction (`to`); the same junction as `from` for junction-internal edges.
    pub to: Option<JunctionId>,
    /// `priority`, if given.
    pub priority: Option<i32>,
    /// Street name (`name`), empty when absent.
    pub name: String,
    /// Edge type (`type`), empty when absent.
    pub edge_type: String,
    /// Its lanes, rightmost (index 0) first.
    pub lanes: Vec<LaneId>,
    /// For a crossing: the edges it crosses.
    pub crossing_edges: Vec<EdgeId>,
    /// The edge's own `shape`, when given (the lanes always have one).
    pub shape: Option<PolyLine>,
    /// The opposite-direction twin of a bidirectional (rail) edge.
    pub bidi: Option<EdgeId>,
}

impl Edge {
    pub fn is_normal(&self) -> bool {
        self.function == EdgeFunction::Normal
    }
}

/// One `<lane>`.
#[derive(Clone, Debug)]
pub struct Lane {
    /// SUMO id (`<edge>_<index>`).
    pub id: String,
    pub edge: EdgeId,
    /// 0 = rightmost.
    pub index: u32,
    /// Speed limit.
    pub speed: MetersPerSecond,
    /// Length SUMO uses for positions on this lane.
    pub length: Meters,
    /// Width (SUMO's default 3.2 m when absent).
    pub width: Meters,
    /// Centre line, in driving direction.
    pub shape: PolyLine,
    /// Which classes may use it.
    pub permissions: VClassSet,
    /// Outgoing connections (in file order).
    pub outgoing: Vec<ConnectionId>,
    /// Incoming connections (in file order).
    pub incoming: Vec<ConnectionId>,
}

/// Lane width SUMO assumes when `width` is absent, metres.
pub const DEFAULT_LANE_WIDTH: f64 = 3.2;

impl Lane {
    /// Whether `class` may use the lane.
    pub fn allows(&self, class: VClass) -> bool {
        self.permissions.contains(class)
    }

    /// Whether only pedestrians may use it (a sidewalk on a normal edge).
    pub fn is_pedestrian_only(&self) -> bool {
        self.permissions == VClassSet::of(&[VClass::Pedestrian])
    }

    /// Arc length along [`Lane::shape`] for lane position `pos` (SUMO scales lane
    /// positions by length / shape length).
    pub fn shape_s(&self, pos: f64) -> f64 {
        let shape_len = self.shape.length();
        if self.length.0 > 0.0 && shape_len > 0.0 {
            pos * shape_len / self.length.0
        } else {
            pos
        }
    }

    /// Lane position for arc length `s` along the shape (inverse of [`Lane::shape_s`]).
    pub fn lane_pos(&self, s: f64) -> f64 {
        let shape_len = self.shape.length();
        if self.length.0 > 0.0 && shape_len > 0.0 {
            s * self.length.0 / shape_len
        } else {
            s
        }
    }

    /// The point on the centre line at lane position `pos`.
    pub fn point_at(&self, pos: f64) -> Point2 {
        self.shape.point_at(self.shape_s(pos))
    }
}

/// One `<junction>`.
#[derive(Clone, Debug)]
pub struct Junction {
    pub id: String,
    /// SUMO's junction type (`priority`, `traffic_light`, `internal`, `dead_end`, …).
    pub junction_type: String,
    pub position: Point2,
    /// Outline polygon (may be empty).
    pub shape: Vec<Point2>,
    /// Lanes ending here (`incLanes`).
    pub inc_lanes: Vec<LaneId>,
    /// Internal lanes inside (`intLanes`).
    pub int_lanes: Vec<LaneId>,
}

impl Junction {
    /// An internal junction (`:…`, a waiting point inside a junction), as sumolib
    /// tells them apart.
    pub fn is_internal(&self) -> bool {
        self.id.starts_with(':')
    }
}

/// Turn direction of a connection (`dir`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Direction {
    /// `s`
    Straight,
    /// `t`
    Turn,
    /// `T` (turnaround in left-hand traffic)
    TurnLefthand,
    /// `l`
    Left,
    /// `r`
    Right,
    /// `L`
    PartLeft,
    /// `R`
    PartRight,
    /// `invalid` (SUMO writes it for some pedestrian links)
    Invalid,
}

impl Direction {
    pub fn from_code(code: &str) -> Option<Direction> {
        Some(match code {
            "s" => Direction::Straight,
            "t" => Direction::Turn,
            "T" => Direction::TurnLefthand,
            "l" => Direction::Left,
            "r" => Direction::Right,
            "L" => Direction::PartLeft,
            "R" => Direction::PartRight,
            "invalid" => Direction::Invalid,
            _ => return None,
        })
    }
}

/// One `<connection>`: lane → lane through a junction.
#[derive(Clone, Debug)]
pub struct Connection {
    pub from_lane: LaneId,
    pub to_lane: LaneId,
    /// The internal lane a vehicle takes through the junction (`via`).
    pub via: Option<LaneId>,
    /// The traffic light controlling it (`tl`).
    pub tls: Option<TlsId>,
    /// Its index into the traffic light's state string (`linkIndex`).
    pub link_index: Option<u32>,
    /// Second index (`linkIndex2`), for the reverse direction of a crossing.
    pub link_index2: Option<u32>,
    pub dir: Direction,
    /// The right of way the net gives the link (`state`: major, minor, equal, stop,
    /// all-way stop, off, …).
    pub state: LinkState,
    /// Extra restrictions from the connection's own `allow`/`disallow`.
    pub permissions: VClassSet,
}

/// One phase of a traffic-light program.
#[derive(Clone, Debug, PartialEq)]
pub struct Phase {
    pub duration: Seconds,
    /// One character per link index (`G`, `g`, `y`, `r`, …).
    pub state: String,
    pub min_dur: Option<Seconds>,
    pub max_dur: Option<Seconds>,
    pub name: String,
    /// Successor phase indices (`next`), empty for "the following one".
    pub next: Vec<u32>,
}

/// One `<tlLogic>` program.
#[derive(Clone, Debug, PartialEq)]
pub struct TlProgram {
    /// `type`: `static`, `actuated`, `delay_based`, …
    pub program_type: String,
    pub program_id: String,
    pub offset: Seconds,
    pub phases: Vec<Phase>,
}

/// A traffic light: one id, its programs in file order.
#[derive(Clone, Debug)]
pub struct TrafficLight {
    pub id: String,
    pub programs: Vec<TlProgram>,
}

/// One `<roundabout>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Roundabout {
    pub junctions: Vec<JunctionId>,
    pub edges: Vec<EdgeId>,
}

/// A road network. Build it with [`Net::from_file`] or [`Net::from_str`].
#[derive(Debug)]
pub struct Net {
    /// The file it was read from (`<string>` for text).
    pub path: PathBuf,
    pub location: Location,
    edges: Vec<Edge>,
    lanes: Vec<Lane>,
    junctions: Vec<Junction>,
    connections: Vec<Connection>,
    traffic_lights: Vec<TrafficLight>,
    roundabouts: Vec<Roundabout>,
    edge_ids: BTreeMap<String, EdgeId>,
    lane_ids: BTreeMap<String, LaneId>,
    junction_ids: BTreeMap<String, JunctionId>,
    tls_ids: BTreeMap<String, TlsId>,
    index: spatial::LaneIndex,
}

impl Net {
    /// Read a `.net.xml`, or a gzipped `.net.xml.gz` (told apart by content).
    pub fn from_file(path: impl AsRef<Path>) -> Result<Net, NetError> {
        let path = path.as_ref();
        let io = |source| NetError::from(FileError::io(path, source));
        let bytes = std::fs::read(path).map_err(io)?;
        let text = if bytes.starts_with(&[0x1f, 0x8b]) {
            let mut s = String::new();
            std::io::Read::read_to_string(
                &mut flate2::read::MultiGzDecoder::new(&bytes[..]),
                &mut s,
            )
            .map_err(io)?;
            s
        } else {
            String::from_utf8(bytes)
                .map_err(|e| io(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))?
        };
        Ok(parse::parse(&text, path)?)
    }

    /// Read a net from XML text; `path` only names it in errors.
    pub fn from_str(text: &str, path: impl AsRef<Path>) -> Result<Net, NetError> {
        Ok(parse::parse(text, path.as_ref())?)
    }

    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }
    pub fn lanes(&self) -> &[Lane] {
        &self.lanes
    }
    pub fn junctions(&self) -> &[Junction] {
        &self.junctions
    }
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }
    pub fn traffic_lights(&self) -> &[TrafficLight] {
        &self.traffic_lights
    }
    pub fn roundabouts(&self) -> &[Roundabout] {
        &self.roundabouts
    }

    /// Ids of every edge, in file order.
    pub fn edge_ids(&self) -> impl Iterator<Item = EdgeId> {
        (0..self.edges.len() as u32).map(EdgeId)
    }
    /// Ids of every lane, in file order.
    pub fn lane_ids(&self) -> impl Iterator<Item = LaneId> {
        (0..self.lanes.len() as u32).map(LaneId)
    }

    pub fn edge(&self, id: EdgeId) -> &Edge {
        &self.edges[id.index()]
    }
    pub fn lane(&self, id: LaneId) -> &Lane {
        &self.lanes[id.index()]
    }
    pub fn junction(&self, id: JunctionId) -> &Junction {
        &self.junctions[id.index()]
    }
    pub fn connection(&self, id: ConnectionId) -> &Connection {
        &self.connections[id.index()]
    }
    pub fn traffic_light(&self, id: TlsId) -> &TrafficLight {
        &self.traffic_lights[id.index()]
    }

    /// The edge with SUMO id `id`.
    pub fn edge_by_id(&self, id: &str) -> Option<EdgeId> {
        self.edge_ids.get(id).copied()
    }
    /// The lane with SUMO id `id`.
    pub fn lane_by_id(&self, id: &str) -> Option<LaneId> {
        self.lane_ids.get(id).copied()
    }
    pub fn junction_by_id(&self, id: &str) -> Option<JunctionId> {
        self.junction_ids.get(id).copied()
    }
    pub fn tls_by_id(&self, id: &str) -> Option<TlsId> {
        self.tls_ids.get(id).copied()
    }

    /// Like [`Net::lane_by_id`], as an error naming the id.
    pub fn require_lane(&self, id: &str) -> Result<LaneId, NetError> {
        self.lane_by_id(id).ok_or_else(|| NetError::UnknownId {
            kind: "lane",
            id: id.into(),
        })
    }
    /// Like [`Net::edge_by_id`], as an error naming the id.
    pub fn require_edge(&self, id: &str) -> Result<EdgeId, NetError> {
        self.edge_by_id(id).ok_or_else(|| NetError::UnknownId {
            kind: "edge",
            id: id.into(),
        })
    }

    /// `Display` of an id as its SUMO id: `format!("{}", net.name(lane))`.
    pub fn name<T: NetObject>(&self, id: T) -> Named<'_, T> {
        Named { net: self, id }
    }

    /// The edge a lane belongs to.
    pub fn lane_edge(&self, lane: LaneId) -> &Edge {
        self.edge(self.lane(lane).edge)
    }

    /// The lane of the same edge `offset` indices to the left (+) or right (−).
    pub fn lane_beside(&self, lane: LaneId, offset: i32) -> Option<LaneId> {
        let l = self.lane(lane);
        let i = l.index as i64 + offset as i64;
        let lanes = &self.edge(l.edge).lanes;
        usize::try_from(i).ok().and_then(|i| lanes.get(i)).copied()
    }

    /// Outgoing connections of a lane.
    pub fn outgoing(&self, lane: LaneId) -> impl Iterator<Item = &Connection> {
        self.lane(lane).outgoing.iter().map(|c| self.connection(*c))
    }
}

#[cfg(test)]
mod tests;
