//! Which agent drives, by name: [`AgentKind`] (the command line's `--agent`), the
//! model directory of a neural agent, and [`build`], the one place that makes an
//! agent of a kind.

use super::expert::ExpertAgent;
use super::neural::{Creep, HeadsUse, LoadError, NeuralAgent};
use super::Agent;
use std::path::PathBuf;

/// Ticks between forward passes of a neural agent (Transfuser's agent: every second
/// tick of 20 Hz).
pub const MODEL_EVERY_TICKS: u64 = 2;

/// The agents tat-sumo can build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum AgentKind {
    /// The privileged rule-based expert.
    Expert,
    /// The shipped TAT agent (`models/tat`), the default: TAT-CT fine-tuned on two
    /// rounds of its own states with the expert's labels (DAgger; `models/README.md`).
    Tat,
    /// A TAT-CT model; without `--model`, the paper's (`models/tat-ct`).
    TatCt,
    /// A TAT-RT model (auto-regressive decoder).
    TatRt,
    /// A TET model (the target point in the queries).
    Tet,
    /// A GRU-decoder model (the shipped baseline: `models/gru`).
    Gru,
    /// A CILRS model (controls from the image and speed).
    Cilrs,
}

impl AgentKind {
    /// The name on the command line and in logs (`tat-ct`, `expert`, ...).
    pub fn name(self) -> &'static str {
        match self {
            AgentKind::Expert => "expert",
            AgentKind::Tat => "tat",
            AgentKind::TatCt => "tat-ct",
            AgentKind::TatRt => "tat-rt",
            AgentKind::Tet => "tet",
            AgentKind::Gru => "gru",
            AgentKind::Cilrs => "cilrs",
        }
    }

    /// Whether it drives a trained model.
    pub fn is_neural(self) -> bool {
        self != AgentKind::Expert
    }

    /// Where its model lives unless one is named: `models/<name>`. `None` for the
    /// expert.
    pub fn default_model_dir(self) -> Option<PathBuf> {
        if self == AgentKind::Expert {
            return None;
        }
        Some(
            crate::provision::project_root()
                .join("models")
                .join(self.name()),
        )
    }
}

impl std::fmt::Display for AgentKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Which agent drives: its kind, the model directory of a neural agent (default
/// [`AgentKind::default_model_dir`]), whether a neural agent gets the creep
/// controller, and how a model with driving-state heads uses them.
#[derive(Clone, Debug, PartialEq)]
pub struct AgentSpec {
    pub kind: AgentKind,
    pub model: Option<PathBuf>,
    pub creep: bool,
    pub heads: HeadsUse,
}

impl AgentSpec {
    /// A neural agent with the creep controller, or the expert; the default model.
    pub fn new(kind: AgentKind) -> AgentSpec {
        AgentSpec {
            kind,
            model: None,
            creep: true,
            heads: HeadsUse::default(),
        }
    }

    /// The model directory it loads (`None` for the expert).
    pub fn model_dir(&self) -> Option<PathBuf> {
        match (&self.model, self.kind.is_neural()) {
            (_, false) => None,
            (Some(m), true) => Some(m.clone()),
            (None, true) => self.kind.default_model_dir(),
        }
    }
}

/// An agent that cannot be built.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error("--agent {kind}: no usable model in {dir} (train one with `tat-sumo train`, or pass --model DIR)")]
    Model {
        kind: AgentKind,
        dir: String,
        source: LoadError,
    },
    #[error("--agent expert takes no --model (it is not a trained model): {0}")]
    ModelForExpert(String),
}

/// Make the agent `spec` names (loading its model).
pub fn build(spec: &AgentSpec) -> Result<Box<dyn Agent>, BuildError> {
    let Some(dir) = spec.model_dir() else {
        if let Some(m) = &spec.model {
            return Err(BuildError::ModelForExpert(m.display().to_string()));
        }
        return Ok(Box::new(ExpertAgent::default()));
    };
    let agent = NeuralAgent::load(spec.kind, &dir, MODEL_EVERY_TICKS).map_err(|source| {
        BuildError::Model {
            kind: spec.kind,
            dir: dir.display().to_string(),
            source,
        }
    })?;
    let agent = agent.with_heads_use(spec.heads);
    Ok(Box::new(if spec.creep {
        agent.with_creep(Creep::default())
    } else {
        agent
    }))
}

/// A factory for runners that make one agent per worker: builds one agent first, so
/// that a bad model is an error here rather than in a worker.
pub fn factory(spec: AgentSpec) -> Result<impl Fn() -> Box<dyn Agent> + Sync, BuildError> {
    build(&spec)?;
    Ok(move || build(&spec).expect("built once before"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    #[test]
    fn names_are_the_command_lines_and_the_shipped_models_their_folders() {
        for k in AgentKind::value_variants() {
            let parsed = AgentKind::from_str(k.name(), false).unwrap();
            assert_eq!(parsed, *k);
        }
        assert!(AgentKind::Tat
            .default_model_dir()
            .unwrap()
            .ends_with("models/tat"));
        // The paper's TAT-CT stays shipped, by its name.
        let paper = AgentKind::TatCt.default_model_dir().unwrap();
        assert!(paper.ends_with("models/tat-ct") && paper.join("config.json").is_file());
        assert!(AgentKind::Gru
            .default_model_dir()
            .unwrap()
            .ends_with("models/gru"));
        assert_eq!(AgentKind::Expert.default_model_dir(), None);
    }

    #[test]
    fn the_expert_takes_no_model_and_a_missing_model_names_its_folder() {
        let mut spec = AgentSpec::new(AgentKind::Expert);
        assert_eq!(build(&spec).unwrap().name(), "expert");
        spec.model = Some("models/gru".into());
        assert!(matches!(build(&spec), Err(BuildError::ModelForExpert(_))));
        let spec = AgentSpec {
            kind: AgentKind::TatCt,
            model: Some("/nonexistent/model".into()),
            ..AgentSpec::new(AgentKind::TatCt)
        };
        let err = build(&spec).err().unwrap().to_string();
        assert!(
            err.contains("--agent tat-ct") && err.contains("/nonexistent/model"),
            "{err}"
        );
    }
}
