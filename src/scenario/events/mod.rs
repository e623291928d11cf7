//! Scripted events along a route: a pedestrian stepping out mid-block in front of the
//! ego, a vehicle running a red light across the ego's junction, a leading vehicle
//! braking hard, oncoming traffic on an unprotected left turn.
//!
//! What happens where is data ([`ScenarioSpec`]): `<scenario>` elements inside a
//! `<route>` of a leaderboard route file (the leaderboard's parser ignores them), or
//! a separate scenario file of the same shape (see [`parse_scenarios`]), or chosen
//! by the seeded generator [`place_events`]. `sim::events::EventRunner` (one per
//! route) sets each event off as the ego's progress along the dense route reaches its
//! trigger, and sends the [`Command`]s its kind emits to SUMO.
//!
//! ```xml
//! <routes>
//!   <route id="3" town="town05">
//!     <waypoint x="427.4" y="704.8" z="0.0"/>
//!     <waypoint x="194.5" y="704.8" z="0.0"/>
//!     <scenario kind="pedestrian_crossing" at_m="40" ahead_m="30"/>
//!     <scenario kind="hard_braking_leader" at_m="120" ahead_m="22" decel="8"/>
//!   </route>
//! </routes>
//! ```
//!
//! Each kind is one file behind one trait, [`ScriptedEvent`]: its name and knobs in
//! files, where it goes on a route, where the seeded generator may put it, and what it
//! does once set off (a [`Running`] state that emits [`Command`]s tick by tick).
//! [`EventKind::script`] is the one place that maps a kind to its file. Nothing here
//! talks to SUMO: commands are plain data, and `sim` turns them into TraCI calls.
//!
//! | file | what it holds |
//! | --- | --- |
//! | `mod.rs` | the kinds ([`EventKind`]), their knobs ([`EventParams`]), one event ([`ScenarioSpec`]), the trait |
//! | `pedestrian_crossing.rs` | a walker crossing mid-block ([`PedestrianCrossing`]) |
//! | `red_light_runner.rs` | a vehicle running its red light across the ego's junction ([`RedLightRunner`]) |
//! | `hard_braking_leader.rs` | a leader inserted ahead that brakes to a stop ([`HardBrakingLeader`]) |
//! | `oncoming_left_turn.rs` | oncoming vehicles where the route turns left ([`OncomingLeftTurn`]) |
//! | `junction.rs` | what the two junction kinds share: finding the approach, timing its vehicles |
//! | `place.rs` | [`Placement`] and [`place`]; helpers on the dense route and the net |
//! | `generate.rs` | the seeded generator [`place_events`] |
//! | `live.rs` | [`Command`], [`Running`] and the vehicle insertions the vehicle kinds share |
//! | `xml.rs` | reading `<scenario>` elements (roxmltree) and writing them (quick-xml) |
//!
//! Placement is a pure function of (net, planned route, spec): where each actor
//! appears does not depend on time or on SUMO; only when actors are inserted depends
//! on the ego's progress and its speed (estimated from the progress). Actor ids
//! start with [`ACTOR_PREFIX`] (`scn_`).
//!
//! Frames and units: the net's frame, metres, seconds, m/s; `at_m`/`trigger_s` are
//! arc lengths along [`PlannedRoute::dense`]; headings in commands are SUMO's
//! navigation headings (degrees, 0 = north, clockwise).

use super::PlannedRoute;
use crate::net::Net;

mod generate;
mod hard_braking_leader;
mod junction;
mod live;
mod oncoming_left_turn;
mod pedestrian_crossing;
mod place;
mod red_light_runner;
mod xml;

pub use generate::{place_events, Candidate, Site, JUNCTION_APPROACH_M};
pub use hard_braking_leader::{HardBrakingLeader, BRAKER_SPEED_MODE};
pub use live::{route_id, Command, EventRef, Insert, Insertions, Now, Running};
pub use oncoming_left_turn::OncomingLeftTurn;
pub use pedestrian_crossing::PedestrianCrossing;
pub use place::{place, ApproachLane, JunctionEntry, PlaceError, Placement, JUNCTION_SEARCH_M};
pub use red_light_runner::{RedLightRunner, RUNNER_SPEED_MODE};
pub use xml::{parse_scenarios, read_scenarios, scenarios_xml, ScenarioError, ScenarioMap};

/// Every actor a scripted event spawns has an id starting with this.
pub const ACTOR_PREFIX: &str = "scn_";

/// Whether a SUMO id belongs to a scripted-event actor.
pub fn is_event_actor(id: &str) -> bool {
    id.starts_with(ACTOR_PREFIX)
}

