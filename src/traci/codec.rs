//! The TraCI wire codec: typed values, command framing and a bounds-checked reader.
//! No I/O happens here, so everything is unit-testable on byte literals.
//!
//! Layout facts (big-endian throughout, see the reference §1.2–1.3): a message is an
//! `int32` total length (counting itself) followed by commands; a command is
//! `ubyte len, ubyte id, content` when it fits in 255 bytes, else
//! `ubyte 0, int32 len, ubyte id, content` (the int counts all 6 header bytes).
//!
//! The [`Reader`] never panics and never trusts a length field: every count is checked
//! against the bytes that remain before anything is allocated, and compound nesting is
//! bounded so a hostile message cannot overflow the stack.

use crate::geom::{Point2, Point3};

/// Type tags of TraCI values.
pub mod tag {
    pub const LON_LAT: u8 = 0x00;
    pub const POSITION_2D: u8 = 0x01;
    pub const LON_LAT_ALT: u8 = 0x02;
    pub const POSITION_3D: u8 = 0x03;
    pub const ROAD_POSITION: u8 = 0x04;
    pub const POLYGON: u8 = 0x06;
    pub const UBYTE: u8 = 0x07;
    pub const BYTE: u8 = 0x08;
    pub const INTEGER: u8 = 0x09;
    pub const DOUBLE: u8 = 0x0B;
    pub const STRING: u8 = 0x0C;
    pub const STRING_LIST: u8 = 0x0E;
    pub const COMPOUND: u8 = 0x0F;
    pub const DOUBLE_LIST: u8 = 0x10;
    pub const COLOR: u8 = 0x11;
}

/// Deepest compound nesting the decoder follows (SUMO's deepest real layout is 3).
pub const MAX_DEPTH: usize = 16;

/// Why bytes could not be decoded. Always fatal for a connection: the stream and the
/// client no longer agree on where values start.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DecodeError {
    #[error("message truncated: needed {needed} more bytes, {available} left")]
    Truncated { needed: usize, available: usize },
    #[error("invalid length {len} for {what} ({available} bytes left)")]
    BadLength {
        what: &'static str,
        len: i64,
        available: usize,
    },
    #[error("expected value type 0x{expected:02x}, got 0x{found:02x}")]
    UnexpectedType { expected: u8, found: u8 },
    #[error("unknown value type 0x{0:02x}")]
    UnknownType(u8),
    #[error("compound values nested deeper than {MAX_DEPTH}")]
    TooDeep,
    #[error("{0}")]
    Invalid(String),
}

/// A colour, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Color {
    pub r: u8,
    pub g: u8,
    pub b: u8,
    pub a: u8,
}

impl Color {
    /// An opaque colour.
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Color { r, g, b, a: 255 }
    }
}

/// A position on the road map: edge id, distance along it (m), lane index.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadPosition {
    pub edge: String,
    pub pos: f64,
    pub lane: u8,
}

/// Any TraCI value, as decoded generically (subscription results, compound items).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    UByte(u8),
    Byte(i8),
    Int(i32),
    Double(f64),
    String(String),
    StringList(Vec<String>),
    Compound(Vec<Value>),
    DoubleList(Vec<f64>),
    Color(Color),
    Polygon(Vec<Point2>),
    Pos2D(Point2),
    Pos3D(Point3),
    /// Longitude, latitude (degrees).
    LonLat(f64, f64),
    /// Longitude, latitude (degrees), altitude (m).
    LonLatAlt(f64, f64, f64),
    RoadPosition(RoadPosition),
}

impl Value {
    /// This value as a double, if it is one (integers widen).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Double(v) => Some(*v),
            Value::Int(v) => Some(*v as f64),
            _ => None,
        }
    }
    /// This value as an integer, if it is one.
    pub fn as_i32(&self) -> Option<i32> {
        match self {
            Value::Int(v) => Some(*v),
            Value::UByte(v) => Some(*v as i32),
            Value::Byte(v) => Some(*v as i32),
            _ => None,
        }
    }
    /// This value as a string, if it is one.
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(s) => Some(s),
            _ => None,
        }
    }
    /// This value as a 2-D point (a 3-D position drops z).
    pub fn as_point2(&self) -> Option<Point2> {
        match self {
            Value::Pos2D(p) => Some(*p),
            Value::Pos3D(p) => Some(Point2::new(p.x, p.y)),
            _ => None,
        }
    }
    /// This value as a string list, if it is one.
    pub fn as_string_list(&self) -> Option<&[String]> {
        match self {
            Value::StringList(v) => Some(v),
            _ => None,
        }
    }
}

