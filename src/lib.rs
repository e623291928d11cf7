//! tat-sumo: a closed-loop evaluation and training bench for end-to-end driving agents
//! on SUMO. A TraCI client drives SUMO town networks step by step (20 Hz), sensors are
//! synthesised from what SUMO simulates, an agent drives the ego through a PID
//! controller and a vehicle model, and every route is scored with the CARLA
//! leaderboard's metrics. See `DESIGN.md` in the shared folder for the data flow.
//!
//! Layout, by floors: a module uses only modules on floors below its own (never one
//! on its own floor or above). `layering_tests` reads every `crate::` path in `src/`
//! and checks it against this table.
//!
//! | floor | modules |
//! | --- | --- |
//! | 0 | [`units`], [`provision`], [`file_error`], [`xml`], [`numeric`], [`dir_lock`] |
//! | 1 | [`geom`] |
//! | 2 | [`world`] |
//! | 3 | [`traci`], [`net`] |
//! | 4 | [`scenario`], [`control`], [`model`] |
//! | 5 | [`sensors`], [`score`] |
//! | 6 | [`dataset`], [`draw`] |
//! | 7 | [`agent`], [`train`] |
//! | 8 | [`sim`] |
//! | 9 | [`eval`] |
//! | 10 | [`bench`](mod@bench), [`experiment`] |
//! | 11 | [`cli`] |
//!
//! - [`units`]: unit newtypes; [`provision`]: where the project's files and SUMO live;
//!   [`file_error`]: the one error type of every file reader (file:line:col, element,
//!   attribute, what was expected); [`xml`]: the one XML writer (quick-xml, the
//!   project's layout); [`numeric`]: FNV-1a, SplitMix64, Box–Muller and the median,
//!   once for every user; [`dir_lock`]: one writing process per output folder.
//! - [`geom`]: poses, polylines, polygons and frame conversions.
//! - [`world`]: one tick's snapshot (ego, actors as boxes, light states) and SUMO's
//!   link states.
//! - [`traci`]: the TraCI wire codec, an async connection, domains, subscriptions,
//!   and the `sumo` launcher.
//! - [`net`]: the road network read from any `.net.xml`, its spatial index and
//!   lane-level routing; building the shipped towns.
//! - [`scenario`]: route files (leaderboard XML), route generation, the route planner
//!   (dense route, sparse plan, target points and commands), traffic demand,
//!   scripted events as data (one file per kind; their commands as plain data).
//! - [`control`]: Transfuser's PID waypoint controller; the kinematic bicycle model.
//! - [`model`]: the driving models in candle (ResNet trunks, Transfuser fusion, the TAT
//!   decoder, GRU and CILRS baselines), their configs and safetensors I/O, batch norms
//!   folded for inference.
//! - [`sensors`]: the static 3-D scene of a net, ray-cast LiDAR and its BEV
//!   histogram, the front camera, the sensors an agent asks for.
//! - [`score`]: leaderboard 1.0 criteria, penalties, scores, results.json and
//!   summary.md — pure, no SUMO.
//! - [`dataset`]: the training-data log (frames of the expert's drives) and reading it.
//! - [`draw`]: pictures for people, drawn and encoded with kept crates: a PNG per
//!   route (the map, the route, the driven path, the infractions), the top-down view,
//!   recordings of a drive (camera, BEV, top-down PNGs and a GIF), loss curves, PNG
//!   encoding.
//! - [`agent`]: the `Agent` trait, the privileged expert, neural agents, and the one
//!   place agents are built by kind.
//! - [`train`]: training samples from the logs (sensors re-rendered, augmented).
//! - [`sim`]: one episode, tick by tick: SUMO, world snapshot, agent, vehicle model,
//!   criteria; episode observers; the scripted-event runner (events' commands as TraCI
//!   calls); the same episode stepped from outside, one action per tick (the Python
//!   package's environment).
//! - [`eval`]: the batch runner (jobs, resume, shards, merge), provenance (what a
//!   results folder was made from) and scenario regression.
//! - [`bench`](mod@bench): measured speed beside the alternatives (`tat-sumo bench`).
//! - [`experiment`]: many models on one training budget, evaluated on the same routes
//!   and seeds; tables with bootstrap intervals beside a paper's numbers, claims as
//!   paired differences (`tat-sumo experiment`).
//! - [`cli`]: clap commands turning arguments into validated configs.
//!
//! Terminology (SUMO's): an *edge* is a directed road, a *lane* one of its lanes
//! (`<edge>_<index>`, index 0 rightmost); *internal* edges (`:J_…`) are the paths
//! through junction `J`; *crossing* and *walkingarea* edges carry pedestrians over and
//! around junctions; a *connection* joins a lane to a lane through a junction.

pub mod agent;
pub mod bench;
pub mod cli;
pub mod control;
pub mod dataset;
pub mod dir_lock;
pub mod draw;
pub mod eval;
pub mod experiment;
pub mod file_error;
pub mod geom;
pub mod model;
pub mod net;
pub mod numeric;
pub mod provision;
pub mod scenario;
pub mod score;
pub mod sensors;
pub mod sim;
pub mod traci;
pub mod train;
pub mod units;
pub mod world;
pub mod xml;

#[cfg(test)]
mod layering_tests;
