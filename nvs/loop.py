"""The one training loop every trainer uses (``train``, ``finetune-depth``, ``train-azimuth``, ``train-matte``).

What it owns: the step counter, resuming from an atomic safetensors checkpoint (``nvs.weights``: weights,
optimiser moments, step, wall-clock so far; nothing is unpickled), checkpoints every N steps, a CSV log (and
TensorBoard when installed), the tqdm bar, and a wall-clock limit (the run stops with a checkpoint; running the
same command again goes on). What it does not own: the step itself. A trainer's ``step_fn(step)`` draws its batch
from a generator seeded by ``step`` (so a resumed run is the uninterrupted one, exactly), trains, and returns
its scalars.
"""

from __future__ import annotations

import csv
import json
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Callable

from .errors import UserError
from .weights import load_resume_state, save_resume_state


@dataclass
class Loop:
    """A training run of ``steps`` steps over ``modules`` / ``optimizers`` (name -> object, as checkpointed).

    ``checkpoint``: the resume file; ``checkpoint_every``: steps between saves (and at the limit);
    ``save_final``: also save after the last step (a run that may be extended); ``csv`` / ``tensorboard``:
    log files (every ``log_every`` steps); ``postfix``: stats shown on the bar; ``max_seconds``: wall-clock
    limit of this session; ``main``: False on DDP ranks other than 0 (no files, no bar); ``meta``: extra
    JSON saved with each checkpoint; ``on_resume(step)``: e.g. replay a learning-rate schedule. ``settings``:
    what defines the run (data, seed, learning rate, ...; not the limits that may change between sessions),
    saved with each checkpoint: resuming with other settings is an error that names them, so one run never
    mixes two recipes.
    """

    steps: int
    checkpoint: str
    modules: dict
    optimizers: dict
    checkpoint_every: int = 100
    save_final: bool = False
    log_every: int = 10
    csv: str | None = None
    tensorboard: str | None = None
    postfix: tuple = ()
    desc: str = "train"
    progress: bool = True
    max_seconds: float | None = None
    main: bool = True
    meta: dict = field(default_factory=dict)
    on_resume: Callable[[int], None] | None = None
    settings: dict = field(default_factory=dict)
    step: int = 0
    seconds: float = 0.0  # wall clock of the sessions before this one

    def resume(self) -> int:
        """Load the checkpoint when there is one; the step to go on from (0 for a new run)."""
        if os.path.isfile(self.checkpoint):
            self.step, meta = load_resume_state(self.checkpoint, self.modules, self.optimizers)
            _check_settings(self.checkpoint, meta.get("settings"), self.settings)
            self.seconds = float(meta.get("seconds", 0.0))
            self.meta = {**meta, **self.meta}  # what the run saved (e.g. a figure from its start) is kept
            if self.on_resume:
                self.on_resume(self.step)
        return self.step

    def save(self, session_seconds: float) -> None:
        if self.main:
            meta = {**self.meta, "settings": _plain(self.settings), "seconds": self.seconds + session_seconds}
            save_resume_state(self.checkpoint, self.modules, self.optimizers, self.step, meta)

    def finish(self) -> None:
        """The run is over and its result written: its checkpoint goes."""
        if self.main and os.path.exists(self.checkpoint):
            os.remove(self.checkpoint)

    def run(self, step_fn: Callable[[int], dict]) -> dict:
        """``step_fn(step)`` for every step from the current one; {steps, seconds (this session), total_seconds,
        last stats, finished (False when the wall-clock limit stopped it)}."""
        from tqdm import tqdm

        bar = tqdm(total=self.steps, initial=self.step, desc=self.desc, disable=not (self.progress and self.main),
                   file=sys.stderr)
        log = _Log(self.csv if self.main else None, self.tensorboard if self.main else None)
        t0, stats = time.perf_counter(), {}
        try:
            while self.step < self.steps:
                stats = step_fn(self.step)
                self.step += 1
                bar.update(1)
                last = self.step == self.steps
                if self.step % self.log_every == 0 or last:
                    log.write(self.step, time.perf_counter() - t0, stats)
                    bar.set_postfix({k: f"{stats[k]:.3f}" for k in self.postfix if k in stats})
                over = not last and self.max_seconds is not None and time.perf_counter() - t0 > self.max_seconds
                if (self.save_final if last else self.step % self.checkpoint_every == 0 or over):
                    self.save(time.perf_counter() - t0)
                if over:
                    break
        finally:
            bar.close()
            log.close()
        wall = time.perf_counter() - t0
        return {"steps": self.step, "seconds": wall, "total_seconds": self.seconds + wall, "last": stats,
                "finished": self.step >= self.steps}


