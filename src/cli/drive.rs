//! `tat-sumo run`, `tat-sumo eval`, `tat-sumo merge`: driving routes and scoring them.

use super::net::resolve_net;
use crate::agent::{AgentKind, AgentSpec};
use crate::draw::{RecordConfig, Recording};
use crate::eval::batch::{merge_runs, run_batch, run_batch_observed, BatchConfig, Shard};
use crate::net::{Net, NetInfo};
use crate::scenario::{Coords, RouteFile};
use crate::sensors::{SceneConfig, Sensing, SensorRig};
use crate::sim::TrafficConfig;
use crate::sim::{NoObserver, TickObserver};
use anyhow::{bail, Context};
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

/// The agent of `run` and `eval`.
#[derive(Debug, Args)]
pub struct AgentArgs {
    /// The agent: a trained model — `tat` (the shipped TAT-CT, `models/tat-ct`),
    /// `tat-ct`, `tat-rt`, `tet`, `gru` (the shipped GRU baseline, `models/gru`),
    /// `cilrs` — or `expert` (the privileged rule-based driver).
    #[arg(long, value_enum, default_value_t = AgentKind::Tat)]
    pub agent: AgentKind,
    /// The model directory of a neural agent (default: `models/<agent>`).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Neural agents without the creep controller (Transfuser 2022's: after 55 s
    /// at a standstill, 1.5 s at 4 m/s unless the LiDAR sees an obstacle just
    /// ahead); TAT.md's PID alone.
    #[arg(long)]
    pub no_creep: bool,
}

impl AgentArgs {
    fn spec(&self) -> AgentSpec {
        AgentSpec {
            kind: self.agent,
            model: self.model.clone(),
            creep: !self.no_creep,
        }
    }
}

/// Arguments shared by `run`, `eval` and `collect`: the episode, not the agent.
#[derive(Debug, Args)]
pub struct DriveArgs {
    /// Seed of SUMO and of the background traffic.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The route file is in CARLA world coordinates (netOffset and flipped y applied).
    #[arg(long)]
    pub carla_coords: bool,
    /// Background vehicles (default: the leaderboard's density, scaled to the net).
    #[arg(long)]
    pub vehicles: Option<usize>,
    /// Pedestrians (default: half the vehicles).
    #[arg(long)]
    pub pedestrians: Option<usize>,
    /// No background traffic at all.
    #[arg(long)]
    pub no_traffic: bool,
    /// Scripted events (pedestrian stepping out, red-light runner, hard-braking leader,
    /// oncoming traffic on an unprotected left) placed per km on routes whose file pins
    /// none; 0 for none.
    #[arg(long, default_value_t = 4.0, value_parser = super::finite_non_negative)]
    pub events_per_km: f64,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// A town name (`town05`) or a path to a `.net.xml`.
    #[arg(long, default_value = "town05")]
    pub net: String,
    /// The route to drive (default: the first of the file).
    #[arg(long)]
    pub route: Option<String>,
    /// The route file (default: `routes/<net>_short.xml`).
    #[arg(long)]
    pub routes: Option<PathBuf>,
    /// Output directory (default: `out/run-<net>-<route>`); a run replaces the results
    /// a previous run left there.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Watch it in sumo-gui.
    #[arg(long)]
    pub gui: bool,
    /// Record the drive into DIR: camera, BEV and top-down PNGs per tick and `run.gif`.
    #[arg(long, value_name = "DIR")]
    pub record: Option<PathBuf>,
    /// Record every this many ticks (1 = every 0.05 s).
    #[arg(long, default_value_t = 1, value_name = "TICKS", value_parser = clap::value_parser!(u64).range(1..))]
    pub record_every: u64,
    /// Height of the recording's GIF, pixels (camera | BEV | top-down side by side).
    #[arg(long, default_value_t = 256, value_name = "PX", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub record_gif_height: u32,
    #[command(flatten)]
    pub agent: AgentArgs,
    #[command(flatten)]
    pub drive: DriveArgs,
}