// ---------------------------------------------------------------------------------
// Encoding

/// Appends TraCI encodings to a reusable byte buffer.
#[derive(Debug, Default)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// The bytes written so far.
    pub fn as_bytes(&self) -> &[u8] {
        &self.buf
    }
    /// Bytes written so far.
    pub fn len(&self) -> usize {
        self.buf.len()
    }
    /// Whether nothing was written.
    pub fn is_empty(&self) -> bool {
        self.buf.is_empty()
    }
    /// Forget the contents but keep the allocation (buffers are reused every tick).
    pub fn clear(&mut self) {
        self.buf.clear();
    }

    /// Start a message: a 4-byte length placeholder, patched by [`Writer::finish_message`].
    pub fn begin_message(&mut self) {
        self.buf.clear();
        self.buf.extend_from_slice(&[0; 4]);
    }
    /// Patch the message length. Fails when the message exceeds the int32 range.
    pub fn finish_message(&mut self) -> Result<&[u8], DecodeError> {
        let len = i32::try_from(self.buf.len()).map_err(|_| DecodeError::BadLength {
            what: "outgoing message",
            len: self.buf.len() as i64,
            available: i32::MAX as usize,
        })?;
        self.buf[..4].copy_from_slice(&len.to_be_bytes());
        Ok(&self.buf)
    }

    /// Write one command: `body` writes its content; the length header is chosen
    /// afterwards (1 byte when the command fits in 255 bytes, else `0` + int32).
    pub fn command(&mut self, id: u8, body: impl FnOnce(&mut Writer)) {
        let start = self.buf.len();
        self.buf.push(0);
        self.buf.push(id);
        body(self);
        let len = self.buf.len() - start;
        if len <= 255 {
            self.buf[start] = len as u8;
        } else {
            // Extended form: the int32 counts the 0 byte, itself, the id and the content.
            let total = (len + 4) as u32;
            self.buf.splice(start + 1..start + 1, total.to_be_bytes());
        }
    }

    pub fn u8(&mut self, v: u8) {
        self.buf.push(v);
    }
    pub fn i8(&mut self, v: i8) {
        self.buf.push(v as u8);
    }
    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_be_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_be_bytes());
    }
    /// A raw (untagged) string: int32 length + UTF-8 bytes.
    pub fn string(&mut self, s: &str) {
        self.i32(s.len() as i32);
        self.buf.extend_from_slice(s.as_bytes());
    }
    /// A raw string list: int32 count + strings.
    pub fn string_list<S: AsRef<str>>(&mut self, items: &[S]) {
        self.i32(items.len() as i32);
        for s in items {
            self.string(s.as_ref());
        }
    }

    pub fn typed_u8(&mut self, v: u8) {
        self.u8(tag::UBYTE);
        self.u8(v);
    }
    pub fn typed_i8(&mut self, v: i8) {
        self.u8(tag::BYTE);
        self.i8(v);
    }
    pub fn typed_i32(&mut self, v: i32) {
        self.u8(tag::INTEGER);
        self.i32(v);
    }
    pub fn typed_f64(&mut self, v: f64) {
        self.u8(tag::DOUBLE);
        self.f64(v);
    }
    pub fn typed_string(&mut self, s: &str) {
        self.u8(tag::STRING);
        self.string(s);
    }
    pub fn typed_string_list<S: AsRef<str>>(&mut self, items: &[S]) {
        self.u8(tag::STRING_LIST);
        self.string_list(items);
    }
    /// A compound header; the caller writes `n` typed items after it.
    pub fn compound(&mut self, n: i32) {
        self.u8(tag::COMPOUND);
        self.i32(n);
    }
    pub fn typed_double_list(&mut self, v: &[f64]) {
        self.u8(tag::DOUBLE_LIST);
        self.i32(v.len() as i32);
        for x in v {
            self.f64(*x);
        }
    }
    pub fn typed_color(&mut self, c: Color) {
        self.buf
            .extend_from_slice(&[tag::COLOR, c.r, c.g, c.b, c.a]);
    }
    pub fn typed_pos2(&mut self, p: Point2) {
        self.u8(tag::POSITION_2D);
        self.f64(p.x);
        self.f64(p.y);
    }
    pub fn typed_pos3(&mut self, p: Point3) {
        self.u8(tag::POSITION_3D);
        self.f64(p.x);
        self.f64(p.y);
        self.f64(p.z);
    }
    /// A polygon: ubyte count (or 0 + int32 count above 255) and (x, y) pairs.
    pub fn typed_polygon(&mut self, pts: &[Point2]) {
        self.u8(tag::POLYGON);
        if pts.len() <= 255 {
            self.u8(pts.len() as u8);
        } else {
            self.u8(0);
            self.i32(pts.len() as i32);
        }
        for p in pts {
            self.f64(p.x);
            self.f64(p.y);
        }
    }

    /// Any value with its type tag.
    pub fn value(&mut self, v: &Value) {
        match v {
            Value::UByte(x) => self.typed_u8(*x),
            Value::Byte(x) => self.typed_i8(*x),
            Value::Int(x) => self.typed_i32(*x),
            Value::Double(x) => self.typed_f64(*x),
            Value::String(s) => self.typed_string(s),
            Value::StringList(l) => self.typed_string_list(l),
            Value::Compound(items) => {
                self.compound(items.len() as i32);
                for it in items {
                    self.value(it);
                }
            }
            Value::DoubleList(l) => self.typed_double_list(l),
            Value::Color(c) => self.typed_color(*c),
            Value::Polygon(p) => self.typed_polygon(p),
            Value::Pos2D(p) => self.typed_pos2(*p),
            Value::Pos3D(p) => self.typed_pos3(*p),
            Value::LonLat(a, b) => {
                self.u8(tag::LON_LAT);
                self.f64(*a);
                self.f64(*b);
            }
            Value::LonLatAlt(a, b, c) => {
                self.u8(tag::LON_LAT_ALT);
                self.f64(*a);
                self.f64(*b);
                self.f64(*c);
            }
            Value::RoadPosition(r) => {
                self.u8(tag::ROAD_POSITION);
                self.string(&r.edge);
                self.f64(r.pos);
                self.u8(r.lane);
            }
        }
    }
}

