//! Whole-model tests on tiny configs (CPU, a second or so each in debug builds):
//! shapes of every variant, input checks, gradients, overfitting, save/load, cost.

use candle_core::{DType, Device, Tensor, Var};
use candle_nn::{AdamW, Optimizer, ParamsAdamW};

use super::weights::{load_weights, parameter_count, trainable_vars};
use super::*;

/// The compact graph shrunk to 64×64 inputs and base width 4: every part present,
/// every map at least 2×2.
fn tiny(kind: DecoderKind) -> ModelConfig {
    let mut c = ModelConfig::compact().with_decoder(kind);
    c.image.height = 64;
    c.image.width = 64;
    c.lidar.height = 64;
    c.lidar.width = 64;
    c.backbone.base_width = 4;
    c.backbone.image_depth = 18;
    c.backbone.gpt.n_layer = 1;
    c.backbone.gpt.n_head = 2;
    c.backbone.gpt.vert_anchors = 2;
    c.backbone.gpt.horz_anchors = 2;
    c.decoder.tat.d_model = 32;
    c.decoder.tat.n_layer = 2;
    c.decoder.tat.n_head = 4;
    c.decoder.tat.ff_dim = 64;
    c.decoder.gru.join = vec![16, 8];
    c.decoder.cilrs.hidden = 16;
    c
}

/// The variants the tests run: every decoder on both backbones, and the ablations.
fn variants() -> Vec<(&'static str, ModelConfig)> {
    let mut v = Vec::new();
    for (name, kind) in [
        ("tat-ct", DecoderKind::TatCt),
        ("tat-rt", DecoderKind::TatRt),
        ("tet", DecoderKind::Tet),
        ("gru", DecoderKind::Gru),
        ("cilrs", DecoderKind::Cilrs),
    ] {
        v.push((name, tiny(kind)));
    }
    for (name, kind) in [
        ("tat-cr", DecoderKind::TatCt),
        ("tat-rr", DecoderKind::TatRt),
        ("aim", DecoderKind::Gru),
    ] {
        v.push((name, tiny(kind).with_backbone(BackboneKind::Resnet34)));
    }
    let ablation = |f: fn(&mut ModelConfig)| {
        let mut c = tiny(DecoderKind::TatCt);
        f(&mut c);
        c
    };
    v.push((
        "gelu",
        ablation(|c| c.decoder.tat.activation = Activation::Gelu),
    ));
    v.push((
        "tanh",
        ablation(|c| c.decoder.tat.activation = Activation::Tanh),
    ));
    v.push(("no-query-pe", ablation(|c| c.decoder.tat.query_pe = false)));
    v.push((
        "no-memory-pe",
        ablation(|c| c.decoder.tat.memory_pe = MemoryPe::None),
    ));
    v.push((
        "sine2d-memory-pe",
        ablation(|c| c.decoder.tat.memory_pe = MemoryPe::Sine2d),
    ));
    v.push((
        "concat",
        ablation(|c| c.backbone.fusion = FeatureFusion::Concat),
    ));
    v
}

struct Batch {
    image: Tensor,
    lidar: Tensor,
    target: Tensor,
    speed: Tensor,
    command: Tensor,
    waypoints: Tensor,
    controls: Tensor,
}

