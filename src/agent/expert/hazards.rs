//! The dynamic part of the expert's profile: each tick, the hazards ahead it must
//! stop for or slow behind — leaders on the route corridor, actors predicted to
//! enter it, red and yellow lights, stop signs, yielding at minor links and
//! unprotected left turns — as obstacles with a stop point on the route.

use super::profile::{Crossing, RouteCache, Rule};
use super::{ExpertAgent, ExpertConfig};
use crate::dataset::HazardKind;
use crate::geom::{distance_to_polygon, Pose2, Vector2};
use crate::net::Direction;
use crate::world::{ActorKind, LinkState, World};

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

impl Hazard {
    /// Its kind, as the training log records it.
    pub fn kind(&self) -> HazardKind {
        match self {
            Hazard::Vehicle(_) => HazardKind::Vehicle,
            Hazard::Pedestrian(_) => HazardKind::Pedestrian,
            Hazard::RedLight(_) => HazardKind::RedLight,
            Hazard::YellowLight(_) => HazardKind::YellowLight,
            Hazard::StopSign => HazardKind::StopSign,
            Hazard::Yield => HazardKind::Yield,
        }
    }
}

/// Something ahead the ego must stop for: its centre should stop at `s_stop`
/// (moving on at `v` along the route).
#[derive(Clone, Debug)]
pub(super) struct Obstacle {
    pub(super) s_stop: f64,
    pub(super) v: f64,
    pub(super) hazard: Hazard,
}

/// Per-route memory of the rules with state.
#[derive(Clone, Debug, Default)]
pub(super) struct RuleMemory {
    /// Crossing indices whose stop sign has been served.
    pub(super) stop_done: Vec<bool>,
    /// The crossing being stopped at and since when (simulation seconds).
    pub(super) stopped_since: Option<(usize, f64)>,
    /// The crossing being yielded at and since when.
    pub(super) yield_since: Option<(usize, f64)>,
    /// Crossings the ego decided to go through (yellow too close to stop).
    pub(super) committed: Vec<bool>,
}

impl ExpertAgent {
    /// The obstacles ahead this tick.
    pub(super) fn obstacles(&mut self, world: &World, time: f64, speed: f64) -> Vec<Obstacle> {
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
pub(super) fn corridor_hit(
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
pub(super) fn yield_conflict(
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
