//! `tat-sumo compare`: two agents' evaluations, paired by route and seed
//! ([`crate::experiment::compare`]).

use crate::experiment::compare::{Comparison, Side};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// The model's `eval --out` folders, one per traffic seed.
    #[arg(long, required = true, num_args = 1..)]
    pub model: Vec<PathBuf>,
    /// The baseline's folders, on the same routes and seeds.
    #[arg(long, required = true, num_args = 1..)]
    pub baseline: Vec<PathBuf>,
    /// Bootstrap resamples of the route × seed pairs.
    #[arg(long, default_value_t = 10_000, value_parser = super::at_least_one)]
    pub resamples: usize,
    /// The bootstrap's seed.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print JSON instead of the markdown table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: CompareArgs) -> anyhow::Result<ExitCode> {
    let model = Side::read(&args.model)?;
    let baseline = Side::read(&args.baseline)?;
    let c = Comparison::compute(&model, &baseline, args.resamples, args.seed)?;
    print!(
        "{}",
        if args.json {
            c.to_json()
        } else {
            c.to_markdown()
        }
    );
    Ok(ExitCode::SUCCESS)
}