/// What kind of scripted event.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum EventKind {
    /// A pedestrian walks from the sidewalk across the carriageway, mid-block, in
    /// front of the ego (`pedestrian_crossing`).
    PedestrianCrossing,
    /// A vehicle on a crossing approach runs its red light through the junction the
    /// ego crosses next, timed to arrive as the ego does (`red_light_runner`).
    RedLightRunner,
    /// A vehicle inserted ahead of the ego on its lane at its speed brakes hard to a
    /// stop (`hard_braking_leader`).
    HardBrakingLeader,
    /// Vehicles on the opposing approach of a junction where the route turns left go
    /// straight, timed to arrive with the ego (`oncoming_left_turn`).
    OncomingLeftTurn,
}

impl EventKind {
    /// Every kind, in the order the seeded generator asks them.
    pub const ALL: [EventKind; 4] = [
        EventKind::PedestrianCrossing,
        EventKind::RedLightRunner,
        EventKind::HardBrakingLeader,
        EventKind::OncomingLeftTurn,
    ];

    /// What this kind is and does (its file).
    pub fn script(self) -> &'static dyn ScriptedEvent {
        match self {
            EventKind::PedestrianCrossing => &PedestrianCrossing,
            EventKind::RedLightRunner => &RedLightRunner,
            EventKind::HardBrakingLeader => &HardBrakingLeader,
            EventKind::OncomingLeftTurn => &OncomingLeftTurn,
        }
    }

    /// The name used in files.
    pub fn name(self) -> &'static str {
        self.script().name()
    }

    pub fn from_name(name: &str) -> Option<EventKind> {
        EventKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The attributes (besides `kind` and `at_m`) a `<scenario>` of this kind may have.
    pub fn attributes(self) -> &'static [&'static str] {
        self.script().attributes()
    }

    /// The short name in its actors' ids.
    pub fn short(self) -> &'static str {
        self.script().short()
    }
}

impl std::fmt::Display for EventKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which side, seen from the ego driving along its route.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Side {
    Right,
    Left,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Right => "right",
            Side::Left => "left",
        }
    }
}

/// The knobs of an event; which ones a kind reads is [`EventKind::attributes`], the
/// rest keep their defaults ([`EventParams::defaults`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventParams {
    /// Pedestrian: how far past the trigger (along the route) the walker crosses the
    /// ego's lane (35); hard braker: how far past the trigger it is inserted (22).
    /// Metres.
    pub ahead_m: f64,
    /// The actor's speed, m/s (walker 1.4; runner 12; oncoming 10; braker: 0 = the
    /// ego's speed at the trigger).
    pub speed: f64,
    /// How many seconds before the ego the actor reaches the conflict point
    /// (pedestrian: the ego's lane centre, 0.5, so it is in the ego's path when the
    /// ego gets there; runner: its stop line vs the ego's, 1.0; first oncoming
    /// vehicle: 0). The walker waits on the sidewalk when it is early; an actor that
    /// cannot make it in time starts at once.
    pub lead_s: f64,
    /// Pedestrian: the sidewalk it starts from; runner: the approach it comes from
    /// (always the left where the ego turns right).
    pub side: Side,
    /// Hard braker: seconds after insertion before it brakes.
    pub brake_after_s: f64,
    /// Hard braker: deceleration, m/s² (SUMO's deceleration limit is lifted for it).
    pub decel: f64,
    /// Hard braker: seconds it stays stopped before driving on.
    pub hold_s: f64,
    /// Oncoming: number of vehicles.
    pub count: u32,
    /// Oncoming: seconds between them.
    pub headway_s: f64,
}

impl EventParams {
    /// The defaults every kind starts from (each kind overrides a few:
    /// [`ScriptedEvent::defaults`]).
    pub const SHARED: EventParams = EventParams {
        ahead_m: 30.0,
        speed: 1.4,
        lead_s: 2.0,
        side: Side::Right,
        brake_after_s: 3.0,
        decel: 8.0,
        hold_s: 4.0,
        count: 2,
        headway_s: 2.0,
    };

    /// The defaults of a kind.
    pub fn defaults(kind: EventKind) -> EventParams {
        kind.script().defaults(EventParams::SHARED)
    }
}

/// One scripted event of a route.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScenarioSpec {
    pub kind: EventKind,
    /// Arc length along the dense route where it is set off (when the ego's route
    /// progress reaches it), metres (`at_m` in files).
    pub trigger_s: f64,
    pub params: EventParams,
}

impl ScenarioSpec {
    /// An event of `kind` at `trigger_s` with the kind's default parameters.
    pub fn new(kind: EventKind, trigger_s: f64) -> ScenarioSpec {
        ScenarioSpec {
            kind,
            trigger_s,
            params: EventParams::defaults(kind),
        }
    }

    /// The `<scenario .../>` element for this spec (only the kind's attributes).
    pub fn to_xml(&self) -> String {
        xml::spec_xml(self)
    }
}

