//! `tat-sumo net …`: questions about a road network.

use crate::net::{build, Net, NetInfo};
use crate::provision::{project_root, SumoInstall};
use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct NetArgs {
    #[command(subcommand)]
    pub command: NetCommand,
}

#[derive(Debug, Subcommand)]
pub enum NetCommand {
    /// Summary counts of a net (edges, lanes, junctions, lights, crossings, sidewalks,
    /// drivable km, bounding box); the numbers sumolib reports for the same file.
    Info {
        /// A town name (`town05` = `<project>/sumo-nets/town05.net.xml`) or a path.
        #[arg(long)]
        net: String,
        /// Print one JSON object instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Build the shipped towns from their sources in `sumo-nets/<town>/` with
    /// netconvert, writing `sumo-nets/<town>.net.xml` (reproducible byte for byte).
    Build {
        /// Only this town (default: all eight).
        #[arg(long)]
        town: Option<String>,
    },
}

/// The town a net file is: its name without `.net.xml` (`sumo-nets/town05.net.xml` →
/// `town05`).
pub fn town_of(net_path: &std::path::Path) -> String {
    net_path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("net")
        .trim_end_matches(".net")
        .to_string()
}

/// A net's default route file: `routes/<town>_short.xml`.
pub fn default_routes(net_path: &std::path::Path) -> PathBuf {
    project_root()
        .join("routes")
        .join(format!("{}_short.xml", town_of(net_path)))
}

/// Where `--net` points: an existing path, else a town under `sumo-nets/`.
pub fn resolve_net(name: &str) -> PathBuf {
    let as_path = PathBuf::from(name);
    if as_path.exists() || name.contains('/') || name.ends_with(".xml") || name.ends_with(".gz") {
        return as_path;
    }
    project_root()
        .join("sumo-nets")
        .join(format!("{name}.net.xml"))
}

pub fn run(args: NetArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        NetCommand::Info { net, json } => {
            let path = resolve_net(&net);
            let info = NetInfo::of(&Net::from_file(&path)?);
            if json {
                let mut v = serde_json::to_value(&info)?;
                v["net"] = serde_json::Value::String(path.display().to_string());
                println!("{v}");
            } else {
                let b = info.bbox;
                println!("net          {}", path.display());
                println!("edges        {}", info.edges);
                println!("lanes        {}", info.lanes);
                println!("junctions    {}", info.junctions);
                println!("tls          {}", info.tls);
                println!("crossings    {}", info.crossings);
                println!("sidewalks    {}", info.sidewalks);
                println!("drivable_km  {:.3}", info.drivable_km);
                println!("bbox         [{}, {}, {}, {}]", b[0], b[1], b[2], b[3]);
            }
            Ok(ExitCode::SUCCESS)
        }
        NetCommand::Build { town } => {
            let sumo = SumoInstall::find()?;
            let root = project_root();
            let reports = match town {
                Some(t) => vec![build::build_town(&root, &t, &sumo)?],
                None => build::build_all(&root, &sumo)?,
            };
            for r in reports {
                println!(
                    "{:<8} {} ({} bytes, {}, {} warnings)",
                    r.town,
                    r.output.display(),
                    r.bytes,
                    if r.changed { "changed" } else { "unchanged" },
                    r.warnings.len()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}
