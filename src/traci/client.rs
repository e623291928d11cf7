//! The TraCI connection: one TCP socket to SUMO, lock-step request/reply.
//!
//! Speed comes from round trips, not bytes (a bare round trip costs ~95 µs here), so
//! everything a tick needs goes into one [`Batch`]: queue typed gets, sets and the
//! step, `send` them as ONE message, and read typed results from the [`Reply`] through
//! the [`Handle`]s.
//!
//! Order matters: SUMO executes a step *after* all other commands of its message,
//! wherever the step was queued, and answers it last. So the gets of a batch see the
//! state before that batch's step, and the sets take effect in it; the state after the
//! step comes back in the same reply as subscription results. A tick is therefore:
//! read the subscriptions of the last step, queue sets (and any extra gets), step.
//!
//! The send and receive buffers live in the client and are reused
//! every tick; results are decoded straight from the receive buffer.
//!
//! Robustness: a reply is first *framed* (every status, response id and length checked
//! against the request list) before anything is handed out. A framing failure, I/O
//! error, EOF or timeout marks the client broken and every later call fails with
//! [`TraciError::Unusable`]; a future dropped mid-exchange leaves it broken too, since
//! the socket would be out of step.

use super::codec::{read_version, DecodeError, Reader, Status, Writer};
use super::constants as c;
use super::error::TraciError;
use super::request::{Expect, Raw, Request};
use super::subscription::SubscriptionResults;
use std::marker::PhantomData;
use std::time::Duration;
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpStream, ToSocketAddrs};

/// Connection settings.
#[derive(Clone, Debug)]
pub struct ClientOptions {
    /// How long to wait for a complete reply. Generous by default: big nets step slowly.
    pub reply_timeout: Duration,
    /// Largest reply accepted (bytes); a larger announced length is a fatal error.
    pub max_message_len: usize,
}

impl Default for ClientOptions {
    fn default() -> Self {
        ClientOptions {
            reply_timeout: Duration::from_secs(120),
            max_message_len: 256 << 20,
        }
    }
}

/// Where the reply of one queued command lies in the receive buffer.
#[derive(Debug)]
enum Slot {
    Ok { start: usize, end: usize },
    Refused { status: u8, message: String },
    NotExecuted,
}

#[derive(Clone, Copy, Debug)]
struct Expected {
    cmd: u8,
    kind: Expect,
}

/// An async TraCI client.
#[derive(Debug)]
pub struct Client {
    stream: TcpStream,
    opts: ClientOptions,
    tx: Writer,
    rx: Vec<u8>,
    expects: Vec<Expected>,
    slots: Vec<Slot>,
    subs: SubscriptionResults,
    /// Why the client is unusable, once it is.
    broken: Option<String>,
    /// Serial number of the current batch, so a handle from another batch is refused.
    serial: u64,
}

impl Client {
    /// Connect to a TraCI server (TCP_NODELAY on: lock-step traffic must not wait on Nagle).
    pub async fn connect(
        addr: impl ToSocketAddrs,
        opts: ClientOptions,
    ) -> Result<Self, TraciError> {
        let stream = TcpStream::connect(addr).await?;
        Self::from_stream(stream, opts)
    }

    /// Wrap an already connected socket.
    pub fn from_stream(stream: TcpStream, opts: ClientOptions) -> Result<Self, TraciError> {
        stream.set_nodelay(true)?;
        Ok(Client {
            stream,
            opts,
            tx: Writer::new(),
            rx: Vec::with_capacity(4096),
            expects: Vec::new(),
            slots: Vec::new(),
            subs: SubscriptionResults::default(),
            broken: None,
            serial: 0,
        })
    }

