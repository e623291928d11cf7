//! Boxes standing upright: buildings, poles, signal heads, signs and every actor.
//! The only solid the sensors know besides the ground.
//!
//! A ray is intersected in the box's own frame (rotate and shift the ray, then the
//! slab test against an axis-aligned box), as parry does for its cuboids; our boxes
//! only ever turn about z, so the transform is a 2-D rotation.
//!
//! Frame: the net's (metres, ENU, z up); `yaw` counter-clockwise from +x.

use super::scene::{surface_height, Scene};
use super::{Class, Fnv1a, Rgb};
use crate::geom::Point2;
use crate::world::{Actor, ActorKind};

/// An upright box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cuboid {
    /// Centre, metres (z is the centre's height, not the base's).
    pub center: [f64; 3],
    /// Heading of the box's local +x, radians.
    pub yaw: f64,
    /// Half extents along local x (length), y (width), z (height), metres.
    pub half: [f64; 3],
    pub class: Class,
    pub color: Rgb,
}

impl Cuboid {
    /// A box of `length × width × height` standing on the ground (z = `base`) at
    /// `center` with heading `yaw`.
    pub fn standing(
        center: Point2,
        yaw: f64,
        size: [f64; 3],
        base: f64,
        class: Class,
        color: Rgb,
    ) -> Self {
        Cuboid {
            center: [center.x, center.y, base + size[2] / 2.0],
            yaw,
            half: [size[0] / 2.0, size[1] / 2.0, size[2] / 2.0],
            class,
            color,
        }
    }

    /// Bottom and top heights.
    pub fn z_range(&self) -> (f64, f64) {
        (self.center[2] - self.half[2], self.center[2] + self.half[2])
    }

    /// The footprint's corners, counter-clockwise from front-left.
    pub fn footprint(&self) -> [Point2; 4] {
        let (s, c) = self.yaw.sin_cos();
        let [hx, hy, _] = self.half;
        let at = |lx: f64, ly: f64| {
            Point2::new(
                self.center[0] + c * lx - s * ly,
                self.center[1] + s * lx + c * ly,
            )
        };
        [at(hx, hy), at(-hx, hy), at(-hx, -hy), at(hx, -hy)]
    }

    /// The axis-aligned bounding rectangle of the footprint `[xmin, ymin, xmax, ymax]`.
    pub fn aabb2(&self) -> [f64; 4] {
        let (s, c) = self.yaw.sin_cos();
        let ex = self.half[0] * c.abs() + self.half[1] * s.abs();
        let ey = self.half[0] * s.abs() + self.half[1] * c.abs();
        [
            self.center[0] - ex,
            self.center[1] - ey,
            self.center[0] + ex,
            self.center[1] + ey,
        ]
    }

    /// The 8 corners: bottom face counter-clockwise from front-left, then the top.
    pub fn corners(&self) -> [[f64; 3]; 8] {
        let f = self.footprint();
        let (z0, z1) = self.z_range();
        let mut out = [[0.0; 3]; 8];
        for (i, p) in f.iter().enumerate() {
            out[i] = [p.x, p.y, z0];
            out[i + 4] = [p.x, p.y, z1];
        }
        out
    }

    /// Horizontal distance from `p` to the footprint, 0 inside it.
    pub fn distance2(&self, p: Point2) -> f64 {
        let (lx, ly) = self.local2(p.x, p.y);
        let dx = (lx.abs() - self.half[0]).max(0.0);
        let dy = (ly.abs() - self.half[1]).max(0.0);
        (dx * dx + dy * dy).sqrt()
    }

    #[inline]
    fn local2(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.yaw.sin_cos();
        let (dx, dy) = (x - self.center[0], y - self.center[1]);
        (c * dx + s * dy, -s * dx + c * dy)
    }

    /// The smallest `t` in `[0, t_max)` where `o + t·d` is inside the box (0 when `o`
    /// already is).
    #[inline]
    pub fn ray_hit(&self, o: [f64; 3], d: [f64; 3], t_max: f64) -> Option<f64> {
        self.ray_hit_turned(self.yaw.sin_cos(), o, d, t_max)
    }

