#!/usr/bin/env python3
"""The driving model of `tat-sumo bench model`, re-implemented in PyTorch.

Run by `tat-sumo bench model` beside its own candle model, with the model config JSON
the Rust side writes (`--config`), so both rows measure the same graph and sizes:

- ResNet18/34 trunks as torchvision's (7x7/2 stem, 3x3/2 max-pool, BasicBlocks),
  the LiDAR trunk with `lidar.channels` input channels;
- Transfuser's GPT fusion after each of the four stages (average-pool to the anchor
  grid, learnable position embedding, pre-norm blocks, nearest upsampling back and
  added to each map; no velocity embedding);
- the TAT-CT decoder (learned waypoint queries with sine time encoding, target token
  in the self-attention's keys and values, cross-attention to the memory plus a
  learnable position embedding, post-norm layers, Leaky ReLU, 3-layer head, cumsum),
  or the GRU decoder (join MLP, GRUCell on [last waypoint, target], offsets summed);
- the training loss of `tat-sumo train` (sum over waypoints of the L2 distance,
  mean over the batch, for TAT; mean absolute error for GRU) and AdamW.

Prints one JSON object per line: {"forward_ms": [...], "train_step_s": [...]} with
one entry per timed repeat (the caller takes medians over interleaved runs).

Needs torch (not installed by scripts/setup.sh): `.venv/bin/python -m pip install torch`.
"""

import argparse
import json
import math
import sys
import time

import torch
import torch.nn as nn
import torch.nn.functional as F

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


class BasicBlock(nn.Module):
    def __init__(self, c_in, c_out, stride):
        super().__init__()
        self.conv1 = nn.Conv2d(c_in, c_out, 3, stride, 1, bias=False)
        self.bn1 = nn.BatchNorm2d(c_out)
        self.conv2 = nn.Conv2d(c_out, c_out, 3, 1, 1, bias=False)
        self.bn2 = nn.BatchNorm2d(c_out)
        self.downsample = None
        if stride != 1 or c_in != c_out:
            self.downsample = nn.Sequential(
                nn.Conv2d(c_in, c_out, 1, stride, 0, bias=False), nn.BatchNorm2d(c_out)
            )

    def forward(self, x):
        y = F.relu(self.bn1(self.conv1(x)))
        y = self.bn2(self.conv2(y))
        s = x if self.downsample is None else self.downsample(x)
        return F.relu(y + s)


class ResNet(nn.Module):
    BLOCKS = {18: [2, 2, 2, 2], 34: [3, 4, 6, 3]}

    def __init__(self, depth, c_in, w):
        super().__init__()
        self.conv1 = nn.Conv2d(c_in, w, 7, 2, 3, bias=False)
        self.bn1 = nn.BatchNorm2d(w)
        layers = []
        prev = w
        for i, n in enumerate(self.BLOCKS[depth]):
            c = w << i
            blocks = []
            for j in range(n):
                stride = 2 if i > 0 and j == 0 else 1
                blocks.append(BasicBlock(prev if j == 0 else c, c, stride))
            prev = c
            layers.append(nn.Sequential(*blocks))
        self.layers = nn.ModuleList(layers)

    def stem(self, x):
        x = F.relu(self.bn1(self.conv1(x)))
        return F.max_pool2d(x, 3, 2, 1)


