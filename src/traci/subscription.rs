//! Variable and context subscriptions, their filters, and the results every step
//! refreshes.
//!
//! Results are keyed by domain as well as id: a vehicle and a person may share an id,
//! and two context subscriptions on one ego (vehicles around it, persons around it)
//! arrive as two blocks per step that must not overwrite each other, so a context
//! result is keyed by [`ContextKey`] = (ego domain, ego id, context domain).

use super::codec::{DecodeError, Reader, Value, Writer};
use super::constants as c;
use super::request::{Expect, Raw, Request};
use std::collections::HashMap;

/// A TraCI domain, identified by its get command id (0xa4 vehicle, 0xae person, ...):
/// the id SUMO itself uses to name a context subscription's domain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Domain(pub u8);

impl Domain {
    pub const TRAFFIC_LIGHT: Domain = Domain(c::CMD_GET_TL_VARIABLE);
    pub const LANE: Domain = Domain(c::CMD_GET_LANE_VARIABLE);
    pub const VEHICLE: Domain = Domain(c::CMD_GET_VEHICLE_VARIABLE);
    pub const VEHICLE_TYPE: Domain = Domain(c::CMD_GET_VEHICLETYPE_VARIABLE);
    pub const ROUTE: Domain = Domain(c::CMD_GET_ROUTE_VARIABLE);
    pub const JUNCTION: Domain = Domain(c::CMD_GET_JUNCTION_VARIABLE);
    pub const EDGE: Domain = Domain(c::CMD_GET_EDGE_VARIABLE);
    pub const SIMULATION: Domain = Domain(c::CMD_GET_SIM_VARIABLE);
    pub const PERSON: Domain = Domain(c::CMD_GET_PERSON_VARIABLE);

    /// The variable-subscription command of this domain (get + 0x30).
    pub fn subscribe_cmd(self) -> u8 {
        self.0.wrapping_add(0x30)
    }
    /// The context-subscription command of this domain (get − 0x20).
    pub fn context_cmd(self) -> u8 {
        self.0.wrapping_sub(0x20)
    }
    /// The domain a subscription response id belongs to, and whether it is a context
    /// response. Variable responses are 0xe0–0xef and 0x60–0x6b, context responses
    /// 0x90–0x9f and 0x10–0x1b.
    pub fn of_response(resp: u8) -> Option<(Domain, bool)> {
        match resp {
            0xe0..=0xef | 0x60..=0x6b => Some((Domain(resp - 0x40), false)),
            0x90..=0x9f | 0x10..=0x1b => Some((Domain(resp + 0x10), true)),
            _ => None,
        }
    }
}

/// One subscribed variable's value, or SUMO's error message for it.
pub type VarValue = Result<Value, String>;

/// The subscribed variables of one object, in the order SUMO sent them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Vars {
    entries: Vec<(u8, VarValue)>,
}

impl Vars {
    /// The value (or error) of variable `var`.
    pub fn get(&self, var: u8) -> Option<&VarValue> {
        self.entries.iter().find(|(v, _)| *v == var).map(|(_, x)| x)
    }
    /// The value of `var` if it was delivered without error.
    pub fn value(&self, var: u8) -> Option<&Value> {
        self.get(var).and_then(|r| r.as_ref().ok())
    }
    /// `var` as a double.
    pub fn f64(&self, var: u8) -> Option<f64> {
        self.value(var).and_then(Value::as_f64)
    }
    /// `var` as an integer.
    pub fn i32(&self, var: u8) -> Option<i32> {
        self.value(var).and_then(Value::as_i32)
    }
    /// `var` as a string.
    pub fn str(&self, var: u8) -> Option<&str> {
        self.value(var).and_then(Value::as_str)
    }
    /// `var` as a 2-D point (3-D positions drop z).
    pub fn point2(&self, var: u8) -> Option<crate::geom::Point2> {
        self.value(var).and_then(Value::as_point2)
    }
    /// All (variable, value) pairs.
    pub fn iter(&self) -> impl Iterator<Item = &(u8, VarValue)> {
        self.entries.iter()
    }
    /// Number of variables.
    pub fn len(&self) -> usize {
        self.entries.len()
    }
    /// Whether no variable was delivered.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

/// The key of one context subscription's results.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ContextKey {
    /// Domain of the ego object (whose context subscription it is).
    pub ego_domain: Domain,
    /// Id of the ego object.
    pub ego: String,
    /// Domain of the objects reported around the ego.
    pub domain: Domain,
}

