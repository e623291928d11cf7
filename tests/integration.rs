//! The integration test binary: one module per area. Tests start a real `sumo`.

mod traci_mock;
mod traci_sumo;
mod util;
