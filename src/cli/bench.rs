//! `tat-sumo bench …`: run a benchmark and print its table (or JSON).

use super::net::resolve_net;
use crate::bench::traci::{self, Method, TraciBenchConfig};
use anyhow::Context;
use clap::{Args, Subcommand};
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct BenchArgs {
    #[command(subcommand)]
    pub command: BenchCommand,
}

#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// The closed loop's TraCI workload: SUMO alone, this client, Python traci, libsumo.
    Traci {
        /// A town name or a path to a `.net.xml`.
        #[arg(long, default_value = "town05")]
        net: String,
        /// Ticks per run.
        #[arg(long, default_value_t = 2000)]
        steps: usize,
        /// Runs per method and size (median reported; at least 5 for a stable table).
        #[arg(long, default_value_t = 5)]
        repeats: usize,
        /// Background vehicle counts to measure (pedestrians: about a third as many, at least 60).
        #[arg(long, value_delimiter = ',', default_value = "100,500")]
        vehicles: Vec<usize>,
        #[arg(long, default_value_t = 42)]
        seed: u64,
        /// Print `{"rows": [{"vehicles", "method", "steps_per_s"}, ...]}`.
        #[arg(long)]
        json: bool,
    },
}

pub fn run(args: BenchArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        BenchCommand::Traci {
            net,
            steps,
            repeats,
            vehicles,
            seed,
            json,
        } => {
            anyhow::ensure!(
                steps > 0 && repeats > 0,
                "--steps and --repeats must be positive"
            );
            anyhow::ensure!(!vehicles.is_empty(), "--vehicles needs at least one count");
            let mut cfg = TraciBenchConfig::new(resolve_net(&net));
            cfg.steps = steps;
            cfg.repeats = repeats;
            cfg.seed = seed;
            cfg.sizes = vehicles.iter().map(|&v| (v, (v / 3).max(60))).collect();
            let dir = tempfile::tempdir().context("creating a temporary directory")?;
            let rt = tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()?;
            let (rows, observed) = rt.block_on(traci::run(&cfg, dir.path()))?;
            if json {
                println!("{}", serde_json::json!({ "rows": rows }));
                return Ok(ExitCode::SUCCESS);
            }
            println!(
                "bench traci: {} ({} ticks of 0.05 s per run, median of {} interleaved runs)",
                cfg.net.display(),
                steps,
                repeats
            );
            println!(
                "{:>8} {:>13} {:>10} {:>9} {:>12}",
                "vehicles", "method", "steps/s", "µs/step", "overhead µs"
            );
            for (size_i, chunk) in rows.chunk_by(|a, b| a.vehicles == b.vehicles).enumerate() {
                let alone = chunk
                    .iter()
                    .find(|r| r.method == Method::SumoAlone)
                    .map(|r| 1e6 / r.steps_per_s);
                for r in chunk {
                    let us = 1e6 / r.steps_per_s;
                    let over = alone.map(|a| format!("{:.0}", us - a)).unwrap_or_default();
                    println!(
                        "{:>8} {:>13} {:>10.0} {:>9.0} {:>12}",
                        r.vehicles,
                        r.method.name(),
                        r.steps_per_s,
                        us,
                        over
                    );
                }
                let get = |m| chunk.iter().find(|r| r.method == m).map(|r| r.steps_per_s);
                if let Some(o) = observed.get(size_i) {
                    println!(
                        "         (observed: {:.0} vehicles, {:.0} persons in the net, {:.1} actors in the ego's context)",
                        o.mean_vehicles, o.mean_persons, o.mean_context_actors
                    );
                }
                if let (Some(a), Some(t)) = (get(Method::SumoAlone), get(Method::TatSumo)) {
                    let over_t = 1e6 / t - 1e6 / a;
                    if let Some(p) = get(Method::PythonTraci) {
                        let over_p = 1e6 / p - 1e6 / a;
                        println!(
                            "         overhead tat-sumo / python-traci = {:.2} (goal <= 0.3)",
                            over_t / over_p
                        );
                    }
                    if let Some(l) = get(Method::Libsumo) {
                        println!(
                            "         steps/s tat-sumo / libsumo = {:.2} (goal >= 0.9)",
                            t / l
                        );
                    }
                    println!(
                        "         steps/s tat-sumo / sumo-alone = {:.2} (goal >= 0.7)",
                        t / a
                    );
                }
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
