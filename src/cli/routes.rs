//! `tat-sumo routes …`: generating and checking route files.

use super::net::resolve_net;
use crate::net::Net;
use crate::scenario::{generate_routes, plan_route, Coords, GenConfig, PlanOptions, RouteFile};
use anyhow::{bail, Context};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct RoutesArgs {
    #[command(subcommand)]
    pub command: RoutesCommand,
}

#[derive(Debug, Subcommand)]
pub enum RoutesCommand {
    /// Generate seeded random routes of a length range, as a leaderboard route file;
    /// every route is checked to be drivable before it is written.
    Gen {
        /// A town name or a path to a `.net.xml`.
        #[arg(long)]
        net: String,
        /// Number of routes.
        #[arg(long)]
        count: usize,
        /// Shortest route, metres (dense route length).
        #[arg(long)]
        min_m: f64,
        /// Longest route, metres.
        #[arg(long)]
        max_m: f64,
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// The route file to write.
        #[arg(long)]
        out: PathBuf,
    },
    /// Plan every route of a file on its net and report its length and how far its
    /// keypoints had to move; exit 1 if any route cannot be driven.
    Check {
        #[arg(long)]
        routes: PathBuf,
        /// A town name or a path (default: the `town` attribute of the first route).
        #[arg(long)]
        net: Option<String>,
        /// The file is in CARLA world coordinates (netOffset and flipped y applied).
        #[arg(long)]
        carla_coords: bool,
    },
    /// Place seeded scripted events on every route of a file, as `eval` does, print
    /// them and (with --out) write them as a scenario file to pin or edit.
    Events {
        #[arg(long)]
        routes: PathBuf,
        /// A town name or a path (default: the `town` attribute of the first route).
        #[arg(long)]
        net: Option<String>,
        /// The eval seed they are derived from.
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Events per km.
        #[arg(long, default_value_t = 4.0, value_parser = super::finite_non_negative)]
        per_km: f64,
        /// Write a `<scenarios>` file here.
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

pub fn run(args: RoutesArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        RoutesCommand::Gen {
            net,
            count,
            min_m,
            max_m,
            seed,
            out,
        } => {
            let path = resolve_net(&net);
            let net_model = Net::from_file(&path)?;
            let town = town_name(&path);
            let file = generate_routes(
                &net_model,
                &GenConfig::new(&town, count, min_m, max_m, seed),
            )?;
            std::fs::write(&out, file.to_xml())
                .with_context(|| format!("writing {}", out.display()))?;
            println!(
                "{}: {} routes of {min_m}-{max_m} m on {}",
                out.display(),
                file.routes.len(),
                path.display()
            );
            Ok(ExitCode::SUCCESS)
        }
        RoutesCommand::Check {
            routes,
            net,
            carla_coords,
        } => {
            let (net_path, net_model, file) = load(&routes, net.as_deref(), carla_coords)?;
            let mut failed = 0;
            println!(
                "{:>8} {:>10} {:>10} {:>12}",
                "route", "length_m", "keypoints", "max_snap_m"
            );
            for spec in &file.routes {
                match plan_route(&net_model, spec, &PlanOptions::default()) {
                    Ok(p) => {
                        let snap = p.keypoints.iter().map(|k| k.moved_m).fold(0.0, f64::max);
                        println!(
                            "{:>8} {:>10.1} {:>10} {:>12.2}",
                            spec.id,
                            p.length.0,
                            p.keypoints.len(),
                            snap
                        );
                    }
                    Err(e) => {
                        failed += 1;
                        eprintln!("{}:{}: {e}", routes.display(), spec.line);
                    }
                }
            }
            println!(
                "{} routes on {}, {} not drivable",
                file.routes.len(),
                net_path.display(),
                failed
            );
            Ok(if failed == 0 {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        RoutesCommand::Events {
            routes,
            net,
            seed,
            per_km,
            out,
        } => {
            let (_, net_model, file) = load(&routes, net.as_deref(), false)?;
            let mut map = crate::scenario::events::ScenarioMap::new();
            for (pos, spec) in file.routes.iter().enumerate() {
                let plan = plan_route(&net_model, spec, &PlanOptions::default())?;
                let seed = crate::eval::batch::event_seed(seed, pos);
                let events = crate::scenario::events::place_events(&net_model, &plan, seed, per_km);
                for e in &events {
                    println!(
                        "route {:>4}  {:<22} at {:>7.1} m",
                        spec.id,
                        e.kind.name(),
                        e.trigger_s
                    );
                }
                map.insert(spec.id.clone(), events);
            }
            if let Some(out) = out {
                std::fs::write(&out, crate::scenario::events::scenarios_xml(&map))
                    .with_context(|| format!("writing {}", out.display()))?;
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// A route file and the net it runs on (`--net`, else its first route's `town`).
pub fn load(
    routes: &std::path::Path,
    net: Option<&str>,
    carla_coords: bool,
) -> anyhow::Result<(PathBuf, Net, RouteFile)> {
    let probe = RouteFile::read(routes, Coords::Net)?;
    let net_path = match net {
        Some(n) => resolve_net(n),
        None => {
            let town = probe.routes[0].town.to_lowercase();
            if town.is_empty() {
                bail!(
                    "{}: route {} has no town attribute; pass --net",
                    routes.display(),
                    probe.routes[0].id
                );
            }
            resolve_net(&town)
        }
    };
    let net_model = Net::from_file(&net_path)?;
    let file = if carla_coords {
        RouteFile::read(
            routes,
            Coords::Carla {
                net_offset: crate::geom::Vector2::from(net_model.location.net_offset),
            },
        )?
    } else {
        probe
    };
    Ok((net_path, net_model, file))
}

/// The town name written into generated routes: the file stem without `.net`.
fn town_name(path: &std::path::Path) -> String {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    name.trim_end_matches(".gz")
        .trim_end_matches(".xml")
        .trim_end_matches(".net")
        .to_string()
}
