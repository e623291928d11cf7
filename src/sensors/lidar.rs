//! The leaderboard's ray-cast LiDAR: 64 channels from +10° to −30°, 85 m, 600 000
//! points per second turning at 10 Hz; at 20 Hz each frame holds half a revolution
//! ([`Sweep::Half`], the half ahead, as the agent uses it) or, by option, a whole one.
//! The scan is taken at one instant (no motion skew within a frame).
//!
//! Rays meet the ground ([`GroundMap::hit`](super::GroundMap::hit)) and the upright
//! boxes of the scene and of the actors (the ego's own body is not seen). The boxes a
//! frame can see are binned by the azimuth columns they cover and sorted by distance,
//! so a ray tests only the few boxes in its column and stops at the first box that lies
//! beyond its current hit. Our own structure rather than a BVH: the LiDAR's rays all
//! start at one point, so columns are a one-dimensional index that costs one pass over
//! the boxes per frame; `tat-sumo bench sensors` measures it.
//!
//! Frames: the mount is in the ego frame (x forward, y left, z up, origin at the ego's
//! centre on the ground); points come out in the **sensor frame** (the ego frame
//! shifted to the mount, not turned).

use super::cuboid::actor_cuboid;
use super::scene::Scene;
use super::{Class, Cuboid};
use crate::world::World;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The LiDAR's rig (CARLA's `sensor.lidar.ray_cast` attributes, the leaderboard's values).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LidarConfig {
    pub channels: u32,
    /// Elevation of the top and bottom channels, degrees.
    pub upper_fov_deg: f64,
    pub lower_fov_deg: f64,
    /// Metres.
    pub range_m: f64,
    pub points_per_second: f64,
    /// Revolutions per second.
    pub rotation_hz: f64,
    /// Frames per second (the simulation's rate).
    pub frame_hz: f64,
    /// Mount in the ego frame, metres.
    pub mount: [f64; 3],
    /// Standard deviation of seeded range noise along each ray, metres (0: none).
    pub noise_stddev_m: f64,
    /// Share of points dropped at random (0: none).
    pub dropoff_rate: f64,
    /// What one frame holds (what [`observe`](super::observe) casts).
    pub sweep: Sweep,
}

impl Default for LidarConfig {
    fn default() -> Self {
        LidarConfig {
            channels: 64,
            upper_fov_deg: 10.0,
            lower_fov_deg: -30.0,
            range_m: 85.0,
            points_per_second: 600_000.0,
            rotation_hz: 10.0,
            frame_hz: 20.0,
            mount: [1.3, 0.0, 2.5],
            noise_stddev_m: 0.0,
            dropoff_rate: 0.0,
            sweep: Sweep::Half,
        }
    }
}

impl LidarConfig {
    /// Azimuth columns in one revolution.
    pub fn columns_per_revolution(&self) -> usize {
        let per_rev =
            self.points_per_second / self.rotation_hz.max(1e-9) / self.channels.max(1) as f64;
        // Bounded so that a zero rotation rate cannot ask for trillions of columns.
        (per_rev.round() as usize).clamp(1, MAX_COLUMNS)
    }

    /// Azimuth columns in one frame of `sweep`.
    pub fn columns(&self, sweep: Sweep) -> usize {
        let rev = self.columns_per_revolution();
        match sweep {
            Sweep::Full => rev,
            Sweep::Half => {
                let share = (self.rotation_hz / self.frame_hz.max(1e-9)).min(1.0);
                ((rev as f64 * share).round() as usize).clamp(1, rev)
            }
        }
    }

    /// Elevation of channel `i` (0 = top), radians.
    pub fn elevation(&self, i: u32) -> f64 {
        let n = self.channels.max(2) - 1;
        (self.upper_fov_deg - i as f64 * (self.upper_fov_deg - self.lower_fov_deg) / n as f64)
            .to_radians()
    }
}

/// Most azimuth columns one revolution may have (the leaderboard's rig has 938).
pub const MAX_COLUMNS: usize = 1 << 16;

