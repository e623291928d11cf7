//! The training loop (Transfuser's `train.py` Engine, TAT.md's "Training"): AdamW,
//! the learning rate cut tenfold at 40 % and 70 % of the epochs, the paper's loss
//! (Σ_t ‖w_t − w_t^gt‖₂, mean over the batch) or Transfuser's L1, a validation split
//! by route with ADE/FDE each epoch, and everything a run needs to be read and
//! continued: `metrics.csv`, `loss.png`, `train.json` (the run's settings),
//! `config.json` + `model.safetensors` after every epoch (and the best by validation
//! ADE in `best/`), `checkpoint.json` (what `--resume` continues from).
//!
//! Samples are rendered on the fly by a second thread while the model trains on the
//! previous batch. Units: waypoints in metres, ego frame.

use super::samples::{Sample, SampleConfig, SampleSet, Split, StateLabels, WAYPOINTS};
use crate::model::config::{DecoderKind, HeadsConfig};
use crate::model::kernels::AdamW;
use crate::model::state_head::StateLogits;
use crate::model::weights::{load_weights, save};
use crate::model::{DrivingModel, Mode, ModelConfig, ModelError, ModelInputs, Prediction};
use candle_core::{DType, Device, Tensor};
use candle_nn::{Optimizer, ParamsAdamW};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Which waypoint loss.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WaypointLoss {
    /// TAT.md: Σ_t ‖w_t − w_t^gt‖₂ (the norm, not squared), mean over the batch.
    L2,
    /// Transfuser's: mean absolute error over waypoints and coordinates.
    L1,
}

/// A training run's settings (written to `train.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    pub epochs: usize,
    pub batch_size: usize,
    /// AdamW.
    pub lr: f64,
    pub weight_decay: f64,
    /// The learning rate is multiplied by `lr_factor` at each of these shares of the
    /// epochs.
    pub lr_drops: Vec<f64>,
    pub lr_factor: f64,
    pub loss: WaypointLoss,
    pub seed: u64,
    pub samples: SampleConfig,
    /// At most this many training samples per epoch (drawn anew each epoch), and
    /// validation samples; `None`: all.
    pub max_train_samples: Option<usize>,
    pub max_val_samples: Option<usize>,
    /// Weight of each driving-state head's cross-entropy beside the waypoint loss
    /// (models with [`crate::model::config::HeadsConfig`] heads).
    #[serde(default = "one")]
    pub head_loss_weight: f64,
    /// Start from this trained model's weights instead of the seed's initialisation
    /// (fine-tuning, as a DAgger round refines the policy that drove); its
    /// `config.json` must be the model's. A resumed run continues from its own
    /// checkpoint instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub init: Option<PathBuf>,
}

fn one() -> f64 {
    1.0
}

impl TrainConfig {
    /// TAT.md's settings for a model (L1 for the GRU decoder, as Transfuser), with the
    /// sample sizes the model's inputs need.
    pub fn for_model(model: &ModelConfig) -> Self {
        let loss = match model.decoder.kind {
            DecoderKind::Gru => WaypointLoss::L1,
            _ => WaypointLoss::L2,
        };
        TrainConfig {
            epochs: 100,
            batch_size: 16,
            lr: 1e-4,
            weight_decay: 0.01,
            lr_drops: vec![0.4, 0.7],
            lr_factor: 0.1,
            loss,
            seed: 0,
            samples: SampleConfig {
                image_px: model.image.width as u32,
                bev_px: model.lidar.height as u32,
                ..SampleConfig::default()
            },
            max_train_samples: None,
            max_val_samples: None,
            head_loss_weight: 1.0,
            init: None,
        }
    }

    /// The learning rate in `epoch` (0-based): with 100 epochs and drops at 0.4 and
    /// 0.7, epochs 41 and 71 (1-based) are the first at the lower rates.
    pub fn lr_at(&self, epoch: usize) -> f64 {
        let drops = self
            .lr_drops
            .iter()
            .filter(|&&share| epoch as f64 >= share * self.epochs as f64)
            .count();
        self.lr * self.lr_factor.powi(drops as i32)
    }
}

