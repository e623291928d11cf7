//! Polygons, boxes and a crossing test: the plane geometry the criteria (collisions,
//! the paved road, stop lines) and the expert (junction areas) share.

use super::{project_on_segment, Point2, Vector2};

/// Whether `p` lies inside polygon `poly` (even-odd rule; any simple polygon, either
/// orientation). Fewer than 3 points enclose nothing.
pub fn point_in_polygon(p: Point2, poly: &[Point2]) -> bool {
    let mut inside = false;
    let n = poly.len();
    if n < 3 {
        return false;
    }
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (poly[i], poly[j]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            inside = !inside;
        }
        j = i;
    }
    inside
}

/// Distance from `p` to the outline of `poly` (closed), 0 inside it
/// ([`point_in_polygon`]); infinite for no points.
pub fn distance_to_polygon(poly: &[Point2], p: Point2) -> f64 {
    if point_in_polygon(p, poly) {
        return 0.0;
    }
    let n = poly.len();
    (0..n)
        .map(|i| project_on_segment(poly[i], poly[(i + 1) % n], p).distance)
        .fold(f64::INFINITY, f64::min)
}

/// Whether two convex polygons overlap (separating-axis test; touching counts).
pub fn polygons_overlap(a: &[Point2], b: &[Point2]) -> bool {
    for poly in [a, b] {
        for i in 0..poly.len() {
            let e = poly[(i + 1) % poly.len()] - poly[i];
            let axis = Vector2::new(-e.y, e.x);
            if axis.norm_squared() == 0.0 {
                continue;
            }
            let (amin, amax) = project(a, &axis);
            let (bmin, bmax) = project(b, &axis);
            if amax < bmin || bmax < amin {
                return false;
            }
        }
    }
    true
}

/// The interval a polygon covers on `axis` (in units of `axis`'s length).
fn project(poly: &[Point2], axis: &Vector2) -> (f64, f64) {
    poly.iter()
        .map(|p| p.coords.dot(axis))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: Point2,
    pub max: Point2,
}

impl Aabb {
    /// The box around `points` (empty, min > max, for no points).
    pub fn around(points: &[Point2]) -> Self {
        let mut b = Aabb {
            min: Point2::new(f64::INFINITY, f64::INFINITY),
            max: Point2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        };
        for p in points {
            b.min = Point2::new(b.min.x.min(p.x), b.min.y.min(p.y));
            b.max = Point2::new(b.max.x.max(p.x), b.max.y.max(p.y));
        }
        b
    }

    /// Whether `p` is in the box (its edges included).
    pub fn contains(&self, p: Point2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }
}

/// Whether the step from `from` to `to` crosses, going along `dir` (a unit vector),
/// the line segment through `centre` across `dir` that reaches `half_width` to each
/// side: `from` strictly behind the line, `to` on or past it, and the crossing point
/// within the segment.
pub fn crosses_forward(
    from: Point2,
    to: Point2,
    centre: Point2,
    dir: Vector2,
    half_width: f64,
) -> bool {
    let a = (from - centre).dot(&dir);
    let b = (to - centre).dot(&dir);
    if !(a < 0.0 && b >= 0.0) {
        return false;
    }
    let q = from + (to - from) * (-a / (b - a));
    let normal = Vector2::new(-dir.y, dir.x);
    (q - centre).dot(&normal).abs() <= half_width
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Pose2;

    fn square() -> Vec<Point2> {
        [(0.0, 0.0), (4.0, 0.0), (4.0, 4.0), (0.0, 4.0)]
            .map(|(x, y)| Point2::new(x, y))
            .to_vec()
    }

    /// The corners of a `length` × `width` box at `pose` (as `world::box_corners`).
    fn boxed(pose: Pose2, length: f64, width: f64) -> Vec<Point2> {
        let (f, l) = (
            pose.forward(),
            Vector2::new(-pose.forward().y, pose.forward().x),
        );
        let c = pose.position();
        let (hl, hw) = (length / 2.0, width / 2.0);
        vec![
            c + f * hl + l * hw,
            c - f * hl + l * hw,
            c - f * hl - l * hw,
            c + f * hl - l * hw,
        ]
    }

    #[test]
    fn inside_outside_and_distance() {
        let sq = square();
        assert!(point_in_polygon(Point2::new(1.0, 1.0), &sq));
        assert!(!point_in_polygon(Point2::new(5.0, 1.0), &sq));
        assert!(!point_in_polygon(Point2::new(1.0, 1.0), &sq[..2]));
        // A concave "L": the notch is outside.
        let l = [
            (0.0, 0.0),
            (4.0, 0.0),
            (4.0, 1.0),
            (1.0, 1.0),
            (1.0, 4.0),
            (0.0, 4.0),
        ]
        .map(|(x, y)| Point2::new(x, y));
        assert!(point_in_polygon(Point2::new(0.5, 3.0), &l));
        assert!(!point_in_polygon(Point2::new(3.0, 3.0), &l));
        assert_eq!(distance_to_polygon(&sq, Point2::new(2.0, 2.0)), 0.0);
        assert_eq!(distance_to_polygon(&sq, Point2::new(7.0, 4.0)), 3.0);
        assert_eq!(distance_to_polygon(&sq, Point2::new(7.0, 8.0)), 5.0);
        assert_eq!(
            distance_to_polygon(&[], Point2::new(0.0, 0.0)),
            f64::INFINITY
        );
    }

    #[test]
    fn box_overlap() {
        let a = boxed(Pose2::new(0.0, 0.0, 0.0), 4.0, 2.0);
        let touching = boxed(Pose2::new(3.9, 0.0, 0.0), 4.0, 2.0);
        let apart = boxed(Pose2::new(4.1, 0.0, 0.0), 4.0, 2.0);
        // Rotated 45° near the corner: AABB overlap but separated along a diagonal.
        let diag = boxed(Pose2::new(3.3, 2.3, std::f64::consts::FRAC_PI_4), 2.0, 1.0);
        assert!(polygons_overlap(&a, &touching));
        assert!(!polygons_overlap(&a, &apart));
        assert!(!polygons_overlap(&a, &diag));
        let b = Aabb::around(&a);
        assert_eq!(
            (b.min, b.max),
            (Point2::new(-2.0, -1.0), Point2::new(2.0, 1.0))
        );
        assert!(b.contains(Point2::new(2.0, 0.0)) && !b.contains(Point2::new(2.1, 0.0)));
        assert!(!Aabb::around(&[]).contains(Point2::origin()));
    }

    #[test]
    fn crossing_a_line_forward() {
        let (c, dir) = (Point2::new(10.0, 0.0), Vector2::new(1.0, 0.0));
        let p = |x, y| Point2::new(x, y);
        assert!(crosses_forward(p(9.0, 0.5), p(10.5, 0.5), c, dir, 1.0));
        assert!(crosses_forward(p(9.0, 0.0), p(10.0, 0.0), c, dir, 1.0));
        // Backwards, beside the segment, not reaching it, already past it.
        assert!(!crosses_forward(p(10.5, 0.0), p(9.0, 0.0), c, dir, 1.0));
        assert!(!crosses_forward(p(9.0, 1.5), p(11.0, 1.5), c, dir, 1.0));
        assert!(!crosses_forward(p(8.0, 0.0), p(9.9, 0.0), c, dir, 1.0));
        assert!(!crosses_forward(p(10.0, 0.0), p(11.0, 0.0), c, dir, 1.0));
    }
}
