//! The integration test binary: one module per area. Tests start a real `sumo`.

mod net_info;
mod net_route;
mod util;

mod towns;