class SelfAttention(nn.Module):
    def __init__(self, c, n_head, attn_p, resid_p):
        super().__init__()
        self.key = nn.Linear(c, c)
        self.query = nn.Linear(c, c)
        self.value = nn.Linear(c, c)
        self.proj = nn.Linear(c, c)
        self.n_head = n_head
        self.attn_drop = nn.Dropout(attn_p)
        self.resid_drop = nn.Dropout(resid_p)

    def forward(self, x):
        b, t, c = x.shape
        h = self.n_head
        k = self.key(x).view(b, t, h, c // h).transpose(1, 2)
        q = self.query(x).view(b, t, h, c // h).transpose(1, 2)
        v = self.value(x).view(b, t, h, c // h).transpose(1, 2)
        att = (q @ k.transpose(-2, -1)) * (1.0 / math.sqrt(c // h))
        att = self.attn_drop(F.softmax(att, dim=-1))
        y = (att @ v).transpose(1, 2).contiguous().view(b, t, c)
        return self.resid_drop(self.proj(y))


class GptBlock(nn.Module):
    def __init__(self, c, g):
        super().__init__()
        self.ln1 = nn.LayerNorm(c)
        self.ln2 = nn.LayerNorm(c)
        self.attn = SelfAttention(c, g["n_head"], g["attn_pdrop"], g["resid_pdrop"])
        self.mlp = nn.Sequential(
            nn.Linear(c, g["block_exp"] * c),
            nn.ReLU(),
            nn.Linear(g["block_exp"] * c, c),
            nn.Dropout(g["resid_pdrop"]),
        )

    def forward(self, x):
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class Gpt(nn.Module):
    def __init__(self, c, g):
        super().__init__()
        self.ah, self.aw = g["vert_anchors"], g["horz_anchors"]
        self.pos_emb = nn.Parameter(torch.zeros(1, 2 * self.ah * self.aw, c))
        self.drop = nn.Dropout(g["embd_pdrop"])
        self.blocks = nn.Sequential(*[GptBlock(c, g) for _ in range(g["n_layer"])])
        self.ln_f = nn.LayerNorm(c)

    def forward(self, image, lidar):
        b, c, h, w = image.shape
        ah, aw = self.ah, self.aw

        def tokens(m):
            if m.shape[2:] != (ah, aw):
                m = F.avg_pool2d(m, (m.shape[2] // ah, m.shape[3] // aw))
            return m.flatten(2).transpose(1, 2)

        x = torch.cat([tokens(image), tokens(lidar)], 1)
        x = self.ln_f(self.blocks(self.drop(x + self.pos_emb)))
        n = ah * aw

        def back(i, m):
            grid = x[:, i * n : (i + 1) * n].transpose(1, 2).reshape(b, c, ah, aw)
            fh, fw = m.shape[2] // ah, m.shape[3] // aw
            if (fh, fw) != (1, 1):
                grid = F.interpolate(grid, scale_factor=(fh, fw), mode="nearest")
            return m + grid

        return back(0, image), back(1, lidar)


class Mha(nn.Module):
    """nn.MultiheadAttention's packed projections, batch-first, with the weights' dropout."""

    def __init__(self, d, n_head, p):
        super().__init__()
        self.in_proj = nn.Linear(d, 3 * d)
        self.out_proj = nn.Linear(d, d)
        self.n_head, self.d = n_head, d
        self.drop = nn.Dropout(p)

    def forward(self, q, k, v):
        d, h = self.d, self.n_head
        w, bias = self.in_proj.weight, self.in_proj.bias
        q = F.linear(q, w[:d], bias[:d])
        k = F.linear(k, w[d : 2 * d], bias[d : 2 * d])
        v = F.linear(v, w[2 * d :], bias[2 * d :])
        b, tq, _ = q.shape
        tk = k.shape[1]
        split = lambda x, t: x.view(b, t, h, d // h).transpose(1, 2)
        q, k, v = split(q, tq), split(k, tk), split(v, tk)
        s = (q @ k.transpose(-2, -1)) * (1.0 / math.sqrt(d // h))
        y = self.drop(F.softmax(s, dim=-1)) @ v
        return self.out_proj(y.transpose(1, 2).reshape(b, tq, d))


def act_fn(name):
    return {"leaky_relu": nn.LeakyReLU(0.01), "gelu": nn.GELU(), "tanh": nn.Tanh()}[name]


class TatLayer(nn.Module):
    def __init__(self, t):
        super().__init__()
        d, p = t["d_model"], t["dropout"]
        self.self_attn = Mha(d, t["n_head"], p)
        self.multihead_attn = Mha(d, t["n_head"], p)
        self.linear1 = nn.Linear(d, t["ff_dim"])
        self.linear2 = nn.Linear(t["ff_dim"], d)
        self.norm1, self.norm2, self.norm3 = nn.LayerNorm(d), nn.LayerNorm(d), nn.LayerNorm(d)
        self.drops = nn.ModuleList([nn.Dropout(p) for _ in range(4)])
        self.act = act_fn(t["activation"])

    def forward(self, xs, pos, u, e_t, memory):
        e = xs + pos if pos is not None else xs
        sa = self.self_attn(e, torch.cat([e, u], 1), torch.cat([xs, e_t], 1))
        xs = self.norm1(xs + self.drops[0](sa))
        xs = self.norm2(xs + self.drops[1](self.multihead_attn(xs, memory, memory)))
        ff = self.linear2(self.drops[2](self.act(self.linear1(xs))))
        return self.norm3(xs + self.drops[3](ff))


def time_encoding(tokens, d):
    p = torch.empty(tokens, d)
    for t in range(tokens):
        for k in range(d):
            a = t / 10000 ** (k / d)
            p[t, k] = math.sin(a) if k % 2 == 0 else math.cos(a)
    return p


class TatCt(nn.Module):
    def __init__(self, cfg, n_memory):
        super().__init__()
        t = cfg["decoder"]["tat"]
        d, z = t["d_model"], cfg["decoder"]["waypoints"]
        self.query_embed = nn.Parameter(torch.randn(z, d))
        self.target_embed = nn.Linear(2, d, bias=False)
        self.target_pos = nn.Parameter(0.02 * torch.randn(1, 1, d))
        self.register_buffer("time_pe", time_encoding(z, d) if t["query_pe"] else None)
        self.memory_pos = (
            nn.Parameter(0.02 * torch.randn(n_memory, d)) if t["memory_pe"] == "learnable" else None
        )
        self.layers = nn.ModuleList([TatLayer(t) for _ in range(t["n_layer"])])
        act = act_fn(t["activation"])
        self.head = nn.Sequential(nn.Linear(d, d), act, nn.Linear(d, d), act, nn.Linear(d, 2))

    def forward(self, memory, target):
        if self.memory_pos is not None:
            memory = memory + self.memory_pos
        e_t = self.target_embed(target.unsqueeze(1))
        u = e_t + self.target_pos
        xs = self.query_embed.unsqueeze(0).expand(memory.shape[0], -1, -1)
        for layer in self.layers:
            xs = layer(xs, self.time_pe, u, e_t, memory)
        return self.head(xs).cumsum(1)


class GruDecoder(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        dims = [8 * cfg["backbone"]["base_width"]] + cfg["decoder"]["gru"]["join"]
        layers = []
        for a, b in zip(dims, dims[1:]):
            layers += [nn.Linear(a, b), nn.ReLU()]
        self.join = nn.Sequential(*layers)
        self.decoder = nn.GRUCell(4, dims[-1])
        self.output = nn.Linear(dims[-1], 2)
        self.z = cfg["decoder"]["waypoints"]

    def forward(self, pooled, target):
        h = self.join(pooled)
        x = torch.zeros_like(target)
        out = []
        for _ in range(self.z):
            h = self.decoder(torch.cat([x, target], 1), h)
            x = x + self.output(h)
            out.append(x)
        return torch.stack(out, 1)


class DrivingModel(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        bb = cfg["backbone"]
        assert bb["kind"] == "transfuser", "only the Transfuser backbone is re-implemented"
        assert bb["fusion"] == "sum", "only fusion = sum is re-implemented"
        w = bb["base_width"]
        self.image = ResNet(bb["image_depth"], 3, w)
        self.lidar = ResNet(bb["lidar_depth"], cfg["lidar"]["channels"], w)
        self.gpts = nn.ModuleList([Gpt(w << i, bb["gpt"]) for i in range(4)])
        kind = cfg["decoder"]["kind"]
        n_memory = (cfg["image"]["height"] // 32) * (cfg["image"]["width"] // 32)
        if kind == "tat-ct":
            self.head = TatCt(cfg, n_memory)
        elif kind == "gru":
            self.head = GruDecoder(cfg)
        else:
            raise SystemExit(f"decoder {kind} is not re-implemented (tat-ct, gru are)")
        self.kind = kind
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1))
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1))

    def forward(self, image, lidar, target):
        im = self.image.stem((image - self.mean) / self.std)
        li = self.lidar.stem(lidar)
        for i, gpt in enumerate(self.gpts):
            im, li = gpt(self.image.layers[i](im), self.lidar.layers[i](li))
        if self.kind == "tat-ct":
            return self.head((im + li).flatten(2).transpose(1, 2), target)
        return self.head(im.mean((2, 3)) + li.mean((2, 3)), target)


def inputs(cfg, b, gen):
    i, l = cfg["image"], cfg["lidar"]
    z = cfg["decoder"]["waypoints"]
    return (
        torch.rand(b, 3, i["height"], i["width"], generator=gen),
        torch.rand(b, l["channels"], l["height"], l["width"], generator=gen),
        torch.randn(b, 2, generator=gen) * 10.0,
        torch.rand(b, z, 2, generator=gen) * 10.0,
    )


def loss_of(kind, pred, gt):
    diff = pred - gt
    if kind == "gru":
        return diff.abs().mean()
    dist = (diff.square().sum(2) + 1e-12).sqrt()
    return dist.sum(1).sum() / dist.shape[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", required=True, help="model config JSON written by tat-sumo")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--forward-repeats", type=int, default=5)
    ap.add_argument("--train-steps", type=int, default=3, help="timed steps (0: no training)")
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    with open(a.config) as f:
        cfg = json.load(f)
    model = DrivingModel(cfg)
    gen = torch.Generator().manual_seed(a.seed)

    fwd = []
    if a.forward_repeats > 0:
        model.eval()
        image, lidar, target, _ = inputs(cfg, 1, gen)
        with torch.no_grad():
            model(image, lidar, target)  # warm-up
            for _ in range(a.forward_repeats):
                t0 = time.perf_counter()
                model(image, lidar, target)
                fwd.append((time.perf_counter() - t0) * 1e3)

    steps = []
    if a.train_steps > 0:
        model.train()
        opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=0.01)
        batch = inputs(cfg, a.batch, gen)

        def step():
            image, lidar, target, gt = batch
            loss = loss_of(model.kind, model(image, lidar, target), gt)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
            return loss.item()

        step()  # warm-up (allocations, AdamW state)
        for _ in range(a.train_steps):
            t0 = time.perf_counter()
            step()
            steps.append(time.perf_counter() - t0)

    params = sum(p.numel() for p in model.parameters())
    print(json.dumps({"forward_ms": fwd, "train_step_s": steps, "params": params,
                      "torch": torch.__version__, "threads": torch.get_num_threads()}))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
