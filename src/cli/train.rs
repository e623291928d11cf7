//! `tat-sumo train`: train a driving model on collected datasets.

use crate::model::config::{BackboneKind, DecoderKind, HeadsConfig};
use crate::model::ModelConfig;
use crate::train::{train, TrainConfig, WaypointLoss};
use anyhow::Context;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Debug, Args)]
pub struct TrainArgs {
    /// Dataset folders written by `tat-sumo collect`.
    #[arg(long, required = true, num_args = 1..)]
    pub data: Vec<PathBuf>,
    #[arg(long)]
    pub out: PathBuf,
    /// Model sizes: `compact` (trains on CPUs) or `paper`.
    #[arg(long, default_value = "compact")]
    pub preset: String,
    /// tat-ct | tat-rt | tet | gru | cilrs
    #[arg(long, default_value = "tat-ct")]
    pub decoder: String,
    /// transfuser | resnet34
    #[arg(long, default_value = "transfuser")]
    pub backbone: String,
    #[arg(long, default_value_t = 20)]
    pub epochs: usize,
    #[arg(long, default_value_t = 16)]
    pub batch_size: usize,
    #[arg(long, default_value_t = 1e-4)]
    pub lr: f64,
    /// l2 (TAT.md) | l1 (Transfuser); default: l1 for gru, l2 otherwise.
    #[arg(long)]
    pub loss: Option<String>,
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Training samples drawn per epoch (default: all).
    #[arg(long)]
    pub max_train_samples: Option<usize>,
    /// Validation samples (default: all).
    #[arg(long)]
    pub max_val_samples: Option<usize>,
    /// Share of routes held out for validation (by a stable hash of file name and id).
    #[arg(long, default_value_t = 0.1)]
    pub validation_share: f64,
    /// Driving-state heads beside the waypoints (past the paper): target-speed
    /// classes 0/2/4/6 m/s and a red-light head, trained on the expert's labels.
    #[arg(long)]
    pub heads: bool,
    /// Weight of each head's cross-entropy beside the waypoint loss.
    #[arg(long, default_value_t = 1.0, value_parser = crate::cli::finite_non_negative)]
    pub head_loss_weight: f64,
    /// Of each run of consecutive standstill frames (ego and expert's plan standing),
    /// keep every N-th (1: all).
    #[arg(long, default_value_t = 1, value_parser = crate::cli::at_least_one)]
    pub standstill_every: usize,
    /// Continue from OUT/checkpoint.json.
    #[arg(long)]
    pub resume: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

fn parse<T: serde::de::DeserializeOwned>(
    flag: &str,
    value: &str,
    choices: &str,
) -> anyhow::Result<T> {
    serde_json::from_value(serde_json::Value::String(value.to_string()))
        .map_err(|_| anyhow::anyhow!("--{flag} {value}: expected one of {choices}"))
}

pub fn run(args: TrainArgs) -> anyhow::Result<ExitCode> {
    let decoder: DecoderKind = parse("decoder", &args.decoder, "tat-ct, tat-rt, tet, gru, cilrs")?;
    let backbone: BackboneKind = parse("backbone", &args.backbone, "transfuser, resnet34")?;
    let mut model = ModelConfig::preset(&args.preset)
        .with_context(|| format!("--preset {}", args.preset))?
        .with_decoder(decoder)
        .with_backbone(backbone);
    if args.heads {
        model.heads = HeadsConfig::driving();
    }
    model.validate().context("the model config")?;
    let mut cfg = TrainConfig::for_model(&model);
    cfg.epochs = args.epochs;
    cfg.batch_size = args.batch_size;
    cfg.lr = args.lr;
    cfg.seed = args.seed;
    cfg.max_train_samples = args.max_train_samples;
    cfg.max_val_samples = args.max_val_samples;
    cfg.head_loss_weight = args.head_loss_weight;
    anyhow::ensure!(
        (0.0..1.0).contains(&args.validation_share),
        "--validation-share {}: expected a share in [0, 1)",
        args.validation_share
    );
    cfg.samples.validation_share = args.validation_share;
    cfg.samples.standstill_every = args.standstill_every;
    if let Some(l) = &args.loss {
        cfg.loss = parse::<WaypointLoss>("loss", l, "l2, l1")?;
    }
    anyhow::ensure!(
        args.epochs > 0 && args.batch_size > 0,
        "--epochs and --batch-size must be positive"
    );
    let flops = crate::model::forward_flops(&model);
    eprintln!(
        "training {} ({} preset, {} backbone): {:.3} GFLOP per sample forward; {} epochs, batch {}, into {}",
        args.decoder,
        args.preset,
        args.backbone,
        flops.total() as f64 / 1e9,
        cfg.epochs,
        cfg.batch_size,
        args.out.display()
    );
    let rows = train(
        &model,
        &cfg,
        &args.data,
        &args.out,
        args.resume,
        !args.quiet,
    )?;
    if let Some(last) = rows.last() {
        println!(
            "epoch {}: train loss {:.4}, val loss {:.4}, ADE {:.3} m, FDE {:.3} m; model in {}",
            last.epoch,
            last.train_loss,
            last.val_loss,
            last.val_ade,
            last.val_fde,
            args.out.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

#[derive(Debug, Args)]
pub struct ModelArgs {
    #[command(subcommand)]
    pub command: ModelCommand,
}

#[derive(Debug, clap::Subcommand)]
pub enum ModelCommand {
    /// Copy a trained model directory (config.json, model.safetensors, rig.json) for
    /// shipping, the weights in f16 (half the size; loaded back as f32).
    Export {
        /// A model directory written by `tat-sumo train` (its `best/` or the last epoch).
        src: PathBuf,
        #[arg(long)]
        out: PathBuf,
        /// Keep the weights in f32.
        #[arg(long)]
        f32: bool,
    },
}

pub fn model(args: ModelArgs) -> anyhow::Result<ExitCode> {
    use crate::model::weights;
    let ModelCommand::Export { src, out, f32 } = args.command;
    let (model, varmap) = weights::load(&src, &candle_core::Device::Cpu)
        .with_context(|| format!("reading the model in {}", src.display()))?;
    let rig_src = src.join(crate::sensors::RIG_FILE);
    anyhow::ensure!(
        rig_src.is_file(),
        "{}: missing; a model directory needs the rig it was trained with",
        rig_src.display()
    );
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    weights::write_config(&out.join(weights::CONFIG_FILE), model.config())?;
    let dst = out.join(weights::WEIGHTS_FILE);
    if f32 {
        weights::save_weights(&dst, &varmap)?;
    } else {
        weights::save_weights_f16(&dst, &varmap)?;
    }
    let rig_dst = out.join(crate::sensors::RIG_FILE);
    std::fs::copy(&rig_src, &rig_dst)
        .with_context(|| format!("copying {} to {}", rig_src.display(), rig_dst.display()))?;
    let bytes = std::fs::metadata(&dst).map(|m| m.len()).unwrap_or(0);
    println!(
        "{}: {} parameters, {:.1} MB of weights ({})",
        out.display(),
        weights::parameter_count(&varmap),
        bytes as f64 / 1e6,
        if f32 { "f32" } else { "f16" }
    );
    Ok(ExitCode::SUCCESS)
}
