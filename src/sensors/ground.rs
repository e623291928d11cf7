//! The ground: a classified map of the net's surface (terrain, road, markings,
//! sidewalk) at a fixed resolution, and where a ray meets it.
//!
//! Heights: everything lies on z = 0 except sidewalks, raised by
//! [`SIDEWALK_HEIGHT_M`]; the vertical faces between a sidewalk and the road are the
//! curbs. A ray that comes down between the two heights into a sidewalk cell has hit
//! a curb ([`Class::Curb`]).
//!
//! Storage is sparse (64 × 64-cell tiles, allocated only where something was painted),
//! so a 2 km net at 0.1 m costs megabytes, not hundreds of them. Our own structure, not
//! a mesh in a BVH: the ground is 2.5-D, so a ray needs one or two plane intersections
//! and a few cell lookups instead of a tree walk over millions of triangles.
//!
//! Frame: the net's (metres, ENU, z up).

use super::Class;
use crate::geom::Point2;

/// How far sidewalks stand above the road, metres.
pub const SIDEWALK_HEIGHT_M: f64 = 0.15;
/// The finest ground map allowed, metres.
pub const MIN_RESOLUTION_M: f64 = 0.02;
/// Coordinates beyond this are cut off, metres (no net is 200 km wide).
const MAX_EXTENT_M: f64 = 100_000.0;
/// Most tiles a map may have (their table costs 8 bytes each).
const MAX_TILES: usize = 1 << 22;
/// Cells per tile side.
const TILE: usize = 64;
/// A ray descending to the road through a sidewalk's height is sampled this many
/// times at most (rays that graze the ground far away).
const MAX_CURB_SAMPLES: usize = 256;

/// Where a ray met the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundHit {
    /// Ray parameter (distance in units of the ray's direction vector).
    pub t: f64,
    pub class: Class,
}

/// The classified ground surface (see the module docs).
#[derive(Clone, Debug)]
pub struct GroundMap {
    /// World x, y of cell (0, 0)'s lower-left corner, metres.
    x0: f64,
    y0: f64,
    /// Cell size, metres.
    res: f64,
    tiles_x: usize,
    tiles_y: usize,
    tiles: Vec<Option<Box<[u8]>>>,
}

impl GroundMap {
    /// An all-terrain map covering `bbox` = `[xmin, ymin, xmax, ymax]` at `res` metres.
    pub fn new(bbox: [f64; 4], res: f64) -> Self {
        // A finer map than 2 cm, or one of absurd extent, would not fit in memory.
        let res = if res.is_finite() && res > 0.0 {
            res.max(MIN_RESOLUTION_M)
        } else {
            0.1
        };
        let bbox = bbox.map(|v| {
            if v.is_finite() {
                v.clamp(-MAX_EXTENT_M, MAX_EXTENT_M)
            } else {
                0.0
            }
        });
        let span = |a: f64, b: f64, res: f64| {
            (((b - a).max(0.0) / res).ceil() as usize)
                .div_ceil(TILE)
                .max(1)
        };
        let mut res = res;
        // Coarser than asked rather than a tile table that does not fit in memory.
        while span(bbox[0], bbox[2], res) * span(bbox[1], bbox[3], res) > MAX_TILES {
            res *= 2.0;
        }
        let (tiles_x, tiles_y) = (span(bbox[0], bbox[2], res), span(bbox[1], bbox[3], res));
        GroundMap {
            x0: bbox[0],
            y0: bbox[1],
            res,
            tiles_x,
            tiles_y,
            tiles: vec![None; tiles_x * tiles_y],
        }
    }

    /// Cell size, metres.
    pub fn resolution(&self) -> f64 {
        self.res
    }

    /// The covered area `[xmin, ymin, xmax, ymax]`.
    pub fn bbox(&self) -> [f64; 4] {
        let side = TILE as f64 * self.res;
        [
            self.x0,
            self.y0,
            self.x0 + self.tiles_x as f64 * side,
            self.y0 + self.tiles_y as f64 * side,
        ]
    }

    /// What the surface is at world (x, y); terrain outside the map.
    #[inline]
    pub fn class_at(&self, x: f64, y: f64) -> Class {
        let fx = (x - self.x0) / self.res;
        let fy = (y - self.y0) / self.res;
        if !(fx >= 0.0 && fy >= 0.0) {
            return Class::Terrain;
        }
        Class::from_u8(self.cell(fx as usize, fy as usize))
    }

