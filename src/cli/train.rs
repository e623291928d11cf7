//! `tat-sumo train`: train a driving model on collected datasets.

use crate::model::config::{DecoderKind, HeadsConfig};
use crate::model::ModelConfig;
use crate::train::{train, TrainConfig, WaypointLoss};
use anyhow::Context;
use clap::Args;
use std::path::{Path, PathBuf};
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
    /// A partial model config (TOML, or JSON if the name ends in `.json`) merged over
    /// the preset, e.g. `[decoder.tat]` / `activation = "gelu"`; keys as in a model's
    /// config.json. The flags below apply after it.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// tat-ct | tat-rt | tet | gru | cilrs (default: the preset's, tat-ct).
    #[arg(long)]
    pub decoder: Option<String>,
    /// transfuser | resnet34: the image + LiDAR fusion backbone, or image only
    /// (default: the preset's, transfuser).
    #[arg(long)]
    pub backbone: Option<String>,
    /// The TAT decoder's activation: leaky_relu (the paper's) | gelu | tanh.
    #[arg(long)]
    pub activation: Option<String>,
    /// Without the time encoding of the TAT decoder's waypoint queries (ablation).
    #[arg(long)]
    pub no_query_pe: bool,
    /// The TAT decoder's memory position embedding: learnable (the paper's) | none |
    /// sine2d (DETR's fixed 2-D sine).
    #[arg(long)]
    pub memory_pe: Option<String>,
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
    /// Hang the scene's signal heads this way when rendering the samples (`near`, the
    /// datasets' default; `near-and-far`: a head beyond the junction too, in view
    /// from the stop line — `dataset lights`); the model's rig.json keeps it, so it
    /// drives seeing the same.
    #[arg(long, value_enum)]
    pub signal_heads: Option<crate::sensors::scene::SignalHeads>,
    /// Start from a trained model directory's weights (fine-tuning; e.g. a DAgger round
    /// from the model that drove it). Its architecture must be the one these flags give.
    #[arg(long)]
    pub init: Option<PathBuf>,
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

/// The model and training settings the flags name: the preset, then `--config`, then
/// the flags (each only where given).
pub(crate) fn resolve(args: &TrainArgs) -> anyhow::Result<(ModelConfig, TrainConfig)> {
    let mut model =
        ModelConfig::preset(&args.preset).with_context(|| format!("--preset {}", args.preset))?;
    if let Some(path) = &args.config {
        let overrides = read_overrides(path)?;
        model = crate::model::overrides::merge_overrides(&model, &overrides)
            .with_context(|| format!("--config {}", path.display()))?;
    }
    if let Some(d) = &args.decoder {
        model = model.with_decoder(parse("decoder", d, "tat-ct, tat-rt, tet, gru, cilrs")?);
    }
    if let Some(b) = &args.backbone {
        model = model.with_backbone(parse("backbone", b, "transfuser, resnet34")?);
    }
    let tat_flags = [
        ("--activation", args.activation.is_some()),
        ("--no-query-pe", args.no_query_pe),
        ("--memory-pe", args.memory_pe.is_some()),
    ];
    let uses_tat = matches!(
        model.decoder.kind,
        DecoderKind::TatCt | DecoderKind::TatRt | DecoderKind::Tet
    );
    if let Some((flag, _)) = tat_flags.iter().find(|(_, given)| *given && !uses_tat) {
        anyhow::bail!(
            "{flag} applies to the TAT decoders (tat-ct, tat-rt, tet), not to {}",
            serde_name(model.decoder.kind)
        );
    }
    if let Some(a) = &args.activation {
        model.decoder.tat.activation = parse("activation", a, "leaky_relu, gelu, tanh")?;
    }
    if args.no_query_pe {
        model.decoder.tat.query_pe = false;
    }
    if let Some(m) = &args.memory_pe {
        model.decoder.tat.memory_pe = parse("memory-pe", m, "learnable, none, sine2d")?;
    }
    if args.heads {
        model.heads = HeadsConfig::driving();
    }
    model.validate().context("the model config")?;
    let mut cfg = TrainConfig::for_model(&model);
    anyhow::ensure!(
        args.epochs > 0 && args.batch_size > 0,
        "--epochs and --batch-size must be positive"
    );
    cfg.epochs = args.epochs;
    cfg.batch_size = args.batch_size;
    cfg.lr = args.lr;
    cfg.seed = args.seed;
    cfg.max_train_samples = args.max_train_samples;
    cfg.max_val_samples = args.max_val_samples;
    cfg.head_loss_weight = args.head_loss_weight;
    cfg.init = args.init.clone();
    anyhow::ensure!(
        (0.0..1.0).contains(&args.validation_share),
        "--validation-share {}: expected a share in [0, 1)",
        args.validation_share
    );
    cfg.samples.validation_share = args.validation_share;
    cfg.samples.standstill_every = args.standstill_every;
    cfg.samples.signal_heads = args.signal_heads;
    if let Some(l) = &args.loss {
        cfg.loss = parse::<WaypointLoss>("loss", l, "l2, l1")?;
    }
    Ok((model, cfg))
}

