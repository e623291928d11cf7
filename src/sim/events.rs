//! The scripted-event runner: one [`EventRunner`] per route sets each of its events
//! ([`ScenarioSpec`]s, placed by `scenario::events`) off as the ego's progress along
//! the dense route reaches its trigger, runs it tick by tick through its kind
//! ([`ScriptedEvent`]), and queues the [`Command`]s the kind emits on the tick's TraCI
//! batch ([`push`]). What each kind does lives in its file under `scenario::events`;
//! this file owns the life of an event ([`EventState`]), the ego's speed estimate the
//! kinds time their actors with, and the TraCI calls.
//!
//! Units: seconds (simulation time), metres along the dense route, m/s.

use crate::net::Net;
use crate::scenario::events::{
    is_event_actor, Command, EventRef, Now, PlaceError, Placement, Running, ScenarioSpec,
    ScriptedEvent, ACTOR_PREFIX,
};
use crate::scenario::PlannedRoute;
use crate::traci::vehicle::{AddVehicle, KeepRoute};
use crate::traci::{person, route, vehicle, Batch, Handle};
use std::collections::VecDeque;

/// The ego's speed assumed before two ticks of progress are known, m/s.
pub const DEFAULT_EGO_SPEED: f64 = 8.0;
/// The ego's speed estimate never goes below this when timing actors, m/s.
pub const MIN_EGO_SPEED: f64 = 2.0;

/// Queue `command` on `batch`; a person's add queues two TraCI commands (the second
/// handle is returned, the walking stage).
pub fn push(command: &Command, batch: &mut Batch<'_>) -> Handle<()> {
    match command {
        Command::AddRoute { id, edges } => batch.push(route::add(id, edges)),
        Command::AddVehicle {
            id,
            route,
            lane,
            pos,
            speed,
        } => {
            let (lane, pos, speed) = (lane.to_string(), format!("{pos:.2}"), format!("{speed:.2}"));
            batch.push(vehicle::add(
                id,
                AddVehicle {
                    depart_lane: &lane,
                    depart_pos: &pos,
                    depart_speed: &speed,
                    ..AddVehicle::on_route(route)
                },
            ))
        }
        Command::SetSpeed { id, speed } => batch.push(vehicle::set_speed(id, *speed)),
        Command::SetSpeedMode { id, mode } => batch.push(vehicle::set_speed_mode(id, *mode)),
        Command::SetLaneChangeMode { id, mode } => {
            batch.push(vehicle::set_lane_change_mode(id, *mode))
        }
        Command::AddPerson {
            id,
            edge,
            pos,
            arrival,
        } => {
            batch.push(person::add(
                id,
                edge,
                *pos,
                crate::traci::constants::DEPARTFLAG_NOW,
                "DEFAULT_PEDTYPE",
            ));
            batch.push(person::append_walking_stage(
                id,
                std::slice::from_ref(edge),
                *arrival,
            ))
        }
        Command::MovePerson { id, x, y, angle } => {
            batch.push(person::move_to_xy(id, *x, *y, *angle, KeepRoute::EXACT))
        }
        Command::RemovePerson { id } => batch.push(person::remove(id, 3)),
    }
}

/// Where an event is in its life.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EventState {
    /// Waiting for the ego to reach the trigger.
    Pending,
    /// Set off at this simulation time.
    Active { since: f64 },
    /// Finished (its actors drive on by themselves, or are gone).
    Done,
    /// Not run: the ego was already past the event's place when it reached the
    /// trigger.
    Skipped,
}

/// One event of a runner: its spec, where it goes, its actors and its state.
#[derive(Clone, Debug)]
pub struct Event {
    pub spec: ScenarioSpec,
    pub placement: Placement,
    /// The SUMO ids of its actors (vehicles, or the walker), fixed in advance.
    pub actors: Vec<String>,
    pub state: EventState,
    /// The ego's speed assumed when it was set off, m/s.
    pub ego_speed: Option<f64>,
    /// Its kind's state once set off.
    running: Option<Box<dyn Running>>,
}

/// Runs one route's events: created per route, called every tick before the step.
#[derive(Clone, Debug)]
pub struct EventRunner {
    events: Vec<Event>,
    /// (time, progress) over the last second, for the ego's speed.
    history: VecDeque<(f64, f64)>,
}

