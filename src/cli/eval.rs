//! `tat-sumo eval` and `tat-sumo merge`: route sets in parallel, resumable and
//! sharded, and joining the shards.

use super::drive::{batch_config, read_routes, report_route, AgentArgs, DriveArgs};
use crate::agent::Agent;
use crate::eval::batch::{merge_runs, run_batch, BatchConfig, Shard};
use crate::score::Results;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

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

/// The batch `eval` drives for these arguments: the route file read and planned
/// against its net, the traffic, the events; nothing driven yet.
pub(crate) fn prepare(args: &EvalArgs) -> anyhow::Result<BatchConfig> {
    let (net_path, net, _) = super::routes::load(&args.routes, args.net.as_deref(), false)?;
    let routes = read_routes(&args.routes, &net, args.drive.carla_coords)?;
    let mut cfg = batch_config(&args.drive, routes, net_path, &net, args.out.clone(), false)
        .for_agent(&args.agent.spec());
    cfg.jobs = args.jobs.max(1);
    cfg.resume = args.resume;
    cfg.force = args.force;
    cfg.only = args.only.clone();
    cfg.shard = args
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(anyhow::Error::msg)?;
    cfg.events.pinned = crate::scenario::events::read_scenarios(&args.routes)?;
    Ok(cfg)
}

pub fn eval(args: EvalArgs) -> anyhow::Result<ExitCode> {
    let make = crate::agent::factory(args.agent.spec())?;
    eval_with(&args, &make, args.agent.spec().model_dir(), None)?;
    Ok(ExitCode::SUCCESS)
}

/// `eval` with agents made by `make` instead of `--agent` (a Python host's agent;
/// `model` is the model folder its provenance names). With `stop`, SUMO runs in a
/// process group of its own and setting the flag ends the batch before its next tick
/// with nothing recorded for the routes in progress: for a host that turns Ctrl-C
/// into an exception instead of dying.
pub fn eval_with(
    args: &EvalArgs,
    make: &(dyn Fn() -> Box<dyn Agent> + Sync),
    model: Option<PathBuf>,
    stop: Option<Arc<AtomicBool>>,
) -> anyhow::Result<Results> {
    let mut cfg = prepare(args)?;
    cfg.model = model;
    cfg.episode.own_process_group = stop.is_some();
    cfg.episode.stop = stop;
    let out = args.out.clone();
    let results = run_batch(&cfg, make, &|rec, ep, plan, net| {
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
    Ok(results)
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
