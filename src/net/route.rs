//! Routing on the lane graph and on the edge graph, for one vehicle class.
//!
//! Lane graph: a lane leads, through each of its connections, to the connection's
//! `via` internal lane (or straight to the target lane when the net has no internal
//! links); internal lanes lead on through their own connections. On normal edges a
//! vehicle may also change to the lane beside it, which costs
//! [`RouteOptions::lane_change_penalty`] metres on top of the distance, so a turn
//! that only another lane offers is still found, and is taken with as few changes as
//! the distance allows. Costs are metres of lane `length`.
//!
//! Both searches are one Dijkstra ([`shortest_path`]) over dense state indices.
//! Determinism: a binary heap keyed by (cost, state index), neighbours in file order,
//! predecessors replaced only on a strictly lower cost; no hash maps. (Not
//! petgraph's: its `dijkstra` gives costs only, and its `astar` breaks ties between
//! equal costs in heap order, not by state, and offers no early stop on a goal
//! predicate over product states — routes would change where costs tie.)

use super::{admits, EdgeFunction, EdgeId, LaneId, Net, VClass};
use crate::geom::{Point2, PolyLine};
use crate::units::Meters;
use std::cmp::{Ordering, Reverse};
use std::collections::BinaryHeap;

/// What a route may use and how lane changes are weighed.
#[derive(Clone, Debug, PartialEq)]
pub struct RouteOptions {
    /// The class whose permissions apply; `None` is SUMO's `ignoring` (any lane).
    pub vclass: Option<VClass>,
    /// Extra cost of one lane change, metres.
    pub lane_change_penalty: f64,
}

impl Default for RouteOptions {
    fn default() -> Self {
        RouteOptions {
            vclass: Some(VClass::Passenger),
            lane_change_penalty: 10.0,
        }
    }
}

/// How a route step's lane was entered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepKind {
    /// The lane the route starts on.
    Start,
    /// Entered at its start through a connection (or from an internal lane).
    Follow,
    /// Changed onto from the previous step's lane, beside it on the same edge.
    LaneChange,
}

/// One lane of a route, and the part of it driven.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RouteStep {
    pub lane: LaneId,
    pub kind: StepKind,
    /// Lane position where driving on this lane begins.
    pub from: f64,
    /// Lane position where it ends (`from` when the route changes lane at once).
    pub to: f64,
}

/// A lane-level route: lanes in order, internal lanes included, lane changes marked.
///
/// The lane changes are placed where the lane is entered (the changed-from step
/// drives nothing); smoothing them along the edge is for whoever builds a dense
/// path on top.
#[derive(Clone, Debug, PartialEq)]
pub struct LaneRoute {
    pub steps: Vec<RouteStep>,
    /// Distance driven along the lanes (lane changes count no distance).
    pub length: Meters,
    /// `length` plus the lane-change penalties; what the search minimised.
    pub cost: f64,
}

impl LaneRoute {
    /// The lanes in order.
    pub fn lanes(&self) -> impl Iterator<Item = LaneId> + '_ {
        self.steps.iter().map(|s| s.lane)
    }

    /// How many lane changes the route makes.
    pub fn lane_changes(&self) -> usize {
        self.steps
            .iter()
            .filter(|s| s.kind == StepKind::LaneChange)
            .count()
    }

    /// The normal edges the route drives on, in order, without repeats in a row.
    pub fn edges(&self, net: &Net) -> Vec<EdgeId> {
        let mut out: Vec<EdgeId> = Vec::new();
        for s in &self.steps {
            let e = net.lane(s.lane).edge;
            if net.edge(e).function == EdgeFunction::Normal && out.last() != Some(&e) {
                out.push(e);
            }
        }
        out
    }

    /// The driven parts of the lanes' centre lines joined into one polyline (at a
    /// lane change it steps sideways to the new lane's centre line).
    pub fn polyline(&self, net: &Net) -> PolyLine {
        let mut pts: Vec<Point2> = Vec::new();
        for step in &self.steps {
            let lane = net.lane(step.lane);
            if step.to <= step.from && step.kind != StepKind::LaneChange && !pts.is_empty() {
                continue;
            }
            let part = slice(&lane.shape, lane.shape_s(step.from), lane.shape_s(step.to));
            for p in part {
                if pts.last().is_none_or(|q| (q - p).norm() > 1e-9) {
                    pts.push(p);
                }
            }
        }
        // A route has at least one step, so at least one point.
        PolyLine::new(pts).unwrap_or_else(|| net.lane(self.steps[0].lane).shape.clone())
    }
}