impl EventRunner {
    /// Place every spec on the route (an error names the event that does not fit).
    /// Actor ids are `scn_<route>_<event index>_<kind>[_<k>]`.
    pub fn new(
        net: &Net,
        route: &PlannedRoute,
        specs: &[ScenarioSpec],
    ) -> Result<EventRunner, PlaceError> {
        let rid: String = route
            .id
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        let mut events = Vec::with_capacity(specs.len());
        for (i, spec) in specs.iter().enumerate() {
            let placement = crate::scenario::events::place(net, route, spec)?;
            let base = format!("{ACTOR_PREFIX}{rid}_{i}_{}", spec.kind.short());
            let actors = spec.kind.script().actor_ids(base, &spec.params);
            debug_assert!(actors.iter().all(|a| is_event_actor(a)));
            events.push(Event {
                spec: *spec,
                placement,
                actors,
                state: EventState::Pending,
                ego_speed: None,
                running: None,
            });
        }
        Ok(EventRunner {
            events,
            history: VecDeque::new(),
        })
    }

    /// The events, in the order of the specs.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Whether any event is still to come or running.
    pub fn busy(&self) -> bool {
        self.events
            .iter()
            .any(|e| matches!(e.state, EventState::Pending | EventState::Active { .. }))
    }

    /// The ego's speed estimated from its progress over the last second, m/s.
    pub fn ego_speed(&self) -> Option<f64> {
        let (&(t0, s0), &(t1, s1)) = (self.history.front()?, self.history.back()?);
        (t1 - t0 > 1e-6).then(|| (s1 - s0) / (t1 - t0))
    }

    /// The commands for this tick: `ego_s` is the ego's progress along the dense
    /// route (metres), `time` the simulation time now, before the step. A pure
    /// function of the calls so far: the same calls give the same commands.
    pub fn commands(&mut self, ego_s: f64, time: f64) -> Vec<Command> {
        let dt = self
            .history
            .back()
            .map(|&(t, _)| time - t)
            .filter(|d| *d > 0.0)
            .unwrap_or(0.05);
        self.history.push_back((time, ego_s));
        while self
            .history
            .front()
            .is_some_and(|&(t, _)| time - t > 1.0 + 1e-9)
        {
            self.history.pop_front();
        }
        let ego_v = self.ego_speed().unwrap_or(DEFAULT_EGO_SPEED);
        let mut out = Vec::new();
        for ev in &mut self.events {
            ev.tick(ego_s, ego_v, time, dt, &mut out);
        }
        out
    }

    /// Queue this tick's commands on `batch` (call before `batch.step()`). The
    /// handles tell which were refused (a vehicle SUMO could not insert there, say);
    /// a refused event command need not end the episode.
    pub fn tick(&mut self, batch: &mut Batch<'_>, ego_s: f64, time: f64) -> Vec<Handle<()>> {
        self.commands(ego_s, time)
            .iter()
            .map(|c| push(c, batch))
            .collect()
    }
}

impl Event {
    fn tick(&mut self, ego_s: f64, ego_v: f64, time: f64, dt: f64, out: &mut Vec<Command>) {
        let since = match self.state {
            EventState::Done | EventState::Skipped => return,
            EventState::Active { since } => since,
            EventState::Pending => {
                if ego_s < self.spec.trigger_s {
                    return;
                }
                if ego_s >= self.placement.anchor_s() {
                    tracing::info!(kind = %self.spec.kind, trigger_s = self.spec.trigger_s, ego_s, "scripted event skipped: the ego is past its place");
                    self.state = EventState::Skipped;
                    return;
                }
                let v = ego_v.max(MIN_EGO_SPEED);
                self.ego_speed = Some(v);
                self.state = EventState::Active { since: time };
                let kind: &dyn ScriptedEvent = self.spec.kind.script();
                let ev = EventRef {
                    params: &self.spec.params,
                    placement: &self.placement,
                    actors: &self.actors,
                };
                self.running = Some(kind.start(&ev, ego_s, v, time, out));
                time
            }
        };
        let Some(running) = self.running.as_mut() else {
            return;
        };
        let ev = EventRef {
            params: &self.spec.params,
            placement: &self.placement,
            actors: &self.actors,
        };
        if running.run(&ev, Now { since, time, dt }, out) {
            self.state = EventState::Done;
            self.running = None;
        }
    }
}
