//! Building the shipped towns (`sumo-nets/<town>.net.xml`) from the sources we write.
//!
//! Every town has a folder `sumo-nets/<town>/` with plain-XML inputs (`<town>.nod.xml`,
//! `<town>.edg.xml`, the shared `sumo-nets/types.typ.xml`) and a netconvert configuration
//! `<town>.netccfg` that holds every option of the build. The plain XML is written by
//! `sumo-nets/gen_towns.py` (deterministic; run it after editing it) and committed, so
//! building needs only SUMO.
//!
//! Builds are reproducible byte for byte: netconvert's own output depends only on its
//! inputs, except for the leading comment it writes (date, the options, the output path).
//! [`normalise_header`] replaces that comment by a fixed one naming the sources and the
//! SUMO version, so the same sources and the same SUMO release give the same bytes.
//!
//! ```no_run
//! use tat_sumo::net::build::{build_town, build_all, TOWNS};
//! use tat_sumo::provision::{project_root, SumoInstall};
//! let sumo = SumoInstall::find()?;
//! let report = build_town(&project_root(), "town05", &sumo)?; // writes sumo-nets/town05.net.xml
//! println!("{} ({} bytes, changed: {})", report.output.display(), report.bytes, report.changed);
//! let all = build_all(&project_root(), &sumo)?;                // all of TOWNS
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::io;
use std::path::{Path, PathBuf};
use std::process::ExitStatus;
use std::time::{Duration, Instant};

use crate::provision::SumoInstall;

/// The towns shipped in `sumo-nets/`, in build order.
pub const TOWNS: [&str; 8] = [
    "town01", "town02", "town03", "town04", "town05", "town06", "town07", "town10",
];

/// The SUMO program that builds the towns.
pub const TOOL: &str = "netconvert";

/// How many trailing lines of the tool's stderr an error keeps.
const STDERR_TAIL_LINES: usize = 20;

/// What can go wrong while building a town. Every variant names the town.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    /// The name is not one of [`TOWNS`].
    #[error("unknown town `{town}` (known towns: {})", TOWNS.join(", "))]
    UnknownTown { town: String },
    /// The town's source folder or configuration is missing.
    #[error("{town}: sources not found: {} is missing", path.display())]
    MissingSources { town: String, path: PathBuf },
    /// The tool could not be started.
    #[error("{town}: could not start {tool} ({})", path.display())]
    Spawn {
        town: String,
        tool: String,
        path: PathBuf,
        #[source]
        source: io::Error,
    },
    /// The tool ran and failed.
    #[error("{town}: {tool} failed ({status}); last lines of its stderr:\n{stderr_tail}")]
    ToolFailed {
        town: String,
        tool: String,
        status: ExitStatus,
        stderr_tail: String,
    },
    /// The tool succeeded but wrote something that is not a SUMO network.
    #[error("{town}: {tool} wrote an unexpected file {}: {what}", path.display())]
    BadOutput {
        town: String,
        tool: String,
        path: PathBuf,
        what: String,
    },
    /// Reading or writing a file failed.
    #[error("{town}: {}", path.display())]
    Io {
        town: String,
        path: PathBuf,
        #[source]
        source: io::Error,
    },
}

/// The result of building one town.
#[derive(Clone, Debug)]
pub struct BuildReport {
    /// The town's name (one of [`TOWNS`]).
    pub town: String,
    /// The netconvert configuration it was built from.
    pub config: PathBuf,
    /// The `.net.xml` written.
    pub output: PathBuf,
    /// Size of the output in bytes.
    pub bytes: u64,
    /// Whether the output differs from the file that was there before (or there was none).
    pub changed: bool,
    /// The tool's warnings (`Warning: ...` lines of its stderr), in order.
    pub warnings: Vec<String>,
    /// Wall-clock time of the build.
    pub elapsed: Duration,
}

/// Whether `name` is one of the shipped towns.
pub fn is_town(name: &str) -> bool {
    TOWNS.contains(&name)
}

/// The folder holding the towns' sources and built nets: `<root>/sumo-nets`.
pub fn nets_dir(root: &Path) -> PathBuf {
    root.join("sumo-nets")
}

/// The netconvert configuration of a town: `<root>/sumo-nets/<town>/<town>.netccfg`.
pub fn town_config(root: &Path, town: &str) -> PathBuf {
    nets_dir(root).join(town).join(format!("{town}.netccfg"))
}

