//! A top-down view around the ego for people (recordings, debugging; no agent sees
//! it): the classified ground, buildings and poles, the actors, the ego (red), the
//! route ahead (blue dots), the target point (magenta) and the agent's waypoints
//! (yellow).
//!
//! The view turns with the ego: forward is up, the ego sits at `ego_row_frac` of the
//! height. The ground is the scene's classified map sampled at each pixel's centre;
//! the boxes and the overlay are anti-aliased shapes over it. RGB, row-major.

use super::canvas::Canvas;
use super::Rgb;
use crate::geom::Point2;
use crate::sensors::cuboid::actor_cuboid;
use crate::sensors::{Class, Cuboid, Scene};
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
    /// Lines printed at the top left, over a dark band (a recording's "why": what
    /// the agent's heads said, who drove).
    pub caption: &'a [String],
}

/// Caption text: em size, line pitch and margin, pixels.
const CAPTION_PX: f64 = 11.0;
const CAPTION_LINE_PX: f64 = 14.0;
const CAPTION_MARGIN_PX: f64 = 4.0;
const CAPTION_BAND: Rgb = [20, 20, 20];
const CAPTION_INK: Rgb = [245, 245, 245];

const TERRAIN: Rgb = [70, 95, 55];
const EGO: Rgb = [230, 30, 30];
const ROUTE: Rgb = [40, 110, 240];
const WAYPOINT: Rgb = [250, 220, 40];
const TARGET: Rgb = [230, 40, 230];

/// Draw the view; returns RGB bytes, `size_px` square.
pub fn render(scene: &Scene, world: &World, overlay: &Overlay<'_>, cfg: &TopDownConfig) -> Vec<u8> {
    let n = cfg.size_px.max(1);
    let res = cfg.meters_per_px;
    let ego = &world.ego.pose;
    let row0 = n as f64 * cfg.ego_row_frac;
    let col0 = n as f64 / 2.0;
    // Ego-frame point of a pixel position (x = column, y = row), and back.
    let to_ego = |x: f64, y: f64| Point2::new((row0 - y) * res, (col0 - x) * res);
    let to_px = |p: Point2| (col0 - p.y / res, row0 - p.x / res);
    let mut c = Canvas::new(n, n, TERRAIN);
    for y in 0..n {
        for x in 0..n {
            let p = ego.ego_to_world(to_ego(x as f64 + 0.5, y as f64 + 0.5));
            let color = match scene.ground.class_at(p.x, p.y) {
                Class::Terrain => TERRAIN,
                k => k.color(),
            };
            c.set(x, y, color);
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
            EGO,
        ),
        EGO,
    ));
    for (b, color) in &boxes {
        let corners: Vec<(f64, f64)> = b
            .footprint()
            .iter()
            .map(|&p| to_px(ego.world_to_ego(p)))
            .collect();
        c.fill_polygon(&corners, *color);
    }
    for &p in overlay.route {
        if (p - pos).norm() < reach {
            c.fill_circle(to_px(ego.world_to_ego(p)), 1.5, ROUTE);
        }
    }
    for &w in overlay.waypoints {
        c.fill_circle(to_px(w), 3.0, WAYPOINT);
    }
    if let Some(t) = overlay.target {
        c.fill_circle(to_px(t), 4.0, TARGET);
    }
    if !overlay.caption.is_empty() {
        let widest = overlay
            .caption
            .iter()
            .map(|l| super::text::width(l, CAPTION_PX))
            .fold(0.0, f64::max);
        let m = CAPTION_MARGIN_PX;
        let band_h = overlay.caption.len() as f64 * CAPTION_LINE_PX + m;
        c.fill_rect(
            0.0,
            0.0,
            (widest + 2.0 * m).min(n as f64),
            band_h,
            CAPTION_BAND,
        );
        for (i, line) in overlay.caption.iter().enumerate() {
            let mid = m + (i as f64 + 0.5) * CAPTION_LINE_PX;
            c.text(m, mid, line, CAPTION_PX, CAPTION_INK);
        }
    }
    c.into_rgb()
}
