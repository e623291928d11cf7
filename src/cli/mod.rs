//! The command line: clap definitions, each command's arguments validated into a
//! config before any work starts. Nothing else lives here.

pub mod bench;
pub mod net;
pub mod routes;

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
    /// Questions about a road network (`net info`).
    Net(net::NetArgs),
    /// Route files: generate (`routes gen`) and check (`routes check`).
    Routes(routes::RoutesArgs),
    /// Measured speed beside the alternatives (`bench traci`).
    Bench(bench::BenchArgs),
}

/// Run one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Net(args) => net::run(args),
        Command::Routes(args) => routes::run(args),
        Command::Bench(args) => bench::run(args),
    }
}
