//! Control: turning an agent's waypoints into steer / throttle / brake, and the vehicle
//! model that turns those into the ego's motion.
//!
//! - [`pid`]: Transfuser's windowed PID, one implementation for both loops.
//! - [`controller`]: Transfuser's waypoint controller (TAT.md "Control"): aim point,
//!   desired speed from waypoint spacing, turn and speed PIDs, brake rule.
//! - [`bicycle`]: a kinematic bicycle model stepping the ego's pose and speed.
//!
//! Frames, units and signs, stated once for the whole module:
//! - **Waypoints** come in the **ego frame**: origin at the ego's centre, **x forward,
//!   y left**, metres (TAT.md; [`crate::geom::Pose2::world_to_ego`] makes them).
//! - **Poses** are the world (net) frame, ENU: x east, y north, yaw in radians,
//!   counter-clockwise from east ([`crate::geom::Pose2`]).
//! - **Steering sign: positive = turn left** (counter-clockwise, towards +y of the ego
//!   frame), for both the normalised command [`Control::steer`] in [-1, 1] and the
//!   road-wheel angle [`EgoState::steer_angle`] in radians. A positive steer makes the
//!   ENU yaw grow. This is the **opposite of CARLA's** `VehicleControl.steer`
//!   (positive = right); negate at a CARLA boundary, nowhere else.
//! - Speeds are m/s along the heading, never negative; time steps are seconds. The
//!   controller is meant to be stepped once per simulation step (20 Hz): its PIDs
//!   count steps, not seconds.

pub mod bicycle;
pub mod controller;
pub mod pid;

pub use bicycle::{BicycleParams, EgoState, KinematicBicycle};
pub use controller::{Control, ControlInfo, ControllerConfig, WaypointController};
pub use pid::{Pid, PidGains};