#[derive(Debug, Args)]
pub struct EvalArgs {
    /// The route file (leaderboard XML).
    #[arg(long)]
    pub routes: PathBuf,
    /// A town name or a path (default: the `town` of the file's first route).
    #[arg(long)]
    pub net: Option<String>,
    /// SUMO instances in parallel.
    #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
    pub jobs: usize,
    /// Continue a stopped run: routes already in OUT/results.json are skipped (refused
    /// when OUT was made from other inputs: route file, net, agent, model, seed,
    /// traffic, events, version).
    #[arg(long)]
    pub resume: bool,
    /// Replace the results already in OUT (without it, OUT with results is an error
    /// unless --resume).
    #[arg(long, conflicts_with = "resume")]
    pub force: bool,
    /// Run only this machine's share `I/N` of the routes (routes at positions i with i % N == I).
    #[arg(long)]
    pub shard: Option<String>,
    /// Only these route ids.
    #[arg(long = "route")]
    pub only: Vec<String>,
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub agent: AgentArgs,
    #[command(flatten)]
    pub drive: DriveArgs,
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Output directories of shards (each holding a results.json and the
    /// provenance.json of one run).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    #[arg(long)]
    pub out: PathBuf,
    /// Replace the results already in OUT.
    #[arg(long)]
    pub force: bool,
}

/// Background vehicles per kilometre of drivable lane: the leaderboard's 120
/// vehicles in Town05, spread over our town05's lanes.
const VEHICLES_PER_LANE_KM: f64 = 6.3;
/// The most background vehicles the default puts in any net (Town04's 200).
const MAX_DEFAULT_VEHICLES: usize = 200;

fn traffic(args: &DriveArgs, net: &Net) -> Option<TrafficConfig> {
    if args.no_traffic {
        return None;
    }
    let km = NetInfo::of(net).drivable_km;
    let vehicles = args.vehicles.unwrap_or_else(|| {
        ((km * VEHICLES_PER_LANE_KM).round() as usize).min(MAX_DEFAULT_VEHICLES)
    });
    let pedestrians = args.pedestrians.unwrap_or(vehicles / 2);
    Some(TrafficConfig {
        vehicles,
        pedestrians,
    })
}

pub(crate) fn batch_config(
    drive: &DriveArgs,
    routes: RouteFile,
    net_path: PathBuf,
    net: &Net,
    out: PathBuf,
    gui: bool,
) -> BatchConfig {
    let mut cfg = BatchConfig::new(routes, net_path, out);
    cfg.episode.seed = drive.seed;
    cfg.episode.traffic = traffic(drive, net);
    cfg.episode.gui = gui;
    cfg.events.per_km = drive.events_per_km;
    cfg
}

pub(crate) fn read_routes(path: &Path, net: &Net, carla: bool) -> anyhow::Result<RouteFile> {
    let coords = if carla {
        Coords::Carla {
            net_offset: crate::geom::Vector2::from(net.location.net_offset),
        }
    } else {
        Coords::Net
    };
    Ok(RouteFile::read(path, coords)?)
}

/// After each route: its line on the terminal and its picture in `out`.
fn report_route(
    out: &Path,
    rec: &crate::score::RouteRecord,
    ep: &crate::sim::EpisodeOutcome,
    plan: &crate::scenario::PlannedRoute,
    net: &Net,
) {
    print_record(rec);
    let marks: Vec<(crate::geom::Point2, &str)> = ep
        .infractions
        .iter()
        .map(|i| {
            (
                crate::geom::Point2::new(i.location[0], i.location[1]),
                i.kind.key(),
            )
        })
        .collect();
    let opts = crate::draw::RouteMapOptions {
        title: Some(format!(
            "{} DS {:.1} RC {:.1}",
            rec.route_id, rec.scores.score_composed.0, rec.scores.score_route.0
        )),
        ..Default::default()
    };
    let path = out.join(format!("route_{}.png", plan.id));
    if let Err(e) = crate::draw::render_route_png(net, plan, &ep.driven, &marks, &path, &opts) {
        tracing::warn!(error = %e, "could not write {}", path.display());
    }
}

fn print_record(r: &crate::score::RouteRecord) {
    println!(
        "route {}: {}  DS {:.2}  RC {:.2}  IS {:.3}  ({:.1} s game time, {:.1} s wall)",
        r.route_id,
        r.status.as_str(),
        r.scores.score_composed.0,
        r.scores.score_route.0,
        r.scores.score_penalty.0,
        r.meta.duration_game,
        r.meta.duration_system
    );
    for kind in crate::score::InfractionKind::ALL {
        for m in r.infractions.get(kind) {
            println!("    {}: {m}", kind.key());
        }
    }
}

pub fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let net_path = resolve_net(&args.net);
    let net = Net::from_file(&net_path)?;
    let routes_path = args
        .routes
        .clone()
        .unwrap_or_else(|| super::net::default_routes(&net_path));
    let routes = read_routes(&routes_path, &net, args.drive.carla_coords)
        .with_context(|| format!("no route file for --net {} (pass --routes FILE)", args.net))?;
    let route_id = args
        .route
        .clone()
        .unwrap_or_else(|| routes.routes[0].id.clone());
    if routes.get(&route_id).is_none() {
        bail!(
            "--route {route_id}: no such route in {}",
            routes_path.display()
        );
    }
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(format!("run-{}-{route_id}", super::net::town_of(&net_path)))
    });
    let make = crate::agent::factory(args.agent.spec())?;
    let mut cfg = batch_config(&args.drive, routes, net_path, &net, out.clone(), args.gui);
    cfg.only = vec![route_id];
    cfg.force = true;
    cfg.model = args.agent.spec().model_dir();
    cfg.episode.progress_every_s = Some(10.0);
    cfg.events.pinned = crate::scenario::events::read_scenarios(&routes_path)?;
    eprintln!(
        "driving route {} of {} with the {} agent ...",
        cfg.only[0],
        routes_path.display(),
        args.agent.agent
    );
    if args.record.is_some() {
        eprintln!(
            "building the scene of {} for the recording ...",
            cfg.net_path.display()
        );
        // The recording shows what the agent sees: its own rig when it has one.
        let rig = make().rig().unwrap_or_else(SensorRig::default);
        cfg.episode.sensing = Some(Arc::new(Sensing::new(&net, &SceneConfig::default(), rig)));
    }
    let record_errors = Arc::new(Mutex::new(Vec::new()));
    let every = args.record_every.max(1);
    let record_cfg = RecordConfig {
        every_ticks: every,
        // The GIF plays at about 10 frames a second of game time.
        gif_every: (2 / every).max(1),
        gif_height_px: args.record_gif_height,
        ..RecordConfig::default()
    };
    let make_observer = |_: usize, _: &crate::scenario::RouteSpec| -> Box<dyn TickObserver> {
        match (&args.record, &cfg.episode.sensing) {
            (Some(dir), Some(sensing)) => Box::new(
                Recording::new(dir, sensing.clone(), record_cfg.clone())
                    .with_error_sink(record_errors.clone()),
            ),
            _ => Box::new(NoObserver),
        }
    };
    let results = run_batch_observed(&cfg, &make, &make_observer, &|rec, ep, plan, net| {
        report_route(&out, rec, ep, plan, net)
    })?;
    println!("results: {}", out.join("results.json").display());
    if let Some(dir) = &args.record {
        if let Some(e) = record_errors
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .first()
        {
            bail!("the recording stopped: {e}");
        }
        println!(
            "recording: {} (run.gif, camera/, bev/, topdown/)",
            dir.display()
        );
    }
    Ok(if results.records.is_empty() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

pub fn eval(args: EvalArgs) -> anyhow::Result<ExitCode> {
    let (net_path, net, _) = super::routes::load(&args.routes, args.net.as_deref(), false)?;
    let routes = read_routes(&args.routes, &net, args.drive.carla_coords)?;
    let make = crate::agent::factory(args.agent.spec())?;
    let mut cfg = batch_config(&args.drive, routes, net_path, &net, args.out.clone(), false);
    cfg.jobs = args.jobs.max(1);
    cfg.resume = args.resume;
    cfg.force = args.force;
    cfg.model = args.agent.spec().model_dir();
    cfg.only = args.only.clone();
    cfg.shard = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(anyhow::Error::msg)?;
    cfg.events.pinned = crate::scenario::events::read_scenarios(&args.routes)?;
    let out = args.out.clone();
    let results = run_batch(&cfg, &make, &|rec, ep, plan, net| {
        report_route(&out, rec, ep, plan, net)
    })?;
    if let Some(g) = &results.global_record {
        println!(
            "{} routes: DS {:.2}  RC {:.2}  IS {:.3}",
            results.records.len(),
            g.scores.score_composed.0,
            g.scores.score_route.0,
            g.scores.score_penalty.0
        );
    }
    println!("results: {}", args.out.join("results.json").display());
    Ok(ExitCode::SUCCESS)
}

pub fn merge_dirs(args: MergeArgs) -> anyhow::Result<ExitCode> {
    let merged = merge_runs(&args.dirs, &args.out, args.force)?;
    println!(
        "{} records from {} parts: {}",
        merged.records.len(),
        args.dirs.len(),
        args.out.join("results.json").display()
    );
    Ok(ExitCode::SUCCESS)
}

#[derive(Debug, Args)]
pub struct RegressArgs {
    /// Scenario files or folders of them (`*.toml`).
    #[arg(required = true)]
    pub paths: Vec<PathBuf>,
    /// The agent every scenario runs with.
    #[arg(long, value_enum, default_value_t = AgentKind::Expert)]
    pub agent: AgentKind,
    /// The model directory of a neural agent (default: `models/<agent>`).
    #[arg(long)]
    pub model: Option<PathBuf>,
    /// Neural agents without the creep controller (Transfuser 2022's: after 55 s
    /// at a standstill, 1.5 s at 4 m/s unless the LiDAR sees an obstacle just
    /// ahead); TAT.md's PID alone.
    #[arg(long)]
    pub no_creep: bool,
    /// Scenarios in parallel.
    #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
    pub jobs: usize,
    /// Write JUnit XML here.
    #[arg(long)]
    pub junit: Option<PathBuf>,
}

pub fn regress(args: RegressArgs) -> anyhow::Result<ExitCode> {
    use crate::eval::regress::{collect, junit_xml, run_scenario, Scenario};
    let files = collect(&args.paths)?;
    anyhow::ensure!(
        !files.is_empty(),
        "no scenario files (*.toml) in {:?}",
        args.paths
    );
    let scenarios = files
        .iter()
        .map(|f| Scenario::read(f))
        .collect::<Result<Vec<_>, _>>()?;
    let make = crate::agent::factory(AgentSpec {
        kind: args.agent,
        model: args.model.clone(),
        creep: !args.no_creep,
    })?;
    let work =
        crate::provision::WorkDir::new("regress").context("creating a temporary directory")?;
    let root = crate::provision::project_root();
    let queue =
        std::sync::Mutex::new((0..scenarios.len()).collect::<std::collections::VecDeque<_>>());
    let results = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..args.jobs.max(1) {
            s.spawn(|| loop {
                let Some(i) = queue.lock().unwrap_or_else(|e| e.into_inner()).pop_front() else {
                    break;
                };
                let out = run_scenario(
                    &scenarios[i],
                    &root,
                    &make,
                    &work.path().join(format!("s{i}")),
                );
                results
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .push((i, out));
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    results.sort_by_key(|(i, _)| *i);
    let mut outcomes = Vec::new();
    for (_, r) in results {
        outcomes.push(r?);
    }
    println!(
        "{:<6} {:<48} {:>7} {:>7} {:>8}  details",
        "result", "scenario", "DS", "RC", "time_s"
    );
    for o in &outcomes {
        let r = &o.record;
        println!(
            "{:<6} {:<48} {:>7.2} {:>7.2} {:>8.1}  {}",
            if o.failures.is_empty() {
                "pass"
            } else {
                "FAIL"
            },
            o.scenario.name,
            r.scores.score_composed.0,
            r.scores.score_route.0,
            r.meta.duration_game,
            if o.failures.is_empty() {
                r.status.as_str().to_string()
            } else {
                o.failures.join("; ")
            }
        );
    }
    let failed = outcomes.iter().filter(|o| !o.failures.is_empty()).count();
    println!("{} passed, {} failed", outcomes.len() - failed, failed);
    if let Some(j) = &args.junit {
        std::fs::write(j, junit_xml(&outcomes))
            .with_context(|| format!("writing {}", j.display()))?;
    }
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