/// How much of a revolution one frame holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sweep {
    /// `rotation_hz / frame_hz` of a revolution (half at the leaderboard's rates),
    /// centred straight ahead.
    Half,
    /// A whole revolution.
    Full,
}

/// One return.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LidarPoint {
    /// Sensor frame, metres.
    pub xyz: [f32; 3],
    /// What the ray hit.
    pub class: Class,
}

/// One frame's returns, column by column, top channel first.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointCloud {
    pub points: Vec<LidarPoint>,
    /// Rays cast (returns plus misses and drops).
    pub rays: usize,
}

/// A box a frame can see, with the bounds that let rays skip it.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    /// Horizontal distance from the sensor to the footprint, metres.
    near: f64,
    /// Elevations it spans from the sensor, radians.
    lo: f64,
    hi: f64,
    solid: u32,
}

/// Cast one frame.
pub fn cast(
    scene: &Scene,
    world: &World,
    cfg: &LidarConfig,
    sweep: Sweep,
    seed: u64,
) -> PointCloud {
    cast_with(scene, world, cfg, sweep, seed, true)
}

/// [`cast`] without the azimuth columns: every ray tests every box in range (the
/// baseline `tat-sumo bench sensors` measures the columns against). Noise-free.
pub fn cast_all_boxes(scene: &Scene, world: &World, cfg: &LidarConfig, sweep: Sweep) -> PointCloud {
    let quiet = LidarConfig {
        noise_stddev_m: 0.0,
        dropoff_rate: 0.0,
        ..cfg.clone()
    };
    cast_with(scene, world, &quiet, sweep, 0, false)
}