    #[inline]
    fn cell(&self, ix: usize, iy: usize) -> u8 {
        let (tx, ty) = (ix / TILE, iy / TILE);
        if tx >= self.tiles_x || ty >= self.tiles_y {
            return Class::Terrain as u8;
        }
        match &self.tiles[ty * self.tiles_x + tx] {
            Some(t) => t[(iy % TILE) * TILE + ix % TILE],
            None => Class::Terrain as u8,
        }
    }

    fn set_cell(&mut self, ix: usize, iy: usize, class: Class) {
        let (tx, ty) = (ix / TILE, iy / TILE);
        if tx >= self.tiles_x || ty >= self.tiles_y {
            return;
        }
        let tile = self.tiles[ty * self.tiles_x + tx]
            .get_or_insert_with(|| vec![Class::Terrain as u8; TILE * TILE].into_boxed_slice());
        tile[(iy % TILE) * TILE + ix % TILE] = class as u8;
    }

    fn cells_x(&self) -> usize {
        self.tiles_x * TILE
    }

    fn cells_y(&self) -> usize {
        self.tiles_y * TILE
    }

    /// Paint the polygon `pts` (even-odd rule, cells whose centres are inside).
    pub fn fill_polygon(&mut self, pts: &[Point2], class: Class) {
        if pts.len() < 3 || pts.iter().any(|p| !p.x.is_finite() || !p.y.is_finite()) {
            return;
        }
        let to_cells = |p: &Point2| ((p.x - self.x0) / self.res, (p.y - self.y0) / self.res);
        let poly: Vec<(f64, f64)> = pts.iter().map(to_cells).collect();
        let ymin = poly.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        let ymax = poly.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let y0 = (ymin - 0.5).ceil().max(0.0) as usize;
        let y1 = (ymax - 0.5).floor().min(self.cells_y() as f64 - 1.0);
        if y1 < 0.0 {
            return;
        }
        let mut xs: Vec<f64> = Vec::new();
        for iy in y0..=y1 as usize {
            let yc = iy as f64 + 0.5;
            xs.clear();
            for i in 0..poly.len() {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                if (a.1 <= yc) != (b.1 <= yc) {
                    xs.push(a.0 + (yc - a.1) / (b.1 - a.1) * (b.0 - a.0));
                }
            }
            xs.sort_by(f64::total_cmp);
            for pair in xs.chunks(2) {
                if let [xa, xb] = pair {
                    let a = (xa - 0.5).ceil().max(0.0);
                    let b = ((xb - 0.5).ceil() - 1.0).min(self.cells_x() as f64 - 1.0);
                    if b >= a {
                        for ix in a as usize..=b as usize {
                            self.set_cell(ix, iy, class);
                        }
                    }
                }
            }
        }
    }

    /// Paint a straight band `width` wide from `a` to `b`.
    pub fn fill_band(&mut self, a: Point2, b: Point2, width: f64, class: Class) {
        let d = b - a;
        let len = d.norm();
        if len < 1e-9 {
            return;
        }
        let n = nalgebra::Vector2::new(-d.y, d.x) * (width / 2.0 / len);
        self.fill_polygon(&[a + n, b + n, b - n, a - n], class);
    }

