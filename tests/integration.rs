//! The integration test binary: one module per area. Tests start a real `sumo`.

mod criteria;
mod dataset;
mod draw;
mod events;
mod experiment;
mod net_info;
mod net_route;
mod routes;
mod sensors;
mod sim;
mod stepped;
mod towns;
mod traci_mock;
mod traci_sumo;
mod train;
mod trust;
mod util;