/// The part of `line` between arc lengths `s0` and `s1` (clamped, s0 ≤ s1).
fn slice(line: &PolyLine, s0: f64, s1: f64) -> Vec<Point2> {
    let s0 = s0.clamp(0.0, line.length());
    let s1 = s1.clamp(s0, line.length());
    let mut out = vec![line.point_at(s0)];
    for (p, a) in line.points().iter().zip(line.accum()) {
        if *a > s0 && *a < s1 {
            out.push(*p);
        }
    }
    out.push(line.point_at(s1));
    out
}

/// An edge-level route.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeRoute {
    pub edges: Vec<EdgeId>,
    /// Sum of the edges' lengths (first and last in full), as sumolib's
    /// `getShortestPath` counts it.
    pub length: Meters,
}

/// A total order on finite costs, for the heap.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Cost(f64);
impl Eq for Cost {}
impl PartialOrd for Cost {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cost {
    fn cmp(&self, o: &Self) -> Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// Dijkstra from `start` (entered at cost `start_cost`) over states `0..n` to the
/// first state popped for which `is_goal` holds. `expand(state, cost, relax)` offers
/// each neighbour as `relax(next, cost_to_next, how)`, in a fixed order; a state's
/// predecessor is replaced only on a strictly lower cost and the heap pops equal
/// costs in state order, so ties resolve the same way every time.
///
/// Returns the path from `start` to the goal as `(state, how it was entered)` (`None`
/// for `start`) and the goal's cost; `None` when no goal is reachable.
#[allow(clippy::type_complexity)]
fn shortest_path<H: Copy>(
    n: usize,
    start: usize,
    start_cost: f64,
    mut is_goal: impl FnMut(usize) -> bool,
    mut expand: impl FnMut(usize, f64, &mut dyn FnMut(usize, f64, H)),
) -> Option<(Vec<(usize, Option<H>)>, f64)> {
    let mut dist = vec![f64::INFINITY; n];
    let mut pred: Vec<Option<(usize, H)>> = vec![None; n];
    let mut heap = BinaryHeap::new();
    dist[start] = start_cost;
    heap.push(Reverse((Cost(start_cost), start)));
    while let Some(Reverse((Cost(d), here))) = heap.pop() {
        if d > dist[here] {
            continue;
        }
        if is_goal(here) {
            let mut path = vec![(here, None)];
            let mut at = here;
            while let Some((p, how)) = pred[at] {
                if let Some(last) = path.last_mut() {
                    last.1 = Some(how);
                }
                path.push((p, None));
                at = p;
            }
            path.reverse();
            return Some((path, d));
        }
        expand(here, d, &mut |next, nd, how| {
            if nd < dist[next] {
                dist[next] = nd;
                pred[next] = Some((here, how));
                heap.push(Reverse((Cost(nd), next)));
            }
        });
    }
    None
}

impl Net {
    fn lane_admits(&self, lane: LaneId, vclass: Option<VClass>) -> bool {
        admits(self.lane(lane).permissions, vclass)
    }

    /// Lanes reachable from `lane` in one step along the road, with the cost of
    /// driving all of the next lane.
    fn follow_lanes(
        &self,
        lane: LaneId,
        vclass: Option<VClass>,
    ) -> impl Iterator<Item = LaneId> + '_ {
        self.outgoing(lane)
            .filter(move |c| admits(c.permissions, vclass))
            .map(|c| c.via.unwrap_or(c.to_lane))
            .filter(move |next| self.lane_admits(*next, vclass))
    }