    /// Start a batch of commands to send as one message.
    pub fn batch(&mut self) -> Batch<'_> {
        self.serial += 1;
        self.tx.begin_message();
        self.expects.clear();
        Batch { client: self }
    }

    /// Send one command and return its result (one round trip).
    pub async fn call<R: Request>(&mut self, req: R) -> Result<R::Output, TraciError> {
        let mut b = self.batch();
        let h = b.push(req);
        let mut reply = b.send().await?;
        reply.get(h)
    }

    /// getVersion: `(API level, "SUMO x.y.z")`. Warns when the level is not 22.
    pub async fn version(&mut self) -> Result<(i32, String), TraciError> {
        let v = self.call(GetVersion).await?;
        if v.0 != c::TRACI_VERSION {
            tracing::warn!(
                api = v.0,
                server = %v.1,
                "SUMO speaks TraCI API {} but this client was written for {}",
                v.0,
                c::TRACI_VERSION
            );
        }
        Ok(v)
    }

    /// Advance exactly one simulation step; subscription results are refreshed.
    pub async fn step(&mut self) -> Result<(), TraciError> {
        self.call(SimulationStep(0.0)).await.map(|_| ())
    }

    /// Simulate up to time `t` (s); a time ≤ now does nothing.
    pub async fn step_to(&mut self, t: f64) -> Result<(), TraciError> {
        self.call(SimulationStep(t)).await.map(|_| ())
    }

    /// setOrder: this client's position among several clients.
    pub async fn set_order(&mut self, order: i32) -> Result<(), TraciError> {
        self.call(set_order(order)).await
    }

    /// load: restart the simulation in place with these `sumo` arguments.
    pub async fn load<S: AsRef<str>>(&mut self, args: &[S]) -> Result<(), TraciError> {
        self.subs.begin_step();
        self.call(load(args)).await
    }

    /// close: end the simulation and the connection. The client is unusable afterwards.
    pub async fn close(&mut self) -> Result<(), TraciError> {
        let r = self.call(Raw::new(c::CMD_CLOSE, |_: &mut Writer| {})).await;
        self.broken
            .get_or_insert_with(|| "the connection was closed by this client".into());
        r
    }

    /// The subscription results of the latest step.
    pub fn subscriptions(&self) -> &SubscriptionResults {
        &self.subs
    }

    /// Whether a fatal error made this client unusable.
    pub fn is_broken(&self) -> bool {
        self.broken.is_some()
    }

    fn fail(&mut self, e: TraciError) -> TraciError {
        if e.is_fatal() && !matches!(e, TraciError::Unusable(_)) {
            self.broken = Some(e.to_string());
        }
        e
    }

    /// Send `tx` and receive, frame and index the reply.
    async fn exchange(&mut self) -> Result<(), TraciError> {
        if let Some(why) = &self.broken {
            return Err(TraciError::Unusable(why.clone()));
        }
        if let Err(e) = self.tx.finish_message() {
            return Err(TraciError::InvalidRequest(e.to_string()));
        }
        // Marked broken until the reply is fully read: if this future is dropped
        // midway the socket is out of step and must not be reused.
        self.broken = Some("a request was cancelled before its reply was read".into());
        let timeout = self.opts.reply_timeout;
        let io = tokio::time::timeout(timeout, self.transfer()).await;
        let res = match io {
            Err(_) => Err(TraciError::Timeout(timeout)),
            Ok(r) => r,
        };
        if let Err(e) = res {
            self.broken = None;
            return Err(self.fail(e));
        }
        let framed = frame(&self.rx, &self.expects, &mut self.slots, &mut self.subs);
        self.broken = None;
        framed.map_err(|e| self.fail(TraciError::Protocol(e)))
    }

    async fn transfer(&mut self) -> Result<(), TraciError> {
        self.stream.write_all(self.tx.as_bytes()).await?;
        let mut len = [0u8; 4];
        read_exact(&mut self.stream, &mut len).await?;
        let n = i32::from_be_bytes(len);
        if n < 4 {
            return Err(TraciError::Protocol(DecodeError::BadLength {
                what: "message",
                len: n as i64,
                available: 0,
            }));
        }
        if n as usize > self.opts.max_message_len {
            return Err(TraciError::TooLarge {
                len: n as u64,
                max: self.opts.max_message_len,
            });
        }
        self.rx.clear();
        self.rx.extend_from_slice(&len);
        self.rx.resize(n as usize, 0);
        read_exact(&mut self.stream, &mut self.rx[4..]).await
    }
}

