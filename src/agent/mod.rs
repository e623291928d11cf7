//! The agent side of a tick: what an agent is given besides its sensors.
//!
//! - [`route_planner`]: the sparse route plan with CARLA road options, and
//!   Transfuser's `RoutePlanner` turning it into the target point.

pub mod route_planner;
