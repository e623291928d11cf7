//! The front camera: a pinhole of TAT.md's rig (256 × 256, the centre crop of
//! Transfuser's 400 × 300 image with a 100° horizontal field of view, so
//! fx = 400 / (2·tan 50°) ≈ 167.8 px), at (1.3, 0, 2.3) m, looking straight ahead.
//!
//! One raster gives three images: RGB, depth (metres along the optical axis) and
//! semantic classes. The ground is ray-cast per pixel (it is a classified map, not a
//! mesh); the solids are drawn as triangles with a z-buffer over it: six faces per
//! box, back faces culled, clipped at the near plane, lit by one directional light.
//! Signal heads show their lamp in the tick's light state.
//!
//! Coordinates, stated once (as euc's `CoordinateMode` does): camera frame x forward,
//! y left, z up; pixel (u, v) with u to the right and v down, (0, 0) the top-left
//! corner, pixel centres at half-integers; u = cx − f·y/x, v = cy − f·z/x.

use super::cuboid::actor_cuboid;
use super::scene::{Lamp, Scene, LAMP_SIZE_M, LAMP_Z_OFFSETS};
use super::{Class, Cuboid, Rgb};
use crate::geom::Point2;
use crate::world::World;
use serde::{Deserialize, Serialize};

/// The camera's rig.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraConfig {
    pub width: u32,
    pub height: u32,
    /// Focal length, pixels (square pixels).
    pub focal_px: f64,
    /// Mount in the ego frame, metres.
    pub mount: [f64; 3],
    /// Nothing beyond this is drawn (sky instead), metres.
    pub far_m: f64,
    /// Direction towards the sun (net frame, need not be unit).
    pub light_dir: [f64; 3],
}

impl Default for CameraConfig {
    fn default() -> Self {
        CameraConfig {
            width: 256,
            height: 256,
            focal_px: 400.0 / (2.0 * 50f64.to_radians().tan()),
            mount: [1.3, 0.0, 2.3],
            far_m: 150.0,
            light_dir: [-0.4, -0.5, 0.8],
        }
    }
}

impl CameraConfig {
    /// The same camera rendering `width` pixels across: the focal length scales
    /// with it, so the view is the same.
    pub fn at_width(&self, width: u32) -> CameraConfig {
        let scale = width as f64 / self.width.max(1) as f64;
        CameraConfig {
            width,
            height: (self.height as f64 * scale).round() as u32,
            focal_px: self.focal_px * scale,
            ..self.clone()
        }
    }
}

/// One rendered frame: RGB (row-major, 3 bytes a pixel), depth (metres along the
/// optical axis, infinite for sky) and semantic classes ([`Class`] values).
#[derive(Clone, Debug, PartialEq)]
pub struct CameraFrame {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<u8>,
    pub depth: Vec<f32>,
    pub semantic: Vec<u8>,
}

impl CameraFrame {
    /// The class at pixel (u, v).
    pub fn class_at(&self, u: u32, v: u32) -> Class {
        Class::from_u8(self.semantic[(v * self.width + u) as usize])
    }

