//! One route driven by one agent in a fresh SUMO.

use super::events::EventRunner;
use super::observer::{sensor_seed, NoObserver, TickObserver, TickView};
use super::snapshot::{world_from_subscriptions, CONTEXT_VARS_PERSON, CONTEXT_VARS_VEHICLE};
use crate::agent::{Agent, AgentInput, RouteContext};
use crate::control::{Control, EgoState, KinematicBicycle};
use crate::geom::{Point2, Pose2};
use crate::net::Net;
use crate::scenario::events::ScenarioSpec;
use crate::scenario::route_planner::{sparse_plan, RoutePlanner};
use crate::scenario::{demand_xml, DemandConfig, DemandEdges, PlannedRoute, RouteSpec};
use crate::score::{FinishInfo, Infraction, RouteCriteria, RouteRecord, RouteStatus};
use crate::sensors::Sensing;
use crate::traci::constants::TL_RED_YELLOW_GREEN_STATE;
use crate::traci::subscription::{subscribe, subscribe_context, Domain};
use crate::traci::vehicle::{self, AddVehicle, KeepRoute, MoveToXY};
use crate::traci::{route, trafficlight, Sumo, SumoConfig, TraciError};
use crate::units::{Meters, Seconds};
use crate::world::Ego;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

/// SUMO step, seconds (20 Hz, as the leaderboard).
pub const STEP_LENGTH_S: f64 = 0.05;
/// The ego's SUMO id.
pub const EGO_ID: &str = "ego";
/// moveToXY match threshold for the ego, metres: SUMO searches lanes within this
/// radius at every placement, so it is kept small (the ego is on or near a lane).
pub const EGO_MATCH_THRESHOLD_M: f64 = 10.0;
/// Background vehicles closer than this to the ego when it appears are removed, metres.
pub const SPAWN_CLEARANCE_M: f64 = 25.0;
/// `vehicle.remove` reason: vaporized.
const REMOVE_VAPORIZED: i8 = 3;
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
        }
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
}

/// The seed of route `index`'s demand and sensors in a run seeded `seed`.
pub fn route_seed(seed: u64, index: usize) -> u64 {
    seed.wrapping_mul(1_000_003).wrapping_add(index as u64)
}

/// Drive `plan` (route `spec`, record `index`) with `agent`, with the scripted `events`.
///
/// A SUMO that fails to start or dies mid-route gives a record with status
/// "Failed - Simulation crashed" and the route completion reached so far.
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
    let mut runner = EventRunner::new(net, plan, events)?;
    let io = |source| EpisodeError::Io {
        dir: cfg.work_dir.display().to_string(),
        source,
    };
    std::fs::create_dir_all(&cfg.work_dir).map_err(io)?;
    let route_seed = route_seed(cfg.seed, index);
    let mut sumo_cfg = SumoConfig::new(&cfg.net_path);
    sumo_cfg.seed = cfg.seed;
    sumo_cfg.gui = cfg.gui;
    let ego_file = cfg.work_dir.join("ego.rou.xml");
    std::fs::write(
        &ego_file,
        format!(
            // decel/emergencyDecel: SUMO's followers keep gaps for how hard a leader
            // may brake, and the ego brakes as hard as its vehicle model allows.
            "<routes>\n  <vType id=\"tat_ego\" vClass=\"passenger\" length=\"{}\" width=\"{}\" height=\"{}\" decel=\"8\" emergencyDecel=\"9\" color=\"1,0,0\"/>\n</routes>\n",
            cfg.ego.length, cfg.ego.width, cfg.ego.height
        ),
    )
    .map_err(io)?;
    sumo_cfg.routes.push(ego_file);
    if let Some(t) = &cfg.traffic {
        let demand = DemandConfig {
            vehicles: t.vehicles,
            pedestrians: t.pedestrians,
            duration_s: crate::score::criteria::route_timeout(plan.length).0 + 60.0,
            seed: route_seed,
            ..DemandConfig::default()
        };
        let edges = DemandEdges::from_net(net);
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
        // The sublane model: SUMO's drivers see the ego's real lateral position (it is
        // rarely on a lane's centre line) instead of a whole lane, and change lanes
        // gradually, as CARLA's SUMO co-simulation runs it (it uses 0.25 m).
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

    let mut criteria = RouteCriteria::new(net, plan);
    let mut driven = Vec::new();
    let mut agent_errors = 0;
    let sensing = match &cfg.sensing {
        Some(s) => Some(s.clone()),
        None if agent.sensors().any_rendered() || observer.wants(0).any_rendered() => {
            tracing::info!(net = %cfg.net_path.display(), "building the net's scene for the sensors");
            Some(Arc::new(Sensing::new(
                net,
                &Default::default(),
                agent.rig().unwrap_or_default(),
            )))
        }
        None => None,
    };
    let mut watch = Watch {
        observer,
        sensing: sensing.as_deref(),
        route_seed,
    };
    let failure = drive(
        net,
        plan,
        agent,
        cfg,
        &sumo_cfg,
        &mut criteria,
        &mut runner,
        &mut driven,
        &mut agent_errors,
        &mut watch,
    )
    .await;
    let record = criteria.clone().finish(FinishInfo {
        index,
        route_length: Meters(spec.keypoint_length()),
        duration_system: Seconds(wall.elapsed().as_secs_f64()),
        failure: failure.clone(),
    });
    if let Some(f) = failure {
        tracing::warn!(route = %spec.id, status = f.as_str(), "route ended by a failure");
    }
    watch.observer.on_finish(&record);
    Ok(EpisodeOutcome {
        infractions: criteria.infractions().to_vec(),
        record,
        driven,
        agent_errors,
    })
}

