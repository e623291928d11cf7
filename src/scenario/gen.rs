//! Route generation: seeded random routes of a given length range on a net, written
//! as leaderboard route files.
//!
//! A route is a chain of shortest paths between keypoints placed on lane centre
//! lines, away from the lane ends. Short routes (up to 600 m) are one leg with two
//! keypoints, like the leaderboard's Town05 Short; longer ones chain legs
//! of at least [`GenConfig::min_leg_m`] through intermediate keypoints, like its
//! Long routes. A leg never drives the same normal edge twice, and legs prefer
//! edges the route has not driven yet (small towns need some repeats for long
//! routes); keypoints continue forwards, so there are no U-turns. Every route is re-planned from its written keypoints with
//! [`plan_route`] before it is accepted, so what is written is what a reader drives.

use super::plan::{plan_route, PlanOptions};
use super::{Keypoint, RouteFile, RouteSpec};
use crate::net::{EdgeFunction, EdgeId, LaneId, Net, RouteOptions, VClass};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeSet;

/// Routes up to this long are one leg (two keypoints), as the leaderboard's short routes.
const SINGLE_LEG_MAX_M: f64 = 600.0;

/// What to generate.
#[derive(Clone, Debug)]
pub struct GenConfig {
    /// Number of routes.
    pub count: usize,
    /// Shortest acceptable route (dense route length), metres.
    pub min_m: f64,
    /// Longest acceptable route, metres.
    pub max_m: f64,
    pub seed: u64,
    /// The `town` attribute written on each route.
    pub town: String,
    /// Legs between keypoints are at least this long, metres.
    pub min_leg_m: f64,
    /// Keypoints stay this far from a lane's ends, metres (out of junction areas).
    pub end_margin_m: f64,
}

impl GenConfig {
    pub fn new(town: &str, count: usize, min_m: f64, max_m: f64, seed: u64) -> Self {
        Self {
            count,
            min_m,
            max_m,
            seed,
            town: town.to_string(),
            min_leg_m: 150.0,
            end_margin_m: 8.0,
        }
    }
}

/// Why routes could not be generated.
#[derive(Debug, thiserror::Error)]
pub enum GenError {
    #[error("invalid length range: --min-m {min} must be positive and below --max-m {max}")]
    BadRange { min: f64, max: f64 },
    #[error("the net has no lane a passenger car may use that is longer than {0} m")]
    NoLanes(f64),
    #[error(
        "found only {found} of {wanted} routes of {min}-{max} m after {attempts} attempts; \
         the net may be too small for that length"
    )]
    TooFew {
        found: usize,
        wanted: usize,
        min: f64,
        max: f64,
        attempts: usize,
    },
}

