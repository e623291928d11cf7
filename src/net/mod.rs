//! The road network read from any SUMO `.net.xml`.
pub mod build;
