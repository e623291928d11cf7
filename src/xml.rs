//! Writing the XML files SUMO and the leaderboard read (route files, demand, scenario
//! files, the towns' build header), through one `quick-xml` writer with the project's
//! layout: the UTF-8 declaration, one element a line, two spaces of indentation per
//! level, `<empty/>` elements with no space before the slash, and a final newline.
//!
//! ```
//! use tat_sumo::xml::XmlWriter;
//! let mut w = XmlWriter::new();
//! w.start("routes", &[]);
//! w.empty("route", &[("id", "a&b".into())]);
//! w.end("routes");
//! assert_eq!(
//!     w.finish(),
//!     "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n  <route id=\"a&amp;b\"/>\n</routes>\n"
//! );
//! ```
//!
//! Attribute values are escaped by quick-xml (`&`, `<`, `>`, `"` and `'`) and, here,
//! tabs and line breaks as character references too (a reader turns them into spaces
//! otherwise, so an id holding one would not read back as written); comments are
//! written as given and must not hold `--`.

use quick_xml::events::attributes::Attribute;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

/// A document being written into memory. Writing into a `Vec` cannot fail, so no
/// method returns an error.
pub struct XmlWriter {
    w: Writer<Vec<u8>>,
}

impl Default for XmlWriter {
    fn default() -> Self {
        Self::new()
    }
}

impl XmlWriter {
    /// A document, its XML declaration written.
    pub fn new() -> Self {
        let mut w = Self {
            w: Writer::new_with_indent(Vec::new(), b' ', 2),
        };
        w.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
        w
    }

    fn event(&mut self, e: Event) {
        // The sink is a Vec<u8>: `write_all` on it never fails.
        let _ = self.w.write_event(e);
    }

    fn tag<'a>(name: &'a str, attributes: &'a [(&'a str, String)]) -> BytesStart<'a> {
        tag(name, attributes)
    }

    /// `<!--text-->` on a line of its own (`text` as given, usually with a space at
    /// each end).
    pub fn comment(&mut self, text: &str) {
        self.event(Event::Comment(BytesText::from_escaped(text)));
    }

    /// `<name a="v" ...>`, its children indented one level more.
    pub fn start(&mut self, name: &str, attributes: &[(&str, String)]) {
        self.event(Event::Start(Self::tag(name, attributes)));
    }

    /// `<name a="v" .../>`.
    pub fn empty(&mut self, name: &str, attributes: &[(&str, String)]) {
        self.event(Event::Empty(Self::tag(name, attributes)));
    }

    /// `</name>`.
    pub fn end(&mut self, name: &str) {
        self.event(Event::End(BytesEnd::new(name)));
    }

    /// The document, with a final newline.
    pub fn finish(self) -> String {
        let mut bytes = self.w.into_inner();
        bytes.push(b'\n');
        // Everything written came from `&str`s, so it is UTF-8.
        String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into())
    }
}

fn tag<'a>(name: &'a str, attributes: &'a [(&'a str, String)]) -> BytesStart<'a> {
    let mut t = BytesStart::new(name);
    for (k, v) in attributes {
        let escaped = quick_xml::escape::escape(v.as_str())
            .replace('\t', "&#9;")
            .replace('\n', "&#10;")
            .replace('\r', "&#13;");
        // Bytes are taken as already escaped.
        t.push_attribute(Attribute::from((k.as_bytes(), escaped.as_bytes())));
    }
    t
}

/// `<name a="v" .../>` alone (no declaration, no newline), e.g. one element of a
/// file quoted in a message.
pub fn empty_element(name: &str, attributes: &[(&str, String)]) -> String {
    let mut w = Writer::new(Vec::new());
    let _ = w.write_event(Event::Empty(tag(name, attributes)));
    String::from_utf8(w.into_inner()).unwrap_or_default()
}

/// `<!--text-->` alone (no declaration, no newline), for a header spliced into a file
/// written by another tool; `None` if `text` holds `--` (no XML comment can hold it).
pub fn comment(text: &str) -> Option<String> {
    if text.contains("--") || text.ends_with('-') {
        return None;
    }
    let mut w = Writer::new(Vec::new());
    let _ = w.write_event(Event::Comment(BytesText::from_escaped(text)));
    String::from_utf8(w.into_inner()).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_elements_comments_and_escapes() {
        let mut w = XmlWriter::new();
        w.comment(" made here ");
        w.start("a", &[("x", "1".into()), ("y", "<\"'&>".into())]);
        w.start("b", &[]);
        w.empty("c", &[("z", "2.50".into())]);
        w.end("b");
        w.end("a");
        assert_eq!(
            w.finish(),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- made here -->\n<a x=\"1\" y=\"&lt;&quot;&apos;&amp;&gt;\">\n  <b>\n    <c z=\"2.50\"/>\n  </b>\n</a>\n"
        );
    }

    #[test]
    fn a_comment_alone() {
        assert_eq!(comment(" a\n   b ").as_deref(), Some("<!-- a\n   b -->"));
        assert_eq!(comment(" a -- b "), None);
        assert_eq!(comment(" a -"), None);
    }
}