// ---------------------------------------------------------------------------------
// Decoding

/// A cursor over received bytes. Positions are absolute offsets into `buf`, so a
/// sub-reader over one command can report where its value lies in the whole message.
#[derive(Clone, Debug)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
    end: usize,
}

impl<'a> Reader<'a> {
    /// A reader over all of `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        Reader {
            buf,
            pos: 0,
            end: buf.len(),
        }
    }
    /// A reader over `buf[start..end]` (clamped to the buffer).
    pub fn range(buf: &'a [u8], start: usize, end: usize) -> Self {
        let end = end.min(buf.len());
        Reader {
            buf,
            pos: start.min(end),
            end,
        }
    }
    /// Absolute position of the cursor.
    pub fn pos(&self) -> usize {
        self.pos
    }
    /// Absolute end of this reader's window.
    pub fn end(&self) -> usize {
        self.end
    }
    /// Bytes left in the window.
    pub fn remaining(&self) -> usize {
        self.end - self.pos
    }
    /// Whether the window is used up.
    pub fn is_empty(&self) -> bool {
        self.pos >= self.end
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], DecodeError> {
        if n > self.remaining() {
            return Err(DecodeError::Truncated {
                needed: n,
                available: self.remaining(),
            });
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], DecodeError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N)?);
        Ok(a)
    }

    pub fn u8(&mut self) -> Result<u8, DecodeError> {
        Ok(self.take(1)?[0])
    }
    pub fn i8(&mut self) -> Result<i8, DecodeError> {
        Ok(self.u8()? as i8)
    }
    pub fn i32(&mut self) -> Result<i32, DecodeError> {
        Ok(i32::from_be_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64, DecodeError> {
        Ok(f64::from_be_bytes(self.array()?))
    }

    /// A count of items of at least `item_size` bytes each, checked against what is left
    /// (so no absurd allocation follows from a corrupt length).
    fn count(&mut self, what: &'static str, item_size: usize) -> Result<usize, DecodeError> {
        let n = self.i32()?;
        self.check_count(what, n as i64, item_size)
    }
    fn check_count(
        &self,
        what: &'static str,
        n: i64,
        item_size: usize,
    ) -> Result<usize, DecodeError> {
        let available = self.remaining();
        if n < 0 || (n as u64).saturating_mul(item_size as u64) > available as u64 {
            return Err(DecodeError::BadLength {
                what,
                len: n,
                available,
            });
        }
        Ok(n as usize)
    }

    /// A raw string (int32 length + bytes). Invalid UTF-8 is replaced, not an error.
    pub fn string(&mut self) -> Result<String, DecodeError> {
        let n = self.count("string", 1)?;
        Ok(String::from_utf8_lossy(self.take(n)?).into_owned())
    }
    /// Skip a raw string, returning its bytes.
    pub fn string_bytes(&mut self) -> Result<&'a [u8], DecodeError> {
        let n = self.count("string", 1)?;
        self.take(n)
    }
    /// A raw string list.
    pub fn string_list(&mut self) -> Result<Vec<String>, DecodeError> {
        let n = self.count("string list", 4)?;
        let mut v = Vec::with_capacity(n);
        for _ in 0..n {
            v.push(self.string()?);
        }
        Ok(v)
    }

    /// Read a type tag and check it.
    pub fn expect_tag(&mut self, expected: u8) -> Result<(), DecodeError> {
        let found = self.u8()?;
        if found == expected {
            Ok(())
        } else {
            Err(DecodeError::UnexpectedType { expected, found })
        }
    }
    /// A compound header; returns its item count (each item is at least 2 bytes).
    pub fn compound(&mut self) -> Result<usize, DecodeError> {
        self.expect_tag(tag::COMPOUND)?;
        self.count("compound", 2)
    }
    /// A compound header that must announce exactly `n` items.
    pub fn compound_of(&mut self, n: usize) -> Result<(), DecodeError> {
        let got = self.compound()?;
        if got != n {
            return Err(DecodeError::Invalid(format!(
                "compound of {got} items, expected {n}"
            )));
        }
        Ok(())
    }
    /// A typed value of type `T`.
    pub fn typed<T: Decode>(&mut self) -> Result<T, DecodeError> {
        T::decode(self)
    }

    /// Any typed value.
    pub fn value(&mut self) -> Result<Value, DecodeError> {
        self.value_at_depth(0)
    }

    fn value_at_depth(&mut self, depth: usize) -> Result<Value, DecodeError> {
        let t = self.u8()?;
        self.untagged_value(t, depth)
    }

    /// The value of a given type whose tag was already read.
    pub fn untagged_value(&mut self, t: u8, depth: usize) -> Result<Value, DecodeError> {
        Ok(match t {
            tag::UBYTE => Value::UByte(self.u8()?),
            tag::BYTE => Value::Byte(self.i8()?),
            tag::INTEGER => Value::Int(self.i32()?),
            tag::DOUBLE => Value::Double(self.f64()?),
            tag::STRING => Value::String(self.string()?),
            tag::STRING_LIST => Value::StringList(self.string_list()?),
            tag::COMPOUND => {
                if depth >= MAX_DEPTH {
                    return Err(DecodeError::TooDeep);
                }
                let n = self.count("compound", 2)?;
                let mut items = Vec::with_capacity(n);
                for _ in 0..n {
                    items.push(self.value_at_depth(depth + 1)?);
                }
                Value::Compound(items)
            }
            tag::DOUBLE_LIST => {
                let n = self.count("double list", 8)?;
                let mut v = Vec::with_capacity(n);
                for _ in 0..n {
                    v.push(self.f64()?);
                }
                Value::DoubleList(v)
            }
            tag::COLOR => {
                let [r, g, b, a] = self.array()?;
                Value::Color(Color { r, g, b, a })
            }
            tag::POLYGON => Value::Polygon(self.polygon_body()?),
            tag::POSITION_2D => Value::Pos2D(Point2::new(self.f64()?, self.f64()?)),
            tag::POSITION_3D => Value::Pos3D(Point3::new(self.f64()?, self.f64()?, self.f64()?)),
            tag::LON_LAT => Value::LonLat(self.f64()?, self.f64()?),
            tag::LON_LAT_ALT => Value::LonLatAlt(self.f64()?, self.f64()?, self.f64()?),
            tag::ROAD_POSITION => Value::RoadPosition(RoadPosition {
                edge: self.string()?,
                pos: self.f64()?,
                lane: self.u8()?,
            }),
            other => return Err(DecodeError::UnknownType(other)),
        })
    }

    fn polygon_body(&mut self) -> Result<Vec<Point2>, DecodeError> {
        let short = self.u8()?;
        let n = if short == 0 {
            self.count("polygon", 16)?
        } else {
            self.check_count("polygon", short as i64, 16)?
        };
        let mut pts = Vec::with_capacity(n);
        for _ in 0..n {
            pts.push(Point2::new(self.f64()?, self.f64()?));
        }
        Ok(pts)
    }

    /// One command: reads the length header (either form) and returns the command id and
    /// a reader over its content. The length is checked against the bytes left.
    pub fn command(&mut self) -> Result<(u8, Reader<'a>), DecodeError> {
        let start = self.pos;
        let short = self.u8()?;
        let (len, header) = if short == 0 {
            let l = self.i32()?;
            (l as i64, 6)
        } else {
            (short as i64, 2)
        };
        let available = self.end - start;
        if len < header || len as u64 > available as u64 {
            return Err(DecodeError::BadLength {
                what: "command",
                len,
                available,
            });
        }
        let id = self.u8()?;
        let end = start + len as usize;
        let content = Reader {
            buf: self.buf,
            pos: self.pos,
            end,
        };
        self.pos = end;
        Ok((id, content))
    }
}

