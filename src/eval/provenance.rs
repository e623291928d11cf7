//! What a results folder was made from: `provenance.json` beside `results.json` names
//! the route file and the net (by content digest), the agent and its model (digest of
//! its config, weights and rig), the seed, the traffic, the scripted events and the
//! tat-sumo version. `eval --resume` and `merge` compare it before they add a record,
//! and refuse to mix records of different runs; a folder with results is not
//! overwritten without `--force`. `results.json` itself keeps the leaderboard's layout.

use crate::agent::HeadsUse;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::Path;

/// The file beside `results.json`.
pub const PROVENANCE_FILE: &str = "provenance.json";
/// Its format tag.
pub const FORMAT: &str = "tat-sumo-provenance/1";

/// Background traffic of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficRecord {
    pub vehicles: usize,
    pub pedestrians: usize,
}

/// What a run was made from. Two runs whose provenance is equal drive the same
/// routes the same way, so their records may be joined.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    pub format: String,
    pub tat_sumo_version: String,
    /// The route file as it was given, and the SHA-256 of its bytes.
    pub routes_file: String,
    pub routes_sha256: String,
    /// The net as it was given, and the SHA-256 of its bytes.
    pub net: String,
    pub net_sha256: String,
    /// The agent's name (`expert`, `tat`, ...).
    pub agent: String,
    /// SHA-256 over the model's `config.json`, `model.safetensors` and `rig.json`
    /// (neural agents only).
    pub model_sha256: Option<String>,
    pub seed: u64,
    /// `None`: an empty town.
    pub traffic: Option<TrafficRecord>,
    /// Scripted events per km on routes whose file pins none.
    pub events_per_km: f64,
    /// Whether a neural agent had the creep controller (`--no-creep`: false).
    /// Files from before the field read as true, as they were made.
    #[serde(default = "creep_default")]
    pub creep: bool,
    /// How a model with driving-state heads drove (`--heads`); files from before
    /// the field read as `drive`, as they were made.
    #[serde(default)]
    pub heads: HeadsUse,
}

fn creep_default() -> bool {
    true
}

/// What keeps a folder's records from being used.
#[derive(Debug, thiserror::Error)]
pub enum ProvenanceError {
    #[error("{path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{path}: not a tat-sumo provenance file")]
    Parse {
        path: String,
        source: serde_json::Error,
    },
    #[error("{dir} holds results of another run ({}); use another --out, or --force to replace them", .differences.join("; "))]
    Mismatch {
        dir: String,
        differences: Vec<String>,
    },
    #[error("{dir}/results.json has no {PROVENANCE_FILE} beside it, so what made it is unknown; use another --out, or --force to replace it")]
    Unknown { dir: String },
    #[error("{dir}/results.json exists ({records} routes); pass --resume to continue that run or --force to replace it")]
    Exists { dir: String, records: usize },
}

/// SHA-256 of a file's bytes, hex.
pub fn file_sha256(path: &Path) -> Result<String, ProvenanceError> {
    let bytes = std::fs::read(path).map_err(|source| ProvenanceError::Io {
        path: path.display().to_string(),
        source,
    })?;
    Ok(hex(&Sha256::digest(&bytes)))
}