/// The observer and what it needs to have sensors synthesised.
struct Watch<'a> {
    observer: &'a mut dyn TickObserver,
    sensing: Option<&'a Sensing>,
    route_seed: u64,
}

/// The tick loop; returns the failure that ended it, if any.
#[allow(clippy::too_many_arguments)]
async fn drive(
    net: &Net,
    plan: &PlannedRoute,
    agent: &mut dyn Agent,
    cfg: &EpisodeConfig,
    sumo_cfg: &SumoConfig,
    criteria: &mut RouteCriteria<'_>,
    events: &mut EventRunner,
    driven: &mut Vec<Point2>,
    agent_errors: &mut usize,
    watch: &mut Watch<'_>,
) -> Option<RouteStatus> {
    let crashed = |e: TraciError, sumo: Option<&mut Sumo>| {
        let tail = sumo.map(|s| s.output_tail()).unwrap_or_default();
        tracing::warn!(error = %e, sumo_output = %tail, "SUMO failed");
        Some(RouteStatus::SimulationCrashed)
    };
    let (mut sumo, mut c) = match Sumo::start(sumo_cfg).await {
        Ok(v) => v,
        Err(e) => return crashed(e, None),
    };
    let first = plan.dense[0];
    let mut state = EgoState::at_rest(Pose2::new(first.p.x, first.p.y, first.yaw));
    let ego_edge = net.edge(net.lane(plan.steps[0].lane).edge).id.clone();
    let setup = async {
        c.call(route::add("tat_ego_route", &[ego_edge.as_str()]))
            .await?;
        let mut add = AddVehicle::on_route("tat_ego_route");
        add.type_id = "tat_ego";
        add.depart_pos = "0";
        c.call(vehicle::add(EGO_ID, add)).await?;
        c.call(vehicle::set_speed_mode(EGO_ID, 0)).await?;
        c.call(vehicle::set_lane_change_mode(EGO_ID, 0)).await?;
        let tls = c.call(trafficlight::id_list()).await?;
        for t in &tls {
            c.call(subscribe(
                Domain::TRAFFIC_LIGHT,
                t,
                &[TL_RED_YELLOW_GREEN_STATE],
            ))
            .await?;
        }
        Ok::<_, TraciError>(())
    };
    if let Err(e) = setup.await {
        return crashed(e, Some(&mut sumo));
    }

    let sparse = sparse_plan(plan, net);
    // A planned route has at least one dense point, so its sparse plan is never empty.
    let Some(mut planner) = RoutePlanner::transfuser(sparse.clone()) else {
        return Some(RouteStatus::Failed);
    };
    let route_ctx = RouteContext {
        net,
        route: plan,
        plan: &sparse,
    };
    agent.reset(&route_ctx);
    let bicycle = KinematicBicycle::default();
    let length = cfg.ego.length;
    let place = |s: &EgoState| {
        let (front, nav) = s.pose.to_sumo_front(Meters(length));
        MoveToXY {
            match_threshold: EGO_MATCH_THRESHOLD_M,
            ..MoveToXY::new(front.x, front.y, nav.0, KeepRoute::EXACT)
        }
    };
    // Place the ego, step once, then subscribe around it (it must be in the net).
    let placed = async {
        let mut b = c.batch();
        b.push(vehicle::move_to_xy(EGO_ID, place(&state)));
        b.step();
        b.send().await?;
        c.call(subscribe_context(
            Domain::VEHICLE,
            EGO_ID,
            Domain::VEHICLE,
            CONTEXT_RANGE_M,
            &CONTEXT_VARS_VEHICLE,
        ))
        .await?;
        c.call(subscribe_context(
            Domain::VEHICLE,
            EGO_ID,
            Domain::PERSON,
            CONTEXT_RANGE_M,
            &CONTEXT_VARS_PERSON,
        ))
        .await?;
        let mut b = c.batch();
        b.push(vehicle::move_to_xy(EGO_ID, place(&state)));
        b.step();
        b.send().await?;
        Ok::<_, TraciError>(())
    };
    if let Err(e) = placed.await {
        return crashed(e, Some(&mut sumo));
    }
    // The ego appears in running traffic: clear the cars already too close to it (as
    // the leaderboard spawns the ego on a free spot), so nobody starts inside it or
    // rams it before it can move.
    let too_close: Vec<String> = c
        .subscriptions()
        .context(Domain::VEHICLE, EGO_ID, Domain::VEHICLE)
        .map(|ctx| {
            ctx.objects
                .iter()
                .filter(|(id, v)| {
                    id != EGO_ID
                        && v.point2(crate::traci::constants::VAR_POSITION)
                            .is_some_and(|p| (p - state.pose.position()).norm() < SPAWN_CLEARANCE_M)
                })
                .map(|(id, _)| id.clone())
                .collect()
        })
        .unwrap_or_default();
    if !too_close.is_empty() {
        tracing::debug!(removed = ?too_close, "cleared the ego's spawn point");
        let mut b = c.batch();
        for id in &too_close {
            b.push(vehicle::remove(id, REMOVE_VAPORIZED));
        }
        b.push(vehicle::move_to_xy(EGO_ID, place(&state)));
        b.step();
        if let Err(e) = b.send().await {
            return crashed(e, Some(&mut sumo));
        }
    }

    let mut time = 2.0 * STEP_LENGTH_S;
    let mut progress = 0usize;
    let max_ticks = ((criteria.timeout().0 + 10.0) / STEP_LENGTH_S) as usize;
    for tick in 0..max_ticks as u64 {
        let ego = Ego {
            pose: state.pose,
            speed: state.speed,
            length: cfg.ego.length,
            width: cfg.ego.width,
            height: cfg.ego.height,
        };
        let world = world_from_subscriptions(time, EGO_ID, ego, c.subscriptions());
        driven.push(state.pose.position());
        let outcome = criteria.tick(&world);
        if let Some(every) = cfg.progress_every_s {
            if ((time / STEP_LENGTH_S).round() as u64)
                .is_multiple_of((every / STEP_LENGTH_S).round().max(1.0) as u64)
            {
                tracing::info!(
                    "route {}: {:.0} s, RC {:.1} %, {:.1} m/s, {} infractions",
                    plan.id,
                    time,
                    criteria.route_completion().0,
                    state.speed,
                    criteria.infractions().len()
                );
            }
        }
        for inf in &outcome.infractions {
            // Who was where, for people reading logs (TAT_SUMO_LOG=debug).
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
            tracing::debug!(time, ego_speed = world.ego.speed, kind = inf.kind.key(), message = %inf.message, near = ?near, "infraction");
        }
        if outcome.terminate.is_some() {
            return None;
        }
        let (target, command) = planner.run_step_ego(&state.pose);
        let want = agent.sensors().union(watch.observer.wants(tick));
        let seed = sensor_seed(watch.route_seed, tick);
        let observation = match watch.sensing {
            Some(s) if want.any_rendered() => Some(s.observe(&world, want, seed)),
            _ => None,
        };
        let input = AgentInput {
            time,
            speed: state.speed,
            target,
            command,
            world: &world,
            route: route_ctx,
            observation: observation.as_ref(),
        };
        let output = match agent.run_step(&input) {
            Ok(out) => Some(out),
            Err(e) => {
                *agent_errors += 1;
                tracing::warn!(error = %e, "agent failed; braking");
                None
            }
        };
        let control = output.as_ref().map_or(Control::STOP, |o| o.control);
        watch.observer.on_tick(&TickView {
            tick,
            world: &world,
            target,
            command,
            control,
            output: output.as_ref(),
            observation: observation.as_ref(),
            plan,
            progress,
            sensor_seed: seed,
        });
        bicycle.step(&mut state, &control, Seconds(STEP_LENGTH_S));
        progress = route_progress(plan, progress, state.pose.position());
        let mut b = c.batch();
        b.push(vehicle::move_to_xy(EGO_ID, place(&state)));
        let scripted = events.tick(&mut b, plan.dense[progress].s, time);
        b.step();
        match b.send().await {
            Ok(mut reply) => {
                for h in scripted {
                    if let Err(e) = reply.get(h) {
                        tracing::debug!(error = %e, "a scripted event's command was refused");
                    }
                }
            }
            Err(e) => return crashed(e, Some(&mut sumo)),
        }
        time += STEP_LENGTH_S;
    }
    let _ = c.close().await;
    None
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
