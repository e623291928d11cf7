//! The two tiers of TraCI errors.
//!
//! A *refused* command (SUMO answered with status 0xFF or 0x01: unknown vehicle, bad
//! value) is recoverable: the connection is fine and the next command works. Anything
//! that breaks the agreement about where the next byte belongs (I/O error, EOF,
//! truncated or oversized message, a reply for the wrong command, a bad type tag, a
//! timeout) is *fatal*: the client refuses further use, see [`TraciError::is_fatal`].

use super::codec::DecodeError;
use std::time::Duration;

/// Errors of the TraCI client and the SUMO launcher.
#[derive(Debug, thiserror::Error)]
pub enum TraciError {
    /// SUMO refused the command; the connection stays usable.
    #[error("SUMO refused command 0x{cmd:02x} ({}): {message}", status_name(*.status))]
    Refused {
        cmd: u8,
        status: u8,
        message: String,
    },
    /// The command was queued behind a refused one and SUMO did not answer it.
    #[error("command 0x{cmd:02x} was not executed: an earlier command of the same message failed")]
    NotExecuted { cmd: u8 },
    /// A request that cannot be encoded (checked before anything is sent).
    #[error("invalid request: {0}")]
    InvalidRequest(String),
    /// Reading or writing the socket failed.
    #[error("TraCI connection broken: {0}")]
    Io(#[from] std::io::Error),
    /// SUMO closed the socket.
    #[error("SUMO closed the TraCI connection{0}")]
    Closed(String),
    /// The reply could not be decoded or did not match the request.
    #[error("malformed reply from SUMO: {0}")]
    Protocol(#[from] DecodeError),
    /// A reply announced a size beyond the configured maximum.
    #[error("reply of {len} bytes exceeds the limit of {max} bytes")]
    TooLarge { len: u64, max: usize },
    /// No (complete) reply arrived in time.
    #[error("no reply from SUMO within {0:?}")]
    Timeout(Duration),
    /// The client saw a fatal error earlier and refuses further use.
    #[error("TraCI client unusable after an earlier fatal error: {0}")]
    Unusable(String),
    /// SUMO could not be started, or died before accepting the connection.
    #[error("could not start SUMO: {reason}{}", tail_text(.output))]
    Launch { reason: String, output: String },
}

fn status_name(s: u8) -> &'static str {
    match s {
        0x01 => "not implemented",
        0xFF => "error",
        _ => "unknown status",
    }
}

fn tail_text(t: &str) -> String {
    if t.is_empty() {
        String::new()
    } else {
        format!("\n--- last SUMO output ---\n{t}")
    }
}

impl TraciError {
    /// Whether the connection is gone for good (true for everything but a refused,
    /// skipped or invalid request).
    pub fn is_fatal(&self) -> bool {
        !matches!(
            self,
            TraciError::Refused { .. }
                | TraciError::NotExecuted { .. }
                | TraciError::InvalidRequest(_)
        )
    }
}
