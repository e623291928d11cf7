//! `tat-sumo bench model`: the driving model's speed on this CPU, candle beside
//! PyTorch running the same architecture (`benches/model_bench.py`, read from the
//! model config JSON written here), for each preset and decoder:
//!
//! - forward latency: batch 1, evaluation mode, milliseconds — candle's with the batch
//!   norms folded into the convolutions, as a neural agent runs it (PyTorch's eval
//!   mode does not fold);
//! - training throughput: samples per second of one step (forward, the training
//!   loss of `tat-sumo train`, backward, AdamW) at batch 16 on random inputs of the
//!   model's sizes.
//!
//! The machine's speed drifts (up to 2× within minutes), so candle and PyTorch are
//! measured in interleaved rounds (the order alternating) and the medians over all
//! rounds are reported. PyTorch gets the same 2 threads as candle's pool
//! (`torch.set_num_threads`), and runs with its default and with passive OpenMP
//! waiting, its better result counting (see `TORCH_WAIT_POLICIES`). The PyTorch rows need torch in the project's `.venv`
//! (`scripts/setup.sh` does not install it; `.venv/bin/python -m pip install torch`);
//! without it they are skipped with a note.

use crate::model::config::DecoderKind;
use crate::model::kernels::AdamW;
use crate::model::{DrivingModel, Mode, ModelConfig, ModelInputs};
use crate::numeric::median;
use crate::provision::{project_root, venv_python};
use candle_core::{Device, Tensor};
use candle_nn::{Optimizer, ParamsAdamW};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// What to measure.
#[derive(Clone, Debug)]
pub struct ModelBenchConfig {
    /// Preset names (`compact`, `paper`).
    pub presets: Vec<String>,
    pub decoders: Vec<DecoderKind>,
    /// Interleaved rounds of candle and PyTorch per model.
    pub rounds: usize,
    /// Timed batch-1 forwards per framework and round.
    pub forward_repeats: usize,
    /// Timed training steps per framework and round.
    pub train_steps: usize,
    pub batch: usize,
    /// Also time training of the `paper` preset (about 24 GFLOP a sample forward:
    /// tens of seconds a step at batch 16, minutes a round, so off by default).
    pub paper_train: bool,
    /// Run the PyTorch rows (when torch is importable).
    pub pytorch: bool,
    /// Also time candle with its own ops only (our kernels off).
    pub stock: bool,
    pub seed: u64,
}

