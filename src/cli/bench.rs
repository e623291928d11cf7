//! `tat-sumo bench …`: run a benchmark and print its table (or JSON).

use super::net::resolve_net;
use crate::agent::{AgentKind, AgentSpec};
use crate::bench::model::{self as model_bench, Framework, ModelBenchConfig};
use crate::bench::sensors::{self, SensorBenchConfig};
use crate::bench::traci::{self, Method, TraciBenchConfig};
use crate::provision::WorkDir;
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
    /// The whole closed loop as `eval` runs it: for each agent and job count, the
    /// real-time factor, the time per tick by stage and the routes per hour.
    Loop(LoopArgs),
    /// The driving model: batch-1 forward latency and training throughput (forward,
    /// loss, backward, AdamW at batch 16) in candle, beside PyTorch running the same
    /// architecture (`benches/model_bench.py`) with as many threads.
    ///
    /// The PyTorch rows need torch in the project's `.venv`, which
    /// `scripts/setup.sh` does not install (tests never need it):
    /// `.venv/bin/python -m pip install torch` (PyPI's Linux wheel; it brings CUDA
    /// libraries, several GB, but runs on the CPU). Without it they are skipped.
    Model {
        /// Presets to measure.
        #[arg(long, value_delimiter = ',', default_value = "compact,paper")]
        presets: Vec<String>,
        /// Decoders to measure (tat-ct and gru are re-implemented in PyTorch).
        #[arg(long, value_delimiter = ',', default_value = "tat-ct,gru")]
        decoders: Vec<String>,
        /// Interleaved rounds of candle and PyTorch (medians over all of them).
        #[arg(long, default_value_t = 3)]
        rounds: usize,
        /// Timed batch-1 forwards per framework and round.
        #[arg(long, default_value_t = 5)]
        forward_repeats: usize,
        /// Timed training steps per framework and round.
        #[arg(long, default_value_t = 3)]
        train_steps: usize,
        #[arg(long, default_value_t = 16)]
        batch: usize,
        /// Also time the paper preset's training (tens of seconds a step).
        #[arg(long)]
        paper_train: bool,
        /// Candle rows only.
        #[arg(long)]
        no_pytorch: bool,
        /// Also time candle with its own ops only (our CPU kernels off): rows with
        /// framework "candle-stock", the model as it ran before the kernels.
        #[arg(long)]
        stock: bool,
        /// Keep the model config JSONs given to the PyTorch script here (to run
        /// `benches/model_bench.py --config DIR/compact-tat-ct.json` by hand).
        #[arg(long)]
        config_dir: Option<std::path::PathBuf>,
        /// Print `{"rows": [{"preset", "decoder", "framework", "forward_ms",
        /// "train_samples_per_s"}, ...], "notes": [...]}`.
        #[arg(long)]
        json: bool,
    },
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
    /// Milliseconds per frame of the scene build, LiDAR, BEV histogram and camera, on
    /// worlds from a drive in traffic.
    Sensors {
        #[arg(long, default_value = "town05")]
        net: String,
        /// Route file (default: `routes/<net>_short.xml`) and route (default: its first).
        #[arg(long)]
        routes: Option<std::path::PathBuf>,
        #[arg(long)]
        route: Option<String>,
        /// Worlds kept from the drive (one every 10 ticks).
        #[arg(long, default_value_t = 40)]
        worlds: usize,
        /// Times each world is rendered (medians reported).
        #[arg(long, default_value_t = 3)]
        repeats: usize,
        /// Background traffic (the leaderboard's Town05 density by default).
        #[arg(long, default_value_t = 120)]
        vehicles: usize,
        #[arg(long, default_value_t = 60)]
        pedestrians: usize,
        #[arg(long, default_value_t = 0)]
        seed: u64,
        /// Print `{"scene_build_ms", "lidar_half_ms", "lidar_full_ms", "bev_ms",
        /// "camera_ms", "rays_per_s", ...}`.
        #[arg(long)]
        json: bool,
    },
}

