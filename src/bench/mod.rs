//! `tat-sumo bench …`: measured speed, always side by side with what a user would
//! otherwise use, in one run, interleaved, reported as medians and ratios.

pub mod closed_loop;
pub mod model;
pub mod sensors;
pub mod traci;
