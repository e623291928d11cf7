//! One route driven by one agent in a fresh SUMO.

use super::ego::EgoLink;
use super::events::{EventRunner, EventState};
use super::observer::{sensor_seed, NoObserver, TickObserver, TickView};
use super::snapshot::{world_from_subscriptions, CONTEXT_VARS_PERSON, CONTEXT_VARS_VEHICLE};
use crate::agent::{Agent, AgentInput, RouteContext};
use crate::control::{Control, EgoState, KinematicBicycle};
use crate::geom::{Point2, Pose2};
use crate::net::Net;
use crate::scenario::events::ScenarioSpec;
use crate::scenario::route_planner::{sparse_plan, RoutePlanner};
use crate::scenario::{demand_xml, DemandConfig, DemandEdges, PlannedRoute, RouteSpec};
use crate::score::{
    FinishInfo, Infraction, InfractionKind, RouteCriteria, RouteRecord, RouteStatus,
};
use crate::sensors::Sensing;
use crate::traci::{Client, Sumo, SumoConfig, TraciError};
use crate::units::{Meters, MetersPerSecond, Seconds};
use crate::world::{Ego, World};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// SUMO step, seconds (20 Hz, as the leaderboard).
pub const STEP_LENGTH_S: f64 = 0.05;
/// The ego's SUMO id.
pub const EGO_ID: &str = "ego";
/// moveToXY match threshold for the ego, metres: SUMO searches lanes within this
/// radius at every placement, so it is kept small (the ego is on or near a lane).
pub const EGO_MATCH_THRESHOLD_M: f64 = 10.0;
/// Background vehicles closer than this to the ego when it appears are removed, metres.
pub const SPAWN_CLEARANCE_M: f64 = 25.0;
/// The ego's SUMO vehicle type (written into the episode's `ego.rou.xml`).
const EGO_TYPE: &str = "tat_ego";
/// Radius of the ego's context subscriptions, metres: the actors the world holds.
pub const CONTEXT_RANGE_M: f64 = 80.0;

/// The ego vehicle's body.
#[derive(Clone, Debug)]
pub struct EgoSpec {
    /// Length, width (body, without mirrors), height, metres: a mid-size saloon like
    /// CARLA's Lincoln MKZ.
    pub length: f64,
    pub width: f64,
    pub height: f64,
}

impl Default for EgoSpec {
    fn default() -> Self {
        Self {
            length: 4.9,
            width: 2.1,
            height: 1.5,
        }
    }
}

/// Background traffic.
#[derive(Clone, Debug)]
pub struct TrafficConfig {
    pub vehicles: usize,
    pub pedestrians: usize,
}

/// Background vehicles per kilometre of drivable lane: the leaderboard's 120
/// vehicles in Town05, spread over our town05's lanes.
const VEHICLES_PER_LANE_KM: f64 = 6.3;
/// The most background vehicles the default puts in any net (Town04's 200).
const MAX_DEFAULT_VEHICLES: usize = 200;

impl TrafficConfig {
    /// The leaderboard's density scaled to `net` (its drivable lane length), with
    /// half as many pedestrians as vehicles: what `eval` drives in unless told
    /// otherwise.
    pub fn leaderboard_density(net: &Net) -> TrafficConfig {
        let km = crate::net::NetInfo::of(net).drivable_km;
        let vehicles = ((km * VEHICLES_PER_LANE_KM).round() as usize).min(MAX_DEFAULT_VEHICLES);
        TrafficConfig {
            vehicles,
            pedestrians: vehicles / 2,
        }
    }
}

/// How an episode runs.
#[derive(Clone, Debug)]
pub struct EpisodeConfig {
    pub net_path: PathBuf,
    /// SUMO's `--seed` and the demand's seed (mixed with the route index).
    pub seed: u64,
    /// `None`: an empty town.
    pub traffic: Option<TrafficConfig>,
    pub ego: EgoSpec,
    /// Watch it in sumo-gui.
    pub gui: bool,
    /// Where the episode's SUMO inputs are written.
    pub work_dir: PathBuf,
    /// More SUMO route files (e.g. parked or stopped vehicles a scenario needs).
    pub extra_routes: Vec<PathBuf>,
    /// SUMO additional files (e.g. traffic-light programs a scenario pins).
    pub additional: Vec<PathBuf>,
    /// Log a progress line (game time, route completion, speed) every this many
    /// seconds of game time; `None` for none.
    pub progress_every_s: Option<f64>,
    /// The net's scene and sensor rig, shared between episodes; built for the episode
    /// when an agent or observer needs sensors and none is given.
    pub sensing: Option<Arc<Sensing>>,
    /// Set from another thread to end the episode before its next tick: it then
    /// returns [`EpisodeError::Stopped`] and makes no record (a host stopping a batch
    /// on Ctrl-C, a stepped episode whose controller let go).
    pub stop: Option<Arc<AtomicBool>>,
    /// SUMO in a process group of its own (see [`SumoConfig::own_process_group`]):
    /// for a host that handles Ctrl-C itself, with [`stop`](Self::stop).
    pub own_process_group: bool,
}