/// A batch of `b` random samples (fixed by `seed`) for `cfg`.
fn batch(cfg: &ModelConfig, b: usize, seed: u64) -> Batch {
    let dev = Device::Cpu;
    let mut rng = crate::numeric::SplitMix64::new(seed);
    let mut uniform = |shape: &[usize], lo: f64, hi: f64| {
        let n: usize = shape.iter().product();
        let v: Vec<f32> = (0..n)
            .map(|_| (lo + (hi - lo) * rng.uniform()) as f32)
            .collect();
        Tensor::from_vec(v, shape, &dev).unwrap()
    };
    let (ih, iw) = (cfg.image.height, cfg.image.width);
    let (lc, lh, lw) = (cfg.lidar.channels, cfg.lidar.height, cfg.lidar.width);
    let z = cfg.decoder.waypoints;
    Batch {
        image: uniform(&[b, 3, ih, iw], 0.0, 1.0),
        lidar: uniform(&[b, lc, lh, lw], 0.0, 1.0),
        target: uniform(&[b, 2], -20.0, 20.0),
        speed: uniform(&[b], 0.0, 8.0),
        // Commands 1..=6 in turn, so that every branch is used.
        command: Tensor::from_vec((0..b as u32).map(|i| i % 6 + 1).collect(), b, &dev).unwrap(),
        // Driving-like: 0.5–2.5 m forward and up to 0.5 m sideways every 0.5 s.
        waypoints: Tensor::cat(
            &[
                uniform(&[b, z, 1], 0.5, 2.5),
                uniform(&[b, z, 1], -0.5, 0.5),
            ],
            2,
        )
        .unwrap()
        .cumsum(1)
        .unwrap(),
        controls: uniform(&[b, 3], 0.0, 0.7),
    }
}

fn inputs(data: &Batch) -> ModelInputs<'_> {
    ModelInputs::new(&data.image)
        .lidar(&data.lidar)
        .target(&data.target)
        .speed(&data.speed)
        .command(&data.command)
}

/// The loss each model trains on here: the paper's Σ_t ‖w_t − w_t^gt‖₂ (batch mean)
/// for waypoints; L1 on controls plus 0.05 · L1 on speed for CILRS.
fn loss(pred: &Prediction, data: &Batch) -> Tensor {
    match pred {
        Prediction::Waypoints(w) => {
            let d = (w - &data.waypoints).unwrap();
            d.sqr()
                .unwrap()
                .sum(2)
                .unwrap()
                .sqrt()
                .unwrap()
                .sum(1)
                .unwrap()
                .mean_all()
                .unwrap()
        }
        Prediction::Controls(c) => {
            let controls = Tensor::stack(&[&c.steer, &c.throttle, &c.brake], 1).unwrap();
            let l1 = (controls - &data.controls)
                .unwrap()
                .abs()
                .unwrap()
                .mean_all()
                .unwrap();
            let speed = (&c.speed - &data.speed)
                .unwrap()
                .abs()
                .unwrap()
                .mean_all()
                .unwrap();
            (l1 + (speed * 0.05).unwrap()).unwrap()
        }
    }
}

fn max_abs_diff(a: &Tensor, b: &Tensor) -> f32 {
    (a - b)
        .unwrap()
        .abs()
        .unwrap()
        .flatten_all()
        .unwrap()
        .max(0)
        .unwrap()
        .to_scalar()
        .unwrap()
}

fn output_tensors(p: &Prediction) -> Vec<Tensor> {
    match p {
        Prediction::Waypoints(w) => vec![w.clone()],
        Prediction::Controls(c) => vec![
            c.steer.clone(),
            c.throttle.clone(),
            c.brake.clone(),
            c.speed.clone(),
        ],
    }
}