/// A type that can be read as one typed TraCI value (type tag first).
pub trait Decode: Sized {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError>;
}

macro_rules! simple_decode {
    ($t:ty, $tag:expr, $read:ident) => {
        impl Decode for $t {
            fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
                r.expect_tag($tag)?;
                r.$read()
            }
        }
    };
}
simple_decode!(u8, tag::UBYTE, u8);
simple_decode!(i8, tag::BYTE, i8);
simple_decode!(i32, tag::INTEGER, i32);
simple_decode!(f64, tag::DOUBLE, f64);
simple_decode!(String, tag::STRING, string);
simple_decode!(Vec<String>, tag::STRING_LIST, string_list);

impl Decode for Value {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.value()
    }
}

impl Decode for Vec<f64> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.expect_tag(tag::DOUBLE_LIST)?;
        match r.untagged_value(tag::DOUBLE_LIST, 0)? {
            Value::DoubleList(v) => Ok(v),
            _ => Err(DecodeError::Invalid("double list".into())),
        }
    }
}

impl Decode for Color {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.expect_tag(tag::COLOR)?;
        let [r_, g, b, a] = r.array()?;
        Ok(Color { r: r_, g, b, a })
    }
}

impl Decode for Point2 {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.expect_tag(tag::POSITION_2D)?;
        Ok(Point2::new(r.f64()?, r.f64()?))
    }
}

