//! `tat-sumo collect`: the expert drives route files; its frames are logged as a
//! dataset for training. With `--learner`, a learned agent drives and the expert
//! beside it labels the states it visits (DAgger; `agent::dagger`).

use super::drive::{batch_config, DriveArgs};
use crate::dataset::{
    read_frames, Dataset, DatasetIndex, FrameLogger, RouteEntry, WaypointTargets, FORMAT,
    FRAME_EVERY_TICKS,
};
use crate::eval::batch::run_batch_observed;
use crate::sensors::{SceneConfig, Sensing, SensorRig};
use crate::sim::TickObserver;
use anyhow::{bail, Context};
use clap::Args;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Arc, Mutex};
use std::time::Instant;

#[derive(Debug, Args)]
pub struct CollectArgs {
    /// Route files (leaderboard XML); each is driven on the net of its routes' town.
    #[arg(long, required = true, num_args = 1..)]
    pub routes: Vec<PathBuf>,
    /// The net for every file (default: each file's town).
    #[arg(long)]
    pub net: Option<String>,
    #[arg(long)]
    pub out: PathBuf,
    /// SUMO instances in parallel.
    #[arg(long, default_value_t = 1, value_parser = super::at_least_one)]
    pub jobs: usize,
    /// Continue a stopped collection: routes already logged are skipped.
    #[arg(long)]
    pub resume: bool,
    /// DAgger: this learned agent drives (the expert takes over when it is stuck or
    /// off the route), and the expert labels every frame; the frames' waypoints are
    /// the expert's plan.
    #[arg(long, value_enum)]
    pub learner: Option<crate::agent::AgentKind>,
    /// The learner's model directory (default: `models/<learner>`).
    #[arg(long, requires = "learner")]
    pub model: Option<PathBuf>,
    /// Only the first N routes of each file (a learner drives slower than the expert:
    /// DAgger's rounds on part of the routes).
    #[arg(long, value_parser = super::at_least_one)]
    pub first: Option<usize>,
    #[command(flatten)]
    pub drive: DriveArgs,
}

