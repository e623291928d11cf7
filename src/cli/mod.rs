//! The command line: clap definitions, each command's arguments validated into a
//! config before any work starts. Nothing else lives here.

pub mod bench;
pub mod collect;
pub mod compare;
pub mod dataset;
pub mod drive;
pub mod eval;
pub mod experiment;
pub mod net;
pub mod regress;
pub mod routes;
pub mod run;
pub mod train;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// tat-sumo: drive, sense and score end-to-end driving agents on SUMO.
#[derive(Debug, Parser)]
#[command(name = "tat-sumo", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Drive one route and score it (default: the first of `routes/<net>_short.xml`).
    Run(run::RunArgs),
    /// Drive a route set with N SUMO instances in parallel; resumable, shardable.
    Eval(eval::EvalArgs),
    /// Join shard outputs into one results.json.
    Merge(eval::MergeArgs),
    /// Two agents' evaluations paired by route and seed: means, differences, 95 % intervals.
    Compare(compare::CompareArgs),
    /// Run scenario files with expected outcomes; exit 1 on any failed expectation.
    Regress(regress::RegressArgs),
    /// The expert drives route files; its frames are logged for training.
    Collect(collect::CollectArgs),
    /// Logged datasets: re-create a frame's sensors (`dataset render`, `dataset verify`), count (`dataset stats`).
    Dataset(dataset::DatasetArgs),
    /// Train a driving model (TAT, GRU, CILRS) on collected datasets.
    Train(train::TrainArgs),
    /// Train and evaluate the models an experiment file names on one budget, and
    /// write its tables (intervals, paired claims); resumable.
    Experiment(experiment::ExperimentArgs),
    /// Trained model directories: `model export` (f16 weights, for shipping).
    Model(train::ModelArgs),
    /// Questions about a road network (`net info`).
    Net(net::NetArgs),
    /// Route files: generate (`routes gen`) and check (`routes check`).
    Routes(routes::RoutesArgs),
    /// Measured speed beside the alternatives (`bench traci`, `bench sensors`, `bench model`).
    Bench(bench::BenchArgs),
}

/// A count that must be at least 1 (`--jobs`, `--every`, ...).
pub(crate) fn at_least_one(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err("expected a whole number of at least 1".into()),
    }
}

/// A rate or share that must be a finite number of at least 0 (`--events-per-km`).
pub(crate) fn finite_non_negative(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
        _ => Err("expected a finite number of at least 0".into()),
    }
}

/// Run one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Run(args) => run::run(args),
        Command::Eval(args) => eval::eval(args),
        Command::Merge(args) => eval::merge_dirs(args),
        Command::Compare(args) => compare::run(args),
        Command::Regress(args) => regress::regress(args),
        Command::Collect(args) => collect::collect(args),
        Command::Dataset(args) => dataset::dataset(args),
        Command::Train(args) => train::run(args),
        Command::Experiment(args) => experiment::run(args),
        Command::Model(args) => train::model(args),
        Command::Net(args) => net::run(args),
        Command::Routes(args) => routes::run(args),
        Command::Bench(args) => bench::run(args),
    }
}