/// One epoch's line of `metrics.csv`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EpochRow {
    pub epoch: usize,
    pub lr: f64,
    pub train_loss: f64,
    /// Validation loss, average and final displacement error (metres); NaN (`null` in
    /// JSON) without a validation split.
    #[serde(deserialize_with = "null_as_nan")]
    pub val_loss: f64,
    #[serde(deserialize_with = "null_as_nan")]
    pub val_ade: f64,
    #[serde(deserialize_with = "null_as_nan")]
    pub val_fde: f64,
    pub train_samples_per_s: f64,
    pub seconds: f64,
    /// Validation accuracy of the speed and light heads (NaN without them).
    #[serde(default = "nan", deserialize_with = "null_as_nan")]
    pub val_speed_acc: f64,
    #[serde(default = "nan", deserialize_with = "null_as_nan")]
    pub val_light_acc: f64,
    /// The light head's share of "stop" validation labels it says stop for, and of
    /// "clear" ones it says stop for (a false stop is a standstill at a green in
    /// closed loop); NaN without the head or such labels.
    #[serde(default = "nan", deserialize_with = "null_as_nan")]
    pub val_light_recall: f64,
    #[serde(default = "nan", deserialize_with = "null_as_nan")]
    pub val_light_false_stop: f64,
}

fn nan() -> f64 {
    f64::NAN
}

/// `checkpoint.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Checkpoint {
    epochs_done: usize,
    rows: Vec<EpochRow>,
    /// The best epoch's validation ADE (its training loss without a validation split).
    #[serde(deserialize_with = "null_as_nan")]
    best_val_ade: f64,
    /// Where the dropout stream and the optimizer stood after the last finished epoch
    /// (the moments in [`OPTIMIZER_FILE`]): a resumed run goes on bit for bit as one
    /// never stopped. Absent in checkpoints from before it was kept; such a run
    /// resumes with fresh moments and a fresh stream.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    resume: Option<ResumeState>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct ResumeState {
    /// [`DrivingModel::dropout_state`].
    dropout: u64,
    /// AdamW's step count.
    optimizer_steps: usize,
}

/// The optimizer's moments beside a run's weights: one `[2, n]` tensor (m, v) per
/// parameter, under the parameter's name.
pub const OPTIMIZER_FILE: &str = "optimizer.safetensors";