/// Generate `cfg.count` routes on `net`. Same net, config and seed, same routes.
pub fn generate_routes(net: &Net, cfg: &GenConfig) -> Result<RouteFile, GenError> {
    if !(cfg.min_m > 0.0 && cfg.min_m < cfg.max_m) {
        return Err(GenError::BadRange {
            min: cfg.min_m,
            max: cfg.max_m,
        });
    }
    let min_lane = 2.0 * cfg.end_margin_m + 4.0;
    let lanes: Vec<LaneId> = net
        .lane_ids()
        .filter(|&l| {
            let lane = net.lane(l);
            net.edge(lane.edge).function == EdgeFunction::Normal
                && lane.allows(VClass::Passenger)
                && lane.length.0 >= min_lane
        })
        .collect();
    if lanes.is_empty() {
        return Err(GenError::NoLanes(min_lane));
    }
    let mut cumulative = Vec::with_capacity(lanes.len());
    let mut acc = 0.0;
    for &l in &lanes {
        acc += net.lane(l).length.0;
        cumulative.push(acc);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(cfg.seed);
    let pick = |rng: &mut ChaCha8Rng| -> (LaneId, f64) {
        let x = rng.gen::<f64>() * acc;
        let l = lanes[cumulative.partition_point(|&c| c <= x).min(lanes.len() - 1)];
        let len = net.lane(l).length.0;
        let pos = rng.gen_range(cfg.end_margin_m..(len - cfg.end_margin_m));
        (l, (pos * 10.0).round() / 10.0)
    };

    let opts = RouteOptions::default();
    let plan_opts = PlanOptions::default();
    let mut routes = Vec::with_capacity(cfg.count);
    let mut starts = BTreeSet::new();
    let max_attempts = cfg.count * 400 + 1000;
    let mut attempts = 0;
    while routes.len() < cfg.count && attempts < max_attempts {
        attempts += 1;
        let target = rng.gen_range(cfg.min_m..cfg.max_m);
        let start = pick(&mut rng);
        let mut points = vec![start];
        let mut used: BTreeSet<EdgeId> = BTreeSet::new();
        let mut total = 0.0;
        let mut ok = false;
        for _leg in 0..64 {
            let cur = *points.last().unwrap_or(&start);
            let remaining = target - total;
            let mut found = None;
            for try_ in 0..24 {
                let cand = pick(&mut rng);
                let Some(r) = net.route_lanes(cur.0, cur.1, cand.0, cand.1, &opts) else {
                    continue;
                };
                let len = r.length.0;
                // The final leg lands inside [min, max]; a middle leg leaves room for one more.
                let last_leg =
                    total + len >= cfg.min_m && total + len <= cfg.max_m && len <= remaining + 50.0;
                let middle_leg = cfg.max_m > SINGLE_LEG_MAX_M
                    && len >= cfg.min_leg_m
                    && total + len + cfg.min_leg_m <= cfg.max_m;
                if !(last_leg || middle_leg) || len < 1.0 {
                    continue;
                }
                let edges = r.edges(net);
                // The leg's first edge is the previous leg's last one.
                let fresh = edges
                    .iter()
                    .skip(usize::from(!used.is_empty()))
                    .all(|e| !used.contains(e));
                let no_repeat = edges.iter().collect::<BTreeSet<_>>().len() == edges.len();
                // Prefer edges not driven yet; small towns need repeats for long routes.
                if no_repeat && (fresh || try_ >= 12) {
                    found = Some((
                        cand,
                        edges,
                        len,
                        last_leg && total + len >= target.min(cfg.max_m) - 50.0,
                    ));
                    break;
                }
            }
            let Some((cand, edges, len, finishes)) = found else {
                break;
            };
            used.extend(edges);
            total += len;
            points.push(cand);
            if finishes || (total >= cfg.min_m && total + cfg.min_leg_m > cfg.max_m) {
                ok = total >= cfg.min_m && total <= cfg.max_m;
                break;
            }
        }
        if !ok || !starts.insert((start.0, (start.1 * 10.0) as i64)) {
            continue;
        }
        let keypoints = points
            .iter()
            .map(|&(l, pos)| {
                let lane = net.lane(l);
                let p = lane.point_at(pos);
                let yaw = lane.shape.yaw_at(lane.shape_s(pos)).to_degrees();
                Keypoint {
                    x: round3(p.x),
                    y: round3(p.y),
                    z: 0.0,
                    yaw_deg: Some(round3(yaw)),
                }
            })
            .collect();
        let spec = RouteSpec {
            id: routes.len().to_string(),
            town: cfg.town.clone(),
            keypoints,
            weather: Default::default(),
            line: 0,
        };
        // Check as a reader will see it.
        match plan_route(net, &spec, &plan_opts) {
            Ok(p) if p.length.0 >= cfg.min_m - 1.0 && p.length.0 <= cfg.max_m + 1.0 => {
                routes.push(spec)
            }
            _ => continue,
        }
    }
    if routes.len() < cfg.count {
        return Err(GenError::TooFew {
            found: routes.len(),
            wanted: cfg.count,
            min: cfg.min_m,
            max: cfg.max_m,
            attempts,
        });
    }
    Ok(RouteFile { path: None, routes })
}

/// Millimetres: the precision route files are written with.
fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}