impl Default for ModelBenchConfig {
    fn default() -> Self {
        Self {
            presets: vec!["compact".into(), "paper".into()],
            decoders: vec![DecoderKind::TatCt, DecoderKind::Gru],
            rounds: 3,
            forward_repeats: 5,
            train_steps: 3,
            batch: 16,
            paper_train: false,
            pytorch: true,
            stock: false,
            seed: 0,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Framework {
    /// candle with our kernels (`model::kernels`), as `tat-sumo train` runs.
    Candle,
    /// candle's own ops only (`--stock`): the model as it ran before our kernels.
    #[serde(rename = "candle-stock")]
    CandleStock,
    Pytorch,
}

/// One line of the table (and of `--json`'s `rows`).
#[derive(Clone, Debug, Serialize)]
pub struct ModelBenchRow {
    pub preset: String,
    pub decoder: String,
    pub framework: Framework,
    /// Median batch-1 forward, evaluation mode.
    pub forward_ms: Option<f64>,
    /// Batch size / median training step.
    pub train_samples_per_s: Option<f64>,
    /// Trained parameters (batch-norm running statistics not counted): the check
    /// that both frameworks built the same architecture.
    pub params: usize,
}

/// The rows and what the reader should know about them (skipped rows and why).
#[derive(Clone, Debug, Serialize)]
pub struct ModelBenchReport {
    pub rows: Vec<ModelBenchRow>,
    pub notes: Vec<String>,
    pub threads: usize,
    pub batch: usize,
    pub rounds: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum ModelBenchError {
    #[error(transparent)]
    Model(#[from] crate::model::ModelError),
    #[error("tensor operation failed: {0}")]
    Candle(#[from] candle_core::Error),
    #[error("{0}")]
    Pytorch(String),
    #[error("I/O: {0}")]
    Io(#[from] std::io::Error),
}

pub fn decoder_name(d: DecoderKind) -> &'static str {
    match d {
        DecoderKind::TatCt => "tat-ct",
        DecoderKind::TatRt => "tat-rt",
        DecoderKind::Tet => "tet",
        DecoderKind::Gru => "gru",
        DecoderKind::Cilrs => "cilrs",
    }
}

/// Random inputs of the model's sizes: image, LiDAR, target, ground-truth waypoints.
fn inputs(cfg: &ModelConfig, b: usize, dev: &Device) -> candle_core::Result<[Tensor; 4]> {
    let (i, l) = (&cfg.image, &cfg.lidar);
    Ok([
        Tensor::rand(0f32, 1f32, (b, 3, i.height, i.width), dev)?,
        Tensor::rand(0f32, 1f32, (b, l.channels, l.height, l.width), dev)?,
        (Tensor::randn(0f32, 1f32, (b, 2), dev)? * 10.0)?,
        (Tensor::rand(0f32, 1f32, (b, cfg.decoder.waypoints, 2), dev)? * 10.0)?,
    ])
}

/// The candle side of one model: built once, timed in blocks.
struct CandleModel {
    cfg: ModelConfig,
    params: usize,
    model: DrivingModel,
    /// The same weights with the batch norms folded, as a neural agent runs them.
    inference: DrivingModel,
    opt: AdamW,
    one: [Tensor; 4],
    batch: [Tensor; 4],
}

impl CandleModel {
    fn new(cfg: &ModelConfig, batch: usize, seed: u64) -> Result<Self, ModelBenchError> {
        let dev = Device::Cpu;
        let (model, varmap) = DrivingModel::init(cfg, &dev, seed)?;
        let params = varmap
            .data()
            .lock()
            .map_err(|_| candle_core::Error::Msg("variable store lock poisoned".into()))?
            .iter()
            .filter(|(k, _)| !k.ends_with("running_mean") && !k.ends_with("running_var"))
            .map(|(_, v)| v.elem_count())
            .sum();
        let opt = AdamW::new(
            varmap.all_vars(),
            ParamsAdamW {
                lr: 1e-4,
                weight_decay: 0.01,
                ..ParamsAdamW::default()
            },
        )?;
        let mut inference = model.clone();
        inference.fold_batch_norms()?;
        Ok(Self {
            cfg: cfg.clone(),
            params,
            inference,
            model,
            opt,
            one: inputs(cfg, 1, &dev)?,
            batch: inputs(cfg, batch, &dev)?,
        })
    }

    fn forward_ms(&self) -> Result<f64, ModelBenchError> {
        let [image, lidar, target, _] = &self.one;
        let t0 = Instant::now();
        let w = self
            .inference
            .waypoints(image, Some(lidar), target, Mode::Eval)?;
        // Results are computed eagerly; reading one value makes sure of it.
        w.flatten_all()?.get(0)?.to_scalar::<f32>()?;
        Ok(t0.elapsed().as_secs_f64() * 1e3)
    }

    /// One training step as `tat-sumo train` takes it; seconds.
    fn train_step_s(&mut self) -> Result<f64, ModelBenchError> {
        let t0 = Instant::now();
        crate::model::kernels::on_pool(|| self.train_step())?;
        Ok(t0.elapsed().as_secs_f64())
    }

    fn train_step(&mut self) -> Result<(), ModelBenchError> {
        let [image, lidar, target, gt] = &self.batch;
        let inputs = ModelInputs::new(image).lidar(lidar).target(target);
        let w = self
            .model
            .forward(&inputs, Mode::Train)?
            .waypoints()
            .cloned()
            .ok_or_else(|| candle_core::Error::Msg("no waypoints".into()))?;
        let diff = (w - gt)?;
        let loss = match self.cfg.decoder.kind {
            DecoderKind::Gru => diff.abs()?.mean_all()?,
            _ => {
                let dist = (diff.sqr()?.sum(2)? + 1e-12)?.sqrt()?;
                (dist.sum(1)?.sum_all()? / dist.dim(0)? as f64)?
            }
        };
        loss.to_scalar::<f32>()?;
        self.opt.backward_step(&loss)?;
        Ok(())
    }
}

/// Whether `python` can import torch.
fn torch_importable(python: &Path) -> bool {
    Command::new(python)
        .args(["-c", "import torch"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

#[derive(serde::Deserialize)]
struct PyResult {
    forward_ms: Vec<f64>,
    train_step_s: Vec<f64>,
    params: usize,
}

/// PyTorch's OpenMP threads spin-wait for work by default, which on 2 cores shared
/// with other processes made its training step 2–5× slower than with
/// `OMP_WAIT_POLICY=PASSIVE` (and a quiet machine the other way round), so every
/// round runs both and PyTorch's row is the better of the two for each number: the
/// comparison is against PyTorch at its best here.
const TORCH_WAIT_POLICIES: [Option<&str>; 2] = [None, Some("PASSIVE")];

#[allow(clippy::too_many_arguments)]
fn pytorch_block(
    python: &Path,
    wait_policy: Option<&str>,
    script: &Path,
    config: &Path,
    threads: usize,
    forward_repeats: usize,
    train_steps: usize,
    cfg: &ModelBenchConfig,
) -> Result<PyResult, ModelBenchError> {
    let mut cmd = Command::new(python);
    if let Some(p) = wait_policy {
        cmd.env("OMP_WAIT_POLICY", p);
    }
    let out = cmd
        .arg(script)
        .args(["--config", &config.display().to_string()])
        .args(["--threads", &threads.to_string()])
        .args(["--forward-repeats", &forward_repeats.to_string()])
        .args(["--train-steps", &train_steps.to_string()])
        .args(["--batch", &cfg.batch.to_string()])
        .args(["--seed", &cfg.seed.to_string()])
        .output()?;
    if !out.status.success() {
        return Err(ModelBenchError::Pytorch(format!(
            "{} exited with {}: {}",
            script.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .rev()
        .find_map(|l| serde_json::from_str(l).ok())
        .ok_or_else(|| ModelBenchError::Pytorch(format!("no JSON result in its output: {text}")))
}

/// Runs the benchmark; `progress` is told what is being measured.
pub fn run(
    cfg: &ModelBenchConfig,
    workdir: &Path,
    mut progress: impl FnMut(&str),
) -> Result<ModelBenchReport, ModelBenchError> {
    let threads = candle_core::utils::get_num_threads();
    let mut notes = Vec::new();
    let script = project_root().join("benches").join("model_bench.py");
    let python: Option<PathBuf> = if cfg.pytorch {
        match venv_python() {
            Some(p) if script.is_file() && torch_importable(&p) => Some(p),
            Some(_) if !script.is_file() => {
                notes.push(format!(
                    "{} missing: PyTorch rows skipped",
                    script.display()
                ));
                None
            }
            _ => {
                notes.push(
                    "torch is not importable from .venv/bin/python: PyTorch rows skipped \
                     (install it with `.venv/bin/python -m pip install torch`)"
                        .into(),
                );
                None
            }
        }
    } else {
        None
    };
    let mut rows = Vec::new();
    for preset in &cfg.presets {
        let train = preset != "paper" || cfg.paper_train;
        if !train {
            notes.push(format!(
                "{preset}: training not timed (about {:.0} GFLOP a sample forward: a step \
                 at batch {} takes tens of seconds on 2 cores, a bench round minutes; \
                 --paper-train times it)",
                crate::model::forward_flops(&ModelConfig::preset(preset)?).gflops(),
                cfg.batch
            ));
        }
        for &decoder in &cfg.decoders {
            let mcfg = ModelConfig::preset(preset)?.with_decoder(decoder);
            let name = decoder_name(decoder);
            let config_path = workdir.join(format!("{preset}-{name}.json"));
            std::fs::write(
                &config_path,
                serde_json::to_string_pretty(&mcfg).map_err(std::io::Error::other)?,
            )?;
            progress(&format!("{preset} {name}: building the candle model"));
            let mut candle = CandleModel::new(&mcfg, cfg.batch, cfg.seed)?;
            // Warm-up: first allocations, AdamW's state.
            candle.forward_ms()?;
            if train {
                candle.train_step_s()?;
            }
            if cfg.stock {
                crate::model::kernels::set_enabled(false);
                let r = candle.forward_ms();
                crate::model::kernels::set_enabled(true);
                r?;
            }
            let steps = if train { cfg.train_steps } else { 0 };
            let (mut c_fwd, mut c_step) = (Vec::new(), Vec::new());
            let mut p_fwd = vec![Vec::new(); TORCH_WAIT_POLICIES.len()];
            let mut p_step = vec![Vec::new(); TORCH_WAIT_POLICIES.len()];
            let mut p_params = 0;
            let (mut s_fwd, mut s_step) = (Vec::new(), Vec::new());
            // 0: candle with our kernels, 1: candle's own ops (--stock), 2: PyTorch;
            // the order rotates every round.
            let methods = 3;
            for round in 0..cfg.rounds.max(1) {
                for turn in 0..methods {
                    let method = (turn + round) % methods;
                    if method < 2 {
                        let stock = method == 1;
                        if stock && !cfg.stock {
                            continue;
                        }
                        progress(&format!(
                            "{preset} {name}: {}, round {}/{}",
                            if stock { "candle-stock" } else { "candle" },
                            round + 1,
                            cfg.rounds
                        ));
                        crate::model::kernels::set_enabled(!stock);
                        let (fwd, step) = if stock {
                            (&mut s_fwd, &mut s_step)
                        } else {
                            (&mut c_fwd, &mut c_step)
                        };
                        let run = |fwd: &mut Vec<f64>,
                                   step: &mut Vec<f64>,
                                   candle: &mut CandleModel|
                         -> Result<(), ModelBenchError> {
                            for _ in 0..cfg.forward_repeats {
                                fwd.push(candle.forward_ms()?);
                            }
                            for _ in 0..steps {
                                step.push(candle.train_step_s()?);
                            }
                            Ok(())
                        };
                        let r = run(fwd, step, &mut candle);
                        crate::model::kernels::set_enabled(true);
                        r?;
                    } else if let Some(py) = &python {
                        progress(&format!(
                            "{preset} {name}: pytorch, round {}/{}",
                            round + 1,
                            cfg.rounds
                        ));
                        for (i, policy) in TORCH_WAIT_POLICIES.iter().enumerate() {
                            let r = pytorch_block(
                                py,
                                *policy,
                                &script,
                                &config_path,
                                threads,
                                cfg.forward_repeats,
                                steps,
                                cfg,
                            )?;
                            p_params = r.params;
                            p_fwd[i].extend(r.forward_ms);
                            p_step[i].extend(r.train_step_s);
                        }
                    }
                }
            }
            let sps = |v: &[f64]| median(v).map(|s| cfg.batch as f64 / s);
            rows.push(ModelBenchRow {
                preset: preset.clone(),
                decoder: name.into(),
                framework: Framework::Candle,
                forward_ms: median(&c_fwd),
                train_samples_per_s: sps(&c_step),
                params: candle.params,
            });
            if cfg.stock {
                rows.push(ModelBenchRow {
                    preset: preset.clone(),
                    decoder: name.into(),
                    framework: Framework::CandleStock,
                    forward_ms: median(&s_fwd),
                    train_samples_per_s: sps(&s_step),
                    params: candle.params,
                });
            }
            if python.is_some() {
                let policy = |i: usize| TORCH_WAIT_POLICIES[i].unwrap_or("default");
                let best_fwd = (0..p_fwd.len())
                    .filter_map(|i| median(&p_fwd[i]).map(|m| (m, i)))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                let best_sps = (0..p_step.len())
                    .filter_map(|i| sps(&p_step[i]).map(|m| (m, i)))
                    .max_by(|a, b| a.0.total_cmp(&b.0));
                let show = |v: Vec<Option<f64>>| {
                    v.iter()
                        .enumerate()
                        .map(|(i, m)| {
                            format!(
                                "{} {}",
                                policy(i),
                                m.map_or("-".into(), |m| format!("{m:.1}"))
                            )
                        })
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                notes.push(format!(
                    "{preset} {name}: pytorch by OMP wait policy: forward ms {}; train samples/s {}",
                    show(p_fwd.iter().map(|v| median(v)).collect()),
                    show(p_step.iter().map(|v| sps(v)).collect()),
                ));
                rows.push(ModelBenchRow {
                    preset: preset.clone(),
                    decoder: name.into(),
                    framework: Framework::Pytorch,
                    forward_ms: best_fwd.map(|b| b.0),
                    train_samples_per_s: best_sps.map(|b| b.0),
                    params: p_params,
                });
                if p_params != candle.params {
                    notes.push(format!(
                        "{preset} {name}: candle has {} parameters, the PyTorch model {p_params}",
                        candle.params
                    ));
                }
            }
        }
    }
    Ok(ModelBenchReport {
        rows,
        notes,
        threads,
        batch: cfg.batch,
        rounds: cfg.rounds,
    })
}