async fn read_exact(s: &mut TcpStream, buf: &mut [u8]) -> Result<(), TraciError> {
    match s.read_exact(buf).await {
        Ok(_) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::UnexpectedEof => {
            Err(TraciError::Closed(" in the middle of a reply".into()))
        }
        Err(e) => Err(TraciError::Io(e)),
    }
}

/// Check a whole reply message against the request list and record where each
/// command's result lies. Subscription responses are decoded into `subs` on the way.
fn frame(
    rx: &[u8],
    expects: &[Expected],
    slots: &mut Vec<Slot>,
    subs: &mut SubscriptionResults,
) -> Result<(), DecodeError> {
    let mut r = Reader::range(rx, 4, rx.len());
    let mut refused_earlier = false;
    slots.clear();
    slots.extend(expects.iter().map(|_| Slot::NotExecuted));
    // SUMO runs a simulationStep after every other command of its message, wherever
    // it stands, and answers it last (measured with SUMO 1.28): match step replies
    // after all others.
    let order = (0..expects.len())
        .filter(|&i| expects[i].kind != Expect::Step)
        .chain((0..expects.len()).filter(|&i| expects[i].kind == Expect::Step));
    for i in order {
        let e = &expects[i];
        let slot = &mut slots[i];
        if r.is_empty() && refused_earlier {
            continue;
        }
        let st = Status::read(&mut r)?;
        if st.cmd != e.cmd {
            return Err(DecodeError::Invalid(format!(
                "reply for command 0x{:02x} where 0x{:02x} was expected",
                st.cmd, e.cmd
            )));
        }
        if st.result != c::RTYPE_OK {
            refused_earlier = true;
            *slot = Slot::Refused {
                status: st.result,
                message: st.description,
            };
            continue;
        }
        let resp_id = e.cmd.wrapping_add(0x10);
        match e.kind {
            Expect::Status => {
                *slot = Slot::Ok {
                    start: r.pos(),
                    end: r.pos(),
                }
            }
            Expect::Get { var } => {
                let (id, mut content) = r.command()?;
                if id != resp_id {
                    return Err(DecodeError::Invalid(format!(
                        "response 0x{id:02x} to get command 0x{:02x}",
                        e.cmd
                    )));
                }
                let got = content.u8()?;
                if got != var {
                    return Err(DecodeError::Invalid(format!(
                        "response for variable 0x{got:02x} where 0x{var:02x} was asked"
                    )));
                }
                content.string_bytes()?;
                *slot = Slot::Ok {
                    start: content.pos(),
                    end: content.end(),
                };
            }
            Expect::Version => {
                let start = r.pos();
                read_version(&mut r)?;
                *slot = Slot::Ok {
                    start,
                    end: r.pos(),
                };
            }
            Expect::Step => {
                let start = r.pos();
                let n = r.i32()?;
                // Each subscription response is at least 2 bytes.
                if n < 0 || n as usize > r.remaining() / 2 {
                    return Err(DecodeError::BadLength {
                        what: "subscription responses",
                        len: n as i64,
                        available: r.remaining(),
                    });
                }
                subs.begin_step();
                for _ in 0..n {
                    let (id, content) = r.command()?;
                    subs.ingest(id, content)?;
                }
                *slot = Slot::Ok {
                    start,
                    end: r.pos(),
                };
            }
            Expect::Subscribe => {
                let start = r.pos();
                let (id, content) = r.command()?;
                if id != resp_id {
                    return Err(DecodeError::Invalid(format!(
                        "response 0x{id:02x} to subscription command 0x{:02x}",
                        e.cmd
                    )));
                }
                subs.ingest(id, content)?;
                *slot = Slot::Ok {
                    start,
                    end: r.pos(),
                };
            }
        }
    }
    if !r.is_empty() {
        return Err(DecodeError::Invalid(format!(
            "{} unexpected bytes after the last reply",
            r.remaining()
        )));
    }
    Ok(())
}