#[test]
fn output_shapes_for_every_variant() {
    let dev = Device::Cpu;
    for (name, cfg) in variants() {
        let (model, _) = DrivingModel::init(&cfg, &dev, 1).unwrap();
        let data = batch(&cfg, 2, 2);
        for mode in [Mode::Train, Mode::Eval] {
            let pred = model.forward(&inputs(&data), mode).unwrap();
            match (&pred, cfg.decoder.kind) {
                (Prediction::Controls(c), DecoderKind::Cilrs) => {
                    for t in [&c.steer, &c.throttle, &c.brake, &c.speed] {
                        assert_eq!(t.dims(), [2], "{name}");
                    }
                    let steer = c.steer.to_vec1::<f32>().unwrap();
                    let throttle = c.throttle.to_vec1::<f32>().unwrap();
                    assert!(steer.iter().all(|s| (-1.0..=1.0).contains(s)), "{name}");
                    assert!(throttle.iter().all(|t| (0.0..=0.75).contains(t)), "{name}");
                }
                (Prediction::Waypoints(w), kind) if kind != DecoderKind::Cilrs => {
                    assert_eq!(w.dims(), [2, 4, 2], "{name}");
                }
                _ => panic!("{name}: wrong kind of prediction"),
            }
            for t in output_tensors(&pred) {
                let v = t.flatten_all().unwrap().to_vec1::<f32>().unwrap();
                assert!(v.iter().all(|x| x.is_finite()), "{name}: {v:?}");
            }
        }
        if cfg.decoder.kind == DecoderKind::TatRt {
            let forced = model
                .forward(&inputs(&data).teacher(&data.waypoints), Mode::Train)
                .unwrap();
            assert_eq!(forced.waypoints().unwrap().dims(), [2, 4, 2], "{name}");
        }
    }
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let dev = Device::Cpu;
    let cfg = tiny(DecoderKind::TatCt);
    let (model, _) = DrivingModel::init(&cfg, &dev, 1).unwrap();
    let data = batch(&cfg, 2, 3);
    let err = |i: ModelInputs| model.forward(&i, Mode::Eval).unwrap_err().to_string();

    let small = Tensor::zeros((2, 3, 32, 32), DType::F32, &dev).unwrap();
    let e = err(inputs(&data).clone_with_image(&small));
    assert!(
        e.contains("input image") && e.contains("[2, 3, 64, 64]"),
        "{e}"
    );
    let mut no_lidar = inputs(&data);
    no_lidar.lidar = None;
    assert!(err(no_lidar).contains("lidar is required"));
    let target3 = Tensor::zeros((2, 3), DType::F32, &dev).unwrap();
    assert!(err(inputs(&data).target(&target3)).contains("input target"));
    let image64 = data.image.to_dtype(DType::F64).unwrap();
    assert!(err(inputs(&data).clone_with_image(&image64)).contains("F64"));
    let empty = Tensor::zeros((0, 3, 64, 64), DType::F32, &dev).unwrap();
    assert!(err(inputs(&data).clone_with_image(&empty)).contains("non-empty"));

    let cfg = tiny(DecoderKind::Cilrs);
    let (cilrs, _) = DrivingModel::init(&cfg, &dev, 1).unwrap();
    let bad_command = Tensor::new(&[1u32, 7], &dev).unwrap();
    let e = cilrs
        .forward(&inputs(&data).command(&bad_command), Mode::Eval)
        .unwrap_err()
        .to_string();
    assert!(e.contains("command") && e.contains("value 7"), "{e}");
    let mut no_speed = inputs(&data);
    no_speed.speed = None;
    assert!(cilrs
        .forward(&no_speed, Mode::Eval)
        .unwrap_err()
        .to_string()
        .contains("speed"));
    assert!(cilrs
        .waypoints(&data.image, None, &data.target, Mode::Eval)
        .is_err());

    let mut broken = tiny(DecoderKind::TatCt);
    broken.decoder.tat.n_head = 5;
    assert!(DrivingModel::init(&broken, &dev, 1).is_err());
}

impl<'a> ModelInputs<'a> {
    fn clone_with_image(mut self, image: &'a Tensor) -> Self {
        self.image = image;
        self
    }
}

/// Whether a trainable parameter must receive a gradient: all do but the fusion
/// GPTs' attention key biases. A bias added to every key shifts all of a query's
/// scores by the same amount, which softmax ignores, so its gradient is zero in exact
/// arithmetic (the decoder's packed `in_proj_bias` holds the key bias together with
/// the query and value biases, so it does get one).
fn expects_gradient(name: &str) -> bool {
    !name.ends_with("attn.key.bias")
}

