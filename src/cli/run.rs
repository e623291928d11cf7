//! `tat-sumo run`: drive one route, score it, optionally record it.

use super::drive::{batch_config, read_routes, report_route, AgentArgs, DriveArgs};
use super::net::resolve_net;
use crate::draw::{RecordConfig, Recording};
use crate::eval::batch::run_batch_observed;
use crate::net::Net;
use crate::sensors::{SceneConfig, Sensing, SensorRig};
use crate::sim::{NoObserver, TickObserver};
use anyhow::{bail, Context};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::{Arc, Mutex};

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
    let mut cfg = batch_config(&args.drive, routes, net_path, &net, out.clone(), args.gui)
        .for_agent(&args.agent.spec());
    cfg.only = vec![route_id];
    cfg.force = true;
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
