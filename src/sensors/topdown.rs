//! A top-down view around the ego for people (recordings, debugging; no agent sees
//! it): the classified ground, buildings and poles, the actors, the ego (red), the
//! route ahead (blue dots), the target point (magenta) and the agent's waypoints
//! (yellow).
//!
//! The view turns with the ego: forward is up, the ego sits at `ego_row_frac` of the
//! height. RGB, row-major.

use super::cuboid::actor_cuboid;
use super::{Class, Cuboid, Rgb, Scene};
use crate::geom::Point2;
use crate::world::World;

/// The view's size and scale.
#[derive(Clone, Debug, PartialEq)]
pub struct TopDownConfig {
    pub size_px: u32,
    pub meters_per_px: f64,
    /// Where the ego's centre sits, as a share of the height from the top.
    pub ego_row_frac: f64,
}

impl Default for TopDownConfig {
    fn default() -> Self {
        TopDownConfig {
            size_px: 256,
            meters_per_px: 0.2,
            ego_row_frac: 0.75,
        }
    }
}

/// What is drawn over the map, in the ego frame (x forward, y left, metres) except the
/// route, which is in the net's frame.
#[derive(Clone, Copy, Debug, Default)]
pub struct Overlay<'a> {
    pub route: &'a [Point2],
    pub target: Option<Point2>,
    pub waypoints: &'a [Point2],
}

/// Draw the view; returns RGB bytes, `size_px` square.
pub fn render(scene: &Scene, world: &World, overlay: &Overlay<'_>, cfg: &TopDownConfig) -> Vec<u8> {
    let n = cfg.size_px as usize;
    let res = cfg.meters_per_px;
    let ego = &world.ego.pose;
    let row0 = n as f64 * cfg.ego_row_frac;
    let col0 = n as f64 / 2.0;
    // Ego-frame point of a pixel centre, and back.
    let to_ego = |r: f64, c: f64| Point2::new((row0 - r) * res, (col0 - c) * res);
    let to_px = |p: Point2| (row0 - p.x / res, col0 - p.y / res);
    let mut img = vec![0u8; n * n * 3];
    for r in 0..n {
        for c in 0..n {
            let p = ego.ego_to_world(to_ego(r as f64 + 0.5, c as f64 + 0.5));
            let i = (r * n + c) * 3;
            let color = match scene.ground.class_at(p.x, p.y) {
                Class::Terrain => [70, 95, 55],
                k => k.color(),
            };
            img[i..i + 3].copy_from_slice(&color);
        }
    }
    let reach = n as f64 * res;
    let pos = ego.position();
    let mut boxes: Vec<(Cuboid, Rgb)> = scene
        .solids_near(pos, reach)
        .into_iter()
        .map(|i| {
            let s = scene.solids[i as usize];
            let color = if s.class == Class::Building {
                s.color.map(|v| (v as f64 * 0.6) as u8)
            } else {
                s.color
            };
            (s, color)
        })
        .collect();
    boxes.extend(world.actors.iter().map(|a| {
        let b = actor_cuboid(scene, a);
        (b, b.color)
    }));
    let e = &world.ego;
    boxes.push((
        Cuboid::standing(
            pos,
            ego.yaw,
            [e.length, e.width, e.height],
            0.0,
            Class::Vehicle,
            [230, 30, 30],
        ),
        [230, 30, 30],
    ));
    for (b, color) in &boxes {
        let corners: Vec<(f64, f64)> = b
            .footprint()
            .iter()
            .map(|&p| to_px(ego.world_to_ego(p)))
            .collect();
        fill_convex(&mut img, n, &corners, *color);
    }
    for &p in overlay.route {
        if (p - pos).norm() < reach {
            disc(&mut img, n, to_px(ego.world_to_ego(p)), 1.5, [40, 110, 240]);
        }
    }
    for &w in overlay.waypoints {
        disc(&mut img, n, to_px(w), 3.0, [250, 220, 40]);
    }
    if let Some(t) = overlay.target {
        disc(&mut img, n, to_px(t), 4.0, [230, 40, 230]);
    }
    img
}

/// Fill a convex polygon given in (row, col) pixel coordinates.
fn fill_convex(img: &mut [u8], n: usize, pts: &[(f64, f64)], color: Rgb) {
    let rmin = pts.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let rmax = pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let cmin = pts.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let cmax = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    if !(rmax >= 0.0 && cmax >= 0.0 && rmin < n as f64 && cmin < n as f64) {
        return;
    }
    let inside = |r: f64, c: f64| {
        let mut sign = 0.0;
        for i in 0..pts.len() {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            let cross = (b.0 - a.0) * (c - a.1) - (b.1 - a.1) * (r - a.0);
            if cross != 0.0 {
                if sign != 0.0 && cross.signum() != sign {
                    return false;
                }
                sign = cross.signum();
            }
        }
        true
    };
    let (r0, r1) = (
        rmin.floor().max(0.0) as usize,
        (rmax.ceil() as usize).min(n - 1),
    );
    let (c0, c1) = (
        cmin.floor().max(0.0) as usize,
        (cmax.ceil() as usize).min(n - 1),
    );
    for r in r0..=r1 {
        for c in c0..=c1 {
            if inside(r as f64 + 0.5, c as f64 + 0.5) {
                let i = (r * n + c) * 3;
                img[i..i + 3].copy_from_slice(&color);
            }
        }
    }
}

fn disc(img: &mut [u8], n: usize, (r, c): (f64, f64), radius: f64, color: Rgb) {
    let (r0, r1) = (
        (r - radius).floor().max(0.0),
        (r + radius).ceil().min(n as f64 - 1.0),
    );
    let (c0, c1) = (
        (c - radius).floor().max(0.0),
        (c + radius).ceil().min(n as f64 - 1.0),
    );
    if r1 < r0 || c1 < c0 {
        return;
    }
    for y in r0 as usize..=r1 as usize {
        for x in c0 as usize..=c1 as usize {
            let (dy, dx) = (y as f64 + 0.5 - r, x as f64 + 0.5 - c);
            if dy * dy + dx * dx <= radius * radius {
                let i = (y * n + x) * 3;
                img[i..i + 3].copy_from_slice(&color);
            }
        }
    }
}
