//! What `run`, `eval` and `collect` share: the agent and episode flags, the traffic
//! default, the batch config, the report of a finished route.

use crate::agent::{AgentKind, AgentSpec, HeadsUse};
use crate::eval::batch::BatchConfig;
use crate::net::Net;
use crate::scenario::{Coords, RouteFile};
use crate::sim::TrafficConfig;
use clap::Args;
use std::path::{Path, PathBuf};

/// The agent of `run` and `eval`.
#[derive(Debug, Args)]
pub struct AgentArgs {
    /// The agent: a trained model — `tat` (the shipped default, `models/tat`: TAT-CT
    /// fine-tuned with two DAgger rounds), `tat-ct` (the paper's, `models/tat-ct`),
    /// `tat-rt`, `tet`, `gru` (the shipped GRU baseline, `models/gru`), `cilrs` — or
    /// `expert` (the privileged rule-based driver).
    #[arg(long, value_enum, default_value_t = AgentKind::Tat)]
    pub agent: AgentKind,
    /// The model directory of a neural agent (default: `models/<agent>`).
    #[arg(long)]
    pub model: Option<PathBuf>,
    #[command(flatten)]
    pub neural: NeuralArgs,
}

/// How a neural agent drives besides its model (`run`, `eval`, `regress`).
#[derive(Debug, Args)]
pub struct NeuralArgs {
    /// Neural agents without the creep controller (Transfuser 2022's: after 55 s
    /// at a standstill, 1.5 s at 4 m/s unless the LiDAR sees an obstacle just
    /// ahead); TAT.md's PID alone.
    #[arg(long)]
    pub no_creep: bool,
    /// How a model with driving-state heads (`train --heads`) drives: `drive`, the
    /// heads' speed on the waypoints' path (0 at a predicted red); `gate`, the
    /// waypoints alone; `speed`, the speed head's speed alone — with `gate` and
    /// `speed` the light head only holds the creep back at a predicted red.
    #[arg(long, value_enum, default_value_t = HeadsUse::Drive)]
    pub heads: HeadsUse,
}

impl NeuralArgs {
    /// The agent of `kind` with `model`, driving this way.
    pub fn spec(&self, kind: AgentKind, model: Option<PathBuf>) -> AgentSpec {
        AgentSpec {
            kind,
            model,
            creep: !self.no_creep,
            heads: self.heads,
        }
    }
}

impl AgentArgs {
    pub fn spec(&self) -> AgentSpec {
        self.neural.spec(self.agent, self.model.clone())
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

pub(crate) fn traffic(args: &DriveArgs, net: &Net) -> Option<TrafficConfig> {
    if args.no_traffic {
        return None;
    }
    let density = TrafficConfig::leaderboard_density(net);
    let vehicles = args.vehicles.unwrap_or(density.vehicles);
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
pub(crate) fn report_route(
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