/// The objects one context subscription reported this step, in SUMO's order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ContextResult {
    pub objects: Vec<(String, Vars)>,
}

impl ContextResult {
    /// The variables of object `id`, if it is in range.
    pub fn get(&self, id: &str) -> Option<&Vars> {
        self.objects.iter().find(|(o, _)| o == id).map(|(_, v)| v)
    }
    /// Ids of the objects in range.
    pub fn ids(&self) -> impl Iterator<Item = &str> {
        self.objects.iter().map(|(o, _)| o.as_str())
    }
}

/// All subscription results of the latest step (plus answers of subscribes sent since).
#[derive(Debug, Default)]
pub struct SubscriptionResults {
    vars: HashMap<Domain, HashMap<String, Vars>>,
    contexts: HashMap<ContextKey, ContextResult>,
}

impl SubscriptionResults {
    /// The subscribed variables of object `id` of `domain`.
    pub fn vars(&self, domain: Domain, id: &str) -> Option<&Vars> {
        self.vars.get(&domain)?.get(id)
    }
    /// All objects of `domain` with variable-subscription results.
    pub fn objects(&self, domain: Domain) -> impl Iterator<Item = (&str, &Vars)> {
        self.vars
            .get(&domain)
            .into_iter()
            .flat_map(|m| m.iter().map(|(k, v)| (k.as_str(), v)))
    }
    /// The context result of ego `ego` (of `ego_domain`) for objects of `domain`.
    pub fn context(&self, ego_domain: Domain, ego: &str, domain: Domain) -> Option<&ContextResult> {
        // Few context subscriptions exist at a time: a scan avoids allocating a key.
        self.contexts
            .iter()
            .find(|(k, _)| k.ego_domain == ego_domain && k.domain == domain && k.ego == ego)
            .map(|(_, v)| v)
    }
    /// All context results.
    pub fn contexts(&self) -> impl Iterator<Item = (&ContextKey, &ContextResult)> {
        self.contexts.iter()
    }
    /// Whether nothing is held.
    pub fn is_empty(&self) -> bool {
        self.vars.values().all(HashMap::is_empty) && self.contexts.is_empty()
    }

    /// Forget the previous step's results (a step reply carries all current ones;
    /// objects that left the simulation simply do not appear).
    pub(crate) fn begin_step(&mut self) {
        for m in self.vars.values_mut() {
            m.clear();
        }
        self.contexts.clear();
    }

    /// Decode one subscription response (`resp` id, content after the id).
    pub(crate) fn ingest(&mut self, resp: u8, mut r: Reader<'_>) -> Result<(), DecodeError> {
        let (domain, is_context) = Domain::of_response(resp).ok_or_else(|| {
            DecodeError::Invalid(format!("0x{resp:02x} is not a subscription response"))
        })?;
        let id = r.string()?;
        if !is_context {
            let n = r.u8()?;
            let vars = read_vars(&mut r, n)?;
            self.vars.entry(domain).or_default().insert(id, vars);
        } else {
            let ctx_domain = Domain(r.u8()?);
            let n_vars = r.u8()?;
            let n_obj = r.i32()?;
            // Each object needs at least its 4-byte id length.
            if n_obj < 0 || n_obj as usize > r.remaining() / 4 {
                return Err(DecodeError::BadLength {
                    what: "context objects",
                    len: n_obj as i64,
                    available: r.remaining(),
                });
            }
            let mut objects = Vec::with_capacity(n_obj as usize);
            for _ in 0..n_obj {
                let oid = r.string()?;
                objects.push((oid, read_vars(&mut r, n_vars)?));
            }
            let key = ContextKey {
                ego_domain: domain,
                ego: id,
                domain: ctx_domain,
            };
            self.contexts.insert(key, ContextResult { objects });
        }
        if !r.is_empty() {
            return Err(DecodeError::Invalid(format!(
                "{} bytes left over in subscription response 0x{resp:02x}",
                r.remaining()
            )));
        }
        Ok(())
    }
}