    /// The colour at pixel (u, v).
    pub fn rgb_at(&self, u: u32, v: u32) -> Rgb {
        let i = ((v * self.width + u) * 3) as usize;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// The semantic image as colours (each class in its surface colour).
    pub fn semantic_rgb(&self) -> Vec<u8> {
        self.semantic
            .iter()
            .flat_map(|&c| Class::from_u8(c).color())
            .collect()
    }
}

/// Nearest depth drawn, metres.
const NEAR_M: f64 = 0.1;

/// The camera's pose in the net: position and the (cos, sin) of its heading.
#[derive(Clone, Copy, Debug)]
struct View {
    o: [f64; 3],
    c: f64,
    s: f64,
    f: f64,
    cx: f64,
    cy: f64,
}

impl View {
    fn camera_point(&self, p: [f64; 3]) -> [f64; 3] {
        let (dx, dy) = (p[0] - self.o[0], p[1] - self.o[1]);
        [
            self.c * dx + self.s * dy,
            -self.s * dx + self.c * dy,
            p[2] - self.o[2],
        ]
    }
}

/// Render the camera for `world` (see the module docs).
pub fn render(scene: &Scene, world: &World, cfg: &CameraConfig) -> CameraFrame {
    let (w, h) = (cfg.width as usize, cfg.height as usize);
    let ego = &world.ego.pose;
    let (s, c) = ego.yaw.sin_cos();
    let [mx, my, mz] = cfg.mount;
    let view = View {
        o: [ego.x + c * mx - s * my, ego.y + s * mx + c * my, mz],
        c,
        s,
        f: cfg.focal_px,
        cx: w as f64 / 2.0,
        cy: h as f64 / 2.0,
    };
    let mut frame = CameraFrame {
        width: cfg.width,
        height: cfg.height,
        rgb: vec![0; w * h * 3],
        depth: vec![f32::INFINITY; w * h],
        semantic: vec![Class::Sky as u8; w * h],
    };
    // Depth buffer in f64 for the z-test; the frame keeps f32.
    let mut zbuf = vec![f64::INFINITY; w * h];

    // The solids, nearest first (fewer overwrites), then each face.
    let o2 = Point2::new(view.o[0], view.o[1]);
    let mut drawn: Vec<(Cuboid, bool)> = scene
        .solids_near(o2, cfg.far_m)
        .into_iter()
        .map(|i| (scene.solids[i as usize], false))
        .collect();
    for head in &scene.heads {
        let housing = &scene.solids[head.solid];
        if (Point2::new(housing.center[0], housing.center[1]) - o2).norm() > cfg.far_m {
            continue;
        }
        let lit = Lamp::from_state(world.link_state(&head.tls, head.link_index));
        let (hs, hc) = housing.yaw.sin_cos();
        let out = housing.half[0] + 0.02;
        for (lamp, dz) in LAMP_Z_OFFSETS {
            let on = lamp == lit;
            let color = if on { lamp.color() } else { Lamp::Off.color() };
            drawn.push((
                Cuboid {
                    center: [
                        housing.center[0] + hc * out,
                        housing.center[1] + hs * out,
                        housing.center[2] + dz,
                    ],
                    yaw: housing.yaw,
                    half: [0.03, LAMP_SIZE_M / 2.0, LAMP_SIZE_M / 2.0],
                    class: Class::SignalHead,
                    color,
                },
                on,
            ));
        }
    }
    drawn.extend(world.actors.iter().map(|a| (actor_cuboid(scene, a), false)));
    drawn.sort_by(|a, b| {
        let da = a.0.distance2(o2);
        let db = b.0.distance2(o2);
        da.total_cmp(&db)
    });
    let light = normalize(cfg.light_dir);
    for (b, emissive) in &drawn {
        draw_cuboid(&mut frame, &mut zbuf, &view, b, *emissive, light);
    }

    // The ground, pixel by pixel, where no solid is nearer.
    let sky = Class::Sky.color();
    let footprint = 1.0 / view.f;
    for v in 0..h {
        let zc = -(v as f64 + 0.5 - view.cy) / view.f;
        for u in 0..w {
            let i = v * w + u;
            if frame.semantic[i] != Class::Sky as u8 {
                // A solid is here: the ground counts only if it is nearer.
                if zc >= 0.0 {
                    continue;
                }
            }
            let yc = -(u as f64 + 0.5 - view.cx) / view.f;
            if zc < 0.0 {
                let d = [c - s * yc, s + c * yc, zc];
                let t_max = zbuf[i].min(cfg.far_m);
                if let Some(hit) = scene.ground.hit_lod(view.o, d, t_max, footprint) {
                    if hit.t < zbuf[i] {
                        zbuf[i] = hit.t;
                        frame.depth[i] = hit.t as f32;
                        frame.semantic[i] = hit.class as u8;
                        frame.rgb[i * 3..i * 3 + 3].copy_from_slice(&hit.class.color());
                        continue;
                    }
                }
            }
            if frame.semantic[i] == Class::Sky as u8 {
                frame.rgb[i * 3..i * 3 + 3].copy_from_slice(&sky);
            }
        }
    }
    frame
}

fn normalize(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        [v[0] / n, v[1] / n, v[2] / n]
    } else {
        [0.0, 0.0, 1.0]
    }
}

/// Faces of a box as corner indices (see [`Cuboid::corners`]), counter-clockwise seen
/// from outside, with their local outward normals.
const FACES: [([usize; 4], [f64; 3]); 6] = [
    ([4, 5, 6, 7], [0.0, 0.0, 1.0]),
    ([0, 3, 2, 1], [0.0, 0.0, -1.0]),
    ([3, 0, 4, 7], [1.0, 0.0, 0.0]),
    ([0, 1, 5, 4], [0.0, 1.0, 0.0]),
    ([1, 2, 6, 5], [-1.0, 0.0, 0.0]),
    ([2, 3, 7, 6], [0.0, -1.0, 0.0]),
];