/// `--config FILE`: TOML, or JSON when the name ends in `.json`.
fn read_overrides(path: &std::path::Path) -> anyhow::Result<serde_json::Value> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("--config {}: cannot read it", path.display()))?;
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    {
        serde_json::from_str(&text)
            .with_context(|| format!("--config {}: not JSON", path.display()))
    } else {
        toml::from_str(&text).with_context(|| format!("--config {}: not TOML", path.display()))
    }
}

/// The flag's (and config.json's) spelling of a kind: `tat-ct`, `resnet34`, `gelu`.
fn serde_name(kind: impl serde::Serialize) -> String {
    serde_json::to_value(kind)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

pub fn run(args: TrainArgs) -> anyhow::Result<ExitCode> {
    let (model, cfg) = resolve(&args)?;
    let flops = crate::model::forward_flops(&model);
    eprintln!(
        "training {} ({} preset, {} backbone): {:.3} GFLOP per sample forward; {} epochs, batch {}, into {}",
        serde_name(model.decoder.kind),
        args.preset,
        serde_name(model.backbone.kind),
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
    /// Open-loop scores of a trained model on a dataset's validation split, its
    /// samples made as its training made them (`train.json`): loss, ADE/FDE, and the
    /// heads' accuracies with the light head's recall of stops and false stops.
    Validate {
        /// A model directory written by `tat-sumo train` (or its `best/`).
        dir: PathBuf,
        /// The datasets it was trained on (their validation routes are scored).
        #[arg(long, required = true, num_args = 1..)]
        data: Vec<PathBuf>,
        /// At most this many validation samples (default: as many as its training
        /// validated on).
        #[arg(long, value_parser = super::at_least_one)]
        max_samples: Option<usize>,
        /// One JSON object instead of the table.
        #[arg(long)]
        json: bool,
    },
}

pub fn model(args: ModelArgs) -> anyhow::Result<ExitCode> {
    match args.command {
        ModelCommand::Export { src, out, f32 } => export(&src, &out, f32),
        ModelCommand::Validate {
            dir,
            data,
            max_samples,
            json,
        } => {
            let v = crate::train::validate_dir(&dir, &data, max_samples)
                .with_context(|| format!("validating the model in {}", dir.display()))?;
            if json {
                println!("{}", serde_json::to_string(&v)?);
            } else {
                let pct = |x: f64| {
                    if x.is_finite() {
                        format!("{:.1} %", 100.0 * x)
                    } else {
                        "—".to_string()
                    }
                };
                println!("{}: {} validation samples", dir.display(), v.samples);
                println!(
                    "  loss {:.4}, ADE {:.3} m, FDE {:.3} m",
                    v.loss, v.ade, v.fde
                );
                println!(
                    "  speed head accuracy {}; light head accuracy {}, stops called {}, clears called stop {}",
                    pct(v.speed_acc),
                    pct(v.light_acc),
                    pct(v.light_recall),
                    pct(v.light_false_stop)
                );
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn export(src: &Path, out: &Path, f32: bool) -> anyhow::Result<ExitCode> {
    use crate::model::weights;
    let (model, varmap) = weights::load(src, &candle_core::Device::Cpu)
        .with_context(|| format!("reading the model in {}", src.display()))?;
    let rig_src = src.join(crate::sensors::RIG_FILE);
    anyhow::ensure!(
        rig_src.is_file(),
        "{}: missing; a model directory needs the rig it was trained with",
        rig_src.display()
    );
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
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
    // The training's settings travel with it (`model validate` reads them); a `best/`
    // folder has them in its parent.
    if let Some(settings) = crate::train::settings_file(src) {
        let dst = out.join("train.json");
        std::fs::copy(&settings, &dst)
            .with_context(|| format!("copying {} to {}", settings.display(), dst.display()))?;
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::{Cli, Command};
    use crate::model::config::{Activation, BackboneKind, MemoryPe};
    use clap::Parser;

    fn args(flags: &[&str]) -> TrainArgs {
        let argv = ["tat-sumo", "train", "--data", "d", "--out", "o"];
        match Cli::try_parse_from(argv.iter().chain(flags))
            .unwrap()
            .command
        {
            Command::Train(a) => a,
            other => panic!("{other:?}"),
        }
    }

    fn model(flags: &[&str]) -> ModelConfig {
        resolve(&args(flags)).unwrap().0
    }

    /// Every row of the paper's Tables 1 and 3 is one `train` command: the flags
    /// give the compact preset with exactly the row's change.
    #[test]
    fn each_paper_row_is_one_command() {
        let base = ModelConfig::compact();
        let with = |f: &dyn Fn(&mut ModelConfig)| {
            let mut c = base.clone();
            f(&mut c);
            c
        };
        let rows: [(&str, &[&str], ModelConfig); 13] = [
            ("TAT-CT", &[], base.clone()),
            (
                "TAT-RT",
                &["--decoder", "tat-rt"],
                base.clone().with_decoder(DecoderKind::TatRt),
            ),
            (
                "TAT-CR",
                &["--backbone", "resnet34"],
                base.clone().with_backbone(BackboneKind::Resnet34),
            ),
            (
                "TAT-RR",
                &["--decoder", "tat-rt", "--backbone", "resnet34"],
                base.clone()
                    .with_decoder(DecoderKind::TatRt)
                    .with_backbone(BackboneKind::Resnet34),
            ),
            (
                "Transfuser",
                &["--decoder", "gru"],
                base.clone().with_decoder(DecoderKind::Gru),
            ),
            (
                "AIM",
                &["--decoder", "gru", "--backbone", "resnet34"],
                base.clone()
                    .with_decoder(DecoderKind::Gru)
                    .with_backbone(BackboneKind::Resnet34),
            ),
            (
                "CILRS",
                &["--decoder", "cilrs"],
                base.clone().with_decoder(DecoderKind::Cilrs),
            ),
            (
                "TET",
                &["--decoder", "tet"],
                base.clone().with_decoder(DecoderKind::Tet),
            ),
            (
                "GELU",
                &["--activation", "gelu"],
                with(&|c| c.decoder.tat.activation = Activation::Gelu),
            ),
            (
                "tanh",
                &["--activation", "tanh"],
                with(&|c| c.decoder.tat.activation = Activation::Tanh),
            ),
            (
                "no query PE",
                &["--no-query-pe"],
                with(&|c| c.decoder.tat.query_pe = false),
            ),
            (
                "no memory PE",
                &["--memory-pe", "none"],
                with(&|c| c.decoder.tat.memory_pe = MemoryPe::None),
            ),
            (
                "2-D sine memory PE",
                &["--memory-pe", "sine2d"],
                with(&|c| c.decoder.tat.memory_pe = MemoryPe::Sine2d),
            ),
        ];
        for (row, flags, want) in rows {
            assert_eq!(model(flags), want, "{row}: {flags:?}");
        }
        // The GRU rows train with Transfuser's L1, the others with TAT.md's L2.
        assert_eq!(
            resolve(&args(&["--decoder", "gru"])).unwrap().1.loss,
            WaypointLoss::L1
        );
        assert_eq!(resolve(&args(&[])).unwrap().1.loss, WaypointLoss::L2);
    }

    #[test]
    fn config_files_merge_over_the_preset_and_flags_win() {
        let dir = tempfile::tempdir().unwrap();
        let toml = dir.path().join("small.toml");
        std::fs::write(
            &toml,
            "[decoder]\nkind = \"tat-rt\"\n[decoder.tat]\nactivation = \"gelu\"\nn_layer = 2\n",
        )
        .unwrap();
        let t = toml.to_str().unwrap();
        let got = model(&["--config", t]);
        let mut want = ModelConfig::compact().with_decoder(DecoderKind::TatRt);
        want.decoder.tat.activation = Activation::Gelu;
        want.decoder.tat.n_layer = 2;
        assert_eq!(got, want);
        // Flags apply after the file.
        let got = model(&["--config", t, "--decoder", "tet", "--activation", "tanh"]);
        assert_eq!(got.decoder.kind, DecoderKind::Tet);
        assert_eq!(got.decoder.tat.activation, Activation::Tanh);
        assert_eq!(got.decoder.tat.n_layer, 2);
        // JSON works the same.
        let json = dir.path().join("c.json");
        std::fs::write(&json, r#"{"decoder": {"tat": {"query_pe": false}}}"#).unwrap();
        assert!(
            !model(&["--config", json.to_str().unwrap()])
                .decoder
                .tat
                .query_pe
        );

        let err = |flags: &[&str]| format!("{:#}", resolve(&args(flags)).unwrap_err());
        std::fs::write(&toml, "[decoder.tat]\nactivaton = \"gelu\"\n").unwrap();
        let e = err(&["--config", t]);
        assert!(
            e.contains(t) && e.contains("decoder.tat.activaton: no such key"),
            "{e}"
        );
        std::fs::write(&toml, "[decoder.tat]\nd_model = 100\n").unwrap();
        let e = err(&["--config", t]);
        assert!(
            e.contains("decoder.tat.d_model"),
            "validated after merging: {e}"
        );
        std::fs::write(&toml, "[decoder.tat\n").unwrap();
        assert!(err(&["--config", t]).contains("not TOML"));
        let e = err(&["--config", "/nonexistent/c.toml"]);
        assert!(e.contains("/nonexistent/c.toml"), "{e}");
        let e = err(&["--decoder", "gru", "--memory-pe", "none"]);
        assert!(e.contains("--memory-pe applies to the TAT decoders"), "{e}");
        let e = err(&["--activation", "relu"]);
        assert!(e.contains("expected one of leaky_relu, gelu, tanh"), "{e}");
    }
}