#[test]
fn gradients_reach_every_parameter() {
    let dev = Device::Cpu;
    for (name, cfg) in variants() {
        let (model, varmap) = DrivingModel::init(&cfg, &dev, 4).unwrap();
        // 6 samples, so that CILRS uses every command branch.
        let data = batch(&cfg, 6, 5);
        let mut i = inputs(&data);
        // tat-rt trains teacher-forced; tat-rr goes step by step, so that the
        // gradient through the auto-regressive path is checked too.
        if cfg.decoder.kind == DecoderKind::TatRt && name == "tat-rt" {
            i = i.teacher(&data.waypoints);
        }
        let pred = model.forward(&i, Mode::Train).unwrap();
        let grads = loss(&pred, &data).backward().unwrap();
        let vars = trainable_vars(&varmap);
        assert!(!vars.is_empty());
        for (key, var) in vars {
            let g = grads.get(var.as_tensor());
            let size = g.map(|g| {
                g.abs()
                    .unwrap()
                    .sum_all()
                    .unwrap()
                    .to_scalar::<f32>()
                    .unwrap()
            });
            if expects_gradient(&key) {
                assert!(
                    size.is_some_and(|s| s > 0.0),
                    "{name}: no gradient reaches {key}"
                );
            } else {
                assert!(
                    size.unwrap_or(0.0) < 1e-3,
                    "{name}: {key} has gradient {size:?}"
                );
            }
        }
    }
}

/// Trains `cfg`'s model on one fixed batch of 4 until its loss is a tenth of the
/// first and half that of the best constant prediction (the batch's mean
/// trajectory, which a model can reach without telling samples apart); returns the
/// first loss, the last, the constant baseline and the steps taken.
fn overfit(cfg: &ModelConfig, max_steps: usize, lr: f64) -> (f32, f32, f32, usize) {
    let dev = Device::Cpu;
    let (model, varmap) = DrivingModel::init(cfg, &dev, 7).unwrap();
    let data = batch(cfg, 4, 8);
    let mean = data.waypoints.mean_keepdim(0).unwrap();
    let constant = Prediction::Waypoints(mean.broadcast_as(data.waypoints.shape()).unwrap());
    let baseline = loss(&constant, &data).to_scalar::<f32>().unwrap();
    let vars: Vec<Var> = trainable_vars(&varmap)
        .into_iter()
        .map(|(_, v)| v)
        .collect();
    let params = ParamsAdamW {
        lr,
        ..Default::default()
    };
    let mut opt = AdamW::new(vars, params).unwrap();
    let mut i = inputs(&data);
    if cfg.decoder.kind == DecoderKind::TatRt {
        i = i.teacher(&data.waypoints);
    }
    let mut first = None;
    let mut last = f32::INFINITY;
    for step in 0..=max_steps {
        let l = loss(&model.forward(&i, Mode::Train).unwrap(), &data);
        last = l.to_scalar::<f32>().unwrap();
        let first = *first.get_or_insert(last);
        if last < first / 10.0 && last < baseline / 2.0 {
            return (first, last, baseline, step);
        }
        opt.backward_step(&l).unwrap();
    }
    (first.unwrap_or(last), last, baseline, max_steps)
}

#[test]
fn a_small_batch_overfits() {
    for kind in [DecoderKind::TatCt, DecoderKind::TatRt] {
        // 32×32 inputs (1×1 anchors): candle's convolution backward dominates a step.
        let mut cfg = tiny(kind);
        cfg.image.height = 32;
        cfg.image.width = 32;
        cfg.lidar.height = 32;
        cfg.lidar.width = 32;
        cfg.backbone.gpt.vert_anchors = 1;
        cfg.backbone.gpt.horz_anchors = 1;
        cfg.decoder.tat.dropout = 0.0;
        cfg.backbone.gpt.embd_pdrop = 0.0;
        cfg.backbone.gpt.attn_pdrop = 0.0;
        cfg.backbone.gpt.resid_pdrop = 0.0;
        let (first, last, baseline, steps) = overfit(&cfg, 250, 1e-3);
        println!("{kind:?}: loss {first:.3} → {last:.3} (constant baseline {baseline:.3}) in {steps} AdamW steps");
        assert!(
            last < first / 10.0 && last < baseline / 2.0,
            "{kind:?}: loss {first} → {last} (baseline {baseline}) in {steps} steps"
        );
    }
}

