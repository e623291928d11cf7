//! Planning a route file's route on a net: keypoints snapped to lanes, the lane-level
//! route through them, and the dense route (about one point per metre, through the
//! junctions' internal lanes) that the leaderboard's criteria use.
//!
//! Keypoints in files people bring can lie metres (even tens of metres) from any lane
//! and carry headings that fit no lane. As CARLA's route planner does, each keypoint
//! is snapped to the lane a passenger car may use that it lies on. A keypoint off
//! every lane gets as candidates the lanes within a few metres of the nearest one
//! (both directions of a two-way road, neighbouring lanes), and the combination
//! giving the cheapest route through all keypoints wins (a Viterbi pass), so a
//! keypoint drawn beside the road on the wrong side does not send the route round
//! the block. How far each keypoint moved is kept and logged.
//!
//! Frames and units: the net's frame, metres; yaws are ENU radians.

use super::RouteSpec;
use crate::geom::Point2;
use crate::net::{EdgeFunction, LaneId, Net, RouteOptions, RouteStep, StepKind, VClass};
use crate::units::Meters;

/// How keypoints are snapped and the dense route sampled.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// Keypoints farther than this from every drivable lane are an error, metres.
    pub snap_radius_m: f64,
    /// Lanes this much farther than the nearest one are still candidates, metres
    /// (enough to reach across a two-lane carriageway to the other direction).
    pub candidate_margin_m: f64,
    /// At most this many candidate lanes per keypoint.
    pub max_candidates: usize,
    /// Spacing of the dense route, metres (the leaderboard's hop resolution).
    pub spacing_m: f64,
    /// The class whose lanes the route may use.
    pub vclass: VClass,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self {
            snap_radius_m: 100.0,
            candidate_margin_m: 8.0,
            max_candidates: 4,
            spacing_m: 1.0,
            vclass: VClass::Passenger,
        }
    }
}

/// Where a keypoint ended up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnappedKeypoint {
    /// The keypoint as given (net frame).
    pub given: Point2,
    pub lane: LaneId,
    /// Lane position (SUMO's, along the lane's `length`).
    pub pos: f64,
    /// The point on the lane's centre line it was moved to.
    pub snapped: Point2,
    /// How far it moved, metres.
    pub moved_m: f64,
}

/// One point of the dense route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DensePoint {
    pub p: Point2,
    /// Direction of travel, ENU radians.
    pub yaw: f64,
    /// The lane the point lies on (during a lane change, the lane being left).
    pub lane: LaneId,
    /// Arc length from the route's start, metres.
    pub s: f64,
}

/// A route planned on a net.
#[derive(Clone, Debug)]
pub struct PlannedRoute {
    pub id: String,
    pub keypoints: Vec<SnappedKeypoint>,
    /// The lane-level route through all keypoints.
    pub steps: Vec<RouteStep>,
    /// The dense route, `spacing_m` apart.
    pub dense: Vec<DensePoint>,
    /// Length of the dense route.
    pub length: Meters,
}

/// A route that cannot be driven on the net.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error(
        "route {route}: keypoint {index} at ({x:.2}, {y:.2}) has no lane a {vclass} may use within {radius} m"
    )]
    NoLaneNear {
        route: String,
        index: usize,
        x: f64,
        y: f64,
        radius: f64,
        vclass: String,
    },
    #[error(
        "route {route}: the planned route is {length:.0} m long; routes of more than {max:.0} m are refused (a net whose lanes are that long is not a road network)"
    )]
    TooLong {
        route: String,
        length: f64,
        max: f64,
    },
    #[error(
        "route {route}: no drivable path from keypoint {from} at ({fx:.2}, {fy:.2}) to keypoint {to} at ({tx:.2}, {ty:.2})"
    )]
    NoPath {
        route: String,
        from: usize,
        to: usize,
        fx: f64,
        fy: f64,
        tx: f64,
        ty: f64,
    },
}

