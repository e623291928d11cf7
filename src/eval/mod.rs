//! Evaluating agents over route sets and scenarios, on top of `sim` (one episode) and
//! `score` (the leaderboard's metrics, results.json):
//!
//! - [`batch`]: route sets with N SUMO instances in parallel, resume, shards.
//! - [`provenance`]: what a results folder was made from; resume and merge refuse to mix.
//! - [`regress`]: scenario files with expected outcomes, JUnit XML.

pub mod batch;
pub mod provenance;
pub mod regress;
