//! `red_light_runner`: a vehicle on a crossing approach of the next traffic-lit
//! junction the route crosses runs its red light straight through, timed to reach its
//! stop line `lead_s` (1 s) before the ego reaches its own, at `speed` (12 m/s),
//! ignoring right of way and red lights. It comes from `side` of the ego (from the
//! left where the ego turns right: one from the right going straight would not cross a
//! right-turning ego's path).
//!
//! Frames and units: headings relative to the ego's at its stop line, radians; metres;
//! seconds; m/s.

use super::generate::{Candidate, Site};
use super::junction::{place_at_junction, ApproachRule, Approaching};
use super::live::{Command, EventRef, Running};
use super::place::JunctionEntry;
use super::{EventKind, EventParams, Placement, ScenarioSpec, ScriptedEvent, Side};
use crate::net::{Direction, Net};
use crate::scenario::PlannedRoute;

/// Speed mode of a red-light runner: keep a safe gap to its leader and the
/// acceleration limits, ignore right of way and red lights (bits 0–2).
pub const RUNNER_SPEED_MODE: i32 = 7;

/// The `red_light_runner` kind.
#[derive(Clone, Copy, Debug, Default)]
pub struct RedLightRunner;

/// A traffic-lit junction, one straight lane of the approach 90° to the side.
const RULE: ApproachRule = ApproachRule {
    entry: |c| c.tls.is_none().then_some("no traffic light"),
    approach: |dir, p| {
        // A vehicle coming from the ego's right heads 90° left of the ego.
        let side = match dir {
            Direction::Right | Direction::PartRight => Side::Left,
            _ => p.side,
        };
        let want = match side {
            Side::Right => std::f64::consts::FRAC_PI_2,
            Side::Left => -std::f64::consts::FRAC_PI_2,
        };
        (want, side.name())
    },
    lanes: |lanes| lanes.truncate(1),
};

impl ScriptedEvent for RedLightRunner {
    fn name(&self) -> &'static str {
        "red_light_runner"
    }

    fn short(&self) -> &'static str {
        "runner"
    }

    fn attributes(&self) -> &'static [&'static str] {
        &["speed", "lead_s", "side"]
    }

    fn defaults(&self, shared: EventParams) -> EventParams {
        EventParams {
            speed: 12.0,
            lead_s: 1.0,
            ..shared
        }
    }

    fn place(
        &self,
        net: &Net,
        route: &PlannedRoute,
        spec: &ScenarioSpec,
    ) -> Result<Placement, String> {
        place_at_junction(net, route, spec, &RULE)
    }

    /// At every traffic-lit junction the route enters with a crossing approach on the
    /// drawn side.
    fn candidate_at_junction(
        &self,
        site: &Site<'_>,
        entry: &JunctionEntry<'_>,
        trigger_s: f64,
        rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        let mut sp = ScenarioSpec::new(EventKind::RedLightRunner, trigger_s);
        sp.params.side = Site::draw_side(rng);
        site.at_junction(sp, entry)
    }

    fn start(
        &self,
        ev: &EventRef<'_>,
        ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
    ) -> Box<dyn Running> {
        Box::new(Approaching::start(
            ev,
            ego_s,
            ego_v,
            time,
            out,
            Some(RUNNER_SPEED_MODE),
            true,
        ))
    }
}