/// Plan `spec` on `net`.
pub fn plan_route(
    net: &Net,
    spec: &RouteSpec,
    opts: &PlanOptions,
) -> Result<PlannedRoute, PlanError> {
    let route_opts = RouteOptions {
        vclass: Some(opts.vclass),
        ..RouteOptions::default()
    };
    let drivable = |l: &crate::net::Lane| {
        net.edge(l.edge).function == EdgeFunction::Normal && l.allows(opts.vclass)
    };

    // Candidate lanes per keypoint.
    let mut cands: Vec<Vec<crate::net::LanePosition>> = Vec::with_capacity(spec.keypoints.len());
    for (i, k) in spec.keypoints.iter().enumerate() {
        let near = net.lanes_near(k.xy(), opts.snap_radius_m, drivable);
        let Some(best) = near.first() else {
            return Err(PlanError::NoLaneNear {
                route: spec.id.clone(),
                index: i,
                x: k.x,
                y: k.y,
                radius: opts.snap_radius_m,
                vclass: opts.vclass.name().to_string(),
            });
        };
        // A keypoint on a lane's surface means that lane, as CARLA's nearest-waypoint
        // lookup would have it; only one off every lane gets alternatives.
        let on_lane = best.distance <= net.lane(best.lane).width.0 / 2.0;
        let limit = if on_lane {
            best.distance
        } else {
            best.distance + opts.candidate_margin_m
        };
        cands.push(
            near.iter()
                .copied()
                .filter(|c| c.distance <= limit)
                .take(opts.max_candidates)
                .collect(),
        );
    }

    // Viterbi over candidates: cost = route cost + snapping distance.
    type Back = Option<(usize, crate::net::LaneRoute)>;
    let mut cost: Vec<f64> = cands[0].iter().map(|c| c.distance).collect();
    let mut back: Vec<Vec<Back>> = vec![vec![None; cands[0].len()]];
    for i in 1..cands.len() {
        let mut next_cost = vec![f64::INFINITY; cands[i].len()];
        let mut next_back: Vec<Back> = vec![None; cands[i].len()];
        for (j, to) in cands[i].iter().enumerate() {
            for (k, from) in cands[i - 1].iter().enumerate() {
                if !cost[k].is_finite() {
                    continue;
                }
                if let Some(r) = net.route_lanes(from.lane, from.s, to.lane, to.s, &route_opts) {
                    let c = cost[k] + r.cost + to.distance;
                    if c < next_cost[j] {
                        next_cost[j] = c;
                        next_back[j] = Some((k, r));
                    }
                }
            }
        }
        if next_cost.iter().all(|c| !c.is_finite()) {
            let (a, b) = (spec.keypoints[i - 1], spec.keypoints[i]);
            return Err(PlanError::NoPath {
                route: spec.id.clone(),
                from: i - 1,
                to: i,
                fx: a.x,
                fy: a.y,
                tx: b.x,
                ty: b.y,
            });
        }
        cost = next_cost;
        back.push(next_back);
    }

    // Walk back the cheapest chain (ties to the lower index, for determinism).
    let mut j = (0..cost.len())
        .min_by(|&a, &b| cost[a].total_cmp(&cost[b]).then(a.cmp(&b)))
        .unwrap_or(0);
    let mut chosen = vec![0usize; cands.len()];
    let mut legs = Vec::with_capacity(cands.len().saturating_sub(1));
    for i in (0..cands.len()).rev() {
        chosen[i] = j;
        if let Some((k, r)) = back[i][j].take() {
            legs.push(r);
            j = k;
        }
    }
    legs.reverse();

    let keypoints: Vec<SnappedKeypoint> = chosen
        .iter()
        .zip(&cands)
        .zip(&spec.keypoints)
        .enumerate()
        .map(|(i, ((&c, cs), k))| {
            let lp = cs[c];
            if lp.distance > 0.5 {
                tracing::info!(route = %spec.id, keypoint = i, moved_m = lp.distance, lane = %net.name(lp.lane), "keypoint snapped to lane");
            }
            SnappedKeypoint { given: k.xy(), lane: lp.lane, pos: lp.s, snapped: lp.foot, moved_m: lp.distance }
        })
        .collect();

    let mut steps: Vec<RouteStep> = Vec::new();
    for leg in legs {
        for st in leg.steps {
            // Legs meet at a keypoint on the same lane: merge the two halves.
            if let Some(last) = steps.last_mut() {
                if st.kind == StepKind::Start && last.lane == st.lane {
                    last.to = st.to;
                    continue;
                }
            }
            steps.push(st);
        }
    }
    // What the dense route will hold, before it is allocated: a lane whose length is
    // absurd (a hand-edited or generated net) must be an error, not an allocation
    // that runs the machine out of memory.
    let spacing = opts.spacing_m.max(MIN_SPACING_M);
    let driven: f64 = steps.iter().map(|st| (st.to - st.from).max(0.0)).sum();
    // (A NaN length is too long as well.)
    let fits = driven / spacing <= MAX_DENSE_POINTS as f64;
    if !fits {
        return Err(PlanError::TooLong {
            route: spec.id.clone(),
            length: driven,
            max: MAX_DENSE_POINTS as f64 * spacing,
        });
    }
    let dense = densify(net, &steps, spacing);
    let length = Meters(dense.last().map(|d| d.s).unwrap_or(0.0));
    Ok(PlannedRoute {
        id: spec.id.clone(),
        keypoints,
        steps,
        dense,
        length,
    })
}

