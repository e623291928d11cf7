//! `hard_braking_leader`: a vehicle inserted `ahead_m` (22 m) past the trigger on the
//! ego's lane, at `speed` (0: the ego's speed when set off), driving the rest of the
//! ego's route without lane changes; `brake_after_s` (3 s) after insertion it brakes
//! at `decel` (8 m/s², SUMO's deceleration limit lifted) to a stop, stays stopped
//! `hold_s` (4 s), then is handed back to SUMO.
//!
//! Frames and units: arc lengths along the dense route and lane positions in metres;
//! seconds; m/s; m/s².

use super::generate::{Candidate, Site};
use super::live::{route_id, Command, EventRef, Insert, Insertions, Now, Running};
use super::place::dense_index;
use super::{EventKind, EventParams, Placement, ScenarioSpec, ScriptedEvent};
use crate::net::{EdgeFunction, Net};
use crate::scenario::PlannedRoute;

/// Speed mode of a braking leader while it brakes: SUMO's default without the
/// deceleration limit (bit 2 off).
pub const BRAKER_SPEED_MODE: i32 = 27;
/// SUMO's default speed mode, given back after the hold.
const DEFAULT_SPEED_MODE: i32 = 31;
/// SUMO's default lane-change mode, given back after the hold.
const DEFAULT_LANE_CHANGE_MODE: i32 = 1621;

/// The `hard_braking_leader` kind.
#[derive(Clone, Copy, Debug, Default)]
pub struct HardBrakingLeader;

impl ScriptedEvent for HardBrakingLeader {
    fn name(&self) -> &'static str {
        "hard_braking_leader"
    }

    fn short(&self) -> &'static str {
        "braker"
    }

    fn attributes(&self) -> &'static [&'static str] {
        &["ahead_m", "speed", "brake_after_s", "decel", "hold_s"]
    }

    fn defaults(&self, shared: EventParams) -> EventParams {
        EventParams {
            ahead_m: 22.0,
            speed: 0.0,
            ..shared
        }
    }

    /// On the ego's lane `ahead_m` past the trigger, outside junctions.
    fn place(
        &self,
        net: &Net,
        route: &PlannedRoute,
        spec: &ScenarioSpec,
    ) -> Result<Placement, String> {
        let s = spec.trigger_s + spec.params.ahead_m;
        if s > route.length.0 {
            return Err(format!(
                "the leader's place ({s:.1} m) is past the route's end"
            ));
        }
        let k = dense_index(route, s);
        let d = route.dense[k];
        let lane = net.lane(d.lane);
        if net.edge(lane.edge).function != EdgeFunction::Normal {
            return Err(format!(
                "the leader's place ({s:.1} m) is inside a junction"
            ));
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

    /// Where the route is straight on one lane from the trigger to 40 m past the
    /// leader's place.
    fn candidate_along(
        &self,
        site: &Site<'_>,
        s: f64,
        _rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        let sp = ScenarioSpec::new(EventKind::HardBrakingLeader, s);
        let a = s + sp.params.ahead_m;
        (a + 40.0 < site.length() && site.straight(s, a + 40.0, true) && site.fits(&sp)).then_some(
            Candidate {
                spec: sp,
                from: s,
                to: a + 40.0,
            },
        )
    }

    fn start(
        &self,
        ev: &EventRef<'_>,
        _ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
    ) -> Box<dyn Running> {
        let Placement::Leader {
            lane_index,
            pos,
            edges,
            ..
        } = ev.placement
        else {
            unreachable!("a hard_braking_leader is placed as a Leader")
        };
        let p = ev.params;
        let v = if p.speed > 0.0 { p.speed } else { ego_v };
        out.push(Command::AddRoute {
            id: route_id(ev.actors),
            edges: edges.clone(),
        });
        Box::new(Braking {
            inserts: Insertions {
                pending: vec![Insert {
                    at: time,
                    actor: 0,
                    lane: *lane_index,
                    pos: *pos,
                    speed: v,
                }],
                speed_mode: None,
                no_lane_changes: true,
            },
            v0: v,
            brake_at: time + p.brake_after_s,
            braking: false,
            stopped_at: None,
        })
    }
}

/// A leader cruising at `v0`, braking from `brake_at` on, stopped since `stopped_at`.
#[derive(Clone, Debug, PartialEq)]
struct Braking {
    inserts: Insertions,
    /// Its cruising speed, m/s.
    v0: f64,
    /// When it starts braking, s.
    brake_at: f64,
    braking: bool,
    stopped_at: Option<f64>,
}

impl Running for Braking {
    fn run(&mut self, ev: &EventRef<'_>, now: Now, out: &mut Vec<Command>) -> bool {
        let p = ev.params;
        let time = now.time;
        self.inserts.due(ev.actors, time, out);
        if time + 1e-9 < self.brake_at || time <= now.since + 1e-9 {
            return false;
        }
        let id = ev.actors[0].clone();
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
                return true;
            }
            return false;
        }
        if !self.braking {
            self.braking = true;
            out.push(Command::SetSpeedMode {
                id: id.clone(),
                mode: BRAKER_SPEED_MODE,
            });
        }
        // Its speed at the end of the step after this tick.
        let v = (self.v0 - p.decel * (time + now.dt - self.brake_at)).max(0.0);
        out.push(Command::SetSpeed { id, speed: v });
        if v <= 0.0 {
            self.stopped_at = Some(time + now.dt);
        }
        false
    }

    fn clone_box(&self) -> Box<dyn Running> {
        Box::new(self.clone())
    }
}