    /// Paint a disc.
    pub fn fill_disc(&mut self, c: Point2, r: f64, class: Class) {
        const SIDES: usize = 16;
        let pts: Vec<Point2> = (0..SIDES)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / SIDES as f64;
                c + nalgebra::Vector2::new(a.cos(), a.sin()) * r
            })
            .collect();
        self.fill_polygon(&pts, class);
    }

    /// Where the ray `o + t·d` (t in `(0, t_max]`) first meets the ground, with `o`
    /// above the sidewalks. Rays that do not descend never meet it.
    pub fn hit(&self, o: [f64; 3], d: [f64; 3], t_max: f64) -> Option<GroundHit> {
        self.hit_lod(o, d, t_max, 0.0)
    }

    /// [`GroundMap::hit`] for a ray that stands for a pixel: curbs are searched in
    /// steps of the larger of a cell and `footprint_per_t · t` metres (a pixel's width
    /// on the ground at `t`), since finer detail falls within one pixel anyway.
    pub fn hit_lod(
        &self,
        o: [f64; 3],
        d: [f64; 3],
        t_max: f64,
        footprint_per_t: f64,
    ) -> Option<GroundHit> {
        if d[2] >= 0.0 || o[2] <= SIDEWALK_HEIGHT_M {
            return None;
        }
        let at = |t: f64| (o[0] + d[0] * t, o[1] + d[1] * t);
        let t_top = (SIDEWALK_HEIGHT_M - o[2]) / d[2];
        if t_top > t_max {
            return None;
        }
        let (x, y) = at(t_top);
        if self.class_at(x, y) == Class::Sidewalk {
            return Some(GroundHit {
                t: t_top,
                class: Class::Sidewalk,
            });
        }
        let t_bottom = -o[2] / d[2];
        let t_end = t_bottom.min(t_max);
        // Between the two heights the ray can only meet a curb: walk its footprint
        // cell by cell.
        let horizontal = (d[0] * d[0] + d[1] * d[1]).sqrt();
        if horizontal > 1e-12 {
            let step = self
                .res
                .max(footprint_per_t * t_top * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt());
            let dt = step / horizontal;
            let steps = (((t_end - t_top) / dt).ceil() as usize).min(MAX_CURB_SAMPLES);
            for k in 1..=steps {
                let t = (t_top + k as f64 * dt).min(t_end);
                let (x, y) = at(t);
                if self.class_at(x, y) == Class::Sidewalk {
                    return Some(GroundHit {
                        t,
                        class: Class::Curb,
                    });
                }
            }
        }
        if t_bottom > t_max {
            return None;
        }
        let (x, y) = at(t_bottom);
        let class = match self.class_at(x, y) {
            Class::Sidewalk => Class::Curb,
            c => c,
        };
        Some(GroundHit { t: t_bottom, class })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map_with_sidewalk() -> GroundMap {
        let mut m = GroundMap::new([-50.0, -50.0, 50.0, 50.0], 0.1);
        // Road x in [-5, 5], sidewalk x in [5, 8].
        m.fill_polygon(
            &[
                Point2::new(-5.0, -50.0),
                Point2::new(5.0, -50.0),
                Point2::new(5.0, 50.0),
                Point2::new(-5.0, 50.0),
            ],
            Class::Road,
        );
        m.fill_polygon(
            &[
                Point2::new(5.0, -50.0),
                Point2::new(8.0, -50.0),
                Point2::new(8.0, 50.0),
                Point2::new(5.0, 50.0),
            ],
            Class::Sidewalk,
        );
        m
    }

    #[test]
    fn classes_by_position() {
        let m = map_with_sidewalk();
        assert_eq!(m.class_at(0.0, 0.0), Class::Road);
        assert_eq!(m.class_at(6.0, 10.0), Class::Sidewalk);
        assert_eq!(m.class_at(20.0, 0.0), Class::Terrain);
        assert_eq!(m.class_at(-1000.0, 0.0), Class::Terrain);
        assert_eq!(m.class_at(f64::NAN, 0.0), Class::Terrain);
    }

    #[test]
    fn rays_meet_road_sidewalk_and_curb() {
        let m = map_with_sidewalk();
        // Straight down onto the road from 2.5 m.
        let h = m.hit([0.0, 0.0, 2.5], [0.0, 0.0, -1.0], 10.0).unwrap();
        assert_eq!(h.class, Class::Road);
        assert!((h.t - 2.5).abs() < 1e-12);
        // Down onto the sidewalk: stops 0.15 m higher.
        let h = m.hit([6.5, 0.0, 2.5], [0.0, 0.0, -1.0], 10.0).unwrap();
        assert_eq!(h.class, Class::Sidewalk);
        assert!((h.t - 2.35).abs() < 1e-12);
        // Grazing towards +x from the road: passes z = 0.15 above the road and
        // meets the curb face at x = 5.
        let d = [1.0, 0.0, -0.1];
        let h = m.hit([0.0, 0.0, 0.6], d, 100.0).unwrap();
        assert_eq!(h.class, Class::Curb);
        let x = h.t * d[0];
        assert!((x - 5.0).abs() < 0.15, "curb met at x = {x}");
        // Up: nothing.
        assert!(m.hit([0.0, 0.0, 2.5], [1.0, 0.0, 0.1], 100.0).is_none());
        // Too short a range.
        assert!(m.hit([0.0, 0.0, 2.5], [0.0, 0.0, -1.0], 1.0).is_none());
    }
}