fn cast_with(
    scene: &Scene,
    world: &World,
    cfg: &LidarConfig,
    sweep: Sweep,
    seed: u64,
    binned: bool,
) -> PointCloud {
    let ego = &world.ego.pose;
    let (sy, cy) = ego.yaw.sin_cos();
    let [mx, my, mz] = cfg.mount;
    let o = [ego.x + cy * mx - sy * my, ego.y + sy * mx + cy * my, mz];
    let o2 = crate::geom::Point2::new(o[0], o[1]);
    let range = cfg.range_m.max(0.0);
    let mut boxes: Vec<Cuboid> = scene
        .solids_near(o2, range)
        .into_iter()
        .map(|i| scene.solids[i as usize])
        .collect();
    boxes.extend(
        world
            .actors
            .iter()
            .filter(|a| (a.pose.position() - o2).norm() < range + a.length.max(a.width))
            .map(|a| actor_cuboid(scene, a)),
    );

    let turns: Vec<(f64, f64)> = boxes.iter().map(|b| b.yaw.sin_cos()).collect();
    let per_rev = cfg.columns_per_revolution();
    let n_cols = cfg.columns(sweep);
    let step = std::f64::consts::TAU / per_rev as f64;
    // Column j looks at azimuth start − j·step (sensor frame, counter-clockwise from
    // ahead): a half sweep is centred on 0, a full one starts behind.
    let start = match sweep {
        Sweep::Half => (n_cols as f64 - 1.0) / 2.0 * step,
        Sweep::Full => std::f64::consts::PI,
    };

    // Bin the boxes by column (counting sort into one flat array).
    let mut spans: Vec<(Candidate, i64, i64)> = Vec::with_capacity(boxes.len());
    for (i, b) in boxes.iter().enumerate() {
        let near = b.distance2(o2);
        let (z0, z1) = b.z_range();
        if near == 0.0 && z0 <= o[2] && o[2] <= z1 {
            continue; // the sensor is inside it
        }
        let corners = b.footprint();
        let far = corners.iter().map(|c| (c - o2).norm()).fold(0.0, f64::max);
        let (zb, zt) = (z0 - o[2], z1 - o[2]);
        let hi = zt.atan2(if zt >= 0.0 { near } else { far });
        let lo = zb.atan2(if zb <= 0.0 { near } else { far });
        let (jlo, jhi) = if near == 0.0 || !binned {
            (0, per_rev as i64 - 1)
        } else {
            let centre = (b.center[1] - o[1]).atan2(b.center[0] - o[0]) - ego.yaw;
            let (mut rlo, mut rhi) = (f64::INFINITY, f64::NEG_INFINITY);
            for c in &corners {
                let a = (c.y - o[1]).atan2(c.x - o[0]) - ego.yaw - centre;
                let a = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
                rlo = rlo.min(a);
                rhi = rhi.max(a);
            }
            let jlo = ((start - (centre + rhi)) / step).ceil() as i64;
            let jhi = ((start - (centre + rlo)) / step).floor() as i64;
            (jlo, jhi.min(jlo + per_rev as i64 - 1))
        };
        spans.push((
            Candidate {
                near,
                lo,
                hi,
                solid: i as u32,
            },
            jlo,
            jhi,
        ));
    }
    let column_of = |k: i64| {
        let kk = k.rem_euclid(per_rev as i64) as usize;
        (kk < n_cols).then_some(kk)
    };
    let mut offsets = vec![0usize; n_cols + 1];
    for (_, jlo, jhi) in &spans {
        for k in *jlo..=*jhi {
            if let Some(j) = column_of(k) {
                offsets[j + 1] += 1;
            }
        }
    }
    for j in 0..n_cols {
        offsets[j + 1] += offsets[j];
    }
    let mut fill = offsets.clone();
    let placeholder = Candidate {
        near: 0.0,
        lo: 0.0,
        hi: 0.0,
        solid: 0,
    };
    let mut bins = vec![placeholder; offsets[n_cols]];
    for (c, jlo, jhi) in &spans {
        for k in *jlo..=*jhi {
            if let Some(j) = column_of(k) {
                bins[fill[j]] = *c;
                fill[j] += 1;
            }
        }
    }
    for j in 0..n_cols {
        bins[offsets[j]..offsets[j + 1]]
            .sort_by(|a, b| a.near.total_cmp(&b.near).then(a.solid.cmp(&b.solid)));
    }

    let elevations: Vec<(f64, f64, f64)> = (0..cfg.channels)
        .map(|i| {
            let e = cfg.elevation(i);
            (e, e.cos(), e.sin())
        })
        .collect();
    let noisy = cfg.noise_stddev_m > 0.0 || cfg.dropoff_rate > 0.0;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut points = Vec::with_capacity(n_cols * cfg.channels as usize);
    for j in 0..n_cols {
        let phi = start - j as f64 * step;
        let (sp, cp) = phi.sin_cos();
        let (sw, cw) = (phi + ego.yaw).sin_cos();
        let column = &bins[offsets[j]..offsets[j + 1]];
        for &(e, ce, se) in &elevations {
            let d = [ce * cw, ce * sw, se];
            let mut best = range;
            let mut class = None;
            if let Some(h) = scene.ground.hit(o, d, range) {
                best = h.t;
                class = Some(h.class);
            }
            for c in column {
                if binned {
                    if c.near >= best * ce {
                        break;
                    }
                    if e < c.lo || e > c.hi {
                        continue;
                    }
                }
                let b = &boxes[c.solid as usize];
                if let Some(t) = b.ray_hit_turned(turns[c.solid as usize], o, d, best) {
                    best = t;
                    class = Some(b.class);
                }
            }
            let Some(class) = class else {
                continue;
            };
            let mut t = best;
            if noisy {
                if cfg.dropoff_rate > 0.0 && rng.gen::<f64>() < cfg.dropoff_rate {
                    continue;
                }
                if cfg.noise_stddev_m > 0.0 {
                    t += cfg.noise_stddev_m * gaussian(&mut rng);
                }
            }
            points.push(LidarPoint {
                xyz: [(ce * cp * t) as f32, (ce * sp * t) as f32, (se * t) as f32],
                class,
            });
        }
    }
    PointCloud {
        points,
        rays: n_cols * cfg.channels as usize,
    }
}

/// A standard normal draw (Box–Muller), seeded through `rng`.
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = rng.gen_range(f64::EPSILON..1.0);
    let u2: f64 = rng.gen();
    crate::numeric::box_muller(u1, u2)
}