/// The committed net of a town: `<root>/sumo-nets/<town>.net.xml`.
pub fn committed_net(root: &Path, town: &str) -> PathBuf {
    nets_dir(root).join(format!("{town}.net.xml"))
}

/// Build one town from its sources under `root` (the project root, see
/// [`crate::provision::project_root`]) and write `<root>/sumo-nets/<town>.net.xml`.
pub fn build_town(root: &Path, town: &str, sumo: &SumoInstall) -> Result<BuildReport, BuildError> {
    build_town_into(root, town, sumo, &nets_dir(root))
}

/// Build one town from its sources under `root` and write `<out_dir>/<town>.net.xml`
/// (`out_dir` is created if needed). The file is replaced atomically: a failed build
/// leaves what was there before.
pub fn build_town_into(
    root: &Path,
    town: &str,
    sumo: &SumoInstall,
    out_dir: &Path,
) -> Result<BuildReport, BuildError> {
    let start = Instant::now();
    if !is_town(town) {
        return Err(BuildError::UnknownTown {
            town: town.to_string(),
        });
    }
    let io_err = |path: &Path| {
        let (town, path) = (town.to_string(), path.to_path_buf());
        move |source| BuildError::Io { town, path, source }
    };
    let config = town_config(root, town);
    if !config.is_file() {
        return Err(BuildError::MissingSources {
            town: town.to_string(),
            path: config,
        });
    }
    let config = config.canonicalize().map_err(io_err(&config))?;
    std::fs::create_dir_all(out_dir).map_err(io_err(out_dir))?;
    let out_dir = out_dir.canonicalize().map_err(io_err(out_dir))?;
    let output = out_dir.join(format!("{town}.net.xml"));
    let raw = out_dir.join(format!(".{town}.net.xml.raw-{}", std::process::id()));
    let part = out_dir.join(format!(".{town}.net.xml.part-{}", std::process::id()));

    let mut cmd = sumo.command(TOOL);
    cmd.arg("-c").arg(&config).arg("-o").arg(&raw);
    if let Some(dir) = config.parent() {
        cmd.current_dir(dir);
    }
    let run = cmd.output().map_err(|source| BuildError::Spawn {
        town: town.to_string(),
        tool: TOOL.to_string(),
        path: sumo.binary(TOOL),
        source,
    })?;
    let stderr = String::from_utf8_lossy(&run.stderr);
    if !run.status.success() {
        let _ = std::fs::remove_file(&raw);
        return Err(BuildError::ToolFailed {
            town: town.to_string(),
            tool: TOOL.to_string(),
            status: run.status,
            stderr_tail: tail(&stderr, STDERR_TAIL_LINES),
        });
    }
    let text = std::fs::read_to_string(&raw).map_err(io_err(&raw));
    let _ = std::fs::remove_file(&raw);
    let text = text?;
    let (maj, min, pat) = sumo.version;
    let header = crate::xml::comment(&format!(
        " Built by tat-sumo (src/net/build.rs) from sumo-nets/{town}/{town}.netccfg with Eclipse SUMO \
         {TOOL} {maj}.{min}.{pat}.\n     Do not edit: edit the sources (see sumo-nets/gen_towns.py) and rebuild. "
    ))
    .unwrap_or_default();
    let net = normalise_header(&text, &header).map_err(|what| BuildError::BadOutput {
        town: town.to_string(),
        tool: TOOL.to_string(),
        path: raw.clone(),
        what,
    })?;
    let changed = std::fs::read(&output)
        .map(|old| old != net.as_bytes())
        .unwrap_or(true);
    std::fs::write(&part, &net).map_err(io_err(&part))?;
    std::fs::rename(&part, &output).map_err(|e| {
        let _ = std::fs::remove_file(&part);
        io_err(&output)(e)
    })?;
    Ok(BuildReport {
        town: town.to_string(),
        config,
        output,
        bytes: net.len() as u64,
        changed,
        warnings: stderr
            .lines()
            .filter(|l| l.starts_with("Warning:"))
            .map(str::to_string)
            .collect(),
        elapsed: start.elapsed(),
    })
}

/// Build every town of [`TOWNS`] into `<root>/sumo-nets/`, stopping at the first failure.
pub fn build_all(root: &Path, sumo: &SumoInstall) -> Result<Vec<BuildReport>, BuildError> {
    build_all_into(root, sumo, &nets_dir(root))
}