/// A typed ticket for one queued command's result.
pub struct Handle<T> {
    serial: u64,
    index: usize,
    decode: fn(&mut Reader<'_>) -> Result<T, DecodeError>,
    _t: PhantomData<fn() -> T>,
}

impl<T> Clone for Handle<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Handle<T> {}

impl<T> std::fmt::Debug for Handle<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Handle({}#{})", self.serial, self.index)
    }
}

/// Commands queued to go out as one message.
pub struct Batch<'c> {
    client: &'c mut Client,
}

impl<'c> Batch<'c> {
    /// Queue a typed request (a get, set, subscribe, ...).
    pub fn push<R: Request>(&mut self, req: R) -> Handle<R::Output> {
        let index = self.client.expects.len();
        self.client.expects.push(Expected {
            cmd: req.cmd(),
            kind: req.expect(),
        });
        req.encode(&mut self.client.tx);
        Handle {
            serial: self.client.serial,
            index,
            decode: R::decode,
            _t: PhantomData,
        }
    }

    /// Queue one simulation step (exactly one step). SUMO runs it after every other
    /// command of the batch and answers it last; queue at most one per batch.
    pub fn step(&mut self) -> Handle<i32> {
        self.push(SimulationStep(0.0))
    }

    /// Number of queued commands.
    pub fn len(&self) -> usize {
        self.client.expects.len()
    }

    /// Whether nothing is queued.
    pub fn is_empty(&self) -> bool {
        self.client.expects.is_empty()
    }

    /// Send everything in one message and wait for the reply. Refused commands do not
    /// fail the send: their handles yield [`TraciError::Refused`].
    pub async fn send(self) -> Result<Reply<'c>, TraciError> {
        let client = self.client;
        client.exchange().await?;
        Ok(Reply { client })
    }
}

/// The reply to a [`Batch`]; typed results are decoded on demand from the receive buffer.
pub struct Reply<'c> {
    client: &'c mut Client,
}

impl Reply<'_> {
    /// The result of one queued command.
    pub fn get<T>(&mut self, h: Handle<T>) -> Result<T, TraciError> {
        let c = &mut *self.client;
        if h.serial != c.serial {
            return Err(TraciError::InvalidRequest("handle of another batch".into()));
        }
        let cmd = c.expects.get(h.index).map(|e| e.cmd).unwrap_or(0);
        match c.slots.get(h.index) {
            Some(Slot::Ok { start, end }) => {
                let mut r = Reader::range(&c.rx, *start, *end);
                match (h.decode)(&mut r) {
                    Ok(v) => Ok(v),
                    // The reply is framed, but its value does not have the announced
                    // type: client and server disagree about the protocol.
                    Err(e) => Err(c.fail(TraciError::Protocol(e))),
                }
            }
            Some(Slot::Refused { status, message }) => Err(TraciError::Refused {
                cmd,
                status: *status,
                message: message.clone(),
            }),
            Some(Slot::NotExecuted) => Err(TraciError::NotExecuted { cmd }),
            None => Err(TraciError::InvalidRequest("handle out of range".into())),
        }
    }

    /// The first refused command of this batch, if any (for fire-and-forget setters).
    pub fn first_error(&self) -> Option<TraciError> {
        let c = &*self.client;
        c.slots.iter().zip(&c.expects).find_map(|(s, e)| match s {
            Slot::Refused { status, message } => Some(TraciError::Refused {
                cmd: e.cmd,
                status: *status,
                message: message.clone(),
            }),
            Slot::NotExecuted => Some(TraciError::NotExecuted { cmd: e.cmd }),
            Slot::Ok { .. } => None,
        })
    }

    /// Subscription results (refreshed if the batch held a step).
    pub fn subscriptions(&self) -> &SubscriptionResults {
        &self.client.subs
    }
}