/// `bench loop`'s arguments.
#[derive(Debug, Args)]
pub struct LoopArgs {
    /// The route file.
    #[arg(long, default_value = "routes/town05_short.xml")]
    pub routes: std::path::PathBuf,
    /// The routes to drive (default: the first four of the file).
    #[arg(long = "route")]
    pub only: Vec<String>,
    /// The agents, one row set each (the default agent's model as `eval` loads it).
    #[arg(long, value_enum, value_delimiter = ',', default_value = "expert,tat")]
    pub agents: Vec<AgentKind>,
    /// Job counts, one row each (`eval --jobs N`).
    #[arg(long, value_delimiter = ',', default_value = "1,2", value_parser = super::at_least_one)]
    pub jobs: Vec<usize>,
    /// Pin the whole run (tat-sumo, its threads, SUMO) to one CPU first, as `taskset
    /// -c 0` would; only `--jobs 1` then makes sense.
    #[arg(long)]
    pub one_core: bool,
    #[command(flatten)]
    pub drive: super::drive::DriveArgs,
    /// Print `{"rows": [{"agent", "jobs", "real_time_factor", "routes_per_hour",
    /// "stages_ms", "tick_ms", ...}, ...]}`.
    #[arg(long)]
    pub json: bool,
}

fn bench_loop(args: LoopArgs) -> anyhow::Result<ExitCode> {
    use crate::bench::closed_loop::{self, LoopBenchConfig};
    anyhow::ensure!(
        !args.one_core || args.jobs.iter().all(|&j| j == 1),
        "--one-core runs on one CPU: use --jobs 1"
    );
    // Before any thread or SUMO starts: they inherit the mask.
    let pinned_cpu = if args.one_core {
        Some(
            closed_loop::pin_to_one_cpu()
                .context("--one-core: cannot pin this process to a CPU")?,
        )
    } else {
        None
    };
    let (net_path, net, _) = super::routes::load(&args.routes, None, args.drive.carla_coords)?;
    let mut routes = super::drive::read_routes(&args.routes, &net, args.drive.carla_coords)?;
    if args.only.is_empty() {
        routes.routes.truncate(4);
    } else {
        routes.routes.retain(|r| args.only.contains(&r.id));
        anyhow::ensure!(
            !routes.routes.is_empty(),
            "no route matches {:?}",
            args.only
        );
    }
    let work = WorkDir::new("bench-loop").context("creating a temporary directory")?;
    let mut batch = super::drive::batch_config(
        &args.drive,
        routes,
        net_path,
        &net,
        work.path().join("out"),
        false,
    );
    batch.events.pinned = crate::scenario::events::read_scenarios(&args.routes)?;
    let cfg = LoopBenchConfig {
        batch,
        agents: args.agents.iter().map(|&k| AgentSpec::new(k)).collect(),
        jobs: args.jobs.clone(),
        pinned_cpu,
    };
    let rows = closed_loop::run(&cfg, work.path(), &|m| eprintln!("bench loop: {m}"))?;
    if args.json {
        println!("{}", serde_json::json!({ "rows": rows }));
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "bench loop: {} routes of {} ({}{})",
        cfg.batch.routes.routes.len(),
        args.routes.display(),
        match &cfg.batch.episode.traffic {
            Some(t) => format!("{} vehicles, {} pedestrians", t.vehicles, t.pedestrians),
            None => "no traffic".to_string(),
        },
        match pinned_cpu {
            Some(c) => format!(", pinned to CPU {c}"),
            None => String::new(),
        }
    );
    let stage_names: Vec<String> = rows
        .first()
        .map(|r| r.stages_ms.keys().cloned().collect())
        .unwrap_or_default();
    print!(
        "{:<8} {:>4} {:>7} {:>9} {:>8}",
        "agent", "jobs", "RTF", "routes/h", "tick ms"
    );
    for n in &stage_names {
        print!(" {n:>13}");
    }
    println!();
    for r in &rows {
        print!(
            "{:<8} {:>4} {:>7.1} {:>9.1} {:>8.2}",
            r.agent, r.jobs, r.real_time_factor, r.routes_per_hour, r.tick_ms
        );
        for n in &stage_names {
            print!(" {:>13.3}", r.stages_ms.get(n).copied().unwrap_or(0.0));
        }
        println!();
    }
    for agent in args.agents.iter().map(|k| k.name()) {
        let per = |j: usize| {
            rows.iter()
                .find(|r| r.agent == agent && r.jobs == j)
                .map(|r| r.routes_per_hour)
        };
        if let (Some(one), Some(two)) = (per(1), per(2)) {
            println!(
                "{agent}: routes per hour with --jobs 2 / --jobs 1 = {:.2}",
                two / one
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run(args: BenchArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        BenchCommand::Loop(args) => bench_loop(args),
        BenchCommand::Model {
            presets,
            decoders,
            rounds,
            forward_repeats,
            train_steps,
            batch,
            paper_train,
            no_pytorch,
            stock,
            config_dir,
            json,
        } => {
            anyhow::ensure!(
                rounds > 0 && batch > 0,
                "--rounds and --batch must be positive"
            );
            for p in &presets {
                crate::model::ModelConfig::preset(p)?;
            }
            let decoders = decoders
                .iter()
                .map(|d| {
                    serde_json::from_value(serde_json::Value::String(d.clone()))
                        .with_context(|| format!("unknown decoder {d:?}"))
                })
                .collect::<anyhow::Result<Vec<_>>>()?;
            let cfg = ModelBenchConfig {
                presets,
                decoders,
                rounds,
                forward_repeats,
                train_steps,
                batch,
                paper_train,
                pytorch: !no_pytorch,
                stock,
                ..ModelBenchConfig::default()
            };
            let dir = WorkDir::new("bench-model").context("creating a temporary directory")?;
            let workdir = match &config_dir {
                Some(d) => {
                    std::fs::create_dir_all(d)
                        .with_context(|| format!("creating {}", d.display()))?;
                    d.as_path()
                }
                None => dir.path(),
            };
            let r = model_bench::run(&cfg, workdir, |msg| eprintln!("bench model: {msg}"))?;
            if json {
                println!("{}", serde_json::to_string(&r)?);
                return Ok(ExitCode::SUCCESS);
            }
            println!(
                "bench model: random inputs, {} threads each, medians of {} interleaved rounds; \
                 training = forward + loss + backward + AdamW at batch {}",
                r.threads, r.rounds, r.batch
            );
            println!(
                "{:<8} {:<7} {:<8} {:>11} {:>9} {:>10} {:>9}",
                "preset", "decoder", "framework", "forward ms", "vs torch", "train s/s", "vs torch"
            );
            let fmt = |v: Option<f64>, prec: usize| {
                v.map(|v| format!("{v:.prec$}"))
                    .unwrap_or_else(|| "-".into())
            };
            for row in &r.rows {
                let torch = r.rows.iter().find(|t| {
                    t.framework == Framework::Pytorch
                        && t.preset == row.preset
                        && t.decoder == row.decoder
                });
                // Ratios say how many times slower candle is: latency / latency,
                // throughput / throughput inverted.
                let (fr, tr) = match (row.framework, torch) {
                    (Framework::Candle | Framework::CandleStock, Some(t)) => (
                        row.forward_ms
                            .zip(t.forward_ms)
                            .map(|(c, p)| format!("{:.2}x", c / p)),
                        row.train_samples_per_s
                            .zip(t.train_samples_per_s)
                            .map(|(c, p)| format!("{:.2}x", p / c)),
                    ),
                    _ => (None, None),
                };
                println!(
                    "{:<8} {:<7} {:<8} {:>11} {:>9} {:>10} {:>9}",
                    row.preset,
                    row.decoder,
                    match row.framework {
                        Framework::Candle => "candle",
                        Framework::CandleStock => "stock",
                        Framework::Pytorch => "pytorch",
                    },
                    fmt(row.forward_ms, 1),
                    fr.unwrap_or_default(),
                    fmt(row.train_samples_per_s, 2),
                    tr.unwrap_or_default()
                );
            }
            println!(
                "(vs torch: how many times slower candle is; goal for compact training <= 1.5x)"
            );
            for n in &r.notes {
                println!("note: {n}");
            }
            Ok(ExitCode::SUCCESS)
        }
        BenchCommand::Sensors {
            net,
            routes,
            route,
            worlds,
            repeats,
            vehicles,
            pedestrians,
            seed,
            json,
        } => {
            let net_path = resolve_net(&net);
            let routes = routes.unwrap_or_else(|| super::net::default_routes(&net_path));
            let mut cfg = SensorBenchConfig::new(net_path, routes);
            cfg.route = route;
            cfg.worlds = worlds;
            cfg.repeats = repeats.max(1);
            cfg.seed = seed;
            cfg.traffic = crate::sim::TrafficConfig {
                vehicles,
                pedestrians,
            };
            let dir = WorkDir::new("bench-sensors").context("creating a temporary directory")?;
            let rt = tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()?;
            let r = rt.block_on(sensors::run(&cfg, dir.path()))?;
            if json {
                println!("{}", serde_json::to_string(&r)?);
                return Ok(ExitCode::SUCCESS);
            }
            println!(
                "bench sensors: {} ({} worlds from a drive, {:.1} actors each on average, {} static solids; median of {} renders each; one core)",
                cfg.net.display(), r.worlds, r.mean_actors, r.solids, cfg.repeats
            );
            println!("{:<34} {:>9}", "stage", "ms");
            println!(
                "{:<34} {:>9.1}",
                "scene build (once per net)", r.scene_build_ms
            );
            println!("{:<34} {:>9.2}", "lidar, half sweep", r.lidar_half_ms);
            println!("{:<34} {:>9.2}", "lidar, full sweep", r.lidar_full_ms);
            println!(
                "{:<34} {:>9.2}",
                "lidar, half sweep, no columns", r.lidar_half_all_boxes_ms
            );
            println!("{:<34} {:>9.2}", "bev histogram", r.bev_ms);
            println!("{:<34} {:>9.2}", "camera 256x256", r.camera_ms);
            let frame = r.lidar_half_ms + r.bev_ms + r.camera_ms;
            println!(
                "lidar (half) + bev + camera = {frame:.2} ms per frame (goal < 10); {:.2} M rays/s, {:.0} returns per half sweep; columns are {:.1}x faster than testing every box and {:.1}x faster than parry3d's BVH",
                r.rays_per_s / 1e6, r.mean_points_half, r.lidar_half_all_boxes_ms / r.lidar_half_ms, r.lidar_half_parry_ms / r.lidar_half_ms
            );
            Ok(ExitCode::SUCCESS)
        }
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
            let dir = WorkDir::new("bench-traci").context("creating a temporary directory")?;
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
                "{:>8} {:>13} {:>10} {:>9} {:>18} {:>18}",
                "vehicles",
                "method",
                "steps/s",
                "µs/step",
                "over SUMO alone µs",
                "over the floor µs"
            );
            for (size_i, chunk) in rows.chunk_by(|a, b| a.vehicles == b.vehicles).enumerate() {
                let us_of = |m| {
                    chunk
                        .iter()
                        .find(|r| r.method == m)
                        .map(|r| 1e6 / r.steps_per_s)
                };
                let (alone, floor) = (us_of(Method::SumoAlone), us_of(Method::TraciFloor));
                for r in chunk {
                    let us = 1e6 / r.steps_per_s;
                    let over = |base: Option<f64>| {
                        base.map(|a| format!("{:.0}", us - a)).unwrap_or_default()
                    };
                    let floor_col = match r.method {
                        Method::SumoAlone | Method::Libsumo => String::new(),
                        _ => over(floor),
                    };
                    println!(
                        "{:>8} {:>13} {:>10.0} {:>9.0} {:>18} {:>18}",
                        r.vehicles,
                        r.method.name(),
                        r.steps_per_s,
                        us,
                        over(alone),
                        floor_col
                    );
                }
                if let (Some(f), Some(t), Some(p)) =
                    (floor, us_of(Method::TatSumo), us_of(Method::PythonTraci))
                {
                    println!(
                        "         overhead above the step-only floor: tat-sumo / python-traci = {:.2} (goal <= 0.3)",
                        (t - f) / (p - f)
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
                            "         overhead above SUMO alone: tat-sumo / python-traci = {:.2}",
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
