//! What the two junction kinds (red-light runner, oncoming traffic) share: finding,
//! past the trigger, the first junction the route enters that has the approach a kind
//! asks for ([`ApproachRule`]), and running vehicles down that approach timed to reach
//! its stop line as the ego reaches its own ([`Approaching`]).
//!
//! Frames and units: headings are ENU yaws in radians; arc lengths along the dense
//! route and lane positions in metres; seconds; m/s.

use super::live::{route_id, Command, EventRef, Insert, Insertions, Now, Running};
use super::place::{angle_diff, junction_entries, lane_heading_end};
use super::{ApproachLane, EventParams, Placement, ScenarioSpec, JUNCTION_SEARCH_M};
use crate::net::{Connection, Direction, EdgeFunction, EdgeId, JunctionId, LaneId, Net, VClass};
use crate::scenario::PlannedRoute;

/// How long a junction event is followed after the ego's expected arrival, s.
const APPROACH_TAIL_S: f64 = 20.0;

/// What a junction kind asks of the junctions the route enters.
pub(super) struct ApproachRule {
    /// Why the route's connection through a junction does not suit the kind (`None`:
    /// it does).
    pub entry: fn(&Connection) -> Option<&'static str>,
    /// The heading the approach should have relative to the ego's at its stop line
    /// (radians, ±0.6), given the ego's turn, and the approach's name in errors.
    pub approach: fn(Direction, &EventParams) -> (f64, &'static str),
    /// Keep and order the approach's straight lanes (rightmost first when called): the
    /// k-th vehicle takes `lanes[k % len]`.
    pub lanes: fn(&mut Vec<(LaneId, &Connection)>),
}

/// The first junction within [`JUNCTION_SEARCH_M`] past the trigger that fits `rule`,
/// with the approach its vehicles come down; the error names each junction looked at
/// and why it did not fit.
pub(super) fn place_at_junction(
    net: &Net,
    route: &PlannedRoute,
    spec: &ScenarioSpec,
    rule: &ApproachRule,
) -> Result<Placement, String> {
    let mut why = Vec::new();
    for e in junction_entries(net, route) {
        if e.s < spec.trigger_s {
            continue;
        }
        if e.s > spec.trigger_s + JUNCTION_SEARCH_M {
            break;
        }
        let jid = &net.junction(e.junction).id;
        if let Some(no) = (rule.entry)(e.conn) {
            why.push(format!("{jid}: {no}"));
            continue;
        }
        let ego_edge = net.lane(e.conn.from_lane).edge;
        let ego_h = lane_heading_end(net, e.conn.from_lane);
        let (want, name) = (rule.approach)(e.conn.dir, &spec.params);
        let best = approaches(net, e.junction, ego_edge)
            .into_iter()
            .filter(|(_, h)| angle_diff(angle_diff(*h, ego_h), want).abs() < 0.6)
            .map(|(a, _)| (a, straight_lanes(net, a)))
            .find(|(_, ls)| !ls.is_empty());
        let Some((_, mut lanes)) = best else {
            why.push(format!("{jid}: no {name} approach going straight"));
            continue;
        };
        (rule.lanes)(&mut lanes);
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
    Err(if why.is_empty() {
        format!("no junction within {JUNCTION_SEARCH_M} m past the trigger")
    } else {
        format!(
            "no fitting junction within {JUNCTION_SEARCH_M} m: {}",
            why.join("; ")
        )
    })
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

/// Vehicles running down an approach, each inserted so as to reach its stop line
/// `lead_s` before the ego reaches its own, plus `k × headway_s` for the k-th; over
/// once all are in and [`APPROACH_TAIL_S`] have passed since the ego's expected
/// arrival.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Approaching {
    inserts: Insertions,
    end_at: f64,
}

impl Approaching {
    /// Set off (see `ScriptedEvent::start`): the route now, the vehicles scheduled;
    /// each inserted vehicle gets `speed_mode` and, if `no_lane_changes`, lane-change
    /// mode 0.
    pub fn start(
        ev: &EventRef<'_>,
        ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
        speed_mode: Option<i32>,
        no_lane_changes: bool,
    ) -> Approaching {
        let Placement::Approach {
            entry_s,
            lanes,
            edges,
            ..
        } = ev.placement
        else {
            unreachable!("a junction event is placed as an Approach")
        };
        let p = ev.params;
        let ego_eta = (entry_s - ego_s) / ego_v;
        out.push(Command::AddRoute {
            id: route_id(ev.actors),
            edges: edges.clone(),
        });
        let v = p.speed.max(0.1);
        let mut pending = Vec::with_capacity(ev.actors.len());
        for k in 0..ev.actors.len() {
            let lane = &lanes[k % lanes.len()];
            // Seconds from now until its front reaches the stop line.
            let arrive = (ego_eta - p.lead_s + k as f64 * p.headway_s).max(0.0);
            let run = v * arrive;
            let (at, pos) = if run <= lane.length {
                (time, (lane.length - run).max(0.0))
            } else {
                (time + (run - lane.length) / v, 0.0)
            };
            pending.push(Insert {
                at,
                actor: k,
                lane: lane.index,
                pos,
                speed: v,
            });
        }
        Approaching {
            inserts: Insertions {
                pending,
                speed_mode,
                no_lane_changes,
            },
            end_at: time + ego_eta + APPROACH_TAIL_S,
        }
    }
}

impl Running for Approaching {
    fn run(&mut self, ev: &EventRef<'_>, now: Now, out: &mut Vec<Command>) -> bool {
        self.inserts.due(ev.actors, now.time, out);
        self.inserts.is_empty() && now.time >= self.end_at
    }

    fn clone_box(&self) -> Box<dyn Running> {
        Box::new(self.clone())
    }
}