fn draw_cuboid(
    frame: &mut CameraFrame,
    zbuf: &mut [f64],
    view: &View,
    b: &Cuboid,
    emissive: bool,
    light: [f64; 3],
) {
    let world_corners = b.corners();
    let cam: Vec<[f64; 3]> = world_corners
        .iter()
        .map(|&p| view.camera_point(p))
        .collect();
    if cam.iter().all(|p| p[0] < NEAR_M) {
        return;
    }
    // Entirely left or right of the view.
    let half_fov = view.cx / view.f;
    if cam.iter().all(|p| p[1] > p[0].max(0.0) * half_fov + 0.01)
        || cam.iter().all(|p| -p[1] > p[0].max(0.0) * half_fov + 0.01)
    {
        return;
    }
    let (ys, yc) = b.yaw.sin_cos();
    for (idx, n) in FACES {
        let nw = [yc * n[0] - ys * n[1], ys * n[0] + yc * n[1], n[2]];
        let p0 = world_corners[idx[0]];
        let to_face = [p0[0] - view.o[0], p0[1] - view.o[1], p0[2] - view.o[2]];
        if nw[0] * to_face[0] + nw[1] * to_face[1] + nw[2] * to_face[2] >= 0.0 {
            continue; // faces away
        }
        let color = if emissive {
            b.color
        } else {
            let lambert = (nw[0] * light[0] + nw[1] * light[1] + nw[2] * light[2]).max(0.0);
            let k = 0.55 + 0.45 * lambert;
            b.color.map(|ch| (ch as f64 * k).round().min(255.0) as u8)
        };
        let quad = [cam[idx[0]], cam[idx[1]], cam[idx[2]], cam[idx[3]]];
        let poly = clip_near(&quad);
        if poly.len() < 3 {
            continue;
        }
        let projected: Vec<[f64; 3]> = poly
            .iter()
            .map(|p| {
                [
                    view.cx - view.f * p[1] / p[0],
                    view.cy - view.f * p[2] / p[0],
                    1.0 / p[0],
                ]
            })
            .collect();
        for k in 1..projected.len() - 1 {
            raster_triangle(
                frame,
                zbuf,
                [projected[0], projected[k], projected[k + 1]],
                color,
                b.class,
            );
        }
    }
}

/// Clip a convex polygon (camera frame) to x ≥ [`NEAR_M`] (Sutherland–Hodgman, one plane).
fn clip_near(poly: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (ina, inb) = (a[0] >= NEAR_M, b[0] >= NEAR_M);
        if ina {
            out.push(a);
        }
        if ina != inb {
            let t = (NEAR_M - a[0]) / (b[0] - a[0]);
            out.push([NEAR_M, a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]);
        }
    }
    out
}

/// Fill a screen-space triangle (u, v, 1/depth) where it is nearer than the z-buffer.
/// Pixel centres inside or on an edge are covered (a shared edge may be drawn twice;
/// the z-test makes that harmless).
fn raster_triangle(
    frame: &mut CameraFrame,
    zbuf: &mut [f64],
    t: [[f64; 3]; 3],
    color: Rgb,
    class: Class,
) {
    let (w, h) = (frame.width as usize, frame.height as usize);
    let area =
        (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
    if !area.is_finite() || area.abs() < 1e-12 {
        return;
    }
    let umin = t.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
    let umax = t.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
    let vmin = t.iter().map(|p| p[1]).fold(f64::INFINITY, f64::min);
    let vmax = t.iter().map(|p| p[1]).fold(f64::NEG_INFINITY, f64::max);
    let u0 = (umin - 0.5).ceil().max(0.0);
    let u1 = (umax - 0.5).floor().min(w as f64 - 1.0);
    let v0 = (vmin - 0.5).ceil().max(0.0);
    let v1 = (vmax - 0.5).floor().min(h as f64 - 1.0);
    if u1 < u0 || v1 < v0 {
        return;
    }
    let inv_area = 1.0 / area;
    // Edge function of the edge a→b at (x, y), normalised so the inside is ≥ 0.
    let edge = |a: [f64; 3], b: [f64; 3], x: f64, y: f64| {
        ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) * inv_area
    };
    for v in v0 as usize..=v1 as usize {
        let y = v as f64 + 0.5;
        for u in u0 as usize..=u1 as usize {
            let x = u as f64 + 0.5;
            let b0 = edge(t[1], t[2], x, y);
            let b1 = edge(t[2], t[0], x, y);
            let b2 = edge(t[0], t[1], x, y);
            if b0 < 0.0 || b1 < 0.0 || b2 < 0.0 {
                continue;
            }
            let inv_depth = b0 * t[0][2] + b1 * t[1][2] + b2 * t[2][2];
            if inv_depth <= 0.0 {
                continue;
            }
            let depth = 1.0 / inv_depth;
            let i = v * w + u;
            if depth < zbuf[i] {
                zbuf[i] = depth;
                frame.depth[i] = depth as f32;
                frame.semantic[i] = class as u8;
                frame.rgb[i * 3..i * 3 + 3].copy_from_slice(&color);
            }
        }
    }
}