#[test]
fn same_seed_same_model_and_save_load_gives_identical_outputs() {
    let dev = Device::Cpu;
    let dir = tempfile::tempdir().unwrap();
    for (name, cfg) in [
        ("tat-ct", tiny(DecoderKind::TatCt)),
        ("tat-rt", tiny(DecoderKind::TatRt)),
        ("gru", tiny(DecoderKind::Gru)),
        ("cilrs", tiny(DecoderKind::Cilrs)),
    ] {
        let data = batch(&cfg, 2, 9);
        let (model, varmap) = DrivingModel::init(&cfg, &dev, 11).unwrap();
        let (twin, _) = DrivingModel::init(&cfg, &dev, 11).unwrap();
        // A training pass first, so that the batch norms' running statistics differ
        // from their initial values and must be saved too.
        model.forward(&inputs(&data), Mode::Train).unwrap();
        twin.forward(&inputs(&data), Mode::Train).unwrap();
        let before = output_tensors(&model.forward(&inputs(&data), Mode::Eval).unwrap());
        let twin_out = output_tensors(&twin.forward(&inputs(&data), Mode::Eval).unwrap());
        for (a, b) in before.iter().zip(&twin_out) {
            assert_eq!(max_abs_diff(a, b), 0.0, "{name}: same seed, other weights");
        }

        let path = dir.path().join(name);
        save(&path, &cfg, &varmap).unwrap();
        let (loaded, _) = load(&path, &dev).unwrap();
        assert_eq!(loaded.config(), &cfg);
        let after = output_tensors(&loaded.forward(&inputs(&data), Mode::Eval).unwrap());
        for (a, b) in before.iter().zip(&after) {
            assert_eq!(
                max_abs_diff(a, b),
                0.0,
                "{name}: outputs changed by save/load"
            );
        }
    }
}

#[test]
fn folded_batch_norms_give_the_same_outputs() {
    let dev = Device::Cpu;
    let mut resnet34 = tiny(DecoderKind::TatCt);
    resnet34.backbone.kind = super::config::BackboneKind::Resnet34;
    for (name, cfg) in [
        ("tat-ct", tiny(DecoderKind::TatCt)),
        ("gru", tiny(DecoderKind::Gru)),
        ("tat-cr", resnet34),
        ("cilrs", tiny(DecoderKind::Cilrs)),
    ] {
        let data = batch(&cfg, 2, 9);
        let (mut model, _) = DrivingModel::init(&cfg, &dev, 11).unwrap();
        // Training passes first, so that the running statistics are not the initial
        // 0 and 1 a fold would take for granted.
        for s in 0..3 {
            model
                .forward(&inputs(&batch(&cfg, 2, s)), Mode::Train)
                .unwrap();
        }
        let before = output_tensors(&model.forward(&inputs(&data), Mode::Eval).unwrap());
        model.fold_batch_norms().unwrap();
        let after = output_tensors(&model.forward(&inputs(&data), Mode::Eval).unwrap());
        for (a, b) in before.iter().zip(&after) {
            let d = max_abs_diff(a, b);
            println!("{name}: folded vs unfolded max difference {d:e}");
            assert!(d < 1e-4, "{name}: folding moved an output by {d}");
        }
        // Train mode still runs the batch norms themselves.
        let train = model.forward(&inputs(&data), Mode::Train);
        assert!(train.is_ok(), "{name}");
    }
}