fn read_vars(r: &mut Reader<'_>, n: u8) -> Result<Vars, DecodeError> {
    let mut entries = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let var = r.u8()?;
        let status = r.u8()?;
        let v = r.value()?;
        let item = if status == c::RTYPE_OK {
            Ok(v)
        } else {
            Err(match v {
                Value::String(s) => s,
                other => format!("{other:?}"),
            })
        };
        entries.push((var, item));
    }
    Ok(Vars { entries })
}

/// A variable subscription (or, with no variables, an unsubscribe).
#[derive(Clone, Copy, Debug)]
pub struct Subscribe<'a> {
    domain: Domain,
    id: &'a str,
    vars: &'a [u8],
    begin: f64,
    end: f64,
}

/// Subscribe to `vars` of object `id` of `domain` for the whole run.
pub fn subscribe<'a>(domain: Domain, id: &'a str, vars: &'a [u8]) -> Subscribe<'a> {
    Subscribe {
        domain,
        id,
        vars,
        begin: c::INVALID_DOUBLE_VALUE,
        end: c::INVALID_DOUBLE_VALUE,
    }
}

impl Subscribe<'_> {
    /// Limit the subscription to simulation times [begin, end] (s).
    pub fn between(mut self, begin: f64, end: f64) -> Self {
        self.begin = begin;
        self.end = end;
        self
    }
}

impl Request for Subscribe<'_> {
    type Output = ();
    fn cmd(&self) -> u8 {
        self.domain.subscribe_cmd()
    }
    fn expect(&self) -> Expect {
        // SUMO answers an unsubscribe (no variables) with a status only.
        if self.vars.is_empty() {
            Expect::Status
        } else {
            Expect::Subscribe
        }
    }
    fn encode(self, w: &mut Writer) {
        w.command(self.cmd(), |w| {
            w.f64(self.begin);
            w.f64(self.end);
            w.string(self.id);
            w.u8(self.vars.len().min(255) as u8);
            for v in self.vars.iter().take(255) {
                w.u8(*v);
            }
        })
    }
    fn decode(_: &mut Reader<'_>) -> Result<(), DecodeError> {
        Ok(())
    }
}

/// A context subscription: objects of `domain` within `range` of an ego.
#[derive(Clone, Copy, Debug)]
pub struct SubscribeContext<'a> {
    ego_domain: Domain,
    ego: &'a str,
    domain: Domain,
    range: f64,
    vars: &'a [u8],
    begin: f64,
    end: f64,
}

/// Subscribe to `vars` of every object of `domain` within `range` metres of `ego`
/// (an object of `ego_domain`), for the whole run.
pub fn subscribe_context<'a>(
    ego_domain: Domain,
    ego: &'a str,
    domain: Domain,
    range: f64,
    vars: &'a [u8],
) -> SubscribeContext<'a> {
    SubscribeContext {
        ego_domain,
        ego,
        domain,
        range,
        vars,
        begin: c::INVALID_DOUBLE_VALUE,
        end: c::INVALID_DOUBLE_VALUE,
    }
}

impl Request for SubscribeContext<'_> {
    type Output = ();
    fn cmd(&self) -> u8 {
        self.ego_domain.context_cmd()
    }
    fn expect(&self) -> Expect {
        if self.vars.is_empty() {
            Expect::Status
        } else {
            Expect::Subscribe
        }
    }
    fn encode(self, w: &mut Writer) {
        w.command(self.cmd(), |w| {
            w.f64(self.begin);
            w.f64(self.end);
            w.string(self.ego);
            w.u8(self.domain.0);
            w.f64(self.range);
            w.u8(self.vars.len().min(255) as u8);
            for v in self.vars.iter().take(255) {
                w.u8(*v);
            }
        })
    }
    fn decode(_: &mut Reader<'_>) -> Result<(), DecodeError> {
        Ok(())
    }
}

