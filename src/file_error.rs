//! What can go wrong reading one of the project's input files (a net, a route file, a
//! scenario file, a regression scenario): it cannot be read ([`FileError::Io`]), or its
//! content is wrong ([`ParseError`]: the file, the line and column, the element at
//! fault (`<lane id="x_0">`, `[[event]]`), the attribute or key, and what was
//! expected). One type for every reader, so every message has the same shape:
//!
//! ```text
//! routes/a.xml:3:5: <route id="7"> <waypoint>: attribute "y": expected a finite number, found "abc"
//! ```

use std::path::{Path, PathBuf};

/// An input file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The file could not be read (or un-gzipped).
    #[error("cannot read {}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Its content is malformed.
    #[error(transparent)]
    Parse(#[from] Box<ParseError>),
}

impl From<ParseError> for FileError {
    fn from(e: ParseError) -> Self {
        Self::Parse(Box::new(e))
    }
}

impl FileError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }

    /// The malformed-content error, if this is one.
    pub fn parse_error(&self) -> Option<&ParseError> {
        match self {
            Self::Parse(e) => Some(e),
            Self::Io { .. } => None,
        }
    }
}

/// `std::fs::read_to_string`, failing with [`FileError::Io`].
pub fn read_to_string(path: &Path) -> Result<String, FileError> {
    std::fs::read_to_string(path).map_err(|source| FileError::io(path, source))
}

/// A malformed file: where, and what was wrong.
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
    /// The element at fault, printed as its start tag with its `id` (`<lane id="x_0">`)
    /// or, in TOML, as its table (`[[event]]`); `None` for broken syntax.
    pub element: Option<String>,
    /// The attribute (TOML: key) at fault, if one is.
    pub attribute: Option<String>,
    pub problem: Problem,
}

impl ParseError {
    /// A problem at `line`:`column` of `path`, with no element or attribute named.
    pub fn new(path: impl Into<PathBuf>, (line, column): (u32, u32), problem: Problem) -> Self {
        Self {
            path: path.into(),
            line,
            column,
            element: None,
            attribute: None,
            problem,
        }
    }

    /// The same, naming the element at fault.
    pub fn in_element(mut self, element: impl Into<String>) -> Self {
        self.element = Some(element.into());
        self
    }

    /// The same, naming the attribute (or key) at fault.
    pub fn at_attribute(mut self, attribute: impl Into<String>) -> Self {
        self.attribute = Some(attribute.into());
        self
    }

    /// Text that roxmltree could not parse.
    pub fn xml(path: impl Into<PathBuf>, e: &roxmltree::Error) -> Self {
        let pos = e.pos();
        Self::new(path, (pos.row, pos.col), Problem::Xml(e.to_string()))
    }
}

/// The 1-based line and column (in characters) of byte `offset` of `text`, as
/// roxmltree counts them; for readers (TOML) whose errors give byte spans.
pub fn line_col(text: &str, offset: usize) -> (u32, u32) {
    let mut at = offset.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before
        .rsplit('\n')
        .next()
        .map(|l| l.chars().count() + 1)
        .unwrap_or(1);
    (
        u32::try_from(line).unwrap_or(u32::MAX),
        u32::try_from(col).unwrap_or(u32::MAX),
    )
}

/// The kinds of malformed input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    /// The text is not well-formed XML.
    #[error("not well-formed XML: {0}")]
    Xml(String),
    /// The text is not valid TOML for its schema (the TOML reader's message, which
    /// names the unknown or missing key).
    #[error("{0}")]
    Toml(String),
    /// The root element is not the one the file must have (`<routes>`, or
    /// `<routes> or <scenarios>`).
    #[error("expected a {expected} root element, found <{found}>")]
    Root {
        expected: &'static str,
        found: String,
    },
    #[error("missing required attribute")]
    MissingAttribute,
    #[error("missing required element <{0}>")]
    MissingElement(&'static str),
    /// Fewer children than needed (`at least 2 <waypoint>s`).
    #[error("expected at least {min} {what}, found {found}")]
    TooFew {
        min: usize,
        what: &'static str,
        found: usize,
    },
    #[error("expected {expected}, found {found:?}")]
    Invalid { expected: String, found: String },
    #[error("names unknown {kind} {id:?}")]
    UnknownRef { kind: &'static str, id: String },
    #[error("duplicate {kind} id {id:?}")]
    Duplicate { kind: &'static str, id: String },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_file_line_column_element_attribute_and_expectation() {
        let e = ParseError::new(
            "a.xml",
            (3, 5),
            Problem::Invalid {
                expected: "a finite number".into(),
                found: "abc".into(),
            },
        )
        .in_element("<route id=\"7\"> <waypoint>")
        .at_attribute("y");
        assert_eq!(
            e.to_string(),
            "a.xml:3:5: <route id=\"7\"> <waypoint>: attribute \"y\": expected a finite number, found \"abc\""
        );
        let f = FileError::from(ParseError::new(
            "b.xml",
            (1, 1),
            Problem::MissingElement("route"),
        ));
        assert_eq!(f.to_string(), "b.xml:1:1: missing required element <route>");
        assert!(f.parse_error().is_some());
    }

    #[test]
    fn line_col_counts_characters() {
        let t = "ab\ncäd\n";
        assert_eq!(line_col(t, 0), (1, 1));
        assert_eq!(line_col(t, 3), (2, 1));
        assert_eq!(line_col(t, 6), (2, 3));
        assert_eq!(line_col(t, 5), (2, 2)); // inside 'ä'
        assert_eq!(line_col(t, 99), (3, 1));
    }
}
