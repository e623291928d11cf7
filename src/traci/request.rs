//! Typed requests: what a command writes and how its reply is read.
//!
//! Every getter and setter of a domain module is a one-liner over [`DomainApi`], the
//! same idea as SUMO's libtraci `Domain<GET, SET>` template: one generic helper per
//! shape, the expected type tag carried by the output type `T: Decode`, so a reply of
//! the wrong type is caught in one place.

use super::codec::{Decode, DecodeError, Reader, Writer};
use std::marker::PhantomData;

/// What the reply of one command looks like after its status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// Status only (setters, setOrder, load, close, filters, unsubscribe).
    Status,
    /// A get response `[cmd+0x10][var][objId][typed value]`.
    Get { var: u8 },
    /// The getVersion response.
    Version,
    /// `int32 N` + N subscription responses.
    Step,
    /// One subscription response (the immediate answer to a subscribe).
    Subscribe,
}

/// One TraCI command with a typed result.
pub trait Request {
    /// What [`Request::decode`] yields.
    type Output;
    /// The command id.
    fn cmd(&self) -> u8;
    /// The shape of the reply.
    fn expect(&self) -> Expect;
    /// Append the whole command (length header included) to `w`.
    fn encode(self, w: &mut Writer);
    /// Decode the payload located by the framing pass (for a get: the typed value).
    fn decode(r: &mut Reader<'_>) -> Result<Self::Output, DecodeError>;
}

/// A typed parameter some getters take (e.g. the look-ahead distance of VAR_LEADER).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Param<'a> {
    None,
    Double(f64),
    Int(i32),
    String(&'a str),
}

/// A get of variable `var` of object `id`, yielding a `T`.
#[derive(Clone, Copy, Debug)]
pub struct Get<'a, T> {
    cmd: u8,
    var: u8,
    id: &'a str,
    param: Param<'a>,
    _t: PhantomData<fn() -> T>,
}

impl<'a, T> Get<'a, T> {
    /// A get request; `param` is [`Param::None`] for most variables.
    pub fn new(cmd: u8, var: u8, id: &'a str, param: Param<'a>) -> Self {
        Get {
            cmd,
            var,
            id,
            param,
            _t: PhantomData,
        }
    }
    /// The variable id.
    pub fn var(&self) -> u8 {
        self.var
    }
}

impl<T: Decode> Request for Get<'_, T> {
    type Output = T;
    fn cmd(&self) -> u8 {
        self.cmd
    }
    fn expect(&self) -> Expect {
        Expect::Get { var: self.var }
    }
    fn encode(self, w: &mut Writer) {
        w.command(self.cmd, |w| {
            w.u8(self.var);
            w.string(self.id);
            match self.param {
                Param::None => {}
                Param::Double(v) => w.typed_f64(v),
                Param::Int(v) => w.typed_i32(v),
                Param::String(s) => w.typed_string(s),
            }
        })
    }
    fn decode(r: &mut Reader<'_>) -> Result<T, DecodeError> {
        T::decode(r)
    }
}

/// A set of variable `var` of object `id`; `body` writes the typed value.
pub struct Set<'a, F> {
    cmd: u8,
    var: u8,
    id: &'a str,
    body: F,
}

impl<'a, F: FnOnce(&mut Writer)> Set<'a, F> {
    /// A set request.
    pub fn new(cmd: u8, var: u8, id: &'a str, body: F) -> Self {
        Set { cmd, var, id, body }
    }
}

impl<F: FnOnce(&mut Writer)> Request for Set<'_, F> {
    type Output = ();
    fn cmd(&self) -> u8 {
        self.cmd
    }
    fn expect(&self) -> Expect {
        Expect::Status
    }
    fn encode(self, w: &mut Writer) {
        let (var, id, body) = (self.var, self.id, self.body);
        w.command(self.cmd, |w| {
            w.u8(var);
            w.string(id);
            body(w);
        })
    }
    fn decode(_: &mut Reader<'_>) -> Result<(), DecodeError> {
        Ok(())
    }
}

/// A command with a raw (untagged) body and a status-only reply (setOrder, load, close,
/// subscription filters).
pub struct Raw<F> {
    cmd: u8,
    body: F,
}

impl<F: FnOnce(&mut Writer)> Raw<F> {
    /// A raw command.
    pub fn new(cmd: u8, body: F) -> Self {
        Raw { cmd, body }
    }
}

impl<F: FnOnce(&mut Writer)> Request for Raw<F> {
    type Output = ();
    fn cmd(&self) -> u8 {
        self.cmd
    }
    fn expect(&self) -> Expect {
        Expect::Status
    }
    fn encode(self, w: &mut Writer) {
        w.command(self.cmd, self.body)
    }
    fn decode(_: &mut Reader<'_>) -> Result<(), DecodeError> {
        Ok(())
    }
}

/// The generic helpers of one domain, parameterised by its get and set command ids.
pub struct DomainApi<const GET: u8, const SET: u8>;

impl<const GET: u8, const SET: u8> DomainApi<GET, SET> {
    /// A get of a variable without parameter.
    pub fn get<T: Decode>(var: u8, id: &str) -> Get<'_, T> {
        Get::new(GET, var, id, Param::None)
    }
    /// A get of a parameterised variable.
    pub fn get_with<'a, T: Decode>(var: u8, id: &'a str, param: Param<'a>) -> Get<'a, T> {
        Get::new(GET, var, id, param)
    }
    /// A set with a custom typed body.
    pub fn set<F: FnOnce(&mut Writer)>(var: u8, id: &str, body: F) -> Set<'_, F> {
        Set::new(SET, var, id, body)
    }
    /// A set of a typed double.
    pub fn set_f64(var: u8, id: &str, v: f64) -> Set<'_, impl FnOnce(&mut Writer)> {
        Set::new(SET, var, id, move |w: &mut Writer| w.typed_f64(v))
    }
    /// A set of a typed integer.
    pub fn set_i32(var: u8, id: &str, v: i32) -> Set<'_, impl FnOnce(&mut Writer)> {
        Set::new(SET, var, id, move |w: &mut Writer| w.typed_i32(v))
    }
    /// A set of a typed string.
    pub fn set_str<'a>(var: u8, id: &'a str, v: &'a str) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
        Set::new(SET, var, id, move |w: &mut Writer| w.typed_string(v))
    }
    /// A set of a typed string list.
    pub fn set_strings<'a, S: AsRef<str>>(
        var: u8,
        id: &'a str,
        v: &'a [S],
    ) -> Set<'a, impl FnOnce(&mut Writer) + 'a> {
        Set::new(SET, var, id, move |w: &mut Writer| w.typed_string_list(v))
    }
    /// The ids of all objects of this domain.
    pub fn id_list() -> Get<'static, Vec<String>> {
        Get::new(GET, super::constants::ID_LIST, "", Param::None)
    }
    /// The number of objects of this domain.
    pub fn id_count() -> Get<'static, i32> {
        Get::new(GET, super::constants::ID_COUNT, "", Param::None)
    }
    /// A generic parameter (`<param key=...>`) of an object.
    pub fn parameter<'a>(id: &'a str, key: &'a str) -> Get<'a, String> {
        Get::new(GET, super::constants::VAR_PARAMETER, id, Param::String(key))
    }
}
