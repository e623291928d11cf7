//! `oncoming_left_turn`: `count` (2) vehicles on the opposing approach of the next
//! junction where the route turns left go straight through it, the first timed to
//! reach its stop line `lead_s` (0 s) before the ego reaches its own, the others
//! `headway_s` (2 s) apart, at `speed` (10 m/s). They fill the lane nearest the
//! turning ego first and keep SUMO's own driving (right of way, lights).
//!
//! Frames and units: headings relative to the ego's at its stop line, radians; metres;
//! seconds; m/s.

use super::generate::{Candidate, Site};
use super::junction::{place_at_junction, ApproachRule, Approaching};
use super::live::{Command, EventRef, Running};
use super::place::JunctionEntry;
use super::{EventKind, EventParams, Placement, ScenarioSpec, ScriptedEvent};
use crate::net::{Direction, Net};
use crate::scenario::PlannedRoute;

/// The `oncoming_left_turn` kind.
#[derive(Clone, Copy, Debug, Default)]
pub struct OncomingLeftTurn;

/// A junction where the route turns left, the straight lanes of the approach facing
/// the ego, the one nearest the ego first.
const RULE: ApproachRule = ApproachRule {
    entry: |c| {
        (!matches!(c.dir, Direction::Left | Direction::PartLeft))
            .then_some("the route does not turn left")
    },
    approach: |_, _| (std::f64::consts::PI, "opposing"),
    // Oncoming traffic fills the lane nearest the turning ego first.
    lanes: |lanes| lanes.reverse(),
};

impl ScriptedEvent for OncomingLeftTurn {
    fn name(&self) -> &'static str {
        "oncoming_left_turn"
    }

    fn short(&self) -> &'static str {
        "oncoming"
    }

    fn attributes(&self) -> &'static [&'static str] {
        &["speed", "lead_s", "count", "headway_s"]
    }

    fn defaults(&self, shared: EventParams) -> EventParams {
        EventParams {
            speed: 10.0,
            lead_s: 0.0,
            ..shared
        }
    }

    /// `base_0` … `base_<count-1>` (at least one).
    fn actor_ids(&self, base: String, params: &EventParams) -> Vec<String> {
        (0..params.count.max(1))
            .map(|k| format!("{base}_{k}"))
            .collect()
    }

    fn place(
        &self,
        net: &Net,
        route: &PlannedRoute,
        spec: &ScenarioSpec,
    ) -> Result<Placement, String> {
        place_at_junction(net, route, spec, &RULE)
    }

    /// At every junction the route turns left at across an opposing approach.
    fn candidate_at_junction(
        &self,
        site: &Site<'_>,
        entry: &JunctionEntry<'_>,
        trigger_s: f64,
        _rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        site.at_junction(
            ScenarioSpec::new(EventKind::OncomingLeftTurn, trigger_s),
            entry,
        )
    }

    fn start(
        &self,
        ev: &EventRef<'_>,
        ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
    ) -> Box<dyn Running> {
        Box::new(Approaching::start(ev, ego_s, ego_v, time, out, None, false))
    }
}