impl EpisodeConfig {
    /// An empty town (no traffic), seed 0, the default ego, no GUI, no extra files.
    pub fn new(net_path: PathBuf, work_dir: PathBuf) -> Self {
        Self {
            net_path,
            seed: 0,
            traffic: None,
            ego: EgoSpec::default(),
            gui: false,
            work_dir,
            extra_routes: Vec::new(),
            additional: Vec::new(),
            progress_every_s: None,
            sensing: None,
            stop: None,
            own_process_group: false,
        }
    }

    /// Whether [`stop`](Self::stop) is set.
    pub fn stopped(&self) -> bool {
        self.stop.as_ref().is_some_and(|s| s.load(Ordering::SeqCst))
    }
}

/// Wall time an episode spent in each stage of its ticks (the closed loop's cost, as
/// `bench loop` reports it). A tick's stages add up to the tick: `other` is what is
/// left (the route planner, logging, the loop itself).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes {
    /// Ticks driven.
    pub ticks: u64,
    /// Building the tick's message, SUMO's step and the reply (TraCI round trip).
    pub sumo_traci: Duration,
    /// The world snapshot from the subscription results.
    pub snapshot: Duration,
    /// The leaderboard criteria.
    pub criteria: Duration,
    /// Synthesising the sensors (LiDAR, BEV, camera) for the agent or observer.
    pub sensors: Duration,
    /// The model's forward passes inside the agent ([`Agent::inference_time`]).
    pub model: Duration,
    /// The rest of the agent's step (a neural agent's controller; the expert's
    /// planning and controller).
    pub agent: Duration,
    /// The observer (recordings, the training-data log).
    pub observer: Duration,
    /// The vehicle model and the route progress.
    pub vehicle_model: Duration,
    /// The whole ticks.
    pub total: Duration,
}

