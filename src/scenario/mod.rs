//! Scenarios: route files (the CARLA leaderboard's XML), route generation, and the
//! traffic demand SUMO simulates around the ego.

pub mod route_file;

pub use route_file::{Coords, Keypoint, RouteFile, RouteFileError, RouteSpec};

pub mod demand;

pub use demand::{demand_xml, DemandConfig, DemandEdges, DemandError};

pub mod plan;

pub use plan::{plan_route, DensePoint, PlanError, PlanOptions, PlannedRoute, SnappedKeypoint};

pub mod events;

pub use events::{
    parse_scenarios, place, place_events, read_scenarios, scenarios_xml, EventKind, EventParams,
    EventRunner, EventState, PlaceError, Placement, ScenarioError, ScenarioMap, ScenarioSpec,
};

pub mod gen;

pub use gen::{generate_routes, GenConfig, GenError};
