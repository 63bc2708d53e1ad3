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
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Callable

from .weights import load_resume_state, save_resume_state


@dataclass
class Loop:
    """A training run of ``steps`` steps over ``modules`` / ``optimizers`` (name -> object, as checkpointed).

    ``checkpoint``: the resume file; ``checkpoint_every``: steps between saves (and at the limit);
    ``save_final``: also save after the last step (a run that may be extended); ``csv`` / ``tensorboard``:
    log files (every ``log_every`` steps); ``postfix``: stats shown on the bar; ``max_seconds``: wall-clock
    limit of this session; ``main``: False on DDP ranks other than 0 (no files, no bar); ``meta``: extra
    JSON saved with each checkpoint; ``on_resume(step)``: e.g. replay a learning-rate schedule.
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
    step: int = 0
    seconds: float = 0.0  # wall clock of the sessions before this one

    def resume(self) -> int:
        """Load the checkpoint when there is one; the step to go on from (0 for a new run)."""
        if os.path.isfile(self.checkpoint):
            self.step, meta = load_resume_state(self.checkpoint, self.modules, self.optimizers)
            self.seconds = float(meta.get("seconds", 0.0))
            self.meta = {**meta, **self.meta}  # what the run saved (e.g. a figure from its start) is kept
            if self.on_resume:
                self.on_resume(self.step)
        return self.step

    def save(self, session_seconds: float) -> None:
        if self.main:
            save_resume_state(self.checkpoint, self.modules, self.optimizers, self.step,
                              {**self.meta, "seconds": self.seconds + session_seconds})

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
