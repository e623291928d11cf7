//! What can go wrong reading a net: every parse error names the file, the line and
//! column, the element (`<lane id="x_0">`) and, where one is at fault, the attribute
//! (the project's one [`ParseError`], shared with the other file readers).

use crate::file_error::FileError;
pub use crate::file_error::{ParseError, Problem};

/// An error reading or querying a net.
#[derive(Debug, thiserror::Error)]
pub enum NetError {
    /// The file could not be read (or un-gzipped), or is not a valid SUMO net.
    #[error(transparent)]
    File(#[from] FileError),
    /// A SUMO id that the net does not hold.
    #[error("no {kind} with id {id:?} in the net")]
    UnknownId { kind: &'static str, id: String },
}

impl From<Box<ParseError>> for NetError {
    fn from(e: Box<ParseError>) -> Self {
        NetError::File(FileError::Parse(e))
    }
}