#[test]
fn f16_weights_load_close_to_the_f32_model() {
    let dev = Device::Cpu;
    let dir = tempfile::tempdir().unwrap();
    let cfg = tiny(DecoderKind::TatCt);
    let data = batch(&cfg, 2, 9);
    let (model, varmap) = DrivingModel::init(&cfg, &dev, 11).unwrap();
    model.forward(&inputs(&data), Mode::Train).unwrap();
    let before = output_tensors(&model.forward(&inputs(&data), Mode::Eval).unwrap());
    let full = dir.path().join("f32.safetensors");
    let half = dir.path().join("f16.safetensors");
    super::weights::save_weights(&full, &varmap).unwrap();
    super::weights::save_weights_f16(&half, &varmap).unwrap();
    let (f32_len, f16_len) = (
        std::fs::metadata(&full).unwrap().len(),
        std::fs::metadata(&half).unwrap().len(),
    );
    assert!(
        f16_len * 10 < f32_len * 6,
        "f16 {f16_len} B vs f32 {f32_len} B"
    );
    let (twin, twin_vars) = DrivingModel::init(&cfg, &dev, 12).unwrap();
    load_weights(&half, &twin_vars).unwrap();
    let after = output_tensors(&twin.forward(&inputs(&data), Mode::Eval).unwrap());
    for (a, b) in before.iter().zip(&after) {
        let d = max_abs_diff(a, b);
        // f16 keeps ~3 decimal digits; the outputs are waypoints of a few metres.
        assert!(d > 0.0 && d < 0.05, "f16 weights changed an output by {d}");
    }
}

#[test]
fn loading_mismatched_weights_names_the_file_and_keys() {
    let dev = Device::Cpu;
    let dir = tempfile::tempdir().unwrap();
    let ct = tiny(DecoderKind::TatCt);
    let (_, varmap) = DrivingModel::init(&ct, &dev, 1).unwrap();
    save(dir.path(), &ct, &varmap).unwrap();
    let weights = dir.path().join(weights::WEIGHTS_FILE);

    // RT has waypoint_embed and no query_embed.
    let (_, rt) = DrivingModel::init(&tiny(DecoderKind::TatRt), &dev, 1).unwrap();
    let e = load_weights(&weights, &rt).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("model.safetensors"), "{msg}");
    match e {
        ModelError::Keys {
            missing,
            unexpected,
            ..
        } => {
            assert_eq!(missing, ["waypoint_embed.bias", "waypoint_embed.weight"]);
            assert_eq!(unexpected, ["query_embed.weight"]);
        }
        other => panic!("expected a key mismatch, got {other:?}"),
    }

    let mut wide = ct.clone();
    wide.decoder.tat.ff_dim = 48;
    let (_, other) = DrivingModel::init(&wide, &dev, 1).unwrap();
    let msg = load_weights(&weights, &other).unwrap_err().to_string();
    assert!(
        msg.contains("decoder.layers.0.linear1.bias") && msg.contains("[48]"),
        "{msg}"
    );

    // A PyTorch export carries batch norms' num_batches_tracked: accepted.
    let mut tensors: std::collections::HashMap<String, Tensor> = varmap
        .data()
        .lock()
        .unwrap()
        .iter()
        .map(|(k, v)| (k.clone(), v.as_tensor().clone()))
        .collect();
    tensors.insert(
        "encoder.image_encoder.features.bn1.num_batches_tracked".into(),
        Tensor::new(&[3i64], &dev).unwrap(),
    );
    let torch = dir.path().join("torch.safetensors");
    candle_core::safetensors::save(&tensors, &torch).unwrap();
    load_weights(&torch, &varmap).unwrap();

    let missing = load(&dir.path().join("nowhere"), &dev)
        .err()
        .unwrap()
        .to_string();
    assert!(missing.contains("nowhere"), "{missing}");
    let garbage = dir.path().join("garbage");
    std::fs::create_dir_all(&garbage).unwrap();
    std::fs::write(garbage.join(weights::CONFIG_FILE), "{\"image\": 3}").unwrap();
    let msg = load(&garbage, &dev).err().unwrap().to_string();
    assert!(
        msg.contains("config.json") && msg.contains("not a valid model config"),
        "{msg}"
    );
}

