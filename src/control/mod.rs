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
//!
//! One tick of the loop (waypoints from an agent, here three points straight ahead):
//!
//! ```
//! use tat_sumo::control::{EgoState, KinematicBicycle, WaypointController};
//! use tat_sumo::geom::{Point2, Pose2};
//! use tat_sumo::units::{MetersPerSecond, Seconds};
//!
//! let car = KinematicBicycle::default();
//! let mut controller = WaypointController::default();
//! let mut ego = EgoState::at_rest(Pose2::new(0.0, 0.0, 0.0));
//! for _ in 0..100 {
//!     // 0.5 s apart at 4 m/s, in the ego frame (x forward, y left).
//!     let waypoints = [2.0, 4.0, 6.0].map(|x| Point2::new(x, 0.0));
//!     let control = controller.step(&waypoints, MetersPerSecond(ego.speed));
//!     car.step(&mut ego, &control, Seconds(0.05));
//! }
//! assert!((ego.speed - 4.0).abs() < 0.2 && ego.pose.x > 10.0);
//! ```

pub mod bicycle;
pub mod controller;
pub mod pid;

pub use bicycle::{BicycleParams, EgoState, KinematicBicycle};
pub use controller::{Control, ControlInfo, ControllerConfig, WaypointController};
pub use pid::{Pid, PidGains};