    /// Shortest lane-level route from lane position `from_pos` on `from` to `to_pos`
    /// on `to`, for `opts.vclass`. `None` when no route exists or an end lane is
    /// closed to the class. Positions are clamped to the lanes.
    pub fn route_lanes(
        &self,
        from: LaneId,
        from_pos: f64,
        to: LaneId,
        to_pos: f64,
        opts: &RouteOptions,
    ) -> Option<LaneRoute> {
        let vc = opts.vclass;
        if !self.lane_admits(from, vc) || !self.lane_admits(to, vc) {
            return None;
        }
        let len = |l: LaneId| self.lane(l).length.0;
        let from_pos = if from_pos.is_finite() {
            from_pos.clamp(0.0, len(from))
        } else {
            0.0
        };
        let to_pos = if to_pos.is_finite() {
            to_pos.clamp(0.0, len(to))
        } else {
            len(to)
        };
        let penalty = opts.lane_change_penalty.max(0.0);

        // A state is (lane, entered at from_pos on the start edge?), index
        // `2 * lane + initial` (so state order is (lane id, initial) order). Its cost
        // is that of having driven to the lane's end. States on the start edge
        // reached without leaving it were entered at `from_pos`, so they reach
        // `to_pos` only if it lies ahead.
        let idx = |l: LaneId, initial: bool| l.index() * 2 + initial as usize;
        let state = |i: usize| (LaneId((i / 2) as u32), i % 2 == 1);
        let (chain, _) = shortest_path(
            2 * self.lanes().len(),
            idx(from, true),
            len(from) - from_pos,
            |i| {
                let (lane, initial) = state(i);
                lane == to && (!initial || from_pos <= to_pos)
            },
            |i, d, relax| {
                let (lane, initial) = state(i);
                for next in self.follow_lanes(lane, vc) {
                    relax(idx(next, false), d + len(next), StepKind::Follow);
                }
                if self.lane_edge(lane).function == EdgeFunction::Normal {
                    for side in [-1, 1] {
                        if let Some(next) = self
                            .lane_beside(lane, side)
                            .filter(|l| self.lane_admits(*l, vc))
                        {
                            // Driving on from the same position on a lane of (about)
                            // the same length; never cheaper than staying.
                            let nd = d + penalty + (len(next) - len(lane)).max(0.0);
                            relax(idx(next, initial), nd, StepKind::LaneChange);
                        }
                    }
                }
            },
        )?;
        let mut steps: Vec<RouteStep> = Vec::with_capacity(chain.len());
        for (i, kind) in chain {
            let (lane, _) = state(i);
            let kind = kind.unwrap_or(StepKind::Start);
            let from = match kind {
                StepKind::Start => from_pos,
                StepKind::Follow => 0.0,
                StepKind::LaneChange => {
                    let prev = steps.last_mut().expect("a lane change follows a step");
                    prev.to = prev.from;
                    prev.from.min(len(lane))
                }
            };
            steps.push(RouteStep {
                lane,
                kind,
                from,
                to: len(lane),
            });
        }
        let last = steps.last_mut().expect("route has a goal step");
        last.to = to_pos.max(last.from);
        let length: f64 = steps.iter().map(|s| s.to - s.from).sum();
        let changes = steps
            .iter()
            .filter(|s| s.kind == StepKind::LaneChange)
            .count();
        Some(LaneRoute {
            steps,
            length: Meters(length),
            cost: length + penalty * changes as f64,
        })
    }

    /// Shortest route over normal edges from `from` to `to` (both driven in full),
    /// for `vclass` (`None`: any). An edge leads to another when one of its lanes
    /// the class may use has a connection the class may use onto such a lane.
    pub fn route_edges(
        &self,
        from: EdgeId,
        to: EdgeId,
        vclass: Option<VClass>,
    ) -> Option<EdgeRoute> {
        let elen = |e: EdgeId| {
            self.edge(e)
                .lanes
                .first()
                .map_or(0.0, |l| self.lane(*l).length.0)
        };
        let usable = |e: EdgeId| {
            self.edge(e)
                .lanes
                .iter()
                .any(|l| self.lane_admits(*l, vclass))
        };
        if !usable(from) || !usable(to) {
            return None;
        }
        let (path, d) = shortest_path(
            self.edges().len(),
            from.index(),
            elen(from),
            |i| i == to.index(),
            |i, d, relax| {
                for lane in &self.edge(EdgeId(i as u32)).lanes {
                    if !self.lane_admits(*lane, vclass) {
                        continue;
                    }
                    for c in self.outgoing(*lane) {
                        let next = self.lane(c.to_lane).edge;
                        if admits(c.permissions, vclass)
                            && self.lane_admits(c.to_lane, vclass)
                            && self.edge(next).function == EdgeFunction::Normal
                        {
                            relax(next.index(), d + elen(next), ());
                        }
                    }
                }
            },
        )?;
        Some(EdgeRoute {
            edges: path.into_iter().map(|(i, _)| EdgeId(i as u32)).collect(),
            length: Meters(d),
        })
    }
}