    /// [`Cuboid::ray_hit`] with the yaw's (sin, cos) given: casting many rays at one
    /// box, the trigonometry is done once.
    #[inline]
    pub fn ray_hit_turned(
        &self,
        (s, c): (f64, f64),
        o: [f64; 3],
        d: [f64; 3],
        t_max: f64,
    ) -> Option<f64> {
        let (dx, dy) = (o[0] - self.center[0], o[1] - self.center[1]);
        let lo = [c * dx + s * dy, -s * dx + c * dy, o[2] - self.center[2]];
        let ld = [c * d[0] + s * d[1], -s * d[0] + c * d[1], d[2]];
        let (mut t0, mut t1) = (0.0f64, t_max);
        for k in 0..3 {
            if ld[k].abs() < 1e-15 {
                if lo[k].abs() > self.half[k] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / ld[k];
            let (mut a, mut b) = ((-self.half[k] - lo[k]) * inv, (self.half[k] - lo[k]) * inv);
            if a > b {
                std::mem::swap(&mut a, &mut b);
            }
            t0 = t0.max(a);
            t1 = t1.min(b);
            if t0 > t1 {
                return None;
            }
        }
        (t0 < t_max).then_some(t0)
    }
}

/// Vehicle colours (cars vary theirs; the LiDAR does not care, the camera does).
const VEHICLE_COLORS: [Rgb; 8] = [
    [40, 80, 160],
    [180, 30, 30],
    [220, 220, 225],
    [25, 25, 28],
    [120, 125, 130],
    [30, 110, 60],
    [200, 170, 40],
    [90, 50, 120],
];
const CLOTHES: [Rgb; 5] = [
    [220, 120, 60],
    [60, 90, 170],
    [170, 40, 60],
    [50, 50, 55],
    [230, 200, 90],
];

/// An actor's box, standing on the ground it is on (pedestrians on a sidewalk stand
/// on its top).
pub fn actor_cuboid(scene: &Scene, a: &Actor) -> Cuboid {
    let p = a.pose.position();
    let hash = Fnv1a::of(&a.id) as usize;
    let (class, color, base) = match a.kind {
        ActorKind::Vehicle => (
            Class::Vehicle,
            VEHICLE_COLORS[hash % VEHICLE_COLORS.len()],
            0.0,
        ),
        ActorKind::Bicycle => (Class::Bicycle, Class::Bicycle.color(), 0.0),
        ActorKind::Pedestrian => (
            Class::Pedestrian,
            CLOTHES[hash % CLOTHES.len()],
            surface_height(scene.ground.class_at(p.x, p.y)),
        ),
    };
    Cuboid::standing(
        p,
        a.pose.yaw,
        [a.length, a.width, a.height],
        base,
        class,
        color,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn unit_box(yaw: f64) -> Cuboid {
        Cuboid::standing(
            Point2::new(10.0, 0.0),
            yaw,
            [4.0, 2.0, 1.5],
            0.0,
            Class::Vehicle,
            [0, 0, 0],
        )
    }

    #[test]
    fn ray_meets_the_near_face() {
        let b = unit_box(0.0);
        let t = b.ray_hit([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], 100.0).unwrap();
        assert!((t - 8.0).abs() < 1e-12);
        // Above it, past it, too short.
        assert!(b.ray_hit([0.0, 0.0, 2.0], [1.0, 0.0, 0.0], 100.0).is_none());
        assert!(b.ray_hit([0.0, 3.0, 1.0], [1.0, 0.0, 0.0], 100.0).is_none());
        assert!(b.ray_hit([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], 7.9).is_none());
        // Turned 90°: the box is 2 m long along x now.
        let b = unit_box(std::f64::consts::FRAC_PI_2);
        let t = b.ray_hit([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], 100.0).unwrap();
        assert!((t - 9.0).abs() < 1e-12);
    }

    proptest! {
        // The hit point lies on the box's surface, and no point of the ray before it
        // is inside the box.
        #[test]
        fn hit_point_is_on_the_surface(yaw in -3.2f64..3.2, ang in -3.2f64..3.2, el in -0.5f64..0.5) {
            let b = unit_box(yaw);
            let d = [ang.cos() * el.cos(), ang.sin() * el.cos(), el.sin()];
            let o = [10.0 - 20.0 * d[0], -20.0 * d[1], 0.75 - 20.0 * d[2]];
            if let Some(t) = b.ray_hit(o, d, 100.0) {
                let p = [o[0] + d[0] * t, o[1] + d[1] * t, o[2] + d[2] * t];
                let (lx, ly) = b.local2(p[0], p[1]);
                let lz = p[2] - b.center[2];
                let inside = |e: f64| lx.abs() <= b.half[0] + e && ly.abs() <= b.half[1] + e && lz.abs() <= b.half[2] + e;
                prop_assert!(inside(1e-9));
                prop_assert!(!inside(-1e-6), "hit inside, not on the surface");
            } else {
                // Aimed at the centre from outside: it must hit.
                prop_assert!(false, "missed a ray through the centre");
            }
        }
    }
}
