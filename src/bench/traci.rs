//! `tat-sumo bench traci`: the closed loop's per-tick TraCI workload, measured side by
//! side for SUMO alone (no client), this client, Python `traci` with subscriptions,
//! and `libsumo` (SUMO in-process, no socket), on the same net, demand, seed and ego
//! path.
//!
//! The workload per tick (what `sim` does every 0.05 s): one ego moveToXY
//! (keepRoute=2), one simulation step, the ego's two context subscriptions (vehicles
//! and persons within 50 m: position, angle, speed, length, width, type) and every
//! traffic light's state (variable subscriptions), read back after the step. Here it
//! is one message and one round trip per tick. The Python rows run
//! `benches/traci_bench.py` with the project's `.venv`.
//!
//! The machine's speed drifts (up to 2× within minutes), so the methods are
//! interleaved, each repeat in a rotated order, and the median of the repeats is
//! reported.

use crate::geom::Point2;
use crate::net::Net;
use crate::numeric::median;
use crate::provision::{project_root, venv_python, SumoInstall};
use crate::scenario::{
    demand_xml, generate_routes, plan_route, DemandConfig, DemandEdges, GenConfig, PlanOptions,
};
use crate::sim::EgoLink;
use crate::sim::EGO_MATCH_THRESHOLD_M;
use crate::traci::constants::*;
use crate::traci::subscription::Domain;
use crate::traci::vehicle;
use crate::traci::{person, Sumo, SumoConfig};
use crate::units::{Meters, Radians};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// What to measure.
#[derive(Clone, Debug)]
pub struct TraciBenchConfig {
    pub net: PathBuf,
    /// Background traffic sizes: (vehicles, pedestrians).
    pub sizes: Vec<(usize, usize)>,
    /// Ticks per run.
    pub steps: usize,
    /// Runs per method and size (the median is reported).
    pub repeats: usize,
    pub seed: u64,
    /// Context-subscription range, metres.
    pub range_m: f64,
    /// Ego speed along its path, m/s.
    pub ego_speed: f64,
    /// moveToXY's match threshold, metres: how far SUMO searches for a lane to map
    /// the ego onto. The closed loop keeps it small (the ego is on or near a lane);
    /// SUMO's default of 100 m makes every placement search a 100 m radius.
    pub match_threshold_m: f64,
}

impl TraciBenchConfig {
    pub fn new(net: PathBuf) -> Self {
        Self {
            net,
            sizes: vec![(100, 60), (500, 150)],
            steps: 2000,
            repeats: 5,
            seed: 42,
            range_m: 50.0,
            ego_speed: 8.0,
            match_threshold_m: EGO_MATCH_THRESHOLD_M,
        }
    }
}

/// The ways of driving the workload.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    SumoAlone,
    /// This client sending nothing but `simulationStep` (no ego, no subscriptions):
    /// the floor any TCP client stands on.
    TraciFloor,
    TatSumo,
    PythonTraci,
    Libsumo,
}

impl Method {
    pub const ALL: [Method; 5] = [
        Method::SumoAlone,
        Method::TraciFloor,
        Method::TatSumo,
        Method::PythonTraci,
        Method::Libsumo,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Method::SumoAlone => "sumo-alone",
            Method::TraciFloor => "traci-floor",
            Method::TatSumo => "tat-sumo",
            Method::PythonTraci => "python-traci",
            Method::Libsumo => "libsumo",
        }
    }
}

/// One measured row: the median over repeats.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub vehicles: usize,
    pub method: Method,
    pub steps_per_s: f64,
    #[serde(skip)]
    pub samples: Vec<f64>,
}

/// Extra facts about a size's workload, from the tat-sumo runs.
#[derive(Clone, Debug, Default)]
pub struct Observed {
    pub mean_vehicles: f64,
    pub mean_persons: f64,
    pub mean_context_actors: f64,
}

