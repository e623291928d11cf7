//! Polylines: lane shapes and dense routes, parametrised by arc length.

use super::{Point2, Vector2};
use serde::{Deserialize, Serialize};

/// An open polyline of at least one point, with cumulative arc lengths cached.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolyLine {
    points: Vec<Point2>,
    /// `accum[i]` = arc length from `points[0]` to `points[i]`, metres.
    accum: Vec<f64>,
}

/// Where a point projects onto a polyline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    /// Arc length of the foot point from the polyline's start, metres.
    pub s: f64,
    /// Signed lateral offset, metres: positive to the left of the direction of travel.
    pub lateral: f64,
    /// Unsigned distance from the point to its foot point, metres.
    pub distance: f64,
    /// The foot point.
    pub foot: Point2,
    /// Index of the segment holding the foot point.
    pub segment: usize,
}

/// Where a point projects onto one segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentProjection {
    /// Fraction along the segment of the foot point, in [0, 1].
    pub t: f64,
    pub foot: Point2,
    /// Distance from the point to the foot point, metres.
    pub distance: f64,
    /// Signed offset, positive to the left of a → b (0 for a zero-length segment).
    pub lateral: f64,
}

/// Project `p` onto the segment from `a` to `b` (clamped to it).
pub fn project_on_segment(a: Point2, b: Point2, p: Point2) -> SegmentProjection {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let foot = a + ab * t;
    let len = len2.sqrt();
    let cross = ab.x * (p.y - a.y) - ab.y * (p.x - a.x);
    SegmentProjection {
        t,
        foot,
        distance: (p - foot).norm(),
        lateral: if len > 0.0 { cross / len } else { 0.0 },
    }
}

impl PolyLine {
    /// A polyline through `points`. Returns `None` for an empty list.
    pub fn new(points: Vec<Point2>) -> Option<Self> {
        if points.is_empty() {
            return None;
        }
        let mut accum = Vec::with_capacity(points.len());
        let mut s = 0.0;
        accum.push(0.0);
        for w in points.windows(2) {
            s += (w[1] - w[0]).norm();
            accum.push(s);
        }
        Some(Self { points, accum })
    }

    pub fn points(&self) -> &[Point2] {
        &self.points
    }

    /// Cumulative arc length at each vertex, metres.
    pub fn accum(&self) -> &[f64] {
        &self.accum
    }

    /// Total arc length, metres.
    pub fn length(&self) -> f64 {
        *self.accum.last().unwrap_or(&0.0)
    }

    fn segment_at(&self, s: f64) -> usize {
        if self.points.len() < 2 {
            return 0;
        }
        // First vertex whose accum exceeds s, minus one, clamped to a valid segment.
        let i = self.accum.partition_point(|&a| a <= s);
        i.saturating_sub(1).min(self.points.len() - 2)
    }

    /// The point at arc length `s`, clamped to the ends.
    pub fn point_at(&self, s: f64) -> Point2 {
        if self.points.len() < 2 {
            return self.points[0];
        }
        let s = s.clamp(0.0, self.length());
        let i = self.segment_at(s);
        let seg = self.accum[i + 1] - self.accum[i];
        if seg <= 0.0 {
            return self.points[i];
        }
        let t = (s - self.accum[i]) / seg;
        self.points[i] + (self.points[i + 1] - self.points[i]) * t
    }

    /// Unit direction at arc length `s` (of the segment holding it); +x for a point.
    pub fn direction_at(&self, s: f64) -> Vector2 {
        if self.points.len() < 2 {
            return Vector2::x();
        }
        let mut i = self.segment_at(s.clamp(0.0, self.length()));
        // Skip zero-length segments forwards, then backwards.
        while i + 2 < self.points.len() && (self.points[i + 1] - self.points[i]).norm() == 0.0 {
            i += 1;
        }
        let d = self.points[i + 1] - self.points[i];
        let n = d.norm();
        if n > 0.0 {
            d / n
        } else {
            Vector2::x()
        }
    }

    /// ENU yaw (radians) of the direction at arc length `s`.
    pub fn yaw_at(&self, s: f64) -> f64 {
        let d = self.direction_at(s);
        d.y.atan2(d.x)
    }

    /// The closest point of the polyline to `p`. Ties go to the earliest segment.
    pub fn project(&self, p: Point2) -> Projection {
        if self.points.len() < 2 {
            let d = (p - self.points[0]).norm();
            return Projection {
                s: 0.0,
                lateral: 0.0,
                distance: d,
                foot: self.points[0],
                segment: 0,
            };
        }
        let mut best = Projection {
            s: 0.0,
            lateral: 0.0,
            distance: f64::INFINITY,
            foot: self.points[0],
            segment: 0,
        };
        for i in 0..self.points.len() - 1 {
            let sp = project_on_segment(self.points[i], self.points[i + 1], p);
            if sp.distance < best.distance {
                let len = (self.points[i + 1] - self.points[i]).norm();
                best = Projection {
                    s: self.accum[i] + sp.t * len,
                    lateral: sp.lateral,
                    distance: sp.distance,
                    foot: sp.foot,
                    segment: i,
                };
            }
        }
        best
    }

    /// Points resampled every `step` metres along the line (the last point included).
    pub fn resample(&self, step: f64) -> Vec<Point2> {
        let len = self.length();
        if step <= 0.0 || len == 0.0 {
            return self.points.clone();
        }
        let n = (len / step).ceil() as usize;
        (0..=n)
            .map(|k| self.point_at((k as f64 * step).min(len)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn l_shape() -> PolyLine {
        PolyLine::new(vec![
            Point2::new(0.0, 0.0),
            Point2::new(10.0, 0.0),
            Point2::new(10.0, 10.0),
        ])
        .unwrap()
    }

    #[test]
    fn length_and_point_at() {
        let l = l_shape();
        assert_eq!(l.length(), 20.0);
        assert_eq!(l.point_at(5.0), Point2::new(5.0, 0.0));
        assert_eq!(l.point_at(15.0), Point2::new(10.0, 5.0));
        assert_eq!(l.point_at(-1.0), Point2::new(0.0, 0.0));
        assert_eq!(l.point_at(99.0), Point2::new(10.0, 10.0));
    }

    #[test]
    fn projection_sign_is_left_positive() {
        let l = l_shape();
        let left = l.project(Point2::new(5.0, 2.0));
        assert_eq!(left.s, 5.0);
        assert_eq!(left.lateral, 2.0);
        let right = l.project(Point2::new(12.0, 5.0));
        assert_eq!(right.s, 15.0);
        assert_eq!(right.lateral, -2.0);
        assert_eq!(right.distance, 2.0);
    }

    #[test]
    fn yaw_follows_segments() {
        let l = l_shape();
        assert!(l.yaw_at(1.0).abs() < 1e-12);
        assert!((l.yaw_at(12.0) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn resample_spacing() {
        let pts = l_shape().resample(1.0);
        assert_eq!(pts.len(), 21);
        for w in pts.windows(2) {
            assert!(((w[1] - w[0]).norm() - 1.0).abs() < 1e-9);
        }
    }
}