/// SHA-256 over a model directory's config, weights and rig (each file's name and
/// bytes, those present).
pub fn model_sha256(dir: &Path) -> Result<String, ProvenanceError> {
    let mut h = Sha256::new();
    for name in ["config.json", "model.safetensors", "rig.json"] {
        let path = dir.join(name);
        if !path.exists() {
            continue;
        }
        let bytes = std::fs::read(&path).map_err(|source| ProvenanceError::Io {
            path: path.display().to_string(),
            source,
        })?;
        h.update(name.as_bytes());
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    Ok(hex(&h.finalize()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

impl Provenance {
    /// The fields that differ from `other`, as `name: ours vs theirs`.
    pub fn differences(&self, other: &Provenance) -> Vec<String> {
        let mut out = Vec::new();
        let mut cmp = |name: &str, a: String, b: String| {
            if a != b {
                out.push(format!("{name}: {b} there, {a} here"));
            }
        };
        cmp("format", self.format.clone(), other.format.clone());
        cmp(
            "tat-sumo version",
            self.tat_sumo_version.clone(),
            other.tat_sumo_version.clone(),
        );
        cmp(
            "route file",
            format!("{} ({})", self.routes_file, short(&self.routes_sha256)),
            format!("{} ({})", other.routes_file, short(&other.routes_sha256)),
        );
        cmp(
            "net",
            format!("{} ({})", self.net, short(&self.net_sha256)),
            format!("{} ({})", other.net, short(&other.net_sha256)),
        );
        cmp("agent", self.agent.clone(), other.agent.clone());
        cmp(
            "model",
            format!("{:?}", self.model_sha256.as_deref().map(short)),
            format!("{:?}", other.model_sha256.as_deref().map(short)),
        );
        cmp("seed", self.seed.to_string(), other.seed.to_string());
        cmp(
            "traffic",
            format!("{:?}", self.traffic),
            format!("{:?}", other.traffic),
        );
        cmp(
            "events per km",
            self.events_per_km.to_string(),
            other.events_per_km.to_string(),
        );
        cmp("creep", self.creep.to_string(), other.creep.to_string());
        cmp(
            "heads",
            format!("{:?}", self.heads),
            format!("{:?}", other.heads),
        );
        // Same digests, other paths: the same inputs, moved — not a difference.
        out.retain(|d| {
            !(d.starts_with("route file") && self.routes_sha256 == other.routes_sha256
                || d.starts_with("net") && self.net_sha256 == other.net_sha256)
        });
        out
    }

    /// Read `dir/provenance.json`; `None` when there is none.
    pub fn read(dir: &Path) -> Result<Option<Provenance>, ProvenanceError> {
        let path = dir.join(PROVENANCE_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(source) => {
                return Err(ProvenanceError::Io {
                    path: path.display().to_string(),
                    source,
                })
            }
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(|source| ProvenanceError::Parse {
                path: path.display().to_string(),
                source,
            })
    }

    /// Write `dir/provenance.json` (atomically).
    pub fn write(&self, dir: &Path) -> Result<(), ProvenanceError> {
        let path = dir.join(PROVENANCE_FILE);
        let tmp = dir.join(format!(".{PROVENANCE_FILE}.tmp"));
        let io = |source| ProvenanceError::Io {
            path: path.display().to_string(),
            source,
        };
        let text = serde_json::to_string_pretty(self).expect("plain data serialises");
        std::fs::write(&tmp, text + "\n").map_err(io)?;
        std::fs::rename(&tmp, &path).map_err(io)
    }

    /// Whether records of `dir` (made with `found`) may be joined with ours.
    pub fn check_same(
        &self,
        dir: &Path,
        found: Option<&Provenance>,
    ) -> Result<(), ProvenanceError> {
        let dir_s = dir.display().to_string();
        let Some(found) = found else {
            return Err(ProvenanceError::Unknown { dir: dir_s });
        };
        let differences = self.differences(found);
        if differences.is_empty() {
            Ok(())
        } else {
            Err(ProvenanceError::Mismatch {
                dir: dir_s,
                differences,
            })
        }
    }
}

fn short(digest: &str) -> &str {
    &digest[..digest.len().min(12)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Provenance {
        Provenance {
            format: FORMAT.into(),
            tat_sumo_version: "0.1.0".into(),
            routes_file: "routes/a.xml".into(),
            routes_sha256: "aa".repeat(32),
            net: "sumo-nets/town05.net.xml".into(),
            net_sha256: "bb".repeat(32),
            agent: "expert".into(),
            model_sha256: None,
            seed: 0,
            traffic: Some(TrafficRecord {
                vehicles: 119,
                pedestrians: 59,
            }),
            events_per_km: 4.0,
            creep: true,
            heads: HeadsUse::Drive,
        }
    }

    #[test]
    fn differences_name_the_field_and_ignore_a_moved_file() {
        let a = sample();
        assert!(a.differences(&a).is_empty());
        let mut b = a.clone();
        b.routes_file = "/elsewhere/a.xml".into();
        assert!(a.differences(&b).is_empty(), "same bytes, other path");
        b.agent = "tat".into();
        b.seed = 3;
        let d = a.differences(&b);
        assert_eq!(d.len(), 2, "{d:?}");
        assert!(d[0].starts_with("agent: tat there, expert here"), "{d:?}");
        assert!(d[1].starts_with("seed: 3 there, 0 here"), "{d:?}");
        let dir = tempfile::tempdir().unwrap();
        a.write(dir.path()).unwrap();
        assert_eq!(Provenance::read(dir.path()).unwrap(), Some(a.clone()));
        assert!(a.check_same(dir.path(), Some(&b)).is_err());
        assert!(matches!(
            a.check_same(dir.path(), None),
            Err(ProvenanceError::Unknown { .. })
        ));
        // How the agent drove is part of it.
        let mut c = a.clone();
        c.creep = false;
        c.heads = HeadsUse::Gate;
        let d = a.differences(&c);
        assert_eq!(
            d,
            [
                "creep: false there, true here",
                "heads: Gate there, Drive here"
            ]
        );
    }

    /// A provenance.json written before `creep` and `heads` existed reads as what
    /// made it (the creep on, the heads driving), so such folders still resume.
    #[test]
    fn files_from_before_the_driving_fields_read_as_their_defaults() {
        let mut v = serde_json::to_value(sample()).unwrap();
        let o = v.as_object_mut().unwrap();
        o.remove("creep");
        o.remove("heads");
        let old: Provenance = serde_json::from_value(v).unwrap();
        assert_eq!(old, sample());
        let json = serde_json::to_value(Provenance {
            heads: HeadsUse::Gate,
            ..sample()
        })
        .unwrap();
        assert_eq!(json["heads"], "gate");
    }
}
