//! `tat-sumo bench sensors`: milliseconds per frame of each sensor on one core, on
//! worlds taken from a real closed-loop drive (the expert on a town05 route in SUMO
//! traffic of the leaderboard's Town05 density), so the actors and their places are
//! what the sensors meet in an evaluation.
//!
//! Measured: the scene build (once per net), the LiDAR (half and full sweep), the
//! BEV histogram (from the half sweep) and the camera. The LiDAR's boxes are also
//! cast through two baselines, with the same ground: every box tested by every ray
//! (no azimuth columns), and parry3d's BVH (a `Compound` of cuboids built per frame,
//! as our columns are, and cast ray by ray).
//! Each world is rendered `repeats` times in turn and the medians are reported.

use crate::agent::expert::ExpertAgent;
use crate::net::Net;
use crate::numeric::median;
use crate::scenario::{plan_route, PlanOptions, RouteFile};
use crate::sensors::lidar::{self, Sweep};
use crate::sensors::{camera, Bev, Scene, SceneConfig, SensorRig};
use crate::sim::{run_episode_observed, EpisodeConfig, TickObserver, TickView, TrafficConfig};
use crate::world::World;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What to measure.
#[derive(Clone, Debug)]
pub struct SensorBenchConfig {
    pub net: PathBuf,
    /// The route file and the route driven to collect worlds.
    pub routes: PathBuf,
    pub route: Option<String>,
    /// Worlds kept (one every `every_ticks`).
    pub worlds: usize,
    pub every_ticks: u64,
    pub repeats: usize,
    pub traffic: TrafficConfig,
    pub seed: u64,
}

impl SensorBenchConfig {
    pub fn new(net: PathBuf, routes: PathBuf) -> Self {
        SensorBenchConfig {
            net,
            routes,
            route: None,
            worlds: 40,
            every_ticks: 10,
            repeats: 3,
            traffic: TrafficConfig {
                vehicles: 120,
                pedestrians: 60,
            },
            seed: 0,
        }
    }
}

/// The result (`--json` prints it as is).
#[derive(Clone, Debug, Serialize)]
pub struct SensorBench {
    pub scene_build_ms: f64,
    pub lidar_half_ms: f64,
    pub lidar_full_ms: f64,
    pub bev_ms: f64,
    pub camera_ms: f64,
    /// Rays per second of the half sweep.
    pub rays_per_s: f64,
    /// The half sweep with every box tested by every ray.
    pub lidar_half_all_boxes_ms: f64,
    /// The half sweep with the boxes in parry3d's BVH.
    pub lidar_half_parry_ms: f64,
    pub worlds: usize,
    pub mean_actors: f64,
    pub mean_points_half: f64,
    pub solids: usize,
}

struct Keep {
    every: u64,
    max: usize,
    worlds: Vec<World>,
}

impl TickObserver for Keep {
    fn on_tick(&mut self, view: &TickView<'_>) {
        if view.tick.is_multiple_of(self.every) && self.worlds.len() < self.max {
            self.worlds.push(view.world.clone());
        }
    }
}

fn ms<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let out = f();
    (out, t.elapsed().as_secs_f64() * 1e3)
}

