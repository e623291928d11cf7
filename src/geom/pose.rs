//! 2-D poses and the conversions between SUMO's, tat-sumo's and CARLA's conventions.

use super::{Iso2, Point2, Vector2};
use crate::units::{Meters, NavHeadingDeg, Radians};
use serde::{Deserialize, Serialize};

/// A 2-D pose in the world frame: the **centre** of an actor and its ENU yaw
/// (radians, 0 = east, counter-clockwise).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pose2 {
    /// Centre x in metres.
    pub x: f64,
    /// Centre y in metres.
    pub y: f64,
    /// ENU yaw in radians.
    pub yaw: f64,
}

impl Pose2 {
    pub fn new(x: f64, y: f64, yaw: f64) -> Self {
        Self { x, y, yaw }
    }

    pub fn position(&self) -> Point2 {
        Point2::new(self.x, self.y)
    }

    /// Unit vector pointing forward.
    pub fn forward(&self) -> Vector2 {
        Vector2::new(self.yaw.cos(), self.yaw.sin())
    }

    /// From SUMO's reported pose: `front` is the centre of the front bumper, `heading`
    /// the navigation angle, `length` the actor's length.
    pub fn from_sumo_front(front: Point2, heading: NavHeadingDeg, length: Meters) -> Self {
        let yaw = heading.to_yaw().0;
        let c = front - Vector2::new(yaw.cos(), yaw.sin()) * (length.0 / 2.0);
        Self::new(c.x, c.y, yaw)
    }

    /// The front-bumper position and navigation heading SUMO expects (moveToXY).
    pub fn to_sumo_front(&self, length: Meters) -> (Point2, NavHeadingDeg) {
        let front = self.position() + self.forward() * (length.0 / 2.0);
        (front, Radians(self.yaw).to_nav_heading())
    }

    /// The isometry taking ego-frame coordinates (x forward, y left) to the world frame.
    pub fn to_iso(&self) -> Iso2 {
        Iso2::new(Vector2::new(self.x, self.y), self.yaw)
    }

    /// A world point expressed in this pose's ego frame (x forward, y left).
    pub fn world_to_ego(&self, p: Point2) -> Point2 {
        self.to_iso().inverse_transform_point(&p)
    }

    /// An ego-frame point (x forward, y left) in the world frame.
    pub fn ego_to_world(&self, p: Point2) -> Point2 {
        self.to_iso().transform_point(&p)
    }
}

/// CARLA world coordinates (left-handed: y flipped) to the net's frame, given the net's
/// `netOffset` (netconvert adds it to OpenDRIVE coordinates; CARLA's x equals
/// OpenDRIVE's x and CARLA's y is OpenDRIVE's −y).
pub fn carla_to_net(x: f64, y: f64, net_offset: Vector2) -> Point2 {
    Point2::new(x + net_offset.x, -y + net_offset.y)
}

/// The inverse of [`carla_to_net`].
pub fn net_to_carla(p: Point2, net_offset: Vector2) -> (f64, f64) {
    (p.x - net_offset.x, -(p.y - net_offset.y))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_bumper_conversion_heading_north() {
        // A 5 m car heading north with its front bumper at (10, 20) has its centre 2.5 m south.
        let p = Pose2::from_sumo_front(Point2::new(10.0, 20.0), NavHeadingDeg(0.0), Meters(5.0));
        assert!((p.x - 10.0).abs() < 1e-12 && (p.y - 17.5).abs() < 1e-12);
        assert!((p.yaw - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let (front, nav) = p.to_sumo_front(Meters(5.0));
        assert!((front - Point2::new(10.0, 20.0)).norm() < 1e-12);
        assert!(nav.0.abs() < 1e-9);
    }

    #[test]
    fn ego_frame_is_forward_left() {
        let p = Pose2::new(5.0, 5.0, std::f64::consts::FRAC_PI_2); // facing north
        let ahead = p.world_to_ego(Point2::new(5.0, 8.0));
        assert!((ahead.x - 3.0).abs() < 1e-12 && ahead.y.abs() < 1e-12);
        let left = p.world_to_ego(Point2::new(3.0, 5.0)); // west of a north-facing car is its left
        assert!(left.x.abs() < 1e-12 && (left.y - 2.0).abs() < 1e-12);
        let back = p.ego_to_world(left);
        assert!((back - Point2::new(3.0, 5.0)).norm() < 1e-12);
    }

    #[test]
    fn carla_round_trip() {
        let off = Vector2::new(100.0, -50.0);
        let p = carla_to_net(3.0, 4.0, off);
        assert_eq!(p, Point2::new(103.0, -54.0));
        assert_eq!(net_to_carla(p, off), (3.0, 4.0));
    }
}