/// A 3-D position. A 2-D position is accepted too (z = 0): libsumo has been seen to
/// answer a teleporting vehicle's 3-D position with two values.
impl Decode for Point3 {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        match r.u8()? {
            tag::POSITION_3D => Ok(Point3::new(r.f64()?, r.f64()?, r.f64()?)),
            tag::POSITION_2D => Ok(Point3::new(r.f64()?, r.f64()?, 0.0)),
            found => Err(DecodeError::UnexpectedType {
                expected: tag::POSITION_3D,
                found,
            }),
        }
    }
}

/// A polygon (shape) as points in net coordinates (m).
impl Decode for Vec<Point2> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.expect_tag(tag::POLYGON)?;
        r.polygon_body()
    }
}

impl Decode for RoadPosition {
    fn decode(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        r.expect_tag(tag::ROAD_POSITION)?;
        Ok(RoadPosition {
            edge: r.string()?,
            pos: r.f64()?,
            lane: r.u8()?,
        })
    }
}

/// A status response: `[len][cmd][result][string description]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Status {
    pub cmd: u8,
    pub result: u8,
    pub description: String,
}

impl Status {
    /// Read one status command.
    pub fn read(r: &mut Reader<'_>) -> Result<Status, DecodeError> {
        let (cmd, mut c) = r.command()?;
        let result = c.u8()?;
        let description = c.string()?;
        Ok(Status {
            cmd,
            result,
            description,
        })
    }
}