/// What cannot be benchmarked.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error(transparent)]
    Provision(#[from] crate::provision::ProvisionError),
    #[error(transparent)]
    Net(#[from] crate::net::NetError),
    #[error(transparent)]
    Traci(#[from] crate::traci::TraciError),
    #[error("preparing the workload: {0}")]
    Prepare(String),
    #[error("{method}: {msg}")]
    Method { method: &'static str, msg: String },
    #[error("I/O: {0}")]
    Io(#[from] std::io::Error),
}

/// Inputs shared by every method for one size.
struct Workload {
    vehicles: usize,
    routes: PathBuf,
    ego_path: PathBuf,
    ego_edge: String,
    /// Front-bumper position and navigation heading per tick.
    points: Vec<(f64, f64, f64)>,
}

/// Run the benchmark; rows in size order, then method order.
pub async fn run(
    cfg: &TraciBenchConfig,
    dir: &Path,
) -> Result<(Vec<Row>, Vec<Observed>), BenchError> {
    let sumo = SumoInstall::find()?;
    let python = venv_python();
    let script = project_root().join("benches/traci_bench.py");
    let net = Net::from_file(&cfg.net)?;
    let workloads = cfg
        .sizes
        .iter()
        .enumerate()
        .map(|(i, &(v, p))| prepare(&net, cfg, v, p, &dir.join(format!("size{i}"))))
        .collect::<Result<Vec<_>, _>>()?;
    let methods: Vec<Method> = Method::ALL
        .into_iter()
        .filter(|m| {
            matches!(m, Method::SumoAlone | Method::TraciFloor | Method::TatSumo)
                || (python.is_some() && script.is_file())
        })
        .collect();
    if methods.len() < Method::ALL.len() {
        tracing::warn!("no .venv with traci/libsumo (run scripts/setup.sh): Python rows skipped");
    }
    let mut samples = vec![vec![Vec::new(); methods.len()]; workloads.len()];
    let mut observed = vec![Observed::default(); workloads.len()];
    for rep in 0..cfg.repeats {
        for (w_i, w) in workloads.iter().enumerate() {
            for k in 0..methods.len() {
                let m_i = (k + rep) % methods.len();
                let m = methods[m_i];
                let sps = match m {
                    Method::SumoAlone => sumo_alone(&sumo, cfg, w)?,
                    Method::TraciFloor => traci_floor(&sumo, cfg, w).await?,
                    Method::TatSumo => {
                        let (sps, obs) = tat_sumo(&sumo, cfg, w).await?;
                        observed[w_i] = obs;
                        sps
                    }
                    Method::PythonTraci | Method::Libsumo => python_method(
                        python.as_deref().unwrap_or(Path::new("python3")),
                        &script,
                        &sumo,
                        cfg,
                        w,
                        m,
                    )?,
                };
                tracing::info!(
                    vehicles = w.vehicles,
                    method = m.name(),
                    repeat = rep,
                    steps_per_s = sps,
                    "bench run"
                );
                samples[w_i][m_i].push(sps);
            }
        }
    }
    let mut rows = Vec::new();
    for (w_i, w) in workloads.iter().enumerate() {
        for (m_i, &m) in methods.iter().enumerate() {
            let s = samples[w_i][m_i].clone();
            rows.push(Row {
                vehicles: w.vehicles,
                method: m,
                steps_per_s: median(&s).unwrap_or(f64::NAN),
                samples: s,
            });
        }
    }
    Ok((rows, observed))
}

fn prepare(
    net: &Net,
    cfg: &TraciBenchConfig,
    vehicles: usize,
    persons: usize,
    dir: &Path,
) -> Result<Workload, BenchError> {
    std::fs::create_dir_all(dir)?;
    let edges = DemandEdges::from_net(net);
    let demand = DemandConfig {
        vehicles,
        pedestrians: if edges.walk.is_empty() { 0 } else { persons },
        duration_s: cfg.steps as f64 * 0.05 + 60.0,
        seed: cfg.seed,
        ..DemandConfig::default()
    };
    let xml = demand_xml(&edges, &demand).map_err(|e| BenchError::Prepare(e.to_string()))?;
    let routes = dir.join("demand.rou.xml");
    std::fs::write(&routes, xml)?;

    // The ego drives a generated long route (a short one on a small net).
    let file = generate_routes(net, &GenConfig::new("bench", 1, 1000.0, 2000.0, cfg.seed))
        .or_else(|_| generate_routes(net, &GenConfig::new("bench", 1, 100.0, 500.0, cfg.seed)))
        .map_err(|e| BenchError::Prepare(format!("no ego route: {e}")))?;
    let plan = plan_route(net, &file.routes[0], &PlanOptions::default())
        .map_err(|e| BenchError::Prepare(e.to_string()))?;
    let line = crate::geom::PolyLine::new(plan.dense.iter().map(|d| d.p).collect())
        .ok_or_else(|| BenchError::Prepare("empty ego route".into()))?;
    let step = cfg.ego_speed * 0.05;
    let n = (line.length() / step).floor().max(1.0) as usize;
    let points: Vec<(f64, f64, f64)> = (0..n)
        .map(|k| {
            let s = k as f64 * step;
            let p = line.point_at(s);
            (p.x, p.y, Radians(line.yaw_at(s)).to_nav_heading().0)
        })
        .collect();
    let ego_edge = net.edge(net.lane(plan.steps[0].lane).edge).id.clone();
    let json = serde_json::json!({
        "edge": ego_edge,
        "points": points.iter().map(|&(x, y, h)| [x, y, h]).collect::<Vec<_>>(),
    });
    let ego_path = dir.join("ego.json");
    std::fs::write(&ego_path, json.to_string())?;
    Ok(Workload {
        vehicles,
        routes,
        ego_path,
        ego_edge,
        points,
    })
}

/// Options every method passes to SUMO besides net, routes, seed and step length.
const COMMON_ARGS: [&str; 2] = ["--no-warnings", "true"];

/// SUMO on its own: the loop time SUMO reports (`--duration-log.statistics`: real
/// time factor), start-up excluded as for the client methods.
fn sumo_alone(sumo: &SumoInstall, cfg: &TraciBenchConfig, w: &Workload) -> Result<f64, BenchError> {
    let sim_s = cfg.steps as f64 * 0.05;
    let out = sumo
        .command("sumo")
        .args([
            "-n",
            &cfg.net.display().to_string(),
            "-r",
            &w.routes.display().to_string(),
        ])
        .args([
            "--seed",
            &cfg.seed.to_string(),
            "--step-length",
            "0.05",
            "--no-step-log",
            "true",
        ])
        .args(COMMON_ARGS)
        .args([
            "--end",
            &format!("{sim_s}"),
            "--duration-log.statistics",
            "true",
        ])
        .output()?;
    let text = String::from_utf8_lossy(&out.stdout);
    let err = |msg: String| BenchError::Method {
        method: "sumo-alone",
        msg,
    };
    if !out.status.success() {
        return Err(err(format!(
            "sumo exited with {}: {}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let rtf: f64 = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("Real time factor:"))
        .and_then(|v| v.trim().parse().ok())
        .ok_or_else(|| err(format!("no 'Real time factor' in sumo's output:\n{text}")))?;
    Ok(cfg.steps as f64 / (sim_s / rtf))
}

/// The SUMO every client method runs: the workload's net, demand and seed.
fn sumo_config(sumo: &SumoInstall, cfg: &TraciBenchConfig, w: &Workload) -> SumoConfig {
    let mut sc = SumoConfig::new(&cfg.net);
    sc.routes.push(w.routes.clone());
    sc.seed = cfg.seed;
    sc.extra_args = COMMON_ARGS.iter().map(|s| s.to_string()).collect();
    sc.install = Some(sumo.clone());
    sc
}

/// The SUMO of the other methods under this client, stepped with nothing else asked
/// of it: one `simulationStep` per message, no ego, no subscriptions.
async fn traci_floor(
    sumo: &SumoInstall,
    cfg: &TraciBenchConfig,
    w: &Workload,
) -> Result<f64, BenchError> {
    let (_proc, mut c) = Sumo::start(&sumo_config(sumo, cfg, w)).await?;
    // The same first step as the ego methods take before their clock starts.
    c.step().await?;
    let t0 = Instant::now();
    for _ in 0..cfg.steps {
        c.step().await?;
    }
    let secs = t0.elapsed().as_secs_f64();
    let _ = c.close().await;
    Ok(cfg.steps as f64 / secs)
}

/// This client: one message per tick.
async fn tat_sumo(
    sumo: &SumoInstall,
    cfg: &TraciBenchConfig,
    w: &Workload,
) -> Result<(f64, Observed), BenchError> {
    let (_proc, mut c) = Sumo::start(&sumo_config(sumo, cfg, w)).await?;
    // The closed loop's own steps (sim::EgoLink): insert, lights, place, context.
    let ego = EgoLink {
        id: "ego".to_string(),
        length: Meters(0.0),
        match_threshold_m: cfg.match_threshold_m,
    };
    ego.insert(&mut c, &w.ego_edge, None).await?;
    let tls = EgoLink::subscribe_lights(&mut c).await?;
    let (x0, y0, h0) = w.points[0];
    let mut b = c.batch();
    b.push(vehicle::move_to_xy(
        &ego.id,
        ego.move_to(Point2::new(x0, y0), h0),
    ));
    b.step();
    b.send().await?;
    let vars = [
        VAR_POSITION,
        VAR_ANGLE,
        VAR_SPEED,
        VAR_LENGTH,
        VAR_WIDTH,
        VAR_TYPE,
    ];
    ego.subscribe_context(&mut c, cfg.range_m, &vars, &vars)
        .await?;

    let (mut n_ctx, mut n_states, mut veh_sum, mut per_sum, mut samples) =
        (0usize, 0usize, 0.0, 0.0, 0usize);
    let t0 = Instant::now();
    for k in 0..cfg.steps {
        let (x, y, h) = w.points[(k + 1) % w.points.len()];
        let mut b = c.batch();
        b.push(vehicle::move_to_xy(
            &ego.id,
            ego.move_to(Point2::new(x, y), h),
        ));
        // Population sampled now and then, to report what the workload held.
        let counts =
            (k % 100 == 0).then(|| (b.push(vehicle::id_count()), b.push(person::id_count())));
        b.step();
        let mut r = b.send().await?;
        if let Some((hv, hp)) = counts {
            veh_sum += f64::from(r.get(hv)?);
            per_sum += f64::from(r.get(hp)?);
            samples += 1;
        }
        let subs = r.subscriptions();
        for d in [Domain::VEHICLE, Domain::PERSON] {
            if let Some(ctx) = subs.context(Domain::VEHICLE, "ego", d) {
                for (_, v) in &ctx.objects {
                    n_ctx += usize::from(v.point2(VAR_POSITION).is_some());
                }
            }
        }
        n_states += tls
            .iter()
            .filter(|t| subs.vars(Domain::TRAFFIC_LIGHT, t).is_some())
            .count();
    }
    let secs = t0.elapsed().as_secs_f64();
    let _ = c.close().await;
    if n_states != cfg.steps * tls.len() {
        return Err(BenchError::Method {
            method: "tat-sumo",
            msg: "traffic-light subscription results missing".into(),
        });
    }
    let samples = samples.max(1) as f64;
    let obs = Observed {
        mean_vehicles: veh_sum / samples,
        mean_persons: per_sum / samples,
        mean_context_actors: n_ctx as f64 / cfg.steps as f64,
    };
    Ok((cfg.steps as f64 / secs, obs))
}

fn python_method(
    python: &Path,
    script: &Path,
    sumo: &SumoInstall,
    cfg: &TraciBenchConfig,
    w: &Workload,
    m: Method,
) -> Result<f64, BenchError> {
    let mut cmd = Command::new(python);
    cmd.arg(script)
        .args([
            "--method",
            m.name(),
            "--sumo",
            &sumo.binary("sumo").display().to_string(),
        ])
        .args([
            "--net",
            &cfg.net.display().to_string(),
            "--routes",
            &w.routes.display().to_string(),
        ])
        .args([
            "--ego-path",
            &w.ego_path.display().to_string(),
            "--steps",
            &cfg.steps.to_string(),
        ])
        .args([
            "--seed",
            &cfg.seed.to_string(),
            "--range",
            &cfg.range_m.to_string(),
        ])
        .args(["--match-threshold", &cfg.match_threshold_m.to_string()]);
    if let Some(h) = &sumo.home {
        cmd.env("SUMO_HOME", h);
    }
    let out = cmd.output()?;
    let err = |msg: String| BenchError::Method {
        method: m.name(),
        msg,
    };
    if !out.status.success() {
        return Err(err(format!(
            "{} exited with {}: {}",
            script.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let v: serde_json::Value = text
        .lines()
        .rev()
        .find_map(|l| serde_json::from_str(l).ok())
        .ok_or_else(|| err(format!("no JSON result in its output: {text}")))?;
    v["steps_per_s"]
        .as_f64()
        .ok_or_else(|| err(format!("no steps_per_s in {v}")))
}