// --- control commands ------------------------------------------------------------------

/// getVersion.
#[derive(Clone, Copy, Debug)]
pub struct GetVersion;

impl Request for GetVersion {
    type Output = (i32, String);
    fn cmd(&self) -> u8 {
        c::CMD_GETVERSION
    }
    fn expect(&self) -> Expect {
        Expect::Version
    }
    fn encode(self, w: &mut Writer) {
        w.command(c::CMD_GETVERSION, |_| {})
    }
    fn decode(r: &mut Reader<'_>) -> Result<(i32, String), DecodeError> {
        read_version(r)
    }
}

/// simulationStep to a target time in s (0 = exactly one step). Yields the number of
/// subscription responses; the responses themselves go to the client's
/// [`SubscriptionResults`].
#[derive(Clone, Copy, Debug)]
pub struct SimulationStep(pub f64);

impl Request for SimulationStep {
    type Output = i32;
    fn cmd(&self) -> u8 {
        c::CMD_SIMSTEP
    }
    fn expect(&self) -> Expect {
        Expect::Step
    }
    fn encode(self, w: &mut Writer) {
        w.command(c::CMD_SIMSTEP, |w| w.f64(self.0))
    }
    fn decode(r: &mut Reader<'_>) -> Result<i32, DecodeError> {
        r.i32()
    }
}

/// setOrder (raw int32).
pub fn set_order(order: i32) -> Raw<impl FnOnce(&mut Writer)> {
    Raw::new(c::CMD_SETORDER, move |w: &mut Writer| w.i32(order))
}