/// A filter for the most recent *vehicle* context subscription (SUMO applies it there).
#[derive(Clone, Debug, PartialEq)]
pub enum Filter {
    /// Remove all filters.
    None,
    /// Only these lanes, relative to the ego's (0 = ego lane, −1 right, +1 left).
    Lanes(Vec<i8>),
    /// Exclude vehicles on opposite-direction lanes.
    NoOpposite,
    /// Only up to this distance downstream (m), along the road.
    DownstreamDistance(f64),
    /// Only up to this distance upstream (m), along the road.
    UpstreamDistance(f64),
    /// Only leaders and followers (on the lanes of a [`Filter::Lanes`] filter).
    LeadFollow,
    /// Foes on upcoming junctions, up to this distance (m).
    Turn(f64),
    /// Only these vehicle classes.
    VClass(Vec<String>),
    /// Only these vehicle types.
    VType(Vec<String>),
    /// Only within this opening angle (degrees) around the ego's heading.
    FieldOfVision(f64),
    /// Only within this lateral distance (m).
    LateralDistance(f64),
}

/// The addSubscriptionFilter command for `f`.
pub fn add_filter(f: &Filter) -> Raw<impl FnOnce(&mut Writer) + '_> {
    Raw::new(
        c::CMD_ADD_SUBSCRIPTION_FILTER,
        move |w: &mut Writer| match f {
            Filter::None => w.u8(c::FILTER_TYPE_NONE),
            Filter::NoOpposite => w.u8(c::FILTER_TYPE_NOOPPOSITE),
            Filter::LeadFollow => w.u8(c::FILTER_TYPE_LEAD_FOLLOW),
            Filter::Lanes(lanes) => {
                // Raw bytes: type, count, relative lane indices (two's complement).
                let mut uniq: Vec<i8> = Vec::with_capacity(lanes.len());
                for l in lanes {
                    if !uniq.contains(l) {
                        uniq.push(*l);
                    }
                }
                w.u8(c::FILTER_TYPE_LANES);
                w.u8(uniq.len() as u8);
                for l in uniq {
                    w.i8(l);
                }
            }
            Filter::DownstreamDistance(d) => {
                w.u8(c::FILTER_TYPE_DOWNSTREAM_DIST);
                w.typed_f64(*d)
            }
            Filter::UpstreamDistance(d) => {
                w.u8(c::FILTER_TYPE_UPSTREAM_DIST);
                w.typed_f64(*d)
            }
            Filter::Turn(d) => {
                w.u8(c::FILTER_TYPE_TURN);
                w.typed_f64(*d)
            }
            Filter::FieldOfVision(d) => {
                w.u8(c::FILTER_TYPE_FIELD_OF_VISION);
                w.typed_f64(*d)
            }
            Filter::LateralDistance(d) => {
                w.u8(c::FILTER_TYPE_LATERAL_DIST);
                w.typed_f64(*d)
            }
            Filter::VClass(l) => {
                w.u8(c::FILTER_TYPE_VCLASS);
                w.typed_string_list(l)
            }
            Filter::VType(l) => {
                w.u8(c::FILTER_TYPE_VTYPE);
                w.typed_string_list(l)
            }
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn encode<R: Request>(r: R) -> Vec<u8> {
        let mut w = Writer::new();
        r.encode(&mut w);
        w.as_bytes().to_vec()
    }

    #[test]
    fn response_ids_map_to_domains() {
        assert_eq!(Domain::of_response(0xe4), Some((Domain::VEHICLE, false)));
        assert_eq!(Domain::of_response(0x94), Some((Domain::VEHICLE, true)));
        assert_eq!(Domain::of_response(0xee), Some((Domain::PERSON, false)));
        assert_eq!(Domain::of_response(0x64), Some((Domain(0x24), false)));
        assert_eq!(Domain::of_response(0x14), Some((Domain(0x24), true)));
        assert_eq!(Domain::of_response(0xb4), None);
        assert_eq!(Domain::VEHICLE.subscribe_cmd(), 0xd4);
        assert_eq!(Domain::VEHICLE.context_cmd(), 0x84);
        assert_eq!(Domain::PERSON.context_cmd(), 0x8e);
    }

    #[test]
    fn subscribe_layouts() {
        let b = encode(subscribe(Domain::VEHICLE, "ego", &[0x40, 0x42]));
        let mut want = vec![0x1c, 0xd4];
        want.extend_from_slice(&c::INVALID_DOUBLE_VALUE.to_be_bytes());
        want.extend_from_slice(&c::INVALID_DOUBLE_VALUE.to_be_bytes());
        want.extend_from_slice(&[0, 0, 0, 3, b'e', b'g', b'o', 2, 0x40, 0x42]);
        assert_eq!(b, want);
        let b = encode(subscribe_context(
            Domain::VEHICLE,
            "ego",
            Domain::PERSON,
            50.0,
            &[0x42],
        ));
        assert_eq!(b[1], 0x84);
        assert_eq!(b[25], 0xae); // context domain after 2 + 16 + 7 bytes
        assert_eq!(&b[26..34], &50.0f64.to_be_bytes());
        assert_eq!(&b[34..], &[1, 0x42]);
    }

    #[test]
    fn filter_layouts() {
        assert_eq!(encode(add_filter(&Filter::NoOpposite)), vec![3, 0x7e, 0x02]);
        assert_eq!(
            encode(add_filter(&Filter::Lanes(vec![0, -1, 0, 1]))),
            vec![7, 0x7e, 0x01, 3, 0, 0xff, 1]
        );
        let b = encode(add_filter(&Filter::DownstreamDistance(80.0)));
        assert_eq!(&b[..4], &[12, 0x7e, 0x03, 0x0b]);
        let b = encode(add_filter(&Filter::VClass(vec!["passenger".into()])));
        assert_eq!(&b[..4], &[3 + 1 + 4 + 4 + 9, 0x7e, 0x08, 0x0e]);
    }

    #[test]
    fn two_contexts_on_one_ego_are_kept_apart() {
        let mut res = SubscriptionResults::default();
        for (dom, obj) in [(0xa4u8, "car"), (0xae, "ped")] {
            let mut w = Writer::new();
            w.string("ego");
            w.u8(dom);
            w.u8(1);
            w.i32(1);
            w.string(obj);
            w.u8(0x40);
            w.u8(0);
            w.typed_f64(1.5);
            let b = w.as_bytes().to_vec();
            res.ingest(0x94, Reader::new(&b)).unwrap();
        }
        let cars = res
            .context(Domain::VEHICLE, "ego", Domain::VEHICLE)
            .unwrap();
        let peds = res.context(Domain::VEHICLE, "ego", Domain::PERSON).unwrap();
        assert_eq!(cars.ids().collect::<Vec<_>>(), ["car"]);
        assert_eq!(peds.get("ped").unwrap().f64(0x40), Some(1.5));
        res.begin_step();
        assert!(res.is_empty());
    }

    #[test]
    fn variable_errors_are_kept_as_messages() {
        let mut w = Writer::new();
        w.string("v0");
        w.u8(2);
        w.u8(0x40);
        w.u8(0xff);
        w.typed_string("no such variable");
        w.u8(0x42);
        w.u8(0);
        w.typed_pos2(crate::geom::Point2::new(1.0, 2.0));
        let b = w.as_bytes().to_vec();
        let mut res = SubscriptionResults::default();
        res.ingest(0xe4, Reader::new(&b)).unwrap();
        let v = res.vars(Domain::VEHICLE, "v0").unwrap();
        assert_eq!(v.get(0x40), Some(&Err("no such variable".to_string())));
        assert_eq!(v.point2(0x42), Some(crate::geom::Point2::new(1.0, 2.0)));
        // Trailing garbage is an error, not silently ignored.
        let mut bad = b.clone();
        bad.push(0);
        assert!(res.ingest(0xe4, Reader::new(&bad)).is_err());
    }
}