SESSION_KEYS = ("max_minutes", "log_every", "checkpoint_every", "ckpt_every", "threads", "device", "num_workers",
                "out_dir", "progress")  # limits, logging and hardware: a resumed run may change them


def run_settings(options, drop: tuple = (), **more) -> dict:
    """A run's ``settings`` for ``Loop``: ``options`` (a dataclass, nested ones as dotted keys, or a dict) and
    ``more``, without ``SESSION_KEYS`` and ``drop`` (matched on a dotted key's last part)."""
    import dataclasses

    def flat(d, prefix=""):  # asdict has already turned nested dataclasses into dicts
        for k, v in d.items():
            yield from flat(v, f"{prefix}{k}.") if isinstance(v, dict) else [(prefix + k, v)]

    d = dataclasses.asdict(options) if dataclasses.is_dataclass(options) else dict(options)
    skip = set(SESSION_KEYS) | set(drop)
    return {k: v for k, v in flat({**d, **more}) if k.rsplit(".", 1)[-1] not in skip}


def _plain(settings: dict) -> dict:
    """``settings`` as JSON gives them back (tuples become lists), so saved and current compare equal."""
    return json.loads(json.dumps(settings, sort_keys=True, default=str))


def _check_settings(checkpoint: str, saved: dict | None, current: dict) -> None:
    """One UserError naming the settings in which this run differs from the checkpoint's (none saved: a
    checkpoint from before settings were kept, taken as it is)."""
    if saved is None:
        return
    now = _plain(current)
    diff = sorted(k for k in set(saved) | set(now) if saved.get(k) != now.get(k))
    if diff:
        said = "; ".join(f"{k}: {saved.get(k)!r} then, {now.get(k)!r} now" for k in diff[:4])
        raise UserError(f"{checkpoint} is from a run with other settings ({said}{'; ...' if len(diff) > 4 else ''}); "
                        "run it with the same ones, or delete the checkpoint to start over")


class _Log:
    """CSV rows (header once per file, so a resumed run appends) and TensorBoard scalars when it is installed."""

    def __init__(self, path: str | None, tb_dir: str | None):
        self.fh = self.writer = self.tb = None
        self.new = bool(path) and not os.path.isfile(path)
        if path:
            self.fh = open(path, "a", newline="")
        if tb_dir:
            try:
                from torch.utils.tensorboard import SummaryWriter

                self.tb = SummaryWriter(tb_dir)
            except Exception:  # tensorboard not installed: the CSV is the log
                self.tb = None

    def write(self, step: int, seconds: float, stats: dict) -> None:
        if self.fh:
            row = {"step": step, "time": round(seconds, 3), **{k: round(float(v), 6) for k, v in stats.items()}}
            if self.writer is None:
                self.writer = csv.DictWriter(self.fh, fieldnames=list(row))
                if self.new:
                    self.writer.writeheader()
            self.writer.writerow(row)
            self.fh.flush()
        if self.tb is not None:
            for k, v in stats.items():
                self.tb.add_scalar(k, float(v), step)

    def close(self) -> None:
        if self.fh:
            self.fh.close()
        if self.tb is not None:
            self.tb.close()
