//! The command line: clap definitions, each command's arguments validated into a
//! config before any work starts. Nothing else lives here.

pub mod net;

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
}

/// Run one parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<ExitCode> {
    match cli.command {
        Command::Net(args) => net::run(args),
    }
}