#[test]
fn compact_preset_cost() {
    let dev = Device::Cpu;
    let compact = ModelConfig::compact();
    let (_, varmap) = DrivingModel::init(&compact, &dev, 0).unwrap();
    let params = parameter_count(&varmap);
    let flops = forward_flops(&compact);
    println!(
        "compact tat-ct: {params} parameters, {:.3} GFLOP/sample ({flops:?})",
        flops.gflops()
    );
    assert!((0.05..=0.5).contains(&flops.gflops()), "{flops:?}");
    assert!((1_000_000..=10_000_000).contains(&params), "{params}");
    for kind in [
        DecoderKind::TatRt,
        DecoderKind::Tet,
        DecoderKind::Gru,
        DecoderKind::Cilrs,
    ] {
        let f = forward_flops(&compact.clone().with_decoder(kind));
        println!("compact {kind:?}: {:.3} GFLOP/sample", f.gflops());
        assert!((0.02..=0.5).contains(&f.gflops()), "{kind:?}: {f:?}");
    }
    let paper = forward_flops(&ModelConfig::paper());
    println!(
        "paper tat-ct: {:.2} GFLOP/sample ({paper:?})",
        paper.gflops()
    );
    // 14.2 GFLOP in the two trunks (7.1 G multiply-adds) and 9 in the fusion
    // transformers (8 layers over 128 tokens at up to 512 wide).
    assert!((15.0..=30.0).contains(&paper.gflops()), "{paper:?}");
}

/// The driving-state heads: logits of the configured shapes on both backbones, the
/// waypoints unchanged by their presence (same seed, same graph otherwise), through
/// save and load, and refused on CILRS or with classes that do not start at 0.
#[test]
fn driving_state_heads_have_their_shapes_and_survive_save_and_load() {
    let dev = Device::Cpu;
    for backbone in [BackboneKind::Transfuser, BackboneKind::Resnet34] {
        let mut cfg = tiny(DecoderKind::TatCt).with_backbone(backbone);
        cfg.heads = config::HeadsConfig::driving();
        cfg.heads.hidden = 8;
        let (model, varmap) = DrivingModel::init(&cfg, &dev, 3).unwrap();
        let data = batch(&cfg, 3, 9);
        let (pred, state) = model.forward_all(&inputs(&data), Mode::Eval).unwrap();
        let state = state.expect("heads configured");
        assert_eq!(state.speed.as_ref().unwrap().dims(), &[3, 4]);
        assert_eq!(state.light.as_ref().unwrap().dims(), &[3, 2]);
        assert_eq!(pred.waypoints().unwrap().dims(), &[3, 4, 2]);

        let dir = tempfile::tempdir().unwrap();
        weights::save(dir.path(), &cfg, &varmap).unwrap();
        let (loaded, _) = weights::load(dir.path(), &dev).unwrap();
        assert_eq!(loaded.config().heads, cfg.heads);
        let (_, again) = loaded.forward_all(&inputs(&data), Mode::Eval).unwrap();
        let diff = (state.speed.unwrap() - again.unwrap().speed.unwrap())
            .unwrap()
            .abs()
            .unwrap()
            .max_all()
            .unwrap()
            .to_scalar::<f32>()
            .unwrap();
        assert!(diff < 1e-6, "{diff}");
    }
    let plain = tiny(DecoderKind::TatCt);
    let (model, _) = DrivingModel::init(&plain, &dev, 3).unwrap();
    let (_, none) = model
        .forward_all(&inputs(&batch(&plain, 1, 1)), Mode::Eval)
        .unwrap();
    assert!(none.is_none());

    let mut cilrs = tiny(DecoderKind::Cilrs);
    cilrs.heads = config::HeadsConfig::driving();
    assert!(cilrs.validate().unwrap_err().to_string().contains("heads"));
    let mut bad = tiny(DecoderKind::TatCt);
    bad.heads = config::HeadsConfig::driving();
    bad.heads.speed_classes = vec![1.0, 2.0];
    let e = bad.validate().unwrap_err().to_string();
    assert!(e.contains("heads.speed_classes"), "{e}");
}