/// One kind of scripted event, implemented once, in the kind's own file (as each
/// command is in mini-redis): what it is called in files and which knobs it reads, where
/// its actors go on a route, where the seeded generator may put it, and how it sets off.
/// Once set off, the [`Running`] state [`ScriptedEvent::start`] returns emits the
/// event's [`Command`]s every tick. Every method is a pure function of its arguments:
/// no time, no SUMO.
pub trait ScriptedEvent: Sync {
    /// The name used in files (`pedestrian_crossing`).
    fn name(&self) -> &'static str;

    /// The short name in its actors' ids (`ped`).
    fn short(&self) -> &'static str;

    /// The attributes (besides `kind` and `at_m`) a `<scenario>` of this kind may have,
    /// in the order they are written.
    fn attributes(&self) -> &'static [&'static str];

    /// Its default knobs, from the ones every kind shares ([`EventParams::SHARED`]).
    fn defaults(&self, shared: EventParams) -> EventParams;

    /// The SUMO ids of its actors, from `base` (`scn_<route>_<event index>_<short>`):
    /// by default one actor, `base` itself.
    fn actor_ids(&self, base: String, _params: &EventParams) -> Vec<String> {
        vec![base]
    }

    /// Where its actors go on `route` ([`place`] has checked that the route has points
    /// and that the trigger is on it); the error says why it does not fit.
    fn place(
        &self,
        net: &Net,
        route: &PlannedRoute,
        spec: &ScenarioSpec,
    ) -> Result<Placement, String>;

    /// For the seeded generator: an event of this kind triggered at `s` (metres along
    /// the route; asked every 5 m from 20 m on) if it fits there. Junction kinds say
    /// no here.
    fn candidate_along(
        &self,
        _site: &Site<'_>,
        _s: f64,
        _rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        None
    }

    /// For the seeded generator: an event of this kind triggered at `trigger_s`, for
    /// the junction the route enters at `entry`, if it fits there. Kinds that go
    /// mid-block say no here.
    fn candidate_at_junction(
        &self,
        _site: &Site<'_>,
        _entry: &JunctionEntry<'_>,
        _trigger_s: f64,
        _rng: &mut rand_chacha::ChaCha8Rng,
    ) -> Option<Candidate> {
        None
    }

    /// Set off at `time` (seconds), the ego at `ego_s` along the route (metres) going
    /// `ego_v` (m/s, at least `sim::events::MIN_EGO_SPEED`): push what is sent now on
    /// `out` and return the state that runs the event from then on (its first
    /// [`Running::run`] comes in the same tick).
    fn start(
        &self,
        ev: &EventRef<'_>,
        ego_s: f64,
        ego_v: f64,
        time: f64,
        out: &mut Vec<Command>,
    ) -> Box<dyn Running>;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_has_its_own_names_and_reads_back_by_name() {
        let mut names = std::collections::BTreeSet::new();
        let mut shorts = std::collections::BTreeSet::new();
        for k in EventKind::ALL {
            assert_eq!(EventKind::from_name(k.name()), Some(k));
            assert_eq!(k.to_string(), k.name());
            assert!(names.insert(k.name()) && shorts.insert(k.short()), "{k}");
            assert!(!k.attributes().contains(&"at_m") && !k.attributes().contains(&"kind"));
        }
        assert_eq!(EventKind::from_name("meteor_strike"), None);
    }

    /// The defaults every file and generated event relies on.
    #[test]
    fn defaults_are_pinned() {
        let d = EventParams::defaults;
        let ped = d(EventKind::PedestrianCrossing);
        assert_eq!((ped.ahead_m, ped.speed, ped.lead_s), (35.0, 1.4, 0.5));
        let run = d(EventKind::RedLightRunner);
        assert_eq!((run.speed, run.lead_s, run.side), (12.0, 1.0, Side::Right));
        let brk = d(EventKind::HardBrakingLeader);
        assert_eq!(
            (
                brk.ahead_m,
                brk.speed,
                brk.brake_after_s,
                brk.decel,
                brk.hold_s
            ),
            (22.0, 0.0, 3.0, 8.0, 4.0)
        );
        let onc = d(EventKind::OncomingLeftTurn);
        assert_eq!(
            (onc.speed, onc.lead_s, onc.count, onc.headway_s),
            (10.0, 0.0, 2, 2.0)
        );
    }

    #[test]
    fn actor_ids_one_per_actor() {
        let base = || "scn_r_0_x".to_string();
        let mut p = EventParams::defaults(EventKind::OncomingLeftTurn);
        assert_eq!(
            OncomingLeftTurn.actor_ids(base(), &p),
            ["scn_r_0_x_0", "scn_r_0_x_1"]
        );
        p.count = 0;
        assert_eq!(OncomingLeftTurn.actor_ids(base(), &p), ["scn_r_0_x_0"]);
        assert_eq!(PedestrianCrossing.actor_ids(base(), &p), ["scn_r_0_x"]);
    }
}