impl StageTimes {
    /// The stages with their names, `other` last (what the named ones leave of
    /// `total`).
    pub fn stages(&self) -> [(&'static str, Duration); 9] {
        let named = self.sumo_traci
            + self.snapshot
            + self.criteria
            + self.sensors
            + self.model
            + self.agent
            + self.observer
            + self.vehicle_model;
        [
            ("sumo_traci", self.sumo_traci),
            ("snapshot", self.snapshot),
            ("criteria", self.criteria),
            ("sensors", self.sensors),
            ("model", self.model),
            ("agent", self.agent),
            ("observer", self.observer),
            ("vehicle_model", self.vehicle_model),
            ("other", self.total.saturating_sub(named)),
        ]
    }

    /// Both episodes' times.
    pub fn add(&mut self, o: &StageTimes) {
        self.ticks += o.ticks;
        self.sumo_traci += o.sumo_traci;
        self.snapshot += o.snapshot;
        self.criteria += o.criteria;
        self.sensors += o.sensors;
        self.model += o.model;
        self.agent += o.agent;
        self.observer += o.observer;
        self.vehicle_model += o.vehicle_model;
        self.total += o.total;
    }
}

/// What an episode produced.
#[derive(Clone, Debug)]
pub struct EpisodeOutcome {
    pub record: RouteRecord,
    /// The ego's centre, every tick.
    pub driven: Vec<Point2>,
    pub infractions: Vec<Infraction>,
    /// Ticks the agent failed on (the ego braked instead).
    pub agent_errors: usize,
    /// Each scripted event and the state it ended in (`Pending` or `Skipped`: it
    /// never happened).
    pub events: Vec<(ScenarioSpec, EventState)>,
    /// Where the ticks' wall time went.
    pub stages: StageTimes,
}

/// What keeps an episode from starting at all (a crash mid-route is a record, not this).
#[derive(Debug, thiserror::Error)]
pub enum EpisodeError {
    #[error("writing the episode's SUMO inputs in {dir}")]
    Io { dir: String, source: std::io::Error },
    #[error(transparent)]
    Demand(#[from] crate::scenario::DemandError),
    #[error(transparent)]
    Events(#[from] crate::scenario::events::PlaceError),
    /// SUMO did not start, refused the net or the episode's inputs, or died before
    /// the first tick: a failure of the environment, not of the agent, so no record.
    #[error("SUMO could not start the episode{}", output_suffix(.output))]
    Sumo { source: TraciError, output: String },
    /// [`EpisodeConfig::stop`] was set: the episode ended early and has no record.
    #[error("the episode was stopped before its route ended")]
    Stopped,
}

fn output_suffix(output: &str) -> String {
    if output.trim().is_empty() {
        String::new()
    } else {
        format!("; its last output:\n{output}")
    }
}

/// The seed of route `index`'s demand and sensors in a run seeded `seed`.
pub fn route_seed(seed: u64, index: usize) -> u64 {
    seed.wrapping_mul(1_000_003).wrapping_add(index as u64)
}

/// Drive `plan` (route `spec`, record `index`) with `agent`, with the scripted `events`.
///
/// A SUMO that dies mid-route gives a record with status "Failed - Simulation
/// crashed" and the route completion reached so far; one that cannot start the
/// episode (no SUMO, a net it refuses) is an [`EpisodeError::Sumo`] and no record.
pub async fn run_episode(
    net: &Net,
    spec: &RouteSpec,
    plan: &PlannedRoute,
    agent: &mut dyn Agent,
    cfg: &EpisodeConfig,
    index: usize,
    events: &[ScenarioSpec],
) -> Result<EpisodeOutcome, EpisodeError> {
    run_episode_observed(net, spec, plan, agent, cfg, index, events, &mut NoObserver).await
}

/// [`run_episode`] with an observer that sees every tick.
#[allow(clippy::too_many_arguments)]
pub async fn run_episode_observed(
    net: &Net,
    spec: &RouteSpec,
    plan: &PlannedRoute,
    agent: &mut dyn Agent,
    cfg: &EpisodeConfig,
    index: usize,
    events: &[ScenarioSpec],
    observer: &mut dyn TickObserver,
) -> Result<EpisodeOutcome, EpisodeError> {
    let wall = Instant::now();
    let mut episode = Episode::new(net, plan, cfg, index, events)?;
    let sumo_cfg = episode.sumo_config()?;
    let failure = episode.drive(&sumo_cfg, agent, observer).await?;
    let outcome = episode.finish(spec, Seconds(wall.elapsed().as_secs_f64()), failure);
    observer.on_finish(&outcome.record);
    Ok(outcome)
}

/// One route being driven: what the episode keeps from start to finish. Its steps are
/// the methods, in order: [`sumo_config`](Self::sumo_config) (write SUMO's inputs),
/// [`drive`](Self::drive) (start SUMO, insert the ego, subscribe, clear the spawn
/// point, then tick until the route ends), [`finish`](Self::finish) (the record).
pub struct Episode<'a> {
    net: &'a Net,
    plan: &'a PlannedRoute,
    cfg: &'a EpisodeConfig,
    index: usize,
    route_seed: u64,
    ego: EgoLink,
    criteria: RouteCriteria<'a>,
    events: EventRunner,
    /// The ego's centre, every tick.
    driven: Vec<Point2>,
    /// Ticks the agent failed on.
    agent_errors: usize,
    /// The last time a fallback controller drove (see [`AgentOutput::fallback`]), s.
    last_fallback: Option<f64>,
    /// Red lights run within [`FALLBACK_BLAME_S`] of a fallback's control.
    fallback_red_lights: usize,
    stages: StageTimes,
}

/// A red light run this long after a fallback controller last drove is the
/// fallback's, seconds: the creep drives 1.5 s at a walking pace, and the stop-line
/// test fires when the ego's front has crossed, which can be after the creep let go
/// (the model then drives on from beyond the line).
pub const FALLBACK_BLAME_S: f64 = 3.0;

/// SUMO running with the ego in it, between two ticks.
struct Live {
    sumo: Sumo,
    c: Client,
    /// The vehicle model's state of the ego.
    state: EgoState,
    /// Simulation time of the world SUMO holds now, seconds.
    time: f64,
    /// Index of the dense route point the ego has reached.
    progress: usize,
}

/// What the tick loop needs besides the episode: the agent, its route, the observer
/// and the sensors.
struct Driver<'d> {
    agent: &'d mut dyn Agent,
    observer: &'d mut dyn TickObserver,
    sensing: Option<&'d Sensing>,
    planner: RoutePlanner,
    route: RouteContext<'d>,
}

/// How a tick ended.
enum Tick {
    /// Drive on.
    Next,
    /// The criteria ended the route.
    Done,
}

impl<'a> Episode<'a> {
    /// An episode of route `index` of a run configured by `cfg`; places the scripted
    /// events on the route (no SUMO yet).
    pub fn new(
        net: &'a Net,
        plan: &'a PlannedRoute,
        cfg: &'a EpisodeConfig,
        index: usize,
        events: &[ScenarioSpec],
    ) -> Result<Episode<'a>, EpisodeError> {
        Ok(Episode {
            net,
            plan,
            cfg,
            index,
            route_seed: route_seed(cfg.seed, index),
            ego: EgoLink {
                id: EGO_ID.to_string(),
                length: Meters(cfg.ego.length),
                match_threshold_m: EGO_MATCH_THRESHOLD_M,
            },
            criteria: RouteCriteria::new(net, plan),
            events: EventRunner::new(net, plan, events)?,
            driven: Vec::new(),
            agent_errors: 0,
            last_fallback: None,
            fallback_red_lights: 0,
            stages: StageTimes::default(),
        })
    }

