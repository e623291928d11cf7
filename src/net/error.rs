//! What can go wrong reading a net: every parse error names the file, the line and
//! column, the element (`<lane id="x_0">`) and, where one is at fault, the attribute.

use std::path::PathBuf;

/// An error reading or querying a net.
#[derive(Debug, thiserror::Error)]
pub enum NetError {
    /// The file could not be read (or un-gzipped).
    #[error("cannot read {}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The content is not a valid SUMO net.
    #[error(transparent)]
    Parse(#[from] Box<ParseError>),
    /// A SUMO id that the net does not hold.
    #[error("no {kind} with id {id:?} in the net")]
    UnknownId { kind: &'static str, id: String },
}

/// A malformed net: where, and what was wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}:{line}:{column}: {}{}{problem}", path.display(),
        element.as_ref().map(|e| format!("{e}: ")).unwrap_or_default(),
        attribute.as_ref().map(|a| format!("attribute {a:?}: ")).unwrap_or_default())]
pub struct ParseError {
    /// The file, as given by the caller (`<string>` for in-memory text).
    pub path: PathBuf,
    /// 1-based line.
    pub line: u32,
    /// 1-based column.
    pub column: u32,
    /// The element at fault, printed as its start tag with its `id` (`<lane id="x_0">`);
    /// `None` for broken XML.
    pub element: Option<String>,
    /// The attribute at fault, if one is.
    pub attribute: Option<String>,
    pub problem: Problem,
}

/// The kinds of malformed input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    /// The text is not well-formed XML.
    #[error("XML: {0}")]
    Xml(String),
    #[error("missing required attribute")]
    MissingAttribute,
    #[error("missing required element <{0}>")]
    MissingElement(&'static str),
    #[error("expected {expected}, found {found:?}")]
    Invalid { expected: String, found: String },
    #[error("names unknown {kind} {id:?}")]
    UnknownRef { kind: &'static str, id: String },
    #[error("duplicate {kind} id {id:?}")]
    Duplicate { kind: &'static str, id: String },
}