/// JSON has no NaN or infinity (serde_json writes `null`): read `null` back as NaN.
fn null_as_nan<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// What stops a training run.
#[derive(Debug, thiserror::Error)]
pub enum TrainError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error("tensor operation failed")]
    Candle(#[from] candle_core::Error),
    #[error(transparent)]
    Data(#[from] crate::dataset::DatasetError),
    #[error("{path}")]
    Io {
        path: String,
        source: std::io::Error,
    },
    #[error("{0}")]
    Bad(String),
    #[error(transparent)]
    Lock(#[from] crate::dir_lock::LockError),
}

/// The dataset folders, for a message.
fn joined(data: &[PathBuf]) -> String {
    data.iter()
        .map(|d| d.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> TrainError + '_ {
    move |source| TrainError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// A batch as tensors.
struct Batch {
    image: Tensor,
    lidar: Tensor,
    target: Tensor,
    waypoints: Tensor,
    speed: Tensor,
    command: Tensor,
    /// CILRS's targets: CARLA steer (positive right), throttle, brake.
    control: Tensor,
    /// The heads' classes `[B]` (u32), when the model has the head.
    speed_class: Option<Tensor>,
    light: Option<Tensor>,
}

fn batch(
    samples: &[Sample],
    heads: &HeadsConfig,
    device: &Device,
) -> Result<Batch, candle_core::Error> {
    let b = samples.len();
    let side = |len: usize, ch: usize| ((len / ch) as f64).sqrt() as usize;
    let (ih, bh) = (
        side(samples[0].image.len(), 3),
        side(samples[0].bev.len(), 2),
    );
    let cat = |f: &dyn Fn(&Sample) -> &[f32]| {
        samples
            .iter()
            .flat_map(|s| f(s).iter().copied())
            .collect::<Vec<f32>>()
    };
    let image = Tensor::from_vec(cat(&|s| &s.image), (b, 3, ih, ih), device)?;
    let lidar = Tensor::from_vec(cat(&|s| &s.bev), (b, 2, bh, bh), device)?;
    let target = Tensor::from_vec(
        samples.iter().flat_map(|s| s.target).collect::<Vec<_>>(),
        (b, 2),
        device,
    )?;
    let waypoints = Tensor::from_vec(
        samples
            .iter()
            .flat_map(|s| s.waypoints.iter().flatten().copied())
            .collect::<Vec<_>>(),
        (b, WAYPOINTS, 2),
        device,
    )?;
    let speed = Tensor::from_vec(
        samples.iter().map(|s| s.speed).collect::<Vec<_>>(),
        b,
        device,
    )?;
    // CILRS's branches are RoadOptions 1..=6; "void" drives as lane following.
    let command = Tensor::from_vec(
        samples
            .iter()
            .map(|s| match s.command.value() {
                v if (1..=6).contains(&v) => v as f32,
                _ => 4.0,
            })
            .collect::<Vec<_>>(),
        b,
        device,
    )?;
    let control = Tensor::from_vec(
        samples.iter().flat_map(|s| s.control).collect::<Vec<_>>(),
        (b, 3),
        device,
    )?;
    // Samples without labels were refused before training (`train`).
    let labels = |f: &dyn Fn(&StateLabels) -> u32| {
        let v: Vec<u32> = samples
            .iter()
            .map(|s| s.state.as_ref().map_or(0, f))
            .collect();
        Tensor::from_vec(v, b, device)
    };
    let speed_class = (!heads.speed_classes.is_empty())
        .then(|| labels(&|l| l.speed_class(&heads.speed_classes) as u32))
        .transpose()?;
    let light = heads
        .light
        .then(|| labels(&|l| u32::from(l.light_stop)))
        .transpose()?;
    Ok(Batch {
        image,
        lidar,
        target,
        waypoints,
        speed,
        command,
        control,
        speed_class,
        light,
    })
}

/// What a batch's loss was made of: the loss, the per-sample ADE and FDE sums
/// (metres) when the model predicts waypoints, and the heads' correct predictions.
struct BatchLoss {
    loss: Tensor,
    ade: f64,
    fde: f64,
    speed_correct: usize,
    light_correct: usize,
    light: LightCounts,
}

/// The light head's calls against its labels.
#[derive(Clone, Copy, Debug, Default)]
struct LightCounts {
    stops: usize,
    stops_called: usize,
    clears: usize,
    clears_called_stop: usize,
}

impl LightCounts {
    fn of(logits: &Tensor, labels: &Tensor) -> Result<LightCounts, TrainError> {
        let called = logits.argmax(1)?.to_dtype(DType::U32)?.to_vec1::<u32>()?;
        let truth = labels.to_dtype(DType::U32)?.to_vec1::<u32>()?;
        let mut c = LightCounts::default();
        for (&p, &t) in called.iter().zip(&truth) {
            if t == 1 {
                c.stops += 1;
                c.stops_called += usize::from(p == 1);
            } else {
                c.clears += 1;
                c.clears_called_stop += usize::from(p == 1);
            }
        }
        Ok(c)
    }

    fn add(&mut self, o: LightCounts) {
        self.stops += o.stops;
        self.stops_called += o.stops_called;
        self.clears += o.clears;
        self.clears_called_stop += o.clears_called_stop;
    }

    /// (recall of stops, false-stop rate); NaN where there are no such labels.
    fn rates(&self) -> (f64, f64) {
        let r = |a: usize, n: usize| {
            if n == 0 {
                f64::NAN
            } else {
                a as f64 / n as f64
            }
        };
        (
            r(self.stops_called, self.stops),
            r(self.clears_called_stop, self.clears),
        )
    }
}

/// The loss of a batch: the waypoint (or control) loss plus `head_weight` × the
/// cross-entropy of each driving-state head.
fn loss_of(
    model: &DrivingModel,
    b: &Batch,
    mode: Mode,
    loss: WaypointLoss,
    head_weight: f64,
) -> Result<BatchLoss, TrainError> {
    let (base, ade, fde, state) = waypoint_loss(model, b, mode, loss)?;
    let mut total = base;
    let (mut speed_correct, mut light_correct) = (0, 0);
    let mut light = LightCounts::default();
    if let Some(state) = state {
        if let (Some(logits), Some(labels)) = (&state.light, &b.light) {
            light = LightCounts::of(logits, labels)?;
        }
        for (logits, labels, correct) in [
            (&state.speed, &b.speed_class, &mut speed_correct),
            (&state.light, &b.light, &mut light_correct),
        ] {
            if let (Some(logits), Some(labels)) = (logits, labels) {
                let ce = candle_nn::loss::cross_entropy(logits, labels)?;
                total = (total + (ce * head_weight)?)?;
                let hit = logits.argmax(1)?.eq(labels)?.to_dtype(DType::F32)?;
                *correct = hit.sum_all()?.to_scalar::<f32>()? as usize;
            }
        }
    }
    Ok(BatchLoss {
        loss: total,
        ade,
        fde,
        speed_correct,
        light_correct,
        light,
    })
}

/// The waypoint (or CILRS control) loss, ADE and FDE sums, and the heads' logits.
fn waypoint_loss(
    model: &DrivingModel,
    b: &Batch,
    mode: Mode,
    loss: WaypointLoss,
) -> Result<(Tensor, f64, f64, Option<StateLogits>), TrainError> {
    let mut inputs = ModelInputs::new(&b.image)
        .lidar(&b.lidar)
        .target(&b.target)
        .speed(&b.speed)
        .command(&b.command);
    if mode == Mode::Train && model.config().decoder.kind == DecoderKind::TatRt {
        inputs = inputs.teacher(&b.waypoints);
    }
    let (prediction, state) = model.forward_all(&inputs, mode)?;
    match prediction {
        Prediction::Waypoints(w) => {
            let diff = (w - &b.waypoints)?;
            let dist = (diff.sqr()?.sum(2)? + 1e-12)?.sqrt()?; // [B, Z]
            let n = dist.dim(0)? as f64;
            let l = match loss {
                WaypointLoss::L2 => (dist.sum(1)?.sum_all()? / n)?,
                WaypointLoss::L1 => diff.abs()?.mean_all()?,
            };
            let d = dist.to_dtype(DType::F64)?.to_vec2::<f64>()?;
            let ade: f64 = d
                .iter()
                .map(|r| r.iter().sum::<f64>() / r.len() as f64)
                .sum();
            let fde: f64 = d.iter().map(|r| r.last().copied().unwrap_or(0.0)).sum();
            Ok((l, ade, fde, state))
        }
        Prediction::Controls(c) => {
            let pred =
                Tensor::stack(&[&c.steer, &c.throttle, &c.brake], 1)?.reshape(b.control.shape())?;
            let l = (pred - &b.control)?.abs()?.mean_all()?;
            let ls = (c.speed.reshape(b.speed.shape())? - &b.speed)?
                .abs()?
                .mean_all()?;
            Ok(((l + (ls * 0.05)?)?, 0.0, 0.0, None))
        }
    }
}

/// Train on `data` into `out` (see the module docs); `progress` draws a bar.
pub fn train(
    model_cfg: &ModelConfig,
    cfg: &TrainConfig,
    data: &[PathBuf],
    out: &Path,
    resume: bool,
    progress: bool,
) -> Result<Vec<EpochRow>, TrainError> {
    model_cfg.validate()?;
    if cfg.batch_size == 0 || cfg.epochs == 0 {
        return Err(TrainError::Bad(
            "epochs and batch size must be positive".into(),
        ));
    }
    std::fs::create_dir_all(out).map_err(io(out))?;
    // Held to the end: a second run on this folder would interleave checkpoints.
    let _lock = crate::dir_lock::DirLock::acquire(out)?;
    let train_set = SampleSet::open(data, Split::Train, &cfg.samples)?;
    let val_set = SampleSet::open(data, Split::Validation, &cfg.samples)?;
    if train_set.is_empty() {
        return Err(TrainError::Bad(format!(
            "no training samples in {}",
            joined(data)
        )));
    }
    tracing::info!(
        train = train_set.len(),
        validation = val_set.len(),
        "samples"
    );
    let unlabelled = train_set.unlabelled() + val_set.unlabelled();
    if model_cfg.heads.any() && unlabelled > 0 {
        return Err(TrainError::Bad(format!(
            "{unlabelled} samples of {} have no expert labels (logged before them): the \
             driving-state heads need data collected by this version of `tat-sumo collect`",
            joined(data)
        )));
    }
    let device = Device::Cpu;
    let (model, varmap) = DrivingModel::init(model_cfg, &device, cfg.seed)?;
    let ckpt_path = out.join("checkpoint.json");
    let mut ckpt = Checkpoint {
        epochs_done: 0,
        rows: Vec::new(),
        best_val_ade: f64::INFINITY,
        resume: None,
    };
    if resume && ckpt_path.exists() {
        let text = std::fs::read_to_string(&ckpt_path).map_err(io(&ckpt_path))?;
        ckpt = serde_json::from_str(&text)
            .map_err(|e| TrainError::Bad(format!("{}: {e}", ckpt_path.display())))?;
        load_weights(&out.join("model.safetensors"), &varmap)?;
        tracing::info!(epochs_done = ckpt.epochs_done, "resuming");
    } else if let Some(dir) = &cfg.init {
        load_init(dir, model_cfg, &varmap)?;
        tracing::info!(init = %dir.display(), "starting from a trained model's weights");
    }
    let json = serde_json::to_string_pretty(cfg).map_err(|e| TrainError::Bad(e.to_string()))?;
    std::fs::write(out.join("train.json"), json + "\n").map_err(io(out))?;
    let mut opt = AdamW::new(
        varmap.all_vars(),
        ParamsAdamW {
            lr: cfg.lr,
            weight_decay: cfg.weight_decay,
            ..ParamsAdamW::default()
        },
    )?;
    let names: std::collections::HashMap<candle_core::TensorId, String> = {
        let data = varmap.data().lock().unwrap_or_else(|e| e.into_inner());
        data.iter().map(|(n, v)| (v.id(), n.clone())).collect()
    };
    let name_of = |v: &candle_core::Var| names.get(&v.id()).cloned().unwrap_or_default();
    if ckpt.epochs_done > 0 {
        match ckpt.resume {
            Some(state) => {
                let path = out.join(OPTIMIZER_FILE);
                let moments = candle_core::safetensors::load(&path, &device)
                    .map_err(|e| TrainError::Bad(format!("{}: {e}", path.display())))?;
                opt.restore(
                    state.optimizer_steps,
                    |v| moments.get(&name_of(v)).cloned(),
                    name_of,
                )
                .map_err(|e| TrainError::Bad(format!("{}: {e}", path.display())))?;
                model.set_dropout_state(state.dropout);
            }
            None => tracing::warn!(
                "{}: no optimizer state (a run from before it was kept): resuming with \
                 fresh moments, so not bit for bit as an uninterrupted run",
                ckpt_path.display()
            ),
        }
    }
    for epoch in ckpt.epochs_done..cfg.epochs {
        let start = Instant::now();
        let lr = cfg.lr_at(epoch);
        opt.set_learning_rate(lr);
        let mut rng =
            ChaCha8Rng::seed_from_u64(cfg.seed ^ (epoch as u64).wrapping_mul(0x9e37_79b9));
        let mut order: Vec<usize> = (0..train_set.len()).collect();
        order.shuffle(&mut rng);
        order.truncate(cfg.max_train_samples.unwrap_or(usize::MAX).max(1));
        let bar = progress.then(|| {
            let pb = indicatif::ProgressBar::new(order.len() as u64);
            pb.set_style(
                indicatif::ProgressStyle::with_template(
                    "epoch {prefix} [{bar:30}] {pos}/{len} samples, {per_sec}, loss {msg}",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
            pb.set_prefix(format!("{}/{}", epoch + 1, cfg.epochs));
            pb
        });
        let (mut loss_sum, mut seen) = (0.0, 0usize);
        let seed = cfg.seed;
        std::thread::scope(|scope| -> Result<(), TrainError> {
            let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<Sample>>(2);
            let train_set = &train_set;
            let order = &order;
            let batch_size = cfg.batch_size;
            scope.spawn(move || {
                for chunk in order.chunks(batch_size) {
                    let samples: Vec<Sample> = chunk
                        .iter()
                        .map(|&i| {
                            let aug = seed ^ ((epoch as u64) << 32) ^ i as u64;
                            train_set.sample(i, Some(aug))
                        })
                        .collect();
                    if tx.send(samples).is_err() {
                        break;
                    }
                }
            });
            for samples in rx {
                let b = batch(&samples, &model_cfg.heads, &device)?;
                let v = crate::model::kernels::on_pool(|| -> Result<f64, TrainError> {
                    let loss =
                        loss_of(&model, &b, Mode::Train, cfg.loss, cfg.head_loss_weight)?.loss;
                    let v = loss.to_dtype(DType::F64)?.to_scalar::<f64>()?;
                    if !v.is_finite() {
                        return Err(TrainError::Bad(format!(
                            "epoch {}: the loss is {v}",
                            epoch + 1
                        )));
                    }
                    opt.backward_step(&loss)?;
                    Ok(v)
                })?;
                loss_sum += v * samples.len() as f64;
                seen += samples.len();
                if let Some(pb) = &bar {
                    pb.inc(samples.len() as u64);
                    pb.set_message(format!("{:.3}", loss_sum / seen as f64));
                }
            }
            Ok(())
        })?;
        if let Some(pb) = &bar {
            pb.finish_and_clear();
        }
        let train_s = start.elapsed().as_secs_f64();
        let val = validate(&model, &val_set, cfg)?;
        let row = EpochRow {
            epoch: epoch + 1,
            lr,
            train_loss: loss_sum / seen.max(1) as f64,
            val_loss: val.loss,
            val_ade: val.ade,
            val_fde: val.fde,
            train_samples_per_s: seen as f64 / train_s.max(1e-9),
            seconds: start.elapsed().as_secs_f64(),
            val_speed_acc: val.speed_acc,
            val_light_acc: val.light_acc,
            val_light_recall: val.light_recall,
            val_light_false_stop: val.light_false_stop,
        };
        tracing::info!(
            "epoch {}/{}: train loss {:.4}, val loss {:.4}, ADE {:.3} m, FDE {:.3} m, {:.1} samples/s",
            row.epoch,
            cfg.epochs,
            row.train_loss,
            row.val_loss,
            row.val_ade,
            row.val_fde,
            row.train_samples_per_s
        );
        if model_cfg.heads.any() {
            tracing::info!(
                "epoch {}: validation accuracy speed {:.3}, light {:.3} (stops called {:.3}, clears called stop {:.3})",
                row.epoch,
                row.val_speed_acc,
                row.val_light_acc,
                row.val_light_recall,
                row.val_light_false_stop
            );
        }
        save(out, model_cfg, &varmap)?;
        write_rig(out, train_set.rig())?;
        // Best by validation ADE; by training loss when there is no validation split.
        let score = if row.val_ade.is_finite() {
            row.val_ade
        } else {
            row.train_loss
        };
        if score < ckpt.best_val_ade || !ckpt.best_val_ade.is_finite() {
            ckpt.best_val_ade = score;
            save(&out.join("best"), model_cfg, &varmap)?;
            write_rig(&out.join("best"), train_set.rig())?;
        }
        save_optimizer(&out.join(OPTIMIZER_FILE), &opt, &name_of)?;
        ckpt.resume = Some(ResumeState {
            dropout: model.dropout_state(),
            optimizer_steps: opt.steps(),
        });
        ckpt.rows.push(row);
        ckpt.epochs_done = epoch + 1;
        write_metrics(out, &ckpt.rows)?;
        let text =
            serde_json::to_string_pretty(&ckpt).map_err(|e| TrainError::Bad(e.to_string()))?;
        let tmp = out.join(".checkpoint.json.tmp");
        std::fs::write(&tmp, text + "\n")
            .and_then(|_| std::fs::rename(&tmp, &ckpt_path))
            .map_err(io(&ckpt_path))?;
    }
    Ok(ckpt.rows)
}

/// Writes the optimizer's moments (through a temporary file: a reader never sees
/// half of it).
fn save_optimizer(
    path: &Path,
    opt: &AdamW,
    name_of: &dyn Fn(&candle_core::Var) -> String,
) -> Result<(), TrainError> {
    let tensors: std::collections::HashMap<String, Tensor> = opt
        .moments()
        .map(|(v, m)| (name_of(v), m.clone()))
        .collect();
    let tmp = path.with_extension("safetensors.tmp");
    candle_core::safetensors::save(&tensors, &tmp)
        .map_err(|e| TrainError::Bad(format!("{}: {e}", tmp.display())))?;
    std::fs::rename(&tmp, path).map_err(io(path))
}

/// Sets `varmap` to the weights of the model in `dir` (`--init`), whose config must be
/// `model_cfg`, or `model_cfg` without its driving-state heads (`--heads` added to a
/// model trained without: every other weight is loaded, the heads start from their
/// seeded initialisation). A fine-tune of another architecture would fail on the
/// first missing tensor, and this names the cause instead.
fn load_init(
    dir: &Path,
    model_cfg: &ModelConfig,
    varmap: &candle_nn::VarMap,
) -> Result<(), TrainError> {
    use crate::model::weights::{load_weights_but, read_config, CONFIG_FILE, WEIGHTS_FILE};
    let init_cfg = read_config(&dir.join(CONFIG_FILE))?;
    let heads_added = init_cfg.heads == HeadsConfig::default()
        && ModelConfig {
            heads: model_cfg.heads.clone(),
            ..init_cfg.clone()
        } == *model_cfg;
    if &init_cfg != model_cfg && !heads_added {
        return Err(TrainError::Bad(format!(
            "--init {}: its config.json is not the model being trained (decoder, backbone, \
             sizes and heads must be the same, or heads added to a model without them; \
             train with the flags it was trained with)",
            dir.display()
        )));
    }
    let fresh = (&init_cfg != model_cfg).then_some("heads");
    if fresh.is_some() {
        tracing::info!("--init has no driving-state heads: they start fresh");
    }
    load_weights_but(&dir.join(WEIGHTS_FILE), varmap, fresh)?;
    Ok(())
}

/// How far a run in `out` got: its `checkpoint.json`'s finished epochs (what
/// `--resume` continues after) and their rows; none before the first epoch ends.
pub fn finished_epochs(out: &Path) -> Result<(usize, Vec<EpochRow>), TrainError> {
    let path = out.join("checkpoint.json");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((0, Vec::new())),
        Err(e) => return Err(io(&path)(e)),
    };
    let ckpt: Checkpoint = serde_json::from_str(&text)
        .map_err(|e| TrainError::Bad(format!("{}: {e}", path.display())))?;
    Ok((ckpt.epochs_done, ckpt.rows))
}

/// Validation loss, ADE and FDE (metres), the heads' accuracies, and the light
/// head's recall of stops and false-stop rate on clears (NaN with no validation
/// samples, or without the head).
#[derive(Clone, Debug, Serialize)]
pub struct Validation {
    pub samples: usize,
    pub loss: f64,
    pub ade: f64,
    pub fde: f64,
    pub speed_acc: f64,
    pub light_acc: f64,
    pub light_recall: f64,
    pub light_false_stop: f64,
}

/// The `train.json` of the model in `dir`: its own, or for a `best/` folder its
/// run's.
pub fn settings_file(dir: &Path) -> Option<PathBuf> {
    let own = dir.join("train.json");
    if own.is_file() {
        return Some(own);
    }
    let run = dir.parent()?.join("train.json");
    (dir.file_name()? == "best" && run.is_file()).then_some(run)
}

/// Open-loop scores of the trained model in `dir` (a `tat-sumo train` folder, or its
/// `best/`) on the validation split of `data`, its samples made as its training made
/// them (`train.json`: split, sizes, scene); at most `max_samples` of them, else as
/// many as its training validated on.
pub fn validate_dir(
    dir: &Path,
    data: &[PathBuf],
    max_samples: Option<usize>,
) -> Result<Validation, TrainError> {
    let path = settings_file(dir).ok_or_else(|| {
        TrainError::Bad(format!(
            "{}: no train.json (the settings `tat-sumo train` writes; a best/ folder has its run's)",
            dir.display()
        ))
    })?;
    let text = std::fs::read_to_string(&path).map_err(io(&path))?;
    let mut cfg: TrainConfig = serde_json::from_str(&text)
        .map_err(|e| TrainError::Bad(format!("{}: {e}", path.display())))?;
    if max_samples.is_some() {
        cfg.max_val_samples = max_samples;
    }
    let (model, _) = crate::model::weights::load(dir, &Device::Cpu)?;
    let set = SampleSet::open(data, Split::Validation, &cfg.samples)?;
    if set.is_empty() {
        return Err(TrainError::Bad(format!(
            "no validation samples in {}: {} holds out a share of {} of the routes",
            joined(data),
            path.display(),
            cfg.samples.validation_share
        )));
    }
    if model.config().heads.any() && set.unlabelled() > 0 {
        return Err(TrainError::Bad(format!(
            "{} validation samples have no expert labels: the heads cannot be scored on them",
            set.unlabelled()
        )));
    }
    validate(&model, &set, &cfg)
}

fn validate(
    model: &DrivingModel,
    set: &SampleSet,
    cfg: &TrainConfig,
) -> Result<Validation, TrainError> {
    let n = set.len().min(cfg.max_val_samples.unwrap_or(usize::MAX));
    let heads = &model.config().heads;
    let mut v = Validation {
        samples: n,
        loss: 0.0,
        ade: 0.0,
        fde: 0.0,
        speed_acc: 0.0,
        light_acc: 0.0,
        light_recall: f64::NAN,
        light_false_stop: f64::NAN,
    };
    let mut light = LightCounts::default();
    let device = Device::Cpu;
    let idx: Vec<usize> = (0..n).collect();
    for chunk in idx.chunks(cfg.batch_size.max(1)) {
        let samples: Vec<Sample> = chunk.iter().map(|&i| set.sample(i, None)).collect();
        let b = batch(&samples, heads, &device)?;
        let l = crate::model::kernels::on_pool(|| {
            loss_of(model, &b, Mode::Eval, cfg.loss, cfg.head_loss_weight)
        })?;
        v.loss += l.loss.to_dtype(DType::F64)?.to_scalar::<f64>()? * samples.len() as f64;
        v.ade += l.ade;
        v.fde += l.fde;
        v.speed_acc += l.speed_correct as f64;
        v.light_acc += l.light_correct as f64;
        light.add(l.light);
    }
    let (light_recall, light_false_stop) = light.rates();
    let n = n as f64; // 0 gives NaN throughout
    let per = |x: f64, on: bool| if on { x / n } else { f64::NAN };
    Ok(Validation {
        samples: v.samples,
        loss: v.loss / n,
        ade: v.ade / n,
        fde: v.fde / n,
        speed_acc: per(v.speed_acc, !heads.speed_classes.is_empty()),
        light_acc: per(v.light_acc, heads.light),
        light_recall,
        light_false_stop,
    })
}

/// The rig the samples were rendered with, beside the weights (the agent renders
/// with it).
fn write_rig(dir: &Path, rig: &crate::sensors::SensorRig) -> Result<(), TrainError> {
    let path = dir.join(crate::sensors::RIG_FILE);
    let text = serde_json::to_string_pretty(rig).map_err(|e| TrainError::Bad(e.to_string()))?;
    std::fs::write(&path, text + "\n").map_err(io(&path))
}

fn write_metrics(out: &Path, rows: &[EpochRow]) -> Result<(), TrainError> {
    let mut csv =
        String::from("epoch,lr,train_loss,val_loss,val_ade,val_fde,train_samples_per_s,seconds\n");
    for r in rows {
        csv.push_str(&format!(
            // lr in scientific notation: 1e-4 × 0.1² is 1.0000000000000002e-6 in full.
            "{},{:.3e},{:.6},{:.6},{:.6},{:.6},{:.3},{:.1}\n",
            r.epoch,
            r.lr,
            r.train_loss,
            r.val_loss,
            r.val_ade,
            r.val_fde,
            r.train_samples_per_s,
            r.seconds
        ));
    }
    let path = out.join("metrics.csv");
    std::fs::write(&path, csv).map_err(io(&path))?;
    let png = crate::draw::curve::loss_curve_png(
        &[
            (
                "train loss",
                [40, 110, 240],
                rows.iter().map(|r| r.train_loss).collect(),
            ),
            (
                "val loss",
                [230, 120, 30],
                rows.iter().map(|r| r.val_loss).collect(),
            ),
        ],
        640,
        360,
    );
    let path = out.join("loss.png");
    std::fs::write(&path, png).map_err(io(&path))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn light_counts_split_calls_by_label() {
        let dev = Device::Cpu;
        // Calls: stop, clear, stop, clear; labels: stop, stop, clear, clear.
        let logits = Tensor::from_vec(
            vec![0.0f32, 2.0, 1.0, 0.0, -1.0, 3.0, 0.5, 0.1],
            (4, 2),
            &dev,
        )
        .unwrap();
        let labels = Tensor::from_vec(vec![1u32, 1, 0, 0], 4, &dev).unwrap();
        let mut c = LightCounts::of(&logits, &labels).unwrap();
        assert_eq!(
            (c.stops, c.stops_called, c.clears, c.clears_called_stop),
            (2, 1, 2, 1)
        );
        c.add(
            LightCounts::of(
                &logits.narrow(0, 0, 1).unwrap(),
                &labels.narrow(0, 0, 1).unwrap(),
            )
            .unwrap(),
        );
        assert_eq!(c.rates(), (2.0 / 3.0, 0.5));
        assert!(LightCounts::default().rates().0.is_nan());
    }
}
