//! What a set-off event does: the [`Command`]s it emits, as plain data, and the
//! [`Running`] state each kind keeps between ticks; the vehicle insertions the vehicle
//! kinds share ([`Insertions`]). `sim::events` turns commands into TraCI calls.
//!
//! Units: seconds (simulation time), metres (lane positions), m/s; a person's
//! `angle` is SUMO's navigation heading in degrees.

use super::{EventParams, Placement};

/// One thing an event wants SUMO to do (owned, so a tick's commands can be
/// inspected, compared and logged; `sim::events::push` queues it on a TraCI batch).
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// A route of these edges, for vehicles added later.
    AddRoute { id: String, edges: Vec<String> },
    /// A vehicle on `route`, departing now on lane index `lane` at `pos` (metres along
    /// the lane) with `speed`.
    AddVehicle {
        id: String,
        route: String,
        lane: u32,
        pos: f64,
        speed: f64,
    },
    /// A vehicle's speed, m/s (-1 hands it back to SUMO's car-following).
    SetSpeed { id: String, speed: f64 },
    /// A vehicle's speed mode (SUMO's bitset).
    SetSpeedMode { id: String, mode: i32 },
    /// A vehicle's lane-change mode (SUMO's bitset; 0: none of its own).
    SetLaneChangeMode { id: String, mode: i32 },
    /// A pedestrian (SUMO's default pedestrian type, departing now) on `edge` at
    /// `pos`, walking along `edge` to `arrival` (its position is then set every tick).
    AddPerson {
        id: String,
        edge: String,
        pos: f64,
        arrival: f64,
    },
    /// A pedestrian put at exactly (`x`, `y`) (the net's frame) facing `angle`
    /// (navigation heading, degrees).
    MovePerson {
        id: String,
        x: f64,
        y: f64,
        angle: f64,
    },
    /// A pedestrian taken out of the simulation.
    RemovePerson { id: String },
}

impl Command {
    /// The SUMO id of the object it acts on.
    pub fn id(&self) -> &str {
        match self {
            Command::AddRoute { id, .. }
            | Command::AddVehicle { id, .. }
            | Command::SetSpeed { id, .. }
            | Command::SetSpeedMode { id, .. }
            | Command::SetLaneChangeMode { id, .. }
            | Command::AddPerson { id, .. }
            | Command::MovePerson { id, .. }
            | Command::RemovePerson { id } => id,
        }
    }
}

/// What a set-off event knows of itself: its knobs, where it goes, its actors' ids.
#[derive(Clone, Copy, Debug)]
pub struct EventRef<'a> {
    pub params: &'a EventParams,
    pub placement: &'a Placement,
    pub actors: &'a [String],
}

/// One tick as an event sees it: set off at `since`, now `time` (before the step),
/// the step after this tick `dt` long; seconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Now {
    pub since: f64,
    pub time: f64,
    pub dt: f64,
}

/// A set-off event, as its kind runs it (returned by `ScriptedEvent::start`).
pub trait Running: std::fmt::Debug + Send + Sync {
    /// Push this tick's commands on `out`; true once the event is over (its actors
    /// drive on by themselves, or are gone) and it is not to be run again.
    fn run(&mut self, ev: &EventRef<'_>, now: Now, out: &mut Vec<Command>) -> bool;

    /// A copy of this state (so that a runner can be cloned).
    fn clone_box(&self) -> Box<dyn Running>;
}

impl Clone for Box<dyn Running> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// The id of the route an event's vehicles drive (`<first actor>_route`).
pub fn route_id(actors: &[String]) -> String {
    format!("{}_route", actors[0])
}

/// A vehicle still to be inserted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Insert {
    /// When, simulation time, seconds.
    pub at: f64,
    /// Which of the event's actors.
    pub actor: usize,
    /// Lane index on the route's first edge.
    pub lane: u32,
    /// Metres along the lane.
    pub pos: f64,
    /// m/s, held by `SetSpeed` from insertion on.
    pub speed: f64,
}

/// The vehicles an event inserts, each when it is due, on the event's route
/// ([`route_id`]), each set to its speed, and, where asked, given a speed mode and no
/// lane changes of its own.
#[derive(Clone, Debug, PartialEq)]
pub struct Insertions {
    pub pending: Vec<Insert>,
    /// The speed mode set on insertion, if any.
    pub speed_mode: Option<i32>,
    /// Whether lane changes are turned off (lane-change mode 0) on insertion.
    pub no_lane_changes: bool,
}

impl Insertions {
    /// Push the commands of every insertion due at `time` (within 1e-9 s), in the
    /// order they were scheduled: add, speed mode, lane-change mode, speed.
    pub fn due(&mut self, actors: &[String], time: f64, out: &mut Vec<Command>) {
        let mut rest = Vec::new();
        for ins in std::mem::take(&mut self.pending) {
            if ins.at > time + 1e-9 {
                rest.push(ins);
                continue;
            }
            let id = actors[ins.actor].clone();
            out.push(Command::AddVehicle {
                id: id.clone(),
                route: route_id(actors),
                lane: ins.lane,
                pos: ins.pos,
                speed: ins.speed,
            });
            if let Some(mode) = self.speed_mode {
                out.push(Command::SetSpeedMode {
                    id: id.clone(),
                    mode,
                });
            }
            if self.no_lane_changes {
                out.push(Command::SetLaneChangeMode {
                    id: id.clone(),
                    mode: 0,
                });
            }
            out.push(Command::SetSpeed {
                id,
                speed: ins.speed,
            });
        }
        self.pending = rest;
    }

    /// Whether every vehicle is in.
    pub fn is_empty(&self) -> bool {
        self.pending.is_empty()
    }
}
