//! JSON text as Python's `json.dump(v, indent=4, sort_keys=True)` writes it, for
//! `results.json` (tools written for the leaderboard diff and parse it as Python
//! wrote it): a `serde_json` [`Formatter`] and a key-sorting view of a [`Value`].
//!
//! - Layout: Python's `indent=4` puts every array item and object member on a line of
//!   its own, separated by `,` (no trailing space), with `": "` between key and value,
//!   and writes empty containers as `[]` and `{}` — exactly serde_json's pretty layout
//!   with a 4-space indent, so those methods are [`PrettyFormatter`]'s.
//! - Floats: Python's `repr` (`score::py_float`: `1.0`, `1e-05`, `1e+16`).
//! - Strings: `ensure_ascii=True`: everything outside `' '..='~'` as `\uXXXX`
//!   (UTF-16, lowercase hex), `\n` `\r` `\t` `\b` `\f` `\"` `\\` as serde_json escapes them.
//! - Keys: sorted by code point ([`SortedKeys`]), whatever order the map keeps.

use serde::{Serialize, Serializer};
use serde_json::ser::{CharEscape, Formatter, PrettyFormatter};
use serde_json::Value;
use std::io;

/// Python's `json` layout, floats and string escapes (see the module docs).
pub struct PyFormatter {
    pretty: PrettyFormatter<'static>,
}

impl Default for PyFormatter {
    fn default() -> Self {
        Self {
            pretty: PrettyFormatter::with_indent(b"    "),
        }
    }
}

/// `v` as Python's `json.dumps(v, indent=4, sort_keys=True)`.
pub fn to_string(v: &Value) -> String {
    let mut out = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(&mut out, PyFormatter::default());
    // A Value into a Vec: neither the data (no map keys other than strings) nor the
    // sink can fail.
    let _ = SortedKeys(v).serialize(&mut ser);
    // The formatter writes only ASCII.
    String::from_utf8(out).unwrap_or_default()
}

/// A [`Value`] serialised with every object's keys in sorted order (Python's
/// `sort_keys=True`: by code point, which is UTF-8 byte order).
pub struct SortedKeys<'a>(pub &'a Value);

impl Serialize for SortedKeys<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Value::Array(a) => s.collect_seq(a.iter().map(SortedKeys)),
            Value::Object(m) => {
                let mut members: Vec<(&String, &Value)> = m.iter().collect();
                members.sort_by(|a, b| a.0.cmp(b.0));
                s.collect_map(members.into_iter().map(|(k, v)| (k, SortedKeys(v))))
            }
            v => v.serialize(s),
        }
    }
}

impl Formatter for PyFormatter {
    fn write_f64<W: ?Sized + io::Write>(&mut self, w: &mut W, x: f64) -> io::Result<()> {
        // json.dump's spellings of the non-finite floats (a `Value` holds none).
        let s = if x.is_nan() {
            "NaN".to_string()
        } else if x.is_infinite() {
            if x > 0.0 { "Infinity" } else { "-Infinity" }.to_string()
        } else {
            super::py_float(x)
        };
        w.write_all(s.as_bytes())
    }

    fn write_f32<W: ?Sized + io::Write>(&mut self, w: &mut W, x: f32) -> io::Result<()> {
        self.write_f64(w, f64::from(x))
    }

    /// The unescaped runs between serde_json's escapes: printable ASCII as is, the
    /// rest (DEL and everything above) as `\uXXXX` (`ensure_ascii`).
    fn write_string_fragment<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        fragment: &str,
    ) -> io::Result<()> {
        let mut rest = fragment;
        while let Some(i) = rest.find(|c: char| !(' '..='~').contains(&c)) {
            w.write_all(&rest.as_bytes()[..i])?;
            let c = rest[i..].chars().next().unwrap_or(' ');
            let mut buf = [0u16; 2];
            for u in c.encode_utf16(&mut buf) {
                write!(w, "\\u{u:04x}")?;
            }
            rest = &rest[i + c.len_utf8()..];
        }
        w.write_all(rest.as_bytes())
    }

    fn write_char_escape<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        e: CharEscape,
    ) -> io::Result<()> {
        // serde_json's escapes are Python's (`\u00XX` in lowercase for the other
        // control characters).
        self.pretty.write_char_escape(w, e)
    }

    fn begin_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.begin_array(w)
    }

    fn end_array<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.end_array(w)
    }

    fn begin_array_value<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.pretty.begin_array_value(w, first)
    }

    fn end_array_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.end_array_value(w)
    }

    fn begin_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.begin_object(w)
    }

    fn end_object<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.end_object(w)
    }

    fn begin_object_key<W: ?Sized + io::Write>(
        &mut self,
        w: &mut W,
        first: bool,
    ) -> io::Result<()> {
        self.pretty.begin_object_key(w, first)
    }

    fn begin_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.begin_object_value(w)
    }

    fn end_object_value<W: ?Sized + io::Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.pretty.end_object_value(w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn python_layout_floats_and_escapes() {
        let v = serde_json::json!({
            "b": [1, 2.0, [], {}, [0.1], 1e-5, -0.0, 1e16, u64::MAX, -3],
            "a": {"z": "é\u{1F600}\u{7f}\"\\\n\u{1}/~", "y": null, "x": true},
        });
        // What Python 3 prints for the same dict:
        // json.dumps(d, indent=4, sort_keys=True)
        let want = r#"{
    "a": {
        "x": true,
        "y": null,
        "z": "\u00e9\ud83d\ude00\u007f\"\\\n\u0001/~"
    },
    "b": [
        1,
        2.0,
        [],
        {},
        [
            0.1
        ],
        1e-05,
        -0.0,
        1e+16,
        18446744073709551615,
        -3
    ]
}"#;
        assert_eq!(to_string(&v), want);
        assert_eq!(to_string(&serde_json::json!([])), "[]");
        assert_eq!(to_string(&serde_json::json!("x")), "\"x\"");
    }
}