/// The getVersion reply payload (after the status): `(api level, "SUMO x.y.z")`.
pub fn read_version(r: &mut Reader<'_>) -> Result<(i32, String), DecodeError> {
    let (id, mut c) = r.command()?;
    if id != crate::traci::constants::CMD_GETVERSION {
        return Err(DecodeError::Invalid(format!(
            "getVersion answered by command 0x{id:02x}"
        )));
    }
    Ok((c.i32()?, c.string()?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn hex(s: &str) -> Vec<u8> {
        s.split_whitespace()
            .map(|b| u8::from_str_radix(b, 16).unwrap())
            .collect()
    }

    #[test]
    fn short_and_extended_command_lengths() {
        let mut w = Writer::new();
        w.command(0xc4, |w| w.typed_string("x"));
        assert_eq!(w.as_bytes(), &hex("08 c4 0c 00 00 00 01 78")[..]);
        let long = "a".repeat(300);
        let mut w = Writer::new();
        w.command(0xc4, |w| w.string(&long));
        let b = w.as_bytes();
        assert_eq!(b[0], 0);
        assert_eq!(
            i32::from_be_bytes([b[1], b[2], b[3], b[4]]) as usize,
            b.len()
        );
        assert_eq!(b[5], 0xc4);
        let mut r = Reader::new(b);
        let (id, mut c) = r.command().unwrap();
        assert_eq!(id, 0xc4);
        assert_eq!(c.string().unwrap(), long);
        assert!(r.is_empty());
    }

    #[test]
    fn status_and_version_reply_vectors() {
        let reply = hex(
            "07 00 00 00 00 00 00 15 00 00 00 00 16 00 00 00 0b 53 55 4d 4f 20 31 2e 32 38 2e 30",
        );
        let mut r = Reader::new(&reply);
        let st = Status::read(&mut r).unwrap();
        assert_eq!(
            st,
            Status {
                cmd: 0,
                result: 0,
                description: String::new()
            }
        );
        assert_eq!(
            read_version(&mut r).unwrap(),
            (22, "SUMO 1.28.0".to_string())
        );
        assert!(r.is_empty());
    }

    #[test]
    fn every_value_type_round_trips() {
        let values = vec![
            Value::UByte(200),
            Value::Byte(-3),
            Value::Int(-1073741824),
            Value::Double(13.89),
            Value::String("ego".into()),
            Value::StringList(vec!["a".into(), "".into(), "ccc".into()]),
            Value::Compound(vec![
                Value::Int(1),
                Value::Compound(vec![Value::String("x".into())]),
            ]),
            Value::DoubleList(vec![1.0, -2.5]),
            Value::Color(Color {
                r: 1,
                g: 2,
                b: 3,
                a: 4,
            }),
            Value::Polygon(vec![Point2::new(0.0, 1.0), Point2::new(2.0, 3.0)]),
            Value::Polygon((0..300).map(|i| Point2::new(i as f64, 0.0)).collect()),
            Value::Pos2D(Point2::new(1.5, -2.0)),
            Value::Pos3D(Point3::new(1.0, 2.0, 3.0)),
            Value::LonLat(8.5, 47.3),
            Value::LonLatAlt(8.5, 47.3, 400.0),
            Value::RoadPosition(RoadPosition {
                edge: "A0B0".into(),
                pos: 12.5,
                lane: 1,
            }),
        ];
        for v in values {
            let mut w = Writer::new();
            w.value(&v);
            let bytes = w.as_bytes().to_vec();
            let mut r = Reader::new(&bytes);
            assert_eq!(r.value().unwrap(), v);
            assert!(r.is_empty(), "{v:?} left bytes");
        }
    }

    #[test]
    fn typed_decode_checks_the_tag() {
        let mut w = Writer::new();
        w.typed_i32(5);
        let b = w.as_bytes().to_vec();
        assert_eq!(
            Reader::new(&b).typed::<f64>(),
            Err(DecodeError::UnexpectedType {
                expected: tag::DOUBLE,
                found: tag::INTEGER
            })
        );
        assert_eq!(Reader::new(&b).typed::<i32>(), Ok(5));
    }

    #[test]
    fn absurd_lengths_are_rejected_without_allocating() {
        // A string claiming 2 GiB, a string list claiming 1e9 items, a negative count.
        for bytes in [
            hex("0c 7f ff ff ff 61"),
            hex("0e 3b 9a ca 00 00 00 00 00"),
            hex("10 ff ff ff ff"),
            hex("0f 7f ff ff ff 09"),
            hex("06 00 7f ff ff ff"),
        ] {
            let err = Reader::new(&bytes).value().unwrap_err();
            assert!(matches!(err, DecodeError::BadLength { .. }), "{err:?}");
        }
        // A command header claiming more than is there.
        let err = Reader::new(&hex("00 7f ff ff ff c4"))
            .command()
            .unwrap_err();
        assert!(matches!(err, DecodeError::BadLength { .. }), "{err:?}");
        let err = Reader::new(&hex("01 c4")).command().unwrap_err();
        assert!(matches!(err, DecodeError::BadLength { .. }), "{err:?}");
    }

    #[test]
    fn deep_nesting_is_bounded() {
        let mut b = Vec::new();
        for _ in 0..10_000 {
            b.extend_from_slice(&hex("0f 00 00 00 01"));
        }
        b.extend_from_slice(&hex("07 01"));
        assert_eq!(Reader::new(&b).value(), Err(DecodeError::TooDeep));
    }

    fn arb_value() -> impl Strategy<Value = Value> {
        let leaf = prop_oneof![
            any::<u8>().prop_map(Value::UByte),
            any::<i8>().prop_map(Value::Byte),
            any::<i32>().prop_map(Value::Int),
            (-1e9f64..1e9).prop_map(Value::Double),
            "[a-z0-9_:#]{0,12}".prop_map(Value::String),
            proptest::collection::vec("[a-z]{0,5}", 0..4).prop_map(Value::StringList),
            proptest::collection::vec(-1e6f64..1e6, 0..4).prop_map(Value::DoubleList),
            (any::<u8>(), any::<u8>(), any::<u8>(), any::<u8>())
                .prop_map(|(r, g, b, a)| Value::Color(Color { r, g, b, a })),
            (-1e4f64..1e4, -1e4f64..1e4).prop_map(|(x, y)| Value::Pos2D(Point2::new(x, y))),
            ("[a-z]{0,5}", 0f64..100.0, any::<u8>()).prop_map(|(edge, pos, lane)| {
                Value::RoadPosition(RoadPosition { edge, pos, lane })
            }),
        ];
        leaf.prop_recursive(3, 24, 5, |inner| {
            proptest::collection::vec(inner, 0..5).prop_map(Value::Compound)
        })
    }

    proptest! {
        #[test]
        fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..256)) {
            let mut r = Reader::new(&bytes);
            let _ = r.clone().value();
            let _ = r.clone().command();
            let _ = Status::read(&mut r.clone());
            while let Ok((_, mut c)) = r.command() {
                let _ = c.value();
            }
        }

        #[test]
        fn values_round_trip_and_truncations_fail_cleanly(v in arb_value(), cut in 0usize..1000) {
            let mut w = Writer::new();
            w.value(&v);
            let bytes = w.as_bytes().to_vec();
            prop_assert_eq!(Reader::new(&bytes).value(), Ok(v));
            let cut = cut % bytes.len();
            prop_assert!(Reader::new(&bytes[..cut]).value().is_err());
        }
    }
}