/// A config.json written before the heads existed still loads, with none.
#[test]
fn a_config_without_heads_has_none() {
    let mut v = serde_json::to_value(ModelConfig::compact()).unwrap();
    v.as_object_mut().unwrap().remove("heads");
    let cfg: ModelConfig = serde_json::from_value(v).unwrap();
    assert!(!cfg.heads.any());
}

/// Our CPU kernels train the same model as candle's own ops: from the same weights,
/// ten SGD steps on the same batches (dropout on) end with the same loss and weights
/// up to float rounding, for the Transfuser and image-only backbones. A
/// kernel that got a gradient wrong (or kept a stale buffer between calls) would
/// drift here while a single-call comparison passes.
#[test]
fn training_with_our_kernels_follows_candles_own_ops() {
    use super::kernels::set_enabled;
    let dev = Device::Cpu;
    for cfg in [
        tiny(DecoderKind::TatCt),
        tiny(DecoderKind::Gru).with_backbone(BackboneKind::Resnet34),
    ] {
        let weights_of = |varmap: &candle_nn::VarMap| -> Vec<f32> {
            let data = varmap.data().lock().unwrap();
            let mut names: Vec<_> = data.keys().cloned().collect();
            names.sort();
            names
                .iter()
                .flat_map(|n| data[n].flatten_all().unwrap().to_vec1::<f32>().unwrap())
                .collect()
        };
        let init = weights_of(&DrivingModel::init(&cfg, &dev, 11).unwrap().1);
        let run = |ours: bool| -> (f32, Vec<f32>) {
            set_enabled(ours);
            let (model, varmap) = DrivingModel::init(&cfg, &dev, 11).unwrap();
            // Plain SGD: Adam's normalised steps would turn rounding in a near-zero
            // gradient into a whole step either way.
            let mut opt = candle_nn::SGD::new(varmap.all_vars(), 1e-3).unwrap();
            let mut last = 0.0;
            for step in 0..10 {
                let data = batch(&cfg, 4, 100 + step);
                let l = loss(&model.forward(&inputs(&data), Mode::Train).unwrap(), &data);
                last = l.to_scalar::<f32>().unwrap();
                opt.backward_step(&l).unwrap();
            }
            set_enabled(true);
            (last, weights_of(&varmap))
        };
        let (l_ours, w_ours) = run(true);
        let (l_stock, w_stock) = run(false);
        assert!(
            (l_ours - l_stock).abs() <= 1e-3 * l_stock.abs().max(1.0),
            "{:?}: loss {l_ours} with our kernels, {l_stock} with candle's",
            cfg.decoder.kind
        );
        // Measured against how far training moved the weights, not in absolute
        // terms: summation order differs between CPUs (SIMD width), and ten steps
        // amplify it — on CI's machine the largest single difference was 1.1e-4. A
        // wrong gradient moves the weights elsewhere, a ratio near 1.
        let norm = |v: &mut dyn Iterator<Item = f32>| v.map(|x| x * x).sum::<f32>().sqrt();
        let apart = norm(&mut w_ours.iter().zip(&w_stock).map(|(a, b)| a - b));
        let moved = norm(&mut w_stock.iter().zip(&init).map(|(a, b)| a - b));
        assert!(
            moved > 0.0 && apart < 1e-2 * moved,
            "{:?}: our kernels' weights are {apart} from candle's after training moved them {moved}",
            cfg.decoder.kind
        );
    }
}