    /// Write the episode's SUMO inputs (the ego's vehicle type, the background demand)
    /// into the work folder; the SUMO configuration that runs them.
    pub fn sumo_config(&self) -> Result<SumoConfig, EpisodeError> {
        let cfg = self.cfg;
        let io = |source| EpisodeError::Io {
            dir: cfg.work_dir.display().to_string(),
            source,
        };
        std::fs::create_dir_all(&cfg.work_dir).map_err(io)?;
        let mut sumo_cfg = SumoConfig::new(&cfg.net_path);
        sumo_cfg.seed = cfg.seed;
        sumo_cfg.gui = cfg.gui;
        sumo_cfg.own_process_group = cfg.own_process_group;
        let ego_file = cfg.work_dir.join("ego.rou.xml");
        std::fs::write(
            &ego_file,
            format!(
                // decel/emergencyDecel: SUMO's followers keep gaps for how hard a leader
                // may brake, and the ego brakes as hard as its vehicle model allows.
                "<routes>\n  <vType id=\"{EGO_TYPE}\" vClass=\"passenger\" length=\"{}\" width=\"{}\" height=\"{}\" decel=\"8\" emergencyDecel=\"9\" color=\"1,0,0\"/>\n</routes>\n",
                cfg.ego.length, cfg.ego.width, cfg.ego.height
            ),
        )
        .map_err(io)?;
        sumo_cfg.routes.push(ego_file);
        if let Some(t) = &cfg.traffic {
            let demand = DemandConfig {
                vehicles: t.vehicles,
                pedestrians: t.pedestrians,
                duration_s: self.criteria.timeout().0 + 60.0,
                seed: self.route_seed,
                ..DemandConfig::default()
            };
            let edges = DemandEdges::from_net(self.net);
            let demand = if edges.walk.is_empty() {
                DemandConfig {
                    pedestrians: 0,
                    ..demand
                }
            } else {
                demand
            };
            let path = cfg.work_dir.join("demand.rou.xml");
            std::fs::write(&path, demand_xml(&edges, &demand)?).map_err(io)?;
            sumo_cfg.routes.push(path);
        }
        sumo_cfg.routes.extend(cfg.extra_routes.iter().cloned());
        sumo_cfg.additional.extend(cfg.additional.iter().cloned());
        // tat-sumo decides collisions itself; SUMO must not teleport or remove anyone for
        // a collision. Jams of SUMO's own traffic dissolve after 90 s (SUMO's default is
        // 300 s, longer than the 180 s after which an ego stuck behind one is "blocked").
        sumo_cfg.extra_args = [
            "--collision.action",
            "warn",
            "--ignore-route-errors",
            "true",
            "--no-warnings",
            "true",
            "--time-to-teleport",
            "90",
            // The sublane model: SUMO's drivers see the ego's real lateral position (it
            // is rarely on a lane's centre line) instead of a whole lane, and change
            // lanes gradually, as CARLA's SUMO co-simulation runs it (it uses 0.25 m).
            "--lateral-resolution",
            "0.8",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        if cfg.gui {
            sumo_cfg
                .extra_args
                .extend(["--start".to_string(), "true".to_string()]);
        }
        Ok(sumo_cfg)
    }

    /// The sensors' scene and rig: the configured one, or one built for this net
    /// when the agent or the observer asks for rendered sensors.
    fn sensing(&self, agent: &dyn Agent, observer: &dyn TickObserver) -> Option<Arc<Sensing>> {
        match &self.cfg.sensing {
            Some(s) => Some(s.clone()),
            None if agent.sensors().any_rendered() || observer.wants(0).any_rendered() => {
                tracing::info!(net = %self.cfg.net_path.display(), "building the net's scene for the sensors");
                Some(Arc::new(Sensing::new(
                    self.net,
                    &Default::default(),
                    agent.rig().unwrap_or_default(),
                )))
            }
            None => None,
        }
    }

    /// Start SUMO, insert the ego at the route's start, subscribe, clear its spawn
    /// point, then tick until the route ends. Returns the failure that ended the
    /// route, if any (SUMO dying mid-route is one: the route's record says so); an
    /// error when SUMO could not get the ego to its first tick (nothing was driven),
    /// or [`EpisodeError::Stopped`] when [`EpisodeConfig::stop`] was set (checked
    /// before every tick, and after a failure: a SUMO killed with its host's
    /// Ctrl-C is no crash of the route). SUMO is killed and reaped on return.
    pub async fn drive(
        &mut self,
        sumo_cfg: &SumoConfig,
        agent: &mut dyn Agent,
        observer: &mut dyn TickObserver,
    ) -> Result<Option<RouteStatus>, EpisodeError> {
        if self.cfg.stopped() {
            return Err(EpisodeError::Stopped);
        }
        let sensing = self.sensing(agent, observer);
        let (sumo, c) = Sumo::start(sumo_cfg)
            .await
            .map_err(|source| EpisodeError::Sumo {
                source,
                output: String::new(),
            })?;
        let sparse = sparse_plan(self.plan, self.net);
        // A planned route has at least one dense point, so its sparse plan is never empty.
        let Some(planner) = RoutePlanner::transfuser(sparse.clone()) else {
            return Ok(Some(RouteStatus::Failed));
        };
        let first = self.plan.dense[0];
        let mut live = Live {
            sumo,
            c,
            state: EgoState::at_rest(Pose2::new(first.p.x, first.p.y, first.yaw)),
            time: 2.0 * STEP_LENGTH_S,
            progress: 0,
        };
        if let Err(source) = self.enter(&mut live).await {
            return Err(EpisodeError::Sumo {
                source,
                output: live.sumo.output_tail(),
            });
        }
        let route = RouteContext {
            net: self.net,
            route: self.plan,
            plan: &sparse,
        };
        agent.reset(&route);
        let mut driver = Driver {
            agent,
            observer,
            sensing: sensing.as_deref(),
            planner,
            route,
        };
        let max_ticks = ((self.criteria.timeout().0 + 10.0) / STEP_LENGTH_S) as u64;
        // None: the ticks ran out; Some(failure or none): the route ended.
        let mut ended = None;
        let mut stopped = false;
        for tick in 0..max_ticks {
            if self.cfg.stopped() {
                stopped = true;
                break;
            }
            match self.tick(&mut live, &mut driver, tick).await {
                Ok(Tick::Next) => continue,
                Ok(Tick::Done) => ended = Some(None),
                Err(e) if self.cfg.stopped() => {
                    tracing::debug!(error = %e, "SUMO failed after the episode was stopped");
                    stopped = true;
                }
                Err(e) => ended = Some(crashed(e, &live.sumo)),
            }
            break;
        }
        // The agent's step holds its model's forwards: split them out.
        let model = driver.agent.inference_time();
        self.stages.model = model.min(self.stages.agent);
        self.stages.agent = self.stages.agent.saturating_sub(model);
        if ended.is_none() && !stopped {
            let _ = live.c.close().await;
        }
        // Killed and waited for here, so no SUMO outlives its episode, not even as a
        // zombie in a host that runs many (a Python process stepping episodes).
        let _ = live.sumo.kill().await;
        match ended {
            _ if stopped => Err(EpisodeError::Stopped),
            Some(failure) => Ok(failure),
            None => Ok(None),
        }
    }

    /// Insert the ego, subscribe to the lights, place it and step, subscribe to its
    /// context, and clear its spawn point: SUMO then holds the world of tick 0 (two
    /// steps in).
    async fn enter(&self, live: &mut Live) -> Result<(), TraciError> {
        let c = &mut live.c;
        let ego_edge = &self
            .net
            .edge(self.net.lane(self.plan.steps[0].lane).edge)
            .id;
        self.ego.insert(c, ego_edge, Some(EGO_TYPE)).await?;
        EgoLink::subscribe_lights(c).await?;
        // Place the ego, step once, then subscribe around it (it must be in the net).
        self.ego.place_and_step(c, &live.state.pose).await?;
        self.ego
            .subscribe_context(
                c,
                CONTEXT_RANGE_M,
                &CONTEXT_VARS_VEHICLE,
                &CONTEXT_VARS_PERSON,
            )
            .await?;
        self.ego.place_and_step(c, &live.state.pose).await?;
        let removed = self
            .ego
            .clear_spawn(c, &live.state.pose, SPAWN_CLEARANCE_M)
            .await?;
        if !removed.is_empty() {
            tracing::debug!(?removed, "cleared the ego's spawn point");
        }
        Ok(())
    }

    /// One tick: read the world SUMO left, score it, let the agent decide, move the
    /// ego with the vehicle model, and send its placement, the scripted events'
    /// commands and the step in one message.
    async fn tick(
        &mut self,
        live: &mut Live,
        d: &mut Driver<'_>,
        tick: u64,
    ) -> Result<Tick, TraciError> {
        let (plan, cfg) = (self.plan, self.cfg);
        let state = &mut live.state;
        let ego = Ego {
            pose: state.pose,
            speed: state.speed,
            length: cfg.ego.length,
            width: cfg.ego.width,
            height: cfg.ego.height,
        };
        let time = live.time;
        let t_start = Instant::now();
        let world = world_from_subscriptions(Seconds(time), EGO_ID, ego, live.c.subscriptions());
        self.driven.push(state.pose.position());
        let t = Instant::now();
        self.stages.snapshot += t - t_start;
        let outcome = self.criteria.tick(&world);
        self.stages.criteria += t.elapsed();
        d.observer.on_criteria(&self.criteria);
        if let Some(every) = cfg.progress_every_s {
            if ((time / STEP_LENGTH_S).round() as u64)
                .is_multiple_of((every / STEP_LENGTH_S).round().max(1.0) as u64)
            {
                tracing::info!(
                    "route {}: {:.0} s, RC {:.1} %, {:.1} m/s, {} infractions",
                    plan.id,
                    time,
                    self.criteria.route_completion().0,
                    state.speed,
                    self.criteria.infractions().len()
                );
            }
        }
        for inf in &outcome.infractions {
            log_infraction(&world, inf);
            let blamed = self
                .last_fallback
                .is_some_and(|t| time - t <= FALLBACK_BLAME_S + 1e-9);
            if inf.kind == InfractionKind::RedLight && blamed {
                self.fallback_red_lights += 1;
                tracing::info!(route = %plan.id, "the red light was run by the fallback controller");
            }
        }
        if outcome.terminate.is_some() {
            return Ok(Tick::Done);
        }
        let (target, command) = d.planner.run_step_ego(&state.pose);
        let want = d.agent.sensors_for(&world).union(d.observer.wants(tick));
        let seed = sensor_seed(self.route_seed, tick);
        let t = Instant::now();
        let observation = match d.sensing {
            Some(s) if want.any_rendered() => Some(s.observe(&world, want, seed)),
            _ => None,
        };
        self.stages.sensors += t.elapsed();
        let input = AgentInput {
            time: Seconds(time),
            speed: MetersPerSecond(state.speed),
            target,
            command,
            world: &world,
            route: d.route,
            observation: observation.as_ref(),
        };
        let t = Instant::now();
        let output = match d.agent.run_step(&input) {
            Ok(out) => Some(out),
            Err(e) => {
                self.agent_errors += 1;
                tracing::warn!(error = %e, "agent failed; braking");
                None
            }
        };
        self.stages.agent += t.elapsed();
        if output.as_ref().is_some_and(|o| o.fallback) {
            self.last_fallback = Some(time);
        }
        let control = output.as_ref().map_or(Control::STOP, |o| o.control);
        let t = Instant::now();
        d.observer.on_tick(&TickView {
            tick,
            world: &world,
            target,
            command,
            control,
            output: output.as_ref(),
            observation: observation.as_ref(),
            plan,
            progress: live.progress,
            sensor_seed: seed,
        });
        let t_vehicle = Instant::now();
        self.stages.observer += t_vehicle - t;
        KinematicBicycle::default().step(state, &control, Seconds(STEP_LENGTH_S));
        live.progress = route_progress(plan, live.progress, state.pose.position());
        let t = Instant::now();
        self.stages.vehicle_model += t - t_vehicle;
        let mut b = live.c.batch();
        self.ego.place(&mut b, &state.pose);
        let scripted = self.events.tick(&mut b, plan.dense[live.progress].s, time);
        b.step();
        let mut reply = b.send().await?;
        for h in scripted {
            if let Err(e) = reply.get(h) {
                tracing::debug!(error = %e, "a scripted event's command was refused");
            }
        }
        self.stages.sumo_traci += t.elapsed();
        self.stages.total += t_start.elapsed();
        self.stages.ticks += 1;
        live.time += STEP_LENGTH_S;
        Ok(Tick::Next)
    }

    /// The route's record and what the episode collected.
    pub fn finish(
        self,
        spec: &RouteSpec,
        duration_system: Seconds,
        failure: Option<RouteStatus>,
    ) -> EpisodeOutcome {
        let mut record = self.criteria.clone().finish(FinishInfo {
            index: self.index,
            route_length: Meters(spec.keypoint_length()),
            duration_system,
            failure: failure.clone(),
        });
        record.meta.fallback_red_lights = self.fallback_red_lights;
        if let Some(f) = failure {
            tracing::warn!(route = %spec.id, status = f.as_str(), "route ended by a failure");
        }
        EpisodeOutcome {
            infractions: self.criteria.infractions().to_vec(),
            record,
            driven: self.driven,
            agent_errors: self.agent_errors,
            stages: self.stages,
            events: self
                .events
                .events()
                .iter()
                .map(|e| (e.spec, e.state))
                .collect(),
        }
    }
}

/// SUMO failed mid-route: log its output's tail; the route's record says it crashed.
fn crashed(e: TraciError, sumo: &Sumo) -> Option<RouteStatus> {
    tracing::warn!(error = %e, sumo_output = %sumo.output_tail(), "SUMO failed mid-route");
    Some(RouteStatus::SimulationCrashed)
}

/// Who was where when an infraction happened, for people reading logs
/// (`TAT_SUMO_LOG=debug`).
fn log_infraction(world: &World, inf: &Infraction) {
    let near: Vec<String> = world
        .actors
        .iter()
        .filter(|a| (a.pose.position() - world.ego.pose.position()).norm() < 8.0)
        .map(|a| {
            let rel = world.ego.pose.world_to_ego(a.pose.position());
            format!(
                "{} at ({:.1}, {:.1}) ego frame, {:.1} m/s, heading {:.0} deg rel",
                a.id,
                rel.x,
                rel.y,
                a.speed,
                crate::units::Radians(a.pose.yaw - world.ego.pose.yaw)
                    .wrapped()
                    .degrees()
            )
        })
        .collect();
    tracing::debug!(time = world.time.0, ego_speed = world.ego.speed, kind = inf.kind.key(), message = %inf.message, near = ?near, "infraction");
}

/// Index of the dense-route point nearest to `p`, searched a little ahead of the last
/// one (progress never goes back).
fn route_progress(plan: &PlannedRoute, last: usize, p: Point2) -> usize {
    let end = (last + PROGRESS_WINDOW).min(plan.dense.len());
    (last..end)
        .min_by(|&a, &b| {
            let (da, db) = ((plan.dense[a].p - p).norm(), (plan.dense[b].p - p).norm());
            da.total_cmp(&db).then(a.cmp(&b))
        })
        .unwrap_or(last)
}

/// Dense points (about a metre each) searched ahead for the ego's route progress.
const PROGRESS_WINDOW: usize = 30;