/// A route id as a file name.
fn file_name(id: &str) -> String {
    id.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A net path as the index keeps it: relative to the project root when inside it.
fn net_entry(path: &Path) -> String {
    let root = crate::provision::project_root();
    let abs = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let root = std::fs::canonicalize(&root).unwrap_or(root);
    abs.strip_prefix(&root)
        .map(|p| p.to_path_buf())
        .unwrap_or(abs)
        .display()
        .to_string()
}

pub fn collect(args: CollectArgs) -> anyhow::Result<ExitCode> {
    let wall = Instant::now();
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let scene_cfg = SceneConfig::default();
    let rig = SensorRig::default();
    let errors = Arc::new(Mutex::new(Vec::<String>::new()));
    let learner_spec = args.learner.map(|kind| crate::agent::AgentSpec {
        kind,
        model: args.model.clone(),
        ..crate::agent::AgentSpec::new(kind)
    });
    if learner_spec.as_ref().is_some_and(|s| !s.kind.is_neural()) {
        bail!("--learner expert: the learner is a trained model; the expert labels without it");
    }
    let learner = match &learner_spec {
        Some(spec) => Some(crate::agent::factory(spec.clone())?),
        None => None,
    };
    let (driver, waypoint_targets) = match &learner_spec {
        Some(s) => (format!("dagger-{}", s.kind), WaypointTargets::ExpertPlan),
        None => ("expert".to_string(), WaypointTargets::DrivenPath),
    };
    let mut entries = Vec::new();
    let mut stems = std::collections::BTreeSet::new();
    for routes_path in &args.routes {
        let (net_path, net, _) =
            super::routes::load(routes_path, args.net.as_deref(), args.drive.carla_coords)?;
        let routes = super::drive::read_routes(routes_path, &net, args.drive.carla_coords)?;
        let stem = routes_path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("routes")
            .to_string();
        if !stems.insert(stem.clone()) {
            bail!(
                "{}: two route files named {stem}; rename one",
                routes_path.display()
            );
        }
        let town = super::net::town_of(&net_path);
        eprintln!(
            "collecting {} ({} routes on {town}) ...",
            routes_path.display(),
            args.first
                .map_or(routes.routes.len(), |n| n.min(routes.routes.len()))
        );
        let sensing = Arc::new(Sensing::new(&net, &scene_cfg, rig.clone()));
        let frames_dir = args.out.join("frames").join(&stem);
        let mut cfg = batch_config(
            &args.drive,
            routes.clone(),
            net_path.clone(),
            &net,
            args.out.join("runs").join(&stem),
            false,
        );
        cfg.jobs = args.jobs.max(1);
        cfg.resume = args.resume;
        if let Some(n) = args.first {
            cfg.only = routes.routes.iter().take(n).map(|r| r.id.clone()).collect();
        }
        if args.resume {
            forget_routes_without_frames(&cfg.out_dir, &routes, &frames_dir)?;
        }
        // A collection without --resume makes the dataset anew.
        cfg.force = !args.resume;
        cfg.events.pinned = crate::scenario::events::read_scenarios(routes_path)?;
        if let Some(s) = &learner_spec {
            cfg = cfg.for_agent(s);
        }
        let make_observer =
            |_: usize, spec: &crate::scenario::RouteSpec| -> Box<dyn TickObserver> {
                let path = frames_dir.join(format!("{}.jsonl.gz", file_name(&spec.id)));
                Box::new(FrameLogger::new(
                    &spec.id,
                    path,
                    sensing.clone(),
                    errors.clone(),
                ))
            };
        let make_agent = || -> Box<dyn crate::agent::Agent> {
            let expert = crate::agent::expert::ExpertAgent::default();
            match &learner {
                Some(make) => Box::new(crate::agent::dagger::DaggerAgent::new(
                    make(),
                    expert,
                    Default::default(),
                )),
                None => Box::new(expert),
            }
        };
        let results = run_batch_observed(&cfg, &make_agent, &make_observer, &|rec, _, _, _| {
            eprintln!(
                "  route {}: {} RC {:.1} ({:.0} s game time)",
                rec.route_id,
                rec.status.as_str(),
                rec.scores.score_route.0,
                rec.meta.duration_game
            );
        })?;
        for rec in &results.records {
            let Some(spec) = routes.routes.get(rec.index) else {
                continue;
            };
            let file = Path::new("frames")
                .join(&stem)
                .join(format!("{}.jsonl.gz", file_name(&spec.id)));
            let full = args.out.join(&file);
            let frames = if full.exists() {
                read_frames(&full)?.len()
            } else {
                0
            };
            entries.push(RouteEntry {
                net: net_entry(&net_path),
                town: town.clone(),
                routes_file: routes_path.display().to_string(),
                route_id: spec.id.clone(),
                file: file.display().to_string(),
                frames,
                status: rec.status.as_str().to_string(),
            });
        }
        Dataset::write_index(
            &args.out,
            &DatasetIndex {
                format: FORMAT.to_string(),
                scene: scene_cfg.clone(),
                rig: rig.clone(),
                frame_every_ticks: FRAME_EVERY_TICKS,
                routes: entries.clone(),
                driver: driver.clone(),
                waypoint_targets,
            },
        )?;
    }
    let frames: usize = entries.iter().map(|e| e.frames).sum();
    println!(
        "{frames} frames from {} routes in {:.0} s: {}",
        entries.len(),
        wall.elapsed().as_secs_f64(),
        args.out.join("index.json").display()
    );
    let errors = errors.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(e) = errors.first() {
        bail!("{} frame logs failed; the first: {e}", errors.len());
    }
    Ok(ExitCode::SUCCESS)
}

/// Before a resumed collection: the routes of `run_dir/results.json` whose frames
/// file is gone (deleted, or never written) are taken out of it, so they are driven
/// and logged again instead of counting as done with 0 frames.
fn forget_routes_without_frames(
    run_dir: &Path,
    routes: &crate::scenario::RouteFile,
    frames_dir: &Path,
) -> anyhow::Result<()> {
    let path = run_dir.join("results.json");
    if !path.exists() {
        return Ok(());
    }
    let mut results = crate::score::Results::read(&path)?;
    let before = results.records.len();
    results.records.retain(|rec| {
        routes.routes.get(rec.index).is_some_and(|spec| {
            frames_dir
                .join(format!("{}.jsonl.gz", file_name(&spec.id)))
                .exists()
        })
    });
    if results.records.len() != before {
        eprintln!(
            "  {} routes of {} have no frames file: they are collected again",
            before - results.records.len(),
            path.display()
        );
        results.refresh();
        results.write(&path)?;
    }
    Ok(())
}
