"""End-to-end training: depth (self-supervised) + completion GAN, DDP-ready, resumable.

One step:
  1. depth D_s = DepthNet(I_s); backward-warp I_t into the source with D_s,
     loss L_d (photometric + auto-mask + smoothness) on the object;
  2. coarse view from D_s (occlusion removal, symmetry), completion G;
  3. discriminator step: LSGAN (or DCGAN) on (I_t, G.detach());
  4. generator step: w1 adversarial + w2 ([1-SSIM] + L1) + w3 perceptual(F^D [+ VGG]) + w_depth L_d.

Batches are drawn from a generator seeded by (seed, step), so a run resumed
from a checkpoint sees exactly the batches an uninterrupted run would, and
under DDP each rank takes its share of the same global batch.
"""

from __future__ import annotations

import json
import os

import torch
import torch.distributed as dist
from torch.utils.data import DataLoader, Sampler, default_collate

from . import losses as L
from .config import Config, to_dict
from .data.augment import augment_batch
from .data.dataset import PairDataset, copies_in, load_split, new_shapes_in, source_training_in
from .errors import UserError
from .export import atomic_write_json
from .geometry import backward_warp
from .models import NVSModel
from .models.nvs_model import build_discriminator
from .weights import grown_state, save_weights

CHECKPOINT = "checkpoint.safetensors"
LEGACY_CHECKPOINT = "checkpoint.pt"  # before safetensors checkpoints: refused, never unpickled


class StepBatches(Sampler):
    """Yields, for steps start..steps-1, this rank's indices of a global batch seeded by (seed, step)."""

    def __init__(self, n: int, global_batch: int, steps: int, start: int, seed: int, rank: int = 0, world: int = 1):
        self.n, self.b, self.steps, self.start, self.seed, self.rank, self.world = n, global_batch, steps, start, seed, rank, world

    def __len__(self) -> int:
        return max(self.steps - self.start, 0)

    def __iter__(self):
        for step in range(self.start, self.steps):
            g = torch.Generator().manual_seed(self.seed * 1_000_003 + step)
            idx = torch.randint(self.n, (self.b,), generator=g).tolist()
            yield idx[self.rank::self.world]


def _collate(items):
    out = default_collate([{k: v for k, v in it.items() if k not in ("object", "views")} for it in items])
    out["object"] = [it["object"] for it in items]
    return out


from .device import distributed_env  # noqa: E402  (train's name for it too)


def pick_device(name: str, local_rank: int = 0) -> torch.device:
    from .device import resolve_device

    return resolve_device(name, local_rank)


class VGGFeatures(torch.nn.Module):
    """VGG16 conv layers up to relu3_3, loaded from a local file (safetensors, or a state dict read with weights_only)."""

    CFG = [64, 64, "M", 128, 128, "M", 256, 256, 256]

    def __init__(self, path: str):
        super().__init__()
        layers, cin = [], 3
        for c in self.CFG:
            if c == "M":
                layers.append(torch.nn.MaxPool2d(2))
            else:
                layers += [torch.nn.Conv2d(cin, c, 3, padding=1), torch.nn.ReLU(inplace=False)]
                cin = c
        self.features = torch.nn.Sequential(*layers)
        try:
            if path.endswith(".safetensors"):
                from safetensors.torch import load_file

                state = load_file(path)
            else:
                state = torch.load(path, map_location="cpu", weights_only=True)
        except Exception as exc:
            raise UserError(f"cannot read VGG weights {path}: {type(exc).__name__}")
        state = {k[len("features."):]: v for k, v in state.items() if k.startswith("features.")}
        own = self.features.state_dict()
        if not set(own) <= set(state) or any(state[k].shape != own[k].shape for k in own):
            raise UserError(f"{path} does not hold VGG16 'features.*' weights")
        self.features.load_state_dict({k: state[k] for k in own})
        self.requires_grad_(False).eval()
        self.register_buffer("mean", torch.tensor([0.485, 0.456, 0.406]).view(1, 3, 1, 1))
        self.register_buffer("std", torch.tensor([0.229, 0.224, 0.225]).view(1, 3, 1, 1))

    def forward(self, x):
        x = (x - self.mean) / self.std
        feats = []
        for layer in self.features:
            x = layer(x)
            if isinstance(layer, torch.nn.ReLU):
                feats.append(x)
        return feats[1::2]


