//! Geometry: the nalgebra aliases used everywhere, poses and frame conversions,
//! polylines (lane shapes, routes), and polygons and boxes (overlap, containment,
//! distance) with a line-crossing test.
//!
//! Frames, stated once:
//! - **World (SUMO net) frame**: the net's own x/y in metres, ENU (x east, y north),
//!   after netconvert's `netOffset` has been applied. Everything inside tat-sumo is in
//!   this frame unless a name says otherwise.
//! - **SUMO actor pose**: the position TraCI reports for a vehicle is the **centre of
//!   its front bumper**; its angle is a navigation heading (see [`NavHeadingDeg`]).
//!   [`Pose2::from_sumo_front`] / [`Pose2::to_sumo_front`] are the only conversions.
//! - **Ego frame**: x forward, y left, origin at the ego's centre (TAT.md).
//! - **CARLA world frame**: left-handed, y flipped, shifted by the net's `netOffset`
//!   ([`carla_to_net`] / [`net_to_carla`]).

mod polygon;
mod polyline;
mod pose;

pub use polygon::{crosses_forward, distance_to_polygon, point_in_polygon, polygons_overlap, Aabb};
pub use polyline::{project_on_segment, PolyLine, Projection, SegmentProjection};
pub use pose::{carla_to_net, net_to_carla, Pose2};

pub use crate::units::{NavHeadingDeg, Radians};

/// A point in a 2-D frame (metres).
pub type Point2 = nalgebra::Point2<f64>;
/// A displacement in a 2-D frame (metres).
pub type Vector2 = nalgebra::Vector2<f64>;
/// A point in a 3-D frame (metres, z up).
pub type Point3 = nalgebra::Point3<f64>;
/// A rigid 2-D transform.
pub type Iso2 = nalgebra::Isometry2<f64>;