/// Drive, keep worlds, then time the sensors on them.
pub async fn run(cfg: &SensorBenchConfig, work: &Path) -> anyhow::Result<SensorBench> {
    let net = Net::from_file(&cfg.net)?;
    let routes = RouteFile::read(&cfg.routes, crate::scenario::Coords::Net)?;
    let spec = match &cfg.route {
        Some(id) => routes
            .get(id)
            .ok_or_else(|| anyhow::anyhow!("--route {id}: not in {}", cfg.routes.display()))?,
        None => routes
            .routes
            .first()
            .ok_or_else(|| anyhow::anyhow!("{}: no routes", cfg.routes.display()))?,
    };
    let plan = plan_route(&net, spec, &PlanOptions::default())?;
    let mut ep = EpisodeConfig::new(cfg.net.clone(), work.to_path_buf());
    ep.seed = cfg.seed;
    ep.traffic = Some(cfg.traffic.clone());
    let mut keep = Keep {
        every: cfg.every_ticks.max(1),
        max: cfg.worlds.max(1),
        worlds: Vec::new(),
    };
    let mut agent = ExpertAgent::default();
    run_episode_observed(&net, spec, &plan, &mut agent, &ep, 0, &[], &mut keep).await?;
    anyhow::ensure!(!keep.worlds.is_empty(), "the drive gave no worlds");

    let scene_cfg = SceneConfig::default();
    let rig = SensorRig::default();
    let mut builds = Vec::new();
    let mut scene = None;
    for _ in 0..cfg.repeats.max(1) {
        let (s, t) = ms(|| Scene::build(&net, &scene_cfg));
        builds.push(t);
        scene = Some(s);
    }
    let scene = scene.expect("at least one build");
    let (mut half, mut full, mut bev, mut cam, mut brute) =
        (vec![], vec![], vec![], vec![], vec![]);
    let mut parry = vec![];
    let (mut rays, mut points) = (0usize, 0usize);
    for _ in 0..cfg.repeats.max(1) {
        for w in &keep.worlds {
            let (cloud, t) = ms(|| lidar::cast(&scene, w, &rig.lidar, Sweep::Half, 0));
            half.push(t);
            rays = cloud.rays;
            points += cloud.points.len();
            let (_, t) = ms(|| Bev::from_points(&cloud, &rig.bev));
            bev.push(t);
            let (_, t) = ms(|| lidar::cast(&scene, w, &rig.lidar, Sweep::Full, 0));
            full.push(t);
            let (_, t) = ms(|| camera::render(&scene, w, &rig.camera));
            cam.push(t);
            let (_, t) = ms(|| lidar::cast_all_boxes(&scene, w, &rig.lidar, Sweep::Half));
            brute.push(t);
            let (pc, t) = ms(|| cast_parry(&scene, w, &rig.lidar));
            parry.push(t);
            // Same rays, same boxes: the two casts must agree (f32 inside parry).
            if pc != cloud.points.len() {
                tracing::debug!(
                    ours = cloud.points.len(),
                    parry = pc,
                    "return counts differ"
                );
            }
        }
    }
    let n = keep.worlds.len();
    let lidar_half_ms = median(&half).unwrap_or(f64::NAN);
    Ok(SensorBench {
        scene_build_ms: median(&builds).unwrap_or(f64::NAN),
        lidar_half_ms,
        lidar_full_ms: median(&full).unwrap_or(f64::NAN),
        bev_ms: median(&bev).unwrap_or(f64::NAN),
        camera_ms: median(&cam).unwrap_or(f64::NAN),
        rays_per_s: rays as f64 / (lidar_half_ms / 1e3),
        lidar_half_all_boxes_ms: median(&brute).unwrap_or(f64::NAN),
        lidar_half_parry_ms: median(&parry).unwrap_or(f64::NAN),
        worlds: n,
        mean_actors: keep.worlds.iter().map(|w| w.actors.len()).sum::<usize>() as f64 / n as f64,
        mean_points_half: points as f64 / (n * cfg.repeats.max(1)) as f64,
        solids: scene.solids.len(),
    })
}

/// The half sweep with the same ground and the boxes in parry3d's BVH; returns the
/// number of returns.
fn cast_parry(scene: &Scene, world: &World, cfg: &crate::sensors::LidarConfig) -> usize {
    use parry3d::math::{Pose, Vec3};
    use parry3d::query::{Ray, RayCast};
    use parry3d::shape::{Compound, SharedShape};
    let ego = &world.ego.pose;
    let (sy, cy) = ego.yaw.sin_cos();
    let [mx, my, mz] = cfg.mount;
    let o = [ego.x + cy * mx - sy * my, ego.y + sy * mx + cy * my, mz];
    let o2 = crate::geom::Point2::new(o[0], o[1]);
    let range = cfg.range_m;
    let mut boxes: Vec<crate::sensors::Cuboid> = scene
        .solids_near(o2, range)
        .into_iter()
        .map(|i| scene.solids[i as usize])
        .collect();
    boxes.extend(
        world
            .actors
            .iter()
            .map(|a| crate::sensors::cuboid::actor_cuboid(scene, a)),
    );
    // parry works in f32: boxes relative to the sensor keep the precision.
    let parts: Vec<(Pose, SharedShape)> = boxes
        .iter()
        .filter(|b| b.distance2(o2) > 0.0)
        .map(|b| {
            let t = Vec3::new(
                (b.center[0] - o[0]) as f32,
                (b.center[1] - o[1]) as f32,
                (b.center[2] - o[2]) as f32,
            );
            let shape = SharedShape::cuboid(b.half[0] as f32, b.half[1] as f32, b.half[2] as f32);
            (Pose::new(t, Vec3::new(0.0, 0.0, b.yaw as f32)), shape)
        })
        .collect();
    let compound = (!parts.is_empty()).then(|| Compound::new(parts));
    let n_cols = cfg.columns(Sweep::Half);
    let step = std::f64::consts::TAU / cfg.columns_per_revolution() as f64;
    let start = (n_cols as f64 - 1.0) / 2.0 * step;
    let mut returns = 0;
    for j in 0..n_cols {
        let (sw, cw) = (start - j as f64 * step + ego.yaw).sin_cos();
        for i in 0..cfg.channels {
            let e = cfg.elevation(i);
            let d = [e.cos() * cw, e.cos() * sw, e.sin()];
            let mut best = range;
            let mut hit = false;
            if let Some(h) = scene.ground.hit(o, d, range) {
                best = h.t;
                hit = true;
            }
            if let Some(c) = &compound {
                let ray = Ray::new(Vec3::ZERO, Vec3::new(d[0] as f32, d[1] as f32, d[2] as f32));
                if let Some(t) = c.cast_local_ray(&ray, best as f32, true) {
                    best = t as f64;
                    hit = true;
                }
            }
            returns += usize::from(hit && best <= range);
        }
    }
    returns
}
