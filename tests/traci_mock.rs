//! The TraCI client against a scripted mock server on 127.0.0.1:0: a misbehaving
//! server must give an error (fatal, poisoning the client), never a panic or a hang.

use std::future::Future;
use std::time::Duration;
use tat_sumo::traci::{simulation, vehicle, Client, ClientOptions, GetVersion, TraciError};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

/// Start a one-connection server running `script`, and a client connected to it.
async fn mock<F, Fut>(opts: ClientOptions, script: F) -> (Client, tokio::task::JoinHandle<()>)
where
    F: FnOnce(TcpStream) -> Fut + Send + 'static,
    Fut: Future<Output = ()> + Send,
{
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let server = tokio::spawn(async move {
        let (s, _) = listener.accept().await.unwrap();
        script(s).await;
    });
    (Client::connect(addr, opts).await.unwrap(), server)
}

/// Read one whole request message.
async fn read_msg(s: &mut TcpStream) -> Vec<u8> {
    let mut len = [0u8; 4];
    s.read_exact(&mut len).await.unwrap();
    let mut msg = len.to_vec();
    msg.resize(u32::from_be_bytes(len) as usize, 0);
    s.read_exact(&mut msg[4..]).await.unwrap();
    msg
}

fn with_len(body: &[u8]) -> Vec<u8> {
    let mut m = ((body.len() + 4) as u32).to_be_bytes().to_vec();
    m.extend_from_slice(body);
    m
}

const VERSION_REPLY: &[u8] = &[
    0x07, 0x00, 0x00, 0, 0, 0, 0, 0x15, 0x00, 0, 0, 0, 0x16, 0, 0, 0, 0x0b, b'S', b'U', b'M', b'O',
    b' ', b'1', b'.', b'2', b'8', b'.', b'0',
];

fn quick() -> ClientOptions {
    ClientOptions {
        reply_timeout: Duration::from_millis(300),
        ..ClientOptions::default()
    }
}

#[tokio::test]
async fn well_behaved_server_round_trip() {
    let (mut c, server) = mock(quick(), |mut s| async move {
        assert_eq!(read_msg(&mut s).await, [0, 0, 0, 6, 2, 0]);
        s.write_all(&with_len(VERSION_REPLY)).await.unwrap();
        // A refused get, then an OK one (status 0xff with a message).
        let req = read_msg(&mut s).await;
        assert_eq!(req[5], 0xa4);
        let mut body = vec![0x0a, 0xa4, 0xff, 0, 0, 0, 3, b'b', b'a', b'd'];
        body[0] = body.len() as u8;
        s.write_all(&with_len(&body)).await.unwrap();
        read_msg(&mut s).await;
        let mut body = vec![7, 0xab, 0, 0, 0, 0, 0];
        body.extend_from_slice(&[2 + 1 + 4 + 9, 0xbb, 0x66, 0, 0, 0, 0, 0x0b]);
        body.extend_from_slice(&1.5f64.to_be_bytes());
        s.write_all(&with_len(&body)).await.unwrap();
    })
    .await;
    assert_eq!(
        c.call(GetVersion).await.unwrap(),
        (22, "SUMO 1.28.0".into())
    );
    let e = c.call(vehicle::speed("x")).await.unwrap_err();
    assert!(
        matches!(&e, TraciError::Refused { message, .. } if message == "bad"),
        "{e}"
    );
    assert!(!e.is_fatal());
    assert_eq!(c.call(simulation::time()).await.unwrap(), 1.5);
    server.await.unwrap();
}

/// Assert `e` is fatal and the client now refuses further use.
async fn assert_fatal(c: &mut Client, e: TraciError) {
    assert!(e.is_fatal(), "{e}");
    assert!(c.is_broken());
    assert!(matches!(
        c.call(GetVersion).await,
        Err(TraciError::Unusable(_))
    ));
}

#[tokio::test]
async fn truncated_reply_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        let full = with_len(VERSION_REPLY);
        s.write_all(&full[..full.len() - 5]).await.unwrap();
        // keep the socket open: the client must time out, not hang
        tokio::time::sleep(Duration::from_secs(5)).await;
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(matches!(e, TraciError::Timeout(_)), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn inconsistent_inner_length_is_fatal() {
    // The message length is right, but the command inside claims more than there is.
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        let mut body = VERSION_REPLY.to_vec();
        body[7] = 0x40;
        s.write_all(&with_len(&body)).await.unwrap();
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(matches!(e, TraciError::Protocol(_)), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn wrong_response_id_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        // status for command 0x01 (load) in answer to getVersion
        let mut body = VERSION_REPLY.to_vec();
        body[1] = 0x01;
        s.write_all(&with_len(&body)).await.unwrap();
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(e.to_string().contains("0x01"), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn absurd_length_is_fatal_without_allocating() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        s.write_all(&[0x7f, 0xff, 0xff, 0xff, 0, 0]).await.unwrap();
        tokio::time::sleep(Duration::from_secs(5)).await;
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(matches!(e, TraciError::TooLarge { .. }), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn length_below_header_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        s.write_all(&[0, 0, 0, 2]).await.unwrap();
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(matches!(e, TraciError::Protocol(_)), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn socket_closed_mid_reply_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        s.write_all(&with_len(VERSION_REPLY)[..10]).await.unwrap();
        // dropping `s` closes the socket
    })
    .await;
    let e = c.call(GetVersion).await.unwrap_err();
    assert!(matches!(e, TraciError::Closed(_)), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn silent_server_times_out() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        tokio::time::sleep(Duration::from_secs(10)).await;
    })
    .await;
    let t0 = std::time::Instant::now();
    let e = c.step().await.unwrap_err();
    assert!(
        matches!(e, TraciError::Timeout(d) if d == Duration::from_millis(300)),
        "{e}"
    );
    assert!(t0.elapsed() < Duration::from_secs(5));
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn wrong_value_type_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        // speed answered with an integer instead of a double
        let mut body = vec![7, 0xa4, 0, 0, 0, 0, 0];
        body.extend_from_slice(&[
            2 + 1 + 5 + 5,
            0xb4,
            0x40,
            0,
            0,
            0,
            1,
            b'x',
            0x09,
            0,
            0,
            0,
            5,
        ]);
        s.write_all(&with_len(&body)).await.unwrap();
    })
    .await;
    let e = c.call(vehicle::speed("x")).await.unwrap_err();
    assert!(e.to_string().contains("expected value type 0x0b"), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn corrupt_step_reply_is_fatal() {
    let (mut c, _s) = mock(quick(), |mut s| async move {
        read_msg(&mut s).await;
        // OK status, then a claim of 1e9 subscription responses
        let body = [7, 0x02, 0, 0, 0, 0, 0, 0x3b, 0x9a, 0xca, 0x00];
        s.write_all(&with_len(&body)).await.unwrap();
    })
    .await;
    let e = c.step().await.unwrap_err();
    assert!(matches!(e, TraciError::Protocol(_)), "{e}");
    assert_fatal(&mut c, e).await;
}

#[tokio::test]
async fn cancelled_request_poisons_the_client() {
    let (mut c, _s) = mock(ClientOptions::default(), |mut s| async move {
        read_msg(&mut s).await;
        tokio::time::sleep(Duration::from_secs(10)).await;
    })
    .await;
    let r = tokio::time::timeout(Duration::from_millis(100), c.call(GetVersion)).await;
    assert!(r.is_err(), "the call was cut short");
    assert!(
        c.is_broken(),
        "a half-read reply would desynchronise the socket"
    );
    assert!(matches!(
        c.call(GetVersion).await,
        Err(TraciError::Unusable(_))
    ));
}