/// Build every town of [`TOWNS`] into `out_dir`, stopping at the first failure.
pub fn build_all_into(
    root: &Path,
    sumo: &SumoInstall,
    out_dir: &Path,
) -> Result<Vec<BuildReport>, BuildError> {
    TOWNS
        .iter()
        .map(|t| build_town_into(root, t, sumo, out_dir))
        .collect()
}

/// Replace the comment SUMO writes after the XML declaration of its outputs (it holds the
/// date, the options and the output path, which vary between runs) by `header`, and
/// return the result. `header` must be a complete XML comment. A file without such a
/// comment gets `header` inserted after the declaration. Errors say what was unexpected.
pub fn normalise_header(xml: &str, header: &str) -> Result<String, String> {
    if !(header.starts_with("<!--")
        && header.ends_with("-->")
        && !header[4..header.len() - 3].contains("--"))
    {
        return Err(format!("the header {header:?} is not one XML comment"));
    }
    let decl_end = if xml.starts_with("<?xml") {
        xml.find("?>")
            .map(|i| i + 2)
            .ok_or_else(|| "unterminated XML declaration".to_string())?
    } else {
        0
    };
    let (decl, rest) = xml.split_at(decl_end);
    let body = rest.trim_start();
    let body = if body.starts_with("<!--") {
        let end = body
            .find("-->")
            .ok_or_else(|| "unterminated leading comment".to_string())?;
        body[end + 3..].trim_start()
    } else {
        body
    };
    if !body.starts_with("<net ") && !body.starts_with("<net>") {
        let start: String = body.chars().take(40).collect();
        return Err(format!(
            "expected a <net> element after the header, found {start:?}"
        ));
    }
    let mut out = String::with_capacity(xml.len());
    if !decl.is_empty() {
        out.push_str(decl);
        out.push_str("\n\n");
    }
    out.push_str(header);
    out.push_str("\n\n");
    out.push_str(body);
    Ok(out)
}

/// The last `n` lines of `text`.
fn tail(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "<!-- fixed -->";

    #[test]
    fn replaces_sumo_header_comment() {
        let a = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n<!-- generated on 2026-01-01 by Eclipse SUMO netconvert 1.28.0\n<configuration>\n</configuration>\n-->\n\n<net version=\"1.20\">\n</net>\n";
        let b = a
            .replace("2026-01-01", "2027-02-02")
            .replace("<configuration>", "<configuration x=\"y\">");
        let na = normalise_header(a, HEADER).unwrap();
        assert_eq!(na, normalise_header(&b, HEADER).unwrap());
        assert_eq!(na, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\n<!-- fixed -->\n\n<net version=\"1.20\">\n</net>\n");
        // idempotent
        assert_eq!(normalise_header(&na, HEADER).unwrap(), na);
    }

    #[test]
    fn inserts_header_when_missing() {
        let a = "<?xml version=\"1.0\"?>\n<net>\n</net>\n";
        assert_eq!(
            normalise_header(a, HEADER).unwrap(),
            "<?xml version=\"1.0\"?>\n\n<!-- fixed -->\n\n<net>\n</net>\n"
        );
    }

    #[test]
    fn rejects_non_nets_and_bad_headers() {
        assert!(
            normalise_header("<?xml version=\"1.0\"?>\n<routes/>", HEADER)
                .unwrap_err()
                .contains("<routes/>")
        );
        assert!(normalise_header("<?xml version=\"1.0\"?>\n<!-- open\n<net>", HEADER).is_err());
        assert!(normalise_header("<net/>", "<!-- a -- b -->").is_err());
    }

    #[test]
    fn knows_its_towns() {
        assert!(is_town("town05") && !is_town("town08"));
        assert_eq!(
            town_config(Path::new("/r"), "town01"),
            PathBuf::from("/r/sumo-nets/town01/town01.netccfg")
        );
        assert_eq!(
            committed_net(Path::new("/r"), "town10"),
            PathBuf::from("/r/sumo-nets/town10.net.xml")
        );
    }

    #[test]
    fn tail_keeps_last_lines() {
        assert_eq!(tail("a\nb\nc\n", 2), "b\nc");
        assert_eq!(tail("a", 5), "a");
    }
}
