//! Scenarios: route files (the CARLA leaderboard's XML), route generation, the route
//! planner (keypoints snapped to lanes, the dense route, the sparse plan with CARLA
//! road options and the target points an agent follows), the traffic demand SUMO
//! simulates around the ego, and scripted events as data (`events/`: one file per kind
//! behind one trait, each kind's placement and per-tick commands as plain data). No
//! TraCI: `sim::events` runs them.

pub mod route_file;

pub use route_file::{Coords, Keypoint, RouteFile, RouteSpec};

pub mod demand;

pub use demand::{demand_xml, DemandConfig, DemandEdges, DemandError};

pub mod plan;

pub use plan::{plan_route, DensePoint, PlanError, PlanOptions, PlannedRoute, SnappedKeypoint};

pub mod events;

pub use events::{
    parse_scenarios, place, place_events, read_scenarios, scenarios_xml, EventKind, EventParams,
    PlaceError, Placement, ScenarioError, ScenarioMap, ScenarioSpec, ScriptedEvent,
};

pub mod route_planner;

pub use route_planner::{sparse_plan, PlanPoint, RoadOption, RoutePlanner};

pub mod gen;

pub use gen::{generate_routes, GenConfig, GenError};
