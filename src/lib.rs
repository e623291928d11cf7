//! tat-sumo: a closed-loop evaluation and training bench for end-to-end driving agents
//! on SUMO. A TraCI client drives SUMO town networks step by step (20 Hz), sensors are
//! synthesised from what SUMO simulates, an agent drives the ego through a PID
//! controller and a vehicle model, and every route is scored with the CARLA
//! leaderboard's metrics. See `DESIGN.md` in the shared folder for the data flow.
//!
//! Layout (arrows point down; a module uses only those above it):
//! - [`units`], [`geom`]: unit newtypes; poses, polylines and frame conversions.
//! - [`provision`]: where the project's files and SUMO live.
//! - [`traci`]: the TraCI wire codec, an async connection, domains, subscriptions,
//!   and the `sumo` launcher.
//! - [`net`]: the road network read from any `.net.xml`, its spatial index and
//!   lane-level routing; building the shipped towns.
//! - [`scenario`]: route files (leaderboard XML), route generation, traffic demand.
//! - [`world`]: one tick's snapshot (ego, actors as boxes, light states).
//! - [`sensors`]: the static 3-D scene of a net, ray-cast LiDAR and its BEV
//!   histogram, the front camera, a top-down view for people.
//! - [`control`]: Transfuser's PID waypoint controller; the kinematic bicycle model.
//! - [`model`]: the driving models in candle (ResNet trunks, Transfuser fusion, the TAT
//!   decoder, GRU and CILRS baselines), their configs and safetensors I/O.
//! - [`agent`]: the `Agent` trait, the route planner giving target points and commands.
//! - [`sim`]: one episode, tick by tick: SUMO, world snapshot, agent, vehicle model.
//! - [`dataset`]: the training-data log (frames of the expert's drives) and reading it.
//! - [`train`]: training samples from the logs (sensors re-rendered, augmented).
//! - [`eval`]: leaderboard 1.0 criteria, penalties, scores, results.json and summary.md;
//!   the batch runner (jobs, resume, shards) and scenario regression.
//! - [`plot`]: a PNG per route: the map, the route, the driven path, the infractions.
//! - [`record`]: recordings of a run for people (camera, BEV, top-down PNGs and a GIF).
//! - [`bench`](mod@bench): measured speed beside the alternatives (`tat-sumo bench`).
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
pub mod eval;
pub mod geom;
pub mod model;
pub mod net;
pub mod plot;
pub mod provision;
pub mod record;
pub mod scenario;
pub mod sensors;
pub mod sim;
pub mod traci;
pub mod train;
pub mod units;
pub mod world;
