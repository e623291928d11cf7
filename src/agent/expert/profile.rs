//! What the expert keeps of a route: the dense points, the static target-speed
//! profile (cruise, lane limits, curves, turning junction lanes, the stop at the end,
//! each with the comfortable-deceleration look-ahead) and the junction entries on
//! the route with the rule that governs each. Arc lengths in metres along the dense
//! route, speeds in m/s, yaws ENU radians.

use super::ExpertConfig;
use crate::geom::{Point2, Vector2};
use crate::net::{Direction, EdgeFunction, Net, StepKind};
use crate::scenario::PlannedRoute;
use crate::units::Radians;
use crate::world::LinkState;

/// How a connection on the route is controlled.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Rule {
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
pub(super) struct Crossing {
    /// Arc length of the stop line (end of the approach lane), metres.
    pub(super) s_line: f64,
    pub(super) rule: Rule,
    pub(super) dir: Direction,
    /// The junction's outline (or a square around its centre when it has none).
    pub(super) shape: Vec<Point2>,
    pub(super) centre: Point2,
    /// Route direction at the stop line, ENU radians.
    pub(super) approach_yaw: f64,
}

/// What the expert keeps of a route.
#[derive(Clone, Debug)]
pub(super) struct RouteCache {
    pub(super) pts: Vec<Point2>,
    pub(super) s: Vec<f64>,
    pub(super) yaw: Vec<f64>,
    /// Static speed limit per point, with the deceleration look-ahead baked in.
    pub(super) v_static: Vec<f64>,
    pub(super) crossings: Vec<Crossing>,
}

impl RouteCache {
    pub(super) fn new(net: &Net, route: &PlannedRoute, cfg: &ExpertConfig) -> Option<Self> {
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

    pub(super) fn len(&self) -> usize {
        self.pts.len()
    }

    pub(super) fn end_s(&self) -> f64 {
        self.s[self.len() - 1]
    }

    /// Index of the segment holding arc length `s` (from `hint` on).
    pub(super) fn segment_at(&self, s: f64, hint: usize) -> usize {
        let mut i = hint.min(self.len() - 2);
        while i > 0 && self.s[i] > s {
            i -= 1;
        }
        while i + 2 < self.len() && self.s[i + 1] <= s {
            i += 1;
        }
        i
    }

    pub(super) fn point_at(&self, s: f64, hint: usize) -> Point2 {
        let i = self.segment_at(s, hint);
        let ds = self.s[i + 1] - self.s[i];
        let t = if ds > 0.0 {
            ((s - self.s[i]) / ds).clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.pts[i] + (self.pts[i + 1] - self.pts[i]) * t
    }

    pub(super) fn static_speed_at(&self, s: f64, hint: usize) -> f64 {
        if s >= self.end_s() {
            return 0.0;
        }
        let i = self.segment_at(s, hint);
        self.v_static[i].min(self.v_static[i + 1])
    }
}
