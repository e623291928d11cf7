//! Starting `sumo` (or `sumo-gui`) on a free loopback port and stopping it.
//!
//! SUMO's stdout and stderr are drained by background tasks into a bounded tail
//! buffer: a pipe nobody reads fills up and blocks SUMO. The tail goes into the error
//! when SUMO fails to start. The child is spawned with `kill_on_drop`, so dropping
//! [`Sumo`] stops it; it also stays in our process group, so a terminal's Ctrl-C
//! reaches it — unless [`SumoConfig::own_process_group`] asks for a group of its own,
//! for a host that handles Ctrl-C itself and ends its episodes (then drops [`Sumo`]).
//!
//! Whatever ends this process — SIGTERM, SIGKILL, a panic — SUMO must not outlive
//! it: a SUMO whose client is gone waits for a connection forever, listening on
//! every interface (SUMO 1.28 has no option to bind its TraCI port to the loopback
//! only). On Linux the child asks the kernel for SIGKILL when its parent thread
//! dies (`PR_SET_PDEATHSIG`). That signal follows the *thread* that spawned SUMO,
//! so SUMO must be started from a thread that lives as long as the episode: the
//! runners here start it from the thread that drives the episode.

use super::client::{Client, ClientOptions};
use super::error::TraciError;
use crate::provision::SumoInstall;
use std::collections::VecDeque;
use std::path::PathBuf;
use std::process::{ExitStatus, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tokio::io::{AsyncBufReadExt, AsyncRead, BufReader};
use tokio::process::{Child, Command};

/// Lines of SUMO output kept for error messages.
const TAIL_LINES: usize = 60;

/// What to start.
#[derive(Clone, Debug)]
pub struct SumoConfig {
    /// Use `sumo-gui` instead of `sumo`.
    pub gui: bool,
    /// The `.net.xml`.
    pub net: PathBuf,
    /// Route files (`-r`).
    pub routes: Vec<PathBuf>,
    /// Additional files (`-a`).
    pub additional: Vec<PathBuf>,
    /// Random seed (`--seed`).
    pub seed: u64,
    /// Step length (s); 0.05 = 20 Hz, the CARLA leaderboard's rate.
    pub step_length: f64,
    /// Further `sumo` arguments, appended last.
    pub extra_args: Vec<String>,
    /// How long SUMO may take to open its port.
    pub start_timeout: Duration,
    /// Connection settings.
    pub client: ClientOptions,
    /// SUMO installation; located with [`SumoInstall::find`] when `None`.
    pub install: Option<SumoInstall>,
    /// Start SUMO in a process group of its own, so that a terminal's Ctrl-C reaches
    /// only this process: for a host that turns Ctrl-C into an exception instead of
    /// dying (Python), which then ends its episodes itself. SUMO still dies with this
    /// process (`PR_SET_PDEATHSIG`).
    pub own_process_group: bool,
}

impl SumoConfig {
    /// Defaults for a net: seed 42, step 0.05 s, no GUI.
    pub fn new(net: impl Into<PathBuf>) -> Self {
        SumoConfig {
            gui: false,
            net: net.into(),
            routes: Vec::new(),
            additional: Vec::new(),
            seed: 42,
            step_length: 0.05,
            extra_args: Vec::new(),
            start_timeout: Duration::from_secs(60),
            client: ClientOptions::default(),
            install: None,
            own_process_group: false,
        }
    }

    /// The `sumo` arguments for this config and port.
    pub fn args(&self, port: u16) -> Vec<String> {
        let mut a = vec![
            "-n".to_string(),
            self.net.display().to_string(),
            "--remote-port".into(),
            port.to_string(),
            "--seed".into(),
            self.seed.to_string(),
            "--step-length".into(),
            self.step_length.to_string(),
            "--no-step-log".into(),
            "true".into(),
        ];
        let join = |v: &[PathBuf]| {
            v.iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(",")
        };
        if !self.routes.is_empty() {
            a.push("-r".into());
            a.push(join(&self.routes));
        }
        if !self.additional.is_empty() {
            a.push("-a".into());
            a.push(join(&self.additional));
        }
        a.extend(self.extra_args.iter().cloned());
        a
    }
}

/// Shared tail of SUMO's output.
#[derive(Clone, Debug, Default)]
struct Tail(Arc<Mutex<VecDeque<String>>>);

impl Tail {
    fn push(&self, line: String) {
        let mut q = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if q.len() == TAIL_LINES {
            q.pop_front();
        }
        q.push_back(line);
    }
    fn text(&self) -> String {
        let q = self.0.lock().unwrap_or_else(|e| e.into_inner());
        q.iter().cloned().collect::<Vec<_>>().join("\n")
    }
}

fn drain<R: AsyncRead + Unpin + Send + 'static>(
    r: R,
    tail: Tail,
    name: &'static str,
) -> tokio::task::JoinHandle<()> {
    tokio::spawn(async move {
        let mut lines = BufReader::new(r).lines();
        while let Ok(Some(l)) = lines.next_line().await {
            tracing::debug!(target: "sumo", stream = name, "{l}");
            tail.push(l);
        }
    })
}

/// A running SUMO process. Dropping it kills SUMO.
#[derive(Debug)]
pub struct Sumo {
    child: Child,
    port: u16,
    tail: Tail,
    drains: Vec<tokio::task::JoinHandle<()>>,
}

