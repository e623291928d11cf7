//! `pedestrian_crossing`: a walker on the sidewalk at `side` (right) of the ego's edge,
//! `ahead_m` (35 m) past the trigger, steps out mid-block and walks at `speed`
//! (1.4 m/s) in a straight line across the carriageway, timed to reach the ego's lane
//! centre `lead_s` (0.5 s) before the ego does (it waits on the sidewalk when early).
//! Its position is set every tick (moveToXY), and it is taken out at the far side.
//!
//! Frames and units: the net's frame, metres; arc lengths along the dense route;
//! seconds; m/s; its heading in commands is SUMO's navigation heading (degrees).

use super::generate::{Candidate, Site};
use super::live::{Command, EventRef, Now, Running};
use super::place::dense_index;
use super::{EventKind, EventParams, Placement, ScenarioSpec, ScriptedEvent, Side};
use crate::geom::{Point2, Vector2};
use crate::net::{EdgeFunction, Net};
use crate::scenario::PlannedRoute;
use crate::units::Radians;

/// The `pedestrian_crossing` kind.
#[derive(Clone, Copy, Debug, Default)]
pub struct PedestrianCrossing;

impl ScriptedEvent for PedestrianCrossing {
    fn name(&self) -> &'static str {
        "pedestrian_crossing"
    }

    fn short(&self) -> &'static str {
        "ped"
    }

    fn attributes(&self) -> &'static [&'static str] {
        &["ahead_m", "speed", "lead_s", "side"]
    }

    fn defaults(&self, shared: EventParams) -> EventParams {
        EventParams {
            ahead_m: 35.0,
            lead_s: 0.5,
            ..shared
        }
    }

    /// From the sidewalk (lane 0) of the ego's edge (right) or of the opposite edge
    /// (left) `ahead_m` past the trigger, across to the other sidewalk (or, with none,
    /// a metre past the carriageway).
    fn place(
        &self,
        net: &Net,
        route: &PlannedRoute,
        spec: &ScenarioSpec,
    ) -> Result<Placement, String> {
        let p = &spec.params;
        let s = spec.trigger_s + p.ahead_m;
        if s > route.length.0 {
            return Err(format!(
                "the walker's place ({s:.1} m) is past the route's end"
            ));
        }
        let d = route.dense[dense_index(route, s)];
        let edge = net.lane_edge(d.lane);
        if edge.function != EdgeFunction::Normal {
            return Err(format!(
                "the walker's place ({s:.1} m) is inside a junction"
            ));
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
            return Err(format!(
                "no sidewalk on the {} of edge {} at {s:.1} m",
                p.side.name(),
                edge.id
            ));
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

    /// Mid-block (≥ 12 m from the lane's ends) on a straight (< 10° over ±15 m)
    /// normal edge with a sidewalk on the drawn side; the side is drawn at every `s`.
    fn candidate_along(
        &self,
        site: &Site<'_>,
        s: f64,
        rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        let (net, route, len) = (site.net, site.route, site.length());
        let mut sp = ScenarioSpec::new(EventKind::PedestrianCrossing, s);
        sp.params.side = Site::draw_side(rng);
        let a = s + sp.params.ahead_m;
        let d = route.dense[dense_index(route, a.min(len))];
        let lane = net.lane(d.lane);
        let pos = net.project_onto(d.lane, d.p).s;
        (a + 15.0 < len
            && pos >= 12.0
            && pos <= lane.length.0 - 12.0
            && site.straight(a - 15.0, a + 15.0, false)
            && site.fits(&sp))
        .then_some(Candidate {
            spec: sp,
            from: s,
            to: a + 5.0,
        })
    }

    /// Adds the walker on its sidewalk now; it starts walking so as to reach the ego's
    /// lane centre `lead_s` before the ego (at once if it cannot).
    fn start(
        &self,
        ev: &EventRef<'_>,
        ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
    ) -> Box<dyn Running> {
        let Placement::Walker {
            edge,
            pos,
            start,
            end,
            conflict,
            conflict_s,
        } = ev.placement
        else {
            unreachable!("a pedestrian_crossing is placed as a Walker")
        };
        let p = ev.params;
        out.push(Command::AddPerson {
            id: ev.actors[0].clone(),
            edge: edge.clone(),
            pos: *pos,
            arrival: pos + 1.0,
        });
        // Walk so as to reach the ego's lane centre lead_s before the ego.
        let ego_eta = (conflict_s - ego_s) / ego_v;
        let walk = (conflict - start).norm() / p.speed.max(0.1);
        Box::new(Walking {
            start: *start,
            end: *end,
            go_at: time + (ego_eta - p.lead_s - walk).max(0.0),
        })
    }
}

/// A walker going from `start` to `end` from `go_at` on.
#[derive(Clone, Debug, PartialEq)]
struct Walking {
    start: Point2,
    end: Point2,
    /// When it starts walking, s.
    go_at: f64,
}

impl Running for Walking {
    fn run(&mut self, ev: &EventRef<'_>, now: Now, out: &mut Vec<Command>) -> bool {
        // The person departs in the step after it was added.
        if now.time <= now.since + 1e-9 {
            return false;
        }
        let (start, end) = (self.start, self.end);
        let len = (end - start).norm();
        let dir = (end - start) / len.max(1e-9);
        // Where it is at the end of the step after this tick.
        let d = (ev.params.speed * (now.time + now.dt - self.go_at)).clamp(0.0, len);
        let id = ev.actors[0].clone();
        if d >= len {
            out.push(Command::RemovePerson { id });
            return true;
        }
        let q = start + dir * d;
        out.push(Command::MovePerson {
            id,
            x: q.x,
            y: q.y,
            angle: Radians(dir.y.atan2(dir.x)).to_nav_heading().0,
        });
        false
    }

    fn clone_box(&self) -> Box<dyn Running> {
        Box::new(self.clone())
    }
}
