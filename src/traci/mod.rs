//! TraCI: an async (tokio) client for SUMO 1.28 (API 22), written from the protocol.
//!
//! - [`codec`]: typed values, command framing, a bounds-checked reader (no I/O).
//! - [`client`]: the TCP connection, [`Batch`] (a tick's reads and writes in ONE
//!   message) and typed [`Handle`]s into the [`Reply`].
//! - [`request`]: the [`Request`] trait and the generic domain helpers every per-variable
//!   builder is a one-liner over.
//! - one module per domain: [`simulation`], [`vehicle`], [`person`], [`trafficlight`],
//!   [`route`], [`lane`], [`edge`], [`vehicletype`], [`junction`].
//! - [`subscription`]: variable/context subscriptions, filters, and per-step results
//!   keyed by (object, domain).
//! - [`launcher`]: start `sumo` on a free port, drain its output, stop it on drop.
//! - [`error`]: refused (recoverable) vs fatal errors.
//!
//! ```no_run
//! # async fn demo() -> Result<(), tat_sumo::traci::TraciError> {
//! use tat_sumo::traci::{vehicle, simulation, Sumo, SumoConfig};
//! let (_sumo, mut client) = Sumo::start(&SumoConfig::new("town.net.xml")).await?;
//! let mut b = client.batch();
//! let speed = b.push(vehicle::speed("ego"));
//! let t = b.push(simulation::time());
//! b.step();
//! let mut reply = b.send().await?;
//! println!("{} m/s at {} s", reply.get(speed)?, reply.get(t)?);
//! # Ok(()) }
//! ```

pub mod client;
pub mod codec;
pub mod constants;
pub mod edge;
pub mod error;
pub mod junction;
pub mod lane;
pub mod launcher;
pub mod person;
pub mod request;
pub mod route;
pub mod simulation;
pub mod subscription;
pub mod trafficlight;
pub mod vehicle;
pub mod vehicletype;

pub use client::{Batch, Client, ClientOptions, GetVersion, Handle, Reply, SimulationStep};
pub use codec::{Color, Value};
pub use error::TraciError;
pub use launcher::{Sumo, SumoConfig};
pub use request::Request;
pub use subscription::{ContextKey, Domain, SubscriptionResults};