impl Sumo {
    /// Start SUMO, wait until its port accepts, connect, and check the API version.
    pub async fn start(cfg: &SumoConfig) -> Result<(Sumo, Client), TraciError> {
        let install = match &cfg.install {
            Some(i) => i.clone(),
            None => SumoInstall::find().map_err(|e| TraciError::Launch {
                reason: e.to_string(),
                output: String::new(),
            })?,
        };
        let port = free_port()?;
        let binary = if cfg.gui { "sumo-gui" } else { "sumo" };
        let mut std_cmd = install.command(binary);
        die_with_parent(&mut std_cmd);
        #[cfg(unix)]
        if cfg.own_process_group {
            std::os::unix::process::CommandExt::process_group(&mut std_cmd, 0);
        }
        let mut cmd = Command::from(std_cmd);
        cmd.args(cfg.args(port))
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .kill_on_drop(true);
        let mut child = cmd.spawn().map_err(|e| TraciError::Launch {
            reason: format!("cannot run {}: {e}", install.binary(binary).display()),
            output: String::new(),
        })?;
        let tail = Tail::default();
        let mut drains = Vec::new();
        if let Some(o) = child.stdout.take() {
            drains.push(drain(o, tail.clone(), "stdout"));
        }
        if let Some(e) = child.stderr.take() {
            drains.push(drain(e, tail.clone(), "stderr"));
        }
        let mut sumo = Sumo {
            child,
            port,
            tail,
            drains,
        };
        let stream = sumo.wait_for_port(cfg.start_timeout).await?;
        let mut client = Client::from_stream(stream, cfg.client.clone())?;
        if let Err(e) = client.version().await {
            // SUMO accepts the connection before it reads the net, so a bad input
            // closes the connection here: wait for its exit and its last words.
            let _ = tokio::time::timeout(Duration::from_secs(2), sumo.child.wait()).await;
            sumo.collect_last_words().await;
            return Err(sumo.launch_error(format!("getVersion failed: {e}")));
        }
        Ok((sumo, client))
    }

    /// Let the drain tasks catch what SUMO printed before it exited.
    async fn collect_last_words(&mut self) {
        for d in self.drains.drain(..) {
            let _ = tokio::time::timeout(Duration::from_secs(2), d).await;
        }
    }

    async fn wait_for_port(
        &mut self,
        timeout: Duration,
    ) -> Result<tokio::net::TcpStream, TraciError> {
        let deadline = Instant::now() + timeout;
        loop {
            if let Some(status) = self.child.try_wait()? {
                self.collect_last_words().await;
                return Err(
                    self.launch_error(format!("sumo exited with {status} before opening its port"))
                );
            }
            match tokio::net::TcpStream::connect(("127.0.0.1", self.port)).await {
                // Another process may hold the port we picked (bind-then-release can
                // race): a connection while our SUMO has already exited is not ours.
                Ok(s) if self.child.try_wait()?.is_none() => return Ok(s),
                Ok(_) => continue,
                Err(_) if Instant::now() < deadline => {
                    tokio::time::sleep(Duration::from_millis(20)).await
                }
                Err(e) => {
                    return Err(self.launch_error(format!(
                        "port {} not open after {timeout:?}: {e}",
                        self.port
                    )))
                }
            }
        }
    }

    fn launch_error(&self, reason: String) -> TraciError {
        TraciError::Launch {
            reason,
            output: self.tail.text(),
        }
    }

    /// The TraCI port SUMO listens on.
    pub fn port(&self) -> u16 {
        self.port
    }
    /// SUMO's process id (None once it was reaped).
    pub fn pid(&self) -> Option<u32> {
        self.child.id()
    }
    /// SUMO's exit status if it has exited (a crash mid-route shows up here).
    pub fn exit_status(&mut self) -> Option<ExitStatus> {
        self.child.try_wait().ok().flatten()
    }
    /// The last lines SUMO printed.
    pub fn output_tail(&self) -> String {
        self.tail.text()
    }
    /// Kill SUMO and wait for it to exit.
    pub async fn kill(&mut self) -> std::io::Result<()> {
        self.child.kill().await
    }
    /// Wait for SUMO to exit by itself (e.g. after `Client::close`).
    pub async fn wait(&mut self) -> std::io::Result<ExitStatus> {
        self.child.wait().await
    }
}

/// Have the child killed when the thread that spawns it (and so this process) dies.
#[cfg(target_os = "linux")]
fn die_with_parent(cmd: &mut std::process::Command) {
    use std::os::unix::process::CommandExt;
    let parent = std::process::id();
    // SAFETY: runs in the child between fork and exec, where only async-signal-safe
    // calls are allowed: prctl, getppid and _exit are; nothing allocates.
    unsafe {
        cmd.pre_exec(move || {
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL as libc::c_ulong) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            // The parent may have died between fork and prctl: then nobody waits.
            if libc::getppid() as u32 != parent {
                libc::_exit(1);
            }
            Ok(())
        });
    }
}

#[cfg(not(target_os = "linux"))]
fn die_with_parent(_cmd: &mut std::process::Command) {}

/// A port free on loopback right now (bind to port 0, read it, release it).
fn free_port() -> Result<u16, TraciError> {
    let l = std::net::TcpListener::bind(("127.0.0.1", 0))?;
    Ok(l.local_addr()?.port())
}