class Trainer:
    """Holds models, optimisers and the step loop. ``Trainer(cfg).fit()``."""

    def __init__(self, cfg: Config, log=print):
        if cfg.loss.vgg_weights and not os.path.isfile(cfg.loss.vgg_weights):  # before any data is loaded
            raise UserError(f"VGG weights not found: {cfg.loss.vgg_weights}")
        self.cfg = cfg
        self.log = log
        self.rank, self.world, local = distributed_env()
        if self.world > 1 and not dist.is_initialized():
            dist.init_process_group("nccl" if torch.cuda.is_available() and cfg.train.device != "cpu" else "gloo")
        self.device = pick_device(cfg.train.device, local)
        if cfg.train.threads:
            torch.set_num_threads(cfg.train.threads)
        self.main = self.rank == 0
        root = cfg.data.root
        if not root or not os.path.isdir(root):
            raise UserError(f"data folder not found: {root or '(data.root is empty)'}")
        split = load_split(root, cfg.data.test_fraction, cfg.data.split_seed)
        self.split = split
        train_objects = cfg.data.objects or split["train"]
        self.data = PairDataset(root, train_objects, cfg.data.pair_mode, cfg.data.background, cache=True,
                                extra=[*copies_in(cfg.data.extra_roots, train_objects),
                                       *new_shapes_in(cfg.data.extra_shapes, split, self._init_card()),
                                       *source_training_in(cfg.data.sources)])
        if self.data.image_size != (cfg.model.image_size, cfg.model.image_size):
            raise UserError(f"renders in {root} are {self.data.image_size[0]}x{self.data.image_size[1]}, the model "
                            f"expects {cfg.model.image_size}; render with --size {cfg.model.image_size}")
        if cfg.train.batch_size % self.world:
            raise UserError(f"batch size {cfg.train.batch_size} does not split over {self.world} processes")
        torch.manual_seed(cfg.train.seed)
        self.G = NVSModel(cfg.model).to(self.device)
        self.D = build_discriminator(cfg.model).to(self.device)
        self.vgg = VGGFeatures(cfg.loss.vgg_weights).to(self.device) if cfg.loss.vgg_weights else None
        if cfg.train.freeze_depth:
            self.G.depth.requires_grad_(False).eval()
        betas = (cfg.train.beta1, 0.999)
        self.opt_g = torch.optim.Adam([p for p in self.G.parameters() if p.requires_grad], lr=cfg.train.lr, betas=betas)
        self.opt_d = torch.optim.Adam(self.D.parameters(), lr=cfg.train.lr_disc, betas=betas)
        self.step = 0
        self.out = cfg.train.out_dir
        os.makedirs(self.out, exist_ok=True)
        self.ckpt_path = os.path.join(self.out, CHECKPOINT)
        self.loop = self._make_loop()
        legacy = os.path.join(self.out, LEGACY_CHECKPOINT)
        if os.path.isfile(self.ckpt_path):
            self.step = self.loop.resume()
            if self.main:
                self.log(f"resumed from {self.ckpt_path} at step {self.step}")
        elif os.path.isfile(legacy):
            raise UserError(f"{legacy} is an older, pickled checkpoint that this version does not read; "
                            "delete it to start over, or finish that run with the version that wrote it")
        elif cfg.train.init_weights:
            self._init_from(cfg.train.init_weights)
        self.g_ddp, self.d_ddp = self.G, self.D
        if self.world > 1:
            from torch.nn.parallel import DistributedDataParallel as DDP

            ids = [self.device.index] if self.device.type == "cuda" else None
            self.g_ddp = DDP(self.G, device_ids=ids)
            self.d_ddp = DDP(self.D, device_ids=ids)

    def _init_card(self) -> dict | None:
        """The init weights' card where roots of new shapes need its held-out objects (``new_shapes_in``)."""
        if not (self.cfg.data.extra_shapes and self.cfg.train.init_weights):
            return None
        from .weights import read_card

        return read_card(self.cfg.train.init_weights)

    # -- checkpoints -------------------------------------------------------
    def _resume_parts(self) -> tuple[dict, dict]:
        return {"G": self.G, "D": self.D}, {"opt_g": self.opt_g, "opt_d": self.opt_d}

    def _init_from(self, path: str) -> None:
        from .weights import load_model

        model, card = load_model(path)
        # The nets are fully convolutional: a 64² model may start a 128² run (issue 17, item 4).
        free = {"rgbd": False, "image_size": 0}
        if {**to_dict(model.cfg), **free} != {**to_dict(self.cfg.model), **free}:
            raise UserError(f"init weights {path} have another model config than this run's model section")
        if model.cfg.rgbd and not self.cfg.model.rgbd:
            raise UserError(f"init weights {path} are RGB-D (model.rgbd); this run's model is not")
        self.G.load_state_dict(grown_state(model.state_dict(), self.G.state_dict()))
        if self.main:
            self.log(f"generator initialised from {path} ({card.get('training', {}).get('steps', '?')} steps)")

    # -- one step ------------------------------------------------------------
    def losses(self, b: dict) -> tuple[torch.Tensor, torch.Tensor, dict]:
        cfg = self.cfg
        src, tgt, ms, mt = b["src_rgb"], b["tgt_rgb"], b["src_mask"], b["tgt_mask"]
        out = self.g_ddp(src, ms, b["K"], b["theta"], b["src_pose"])
        fake = out["output"]
        frozen = cfg.train.freeze_depth  # then the depth net's own losses would be constants: not computed
        ld, dstats = torch.zeros((), device=src.device), {}
        if not frozen:  # depth: reconstruct the source from the target through the predicted depth
            warped, valid = backward_warp(tgt, out["depth"], b["K"], b["theta"], mt)
            ld, dstats = L.depth_loss(src, warped, tgt, out["depth"], ms * valid, cfg.loss.w_smooth, cfg.loss.alpha)
        # discriminator on real and (detached) fake in one forward
        logits, _ = self.d_ddp(torch.cat([tgt, fake.detach()]))
        real_l, fake_l = logits.chunk(2)
        d_loss = (L.lsgan_d if cfg.loss.lsgan else L.bce_d)([real_l], [fake_l])
        # generator
        logits_g, feats = self.d_ddp(torch.cat([tgt, fake]))
        g_adv = (L.lsgan_g if cfg.loss.lsgan else L.bce_g)([logits_g.chunk(2)[1]])
        g_rec = L.generator_loss(tgt, fake, cfg.loss.ssim)
        g_perc = torch.zeros((), device=src.device)
        if cfg.loss.perceptual:
            pairs = [f.chunk(2) for f in feats]
            g_perc = L.feature_loss([p[0] for p in pairs], [p[1] for p in pairs])
            if self.vgg is not None:
                g_perc = g_perc + L.feature_loss(self.vgg(tgt), self.vgg(fake))
        g_loss = cfg.loss.w_adv * g_adv + cfg.loss.w_gen * g_rec + cfg.loss.w_perc * g_perc + cfg.loss.w_depth * ld
        if cfg.loss.depth_supervision == "true-depth" and not frozen:
            lt, tstats = L.true_depth_loss(out["depth"], b["src_depth"], ms, cfg.loss.w_depth_grad)
            g_loss = g_loss + cfg.loss.w_true_depth * lt
            dstats = {**dstats, **tstats}
        if cfg.model.rgbd:  # the target view's own depth and silhouette, from the same pass as its image
            ltd, tdst = L.true_depth_loss(out["target_depth"], b["tgt_depth"], mt, cfg.loss.w_depth_grad)
            la = torch.nn.functional.binary_cross_entropy(out["target_alpha"].clamp(1e-5, 1 - 1e-5), mt)
            g_loss = g_loss + cfg.loss.w_target_depth * ltd + cfg.loss.w_alpha * la
            dstats = {**dstats, "target_within5": tdst["within5"], "target_l1_inv": tdst["true_l1_inv"],
                      "alpha_bce": float(la.detach())}
        with torch.no_grad():
            stats = {"g": g_loss.item(), "d": d_loss.item(), "adv": g_adv.item(), "rec": g_rec.item(),
                     "perc": g_perc.item(), "depth": ld.item(), **dstats,
                     "l1": (fake - tgt).abs().mean().item(),
                     "coarse_l1": ((out["coarse"] * out["coarse_mask"] + (1 - out["coarse_mask"])) - tgt).abs().mean().item()}
        return g_loss, d_loss, stats

    def train_step(self, b: dict) -> dict:
        b = {k: (v.to(self.device, non_blocking=True) if torch.is_tensor(v) else v) for k, v in b.items()}
        dc = self.cfg.data
        if dc.mirror > 0 or dc.hue > 0:
            # seeded by the step, so a resumed run augments exactly as an uninterrupted one
            g = torch.Generator().manual_seed(self.cfg.train.seed * 7_919 + self.step + 1)
            b = augment_batch(b, dc.mirror, dc.hue, g)
        g_loss, d_loss, stats = self.losses(b)
        # D first (its loss used the detached fake), then G; grads that G's loss left in D are cleared.
        self.opt_d.zero_grad(set_to_none=True)
        self.opt_g.zero_grad(set_to_none=True)
        d_loss.backward(retain_graph=True)
        d_grads = [p.grad.clone() if p.grad is not None else None for p in self.D.parameters()]
        self.opt_d.zero_grad(set_to_none=True)
        g_loss.backward()
        for p, g in zip(self.D.parameters(), d_grads):
            p.grad = g
        self.opt_d.step()
        self.opt_g.step()
        self.step += 1
        return stats

    # -- the loop ------------------------------------------------------------
    def fit(self, progress: bool = True) -> dict:
        cfg = self.cfg.train
        if self.main and self.cfg.loss.perceptual and self.vgg is None:
            self.log("perceptual loss: discriminator features only (no --vgg-weights given; the VGG term of eq. 8 is off)")
        sampler = StepBatches(len(self.data), cfg.batch_size, cfg.steps, self.step, cfg.seed, self.rank, self.world)
        batches = iter(DataLoader(self.data, batch_sampler=sampler, collate_fn=_collate,
                                  num_workers=self.cfg.data.num_workers))
        self.loop.progress = progress

        def step_fn(step: int) -> dict:
            self.step = step
            return self.train_step(next(batches))

        start_step = self.step
        res = self.loop.run(step_fn)
        if self.main:
            self.export(res["seconds"], start_step)
        if self.world > 1:
            # A record per rank, so anyone can check that DDP kept the replicas identical.
            with open(os.path.join(self.out, f"rank{self.rank}.sha256"), "w") as f:
                f.write(params_digest(self.G, self.D) + "\n")
            dist.barrier()
        return {"steps": self.step, "seconds": res["seconds"], "last": res["last"], "finished": res["finished"]}

    def _make_loop(self):
        """The run's ``nvs.loop.Loop``: its checkpoint, log files and limits from the train config."""
        from .loop import Loop, run_settings

        cfg = self.cfg.train
        return Loop(cfg.steps, self.ckpt_path, *self._resume_parts(), checkpoint_every=cfg.checkpoint_every,
                    save_final=True, log_every=cfg.log_every, csv=os.path.join(self.out, "log.csv"),
                    tensorboard=os.path.join(self.out, "tb"), postfix=("l1", "photometric"), desc="train",
                    max_seconds=cfg.max_minutes * 60 or None, main=self.main, meta={"config": to_dict(self.cfg)},
                    settings=run_settings(self.cfg, drop=("steps",)))  # the learning rate is constant: steps may grow

    def _lineage(self) -> list:
        """The init weights' stages, then this run (read at export, so a resumed run keeps them too)."""
        init = self.cfg.train.init_weights
        before = _init_lineage(init if os.path.isfile(init) else init.split(" ")[0]) if init else []
        return before + [{"stage": "train", "out_dir": self.cfg.train.out_dir, "steps": self.step,
                          "init_weights": init or None}]

    def export(self, wall: float, start_step: int) -> None:
        info_path = os.path.join(self.out, "train_info.json")
        prev = json.load(open(info_path)) if os.path.isfile(info_path) else {"wall_seconds": 0.0}
        total_wall = prev["wall_seconds"] + wall
        atomic_write_json(info_path, {"wall_seconds": total_wall, "steps": self.step})
        card = {
            "data": {"root": os.path.abspath(self.cfg.data.root), "train_objects": sorted(f.object_id for f in self.data.folders),
                     "test_objects": self.split["test"], "split_seed": self.split.get("seed"), "pair_mode": self.cfg.data.pair_mode},
            "training": {"steps": self.step, "wall_seconds": round(total_wall, 1), "world_size": self.world,
                         "device": str(self.device), "config": to_dict(self.cfg), "lineage": self._lineage()},
            "metrics": {},
        }
        save_weights(self.G, os.path.join(self.out, "model"), card)


def _init_lineage(path: str) -> list:
    """The stages that made the init weights (their card's ``training.lineage``), [] when unknown."""
    from .weights import read_card

    try:
        training = read_card(path).get("training") or {}
    except (UserError, OSError, ValueError):
        return []
    return list(training.get("lineage") or [])


def params_digest(*modules) -> str:
    import hashlib

    h = hashlib.sha256()
    for m in modules:
        for k, v in m.state_dict().items():
            h.update(k.encode())
            h.update(v.detach().cpu().contiguous().numpy().tobytes())
    return h.hexdigest()


def train(cfg: Config, progress: bool = True, log=print) -> dict:
    return Trainer(cfg, log).fit(progress)