/// load (typed string list of `sumo` arguments).
pub fn load<S: AsRef<str>>(args: &[S]) -> Raw<impl FnOnce(&mut Writer) + '_> {
    Raw::new(c::CMD_LOAD, move |w: &mut Writer| w.typed_string_list(args))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message<R: Request>(r: R) -> Vec<u8> {
        let mut w = Writer::new();
        w.begin_message();
        r.encode(&mut w);
        w.finish_message().unwrap().to_vec()
    }

    #[test]
    fn reference_vectors() {
        assert_eq!(message(GetVersion), [0, 0, 0, 6, 2, 0]);
        let mut step = vec![0, 0, 0, 0x0e, 0x0a, 0x02];
        step.extend_from_slice(&[0; 8]);
        assert_eq!(message(SimulationStep(0.0)), step);
        assert_eq!(
            message(set_order(1)),
            [0, 0, 0, 0x0a, 0x06, 0x03, 0, 0, 0, 1]
        );
    }

    fn status(cmd: u8, result: u8, msg: &str) -> Vec<u8> {
        let mut w = Writer::new();
        w.command(cmd, |w| {
            w.u8(result);
            w.string(msg);
        });
        w.as_bytes().to_vec()
    }

    fn framed(body: &[u8], expects: &[Expected]) -> Result<Vec<Slot>, DecodeError> {
        let mut rx = ((body.len() + 4) as i32).to_be_bytes().to_vec();
        rx.extend_from_slice(body);
        let mut slots = Vec::new();
        let mut subs = SubscriptionResults::default();
        frame(&rx, expects, &mut slots, &mut subs).map(|_| slots)
    }

    #[test]
    fn framing_checks_ids_and_tolerates_refusals() {
        let get = Expected {
            cmd: 0xa4,
            kind: Expect::Get { var: 0x40 },
        };
        let set = Expected {
            cmd: 0xc4,
            kind: Expect::Status,
        };
        // refused get, then OK set
        let mut body = status(0xa4, 0xff, "Vehicle 'x' is not known");
        body.extend(status(0xc4, 0, ""));
        let slots = framed(&body, &[get, set]).unwrap();
        assert!(
            matches!(&slots[0], Slot::Refused { status: 0xff, message } if message.contains("not known"))
        );
        assert!(matches!(slots[1], Slot::Ok { .. }));
        // message ends after a refusal: the rest was not executed
        let slots = framed(&status(0xa4, 0xff, "x"), &[get, set]).unwrap();
        assert!(matches!(slots[1], Slot::NotExecuted));
        // wrong command id in a status: fatal
        assert!(framed(&status(0xc2, 0, ""), &[set]).is_err());
        // a get answered by the wrong response id / variable: fatal
        let mut body = status(0xa4, 0, "");
        let mut w = Writer::new();
        w.command(0xb4, |w| {
            w.u8(0x41);
            w.string("x");
            w.typed_f64(1.0);
        });
        body.extend_from_slice(w.as_bytes());
        assert!(framed(&body, &[get]).is_err());
        // trailing bytes: fatal
        let mut body = status(0xc4, 0, "");
        body.push(7);
        assert!(framed(&body, &[set]).is_err());
        // truncated: fatal
        assert!(framed(&status(0xa4, 0, ""), &[get]).is_err());
    }

    fn valid_step_reply() -> (Vec<u8>, Vec<Expected>) {
        // status(get time) + time response, status(step) + 2 subscription responses
        let mut w = Writer::new();
        w.begin_message();
        w.command(0xab, |w| {
            w.u8(0);
            w.string("");
        });
        w.command(0xbb, |w| {
            w.u8(0x66);
            w.string("");
            w.typed_f64(1.0);
        });
        w.command(0x02, |w| {
            w.u8(0);
            w.string("");
        });
        w.i32(2);
        w.command(0xe4, |w| {
            w.string("ego");
            w.u8(1);
            w.u8(0x40);
            w.u8(0);
            w.typed_f64(3.0);
        });
        w.command(0x94, |w| {
            w.string("ego");
            w.u8(0xae);
            w.u8(1);
            w.i32(1);
            w.string("p0");
            w.u8(0x42);
            w.u8(0);
            w.typed_pos2(crate::geom::Point2::new(1.0, 2.0));
        });
        let rx = w.finish_message().unwrap().to_vec();
        let expects = vec![
            Expected {
                cmd: 0x02,
                kind: Expect::Step,
            },
            Expected {
                cmd: 0xab,
                kind: Expect::Get { var: 0x66 },
            },
        ];
        (rx, expects)
    }

    #[test]
    fn step_reply_frames_and_fills_subscriptions() {
        let (rx, expects) = valid_step_reply();
        let mut slots = Vec::new();
        let mut subs = SubscriptionResults::default();
        frame(&rx, &expects, &mut slots, &mut subs).unwrap();
        assert!(matches!(slots[0], Slot::Ok { .. }) && matches!(slots[1], Slot::Ok { .. }));
        use crate::traci::subscription::Domain;
        assert_eq!(
            subs.vars(Domain::VEHICLE, "ego").unwrap().f64(0x40),
            Some(3.0)
        );
        assert!(subs
            .context(Domain::VEHICLE, "ego", Domain::PERSON)
            .unwrap()
            .get("p0")
            .is_some());
    }

    proptest::proptest! {
        #[test]
        fn framing_never_panics_on_corrupt_replies(
            cut in 0usize..200,
            flip in 0usize..200,
            byte in proptest::prelude::any::<u8>(),
            noise in proptest::collection::vec(proptest::prelude::any::<u8>(), 0..128),
        ) {
            let (rx, expects) = valid_step_reply();
            let mut slots = Vec::new();
            let mut subs = SubscriptionResults::default();
            // every truncation fails cleanly
            let cut = 4 + cut % (rx.len() - 4);
            proptest::prop_assert!(frame(&rx[..cut], &expects, &mut slots, &mut subs).is_err());
            // a flipped byte never panics
            let mut bad = rx.clone();
            let i = 4 + flip % (bad.len() - 4);
            bad[i] = byte;
            let _ = frame(&bad, &expects, &mut slots, &mut subs);
            // random noise never panics
            let mut junk = rx[..4].to_vec();
            junk.extend_from_slice(&noise);
            let _ = frame(&junk, &expects, &mut slots, &mut subs);
        }
    }
}