/// The most points a dense route may hold (2 000 km at 1 m: far beyond any route a
/// leaderboard runs; it bounds what a broken net can make the planner allocate).
pub const MAX_DENSE_POINTS: usize = 2_000_000;
/// The closest the dense route's points may be, metres.
const MIN_SPACING_M: f64 = 0.01;

/// Sample the lane-level route every `spacing` metres. A lane change (the net's
/// router places it where the lane is entered) is spread over the middle 60 % of the
/// edge it happens on, so the dense route moves across smoothly instead of jumping.
fn densify(net: &Net, steps: &[RouteStep], spacing: f64) -> Vec<DensePoint> {
    let mut pts: Vec<(Point2, LaneId)> = Vec::new();
    let mut i = 0;
    while i < steps.len() {
        // A run: lanes changed through on one edge, then the lane driven on.
        let mut j = i;
        while j + 1 < steps.len() && steps[j + 1].kind == StepKind::LaneChange {
            j += 1;
        }
        let run = &steps[i..=j];
        let (a, b) = (run[0].from, run[run.len() - 1].to);
        let span = (b - a).max(0.0);
        let n = ((span / spacing).ceil() as usize).max(1);
        let changes = run.len() - 1;
        for k in 0..=n {
            let pos = a + span * k as f64 / n as f64;
            // The point, and the lane it is nearest to (during a change, the one being
            // left until half-way across).
            let (p, lane) = if changes == 0 {
                (net.lane(run[0].lane).point_at(pos), run[0].lane)
            } else {
                let t = if span > 0.0 {
                    ((pos - a) / span - 0.2) / 0.6
                } else {
                    1.0
                };
                let f = smoothstep(t.clamp(0.0, 1.0)) * changes as f64;
                let lo = (f.floor() as usize).min(changes - 1);
                let w = f - lo as f64;
                let p0 = net.lane(run[lo].lane).point_at(pos);
                let p1 = net.lane(run[lo + 1].lane).point_at(pos);
                (
                    p0 + (p1 - p0) * w,
                    run[(f.round() as usize).min(changes)].lane,
                )
            };
            if pts.last().is_none_or(|(q, _)| (q - p).norm() > 1e-6) {
                pts.push((p, lane));
            }
        }
        i = j + 1;
    }
    // Re-sample at even spacing along the joined geometry.
    let mut out: Vec<DensePoint> = Vec::with_capacity(pts.len());
    if pts.is_empty() {
        return out;
    }
    let mut s = 0.0;
    let mut next = 0.0;
    for w in 0..pts.len() {
        let (p, lane) = pts[w];
        if w > 0 {
            let (q, _) = pts[w - 1];
            let seg = (p - q).norm();
            while next <= s + seg {
                let t = if seg > 0.0 { (next - s) / seg } else { 0.0 };
                out.push(DensePoint {
                    p: q + (p - q) * t,
                    yaw: 0.0,
                    lane: pts[w - 1].1,
                    s: next,
                });
                next += spacing;
            }
            s += seg;
        } else {
            out.push(DensePoint {
                p,
                yaw: 0.0,
                lane,
                s: 0.0,
            });
            next = spacing;
        }
    }
    let last = pts[pts.len() - 1];
    if out.last().is_none_or(|d| s - d.s > 1e-6) {
        out.push(DensePoint {
            p: last.0,
            yaw: 0.0,
            lane: last.1,
            s,
        });
    }
    for k in 0..out.len() {
        let (a, b) = if k + 1 < out.len() {
            (out[k].p, out[k + 1].p)
        } else {
            (out[k.saturating_sub(1)].p, out[k].p)
        };
        let d = b - a;
        out[k].yaw = if d.norm() > 0.0 {
            d.y.atan2(d.x)
        } else {
            k.checked_sub(1).map(|j| out[j].yaw).unwrap_or(0.0)
        };
    }
    out
}

fn smoothstep(t: f64) -> f64 {
    t * t * (3.0 - 2.0 * t)
}
