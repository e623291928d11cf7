//! The integration test binary: one module per area. Tests start a real `sumo`.

mod util;

mod towns;
