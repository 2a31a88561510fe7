"""Scorer: the EVAL stage as a callable — crops (k×N×3 float32) → probabilities (k×n).

Why a class and not a bare function: the service loads a model once and scores many
requests; the Scorer owns the fused (batch norm folded) eval-mode network, its thread
count, the chunk size that keeps per-neighbour tensors in cache, and whether bf16
autocast is on — only on AMX CPUs, and only when a probe batch shows it accurate and faster,
with bf16 batches padded to a few shapes. A model whose card asks for it is scored on each
crop and its y-mirror, averaged. Why, with the measurements: ``docs/decisions.md`` (Scoring).
"""

from __future__ import annotations

import time
from functools import lru_cache
from typing import Any

import numpy as np
import torch
from torch import nn

from ..errors import InputError
from .model import CROP_BOX, mirror_y

BF16_TOLERANCE = 0.02
# "auto" takes bf16 only when it is at least this much faster on the probe (best of
# BF16_PROBE_REPEATS timings each): bf16 costs up to BF16_TOLERANCE of precision, and a single
# timing on a busy 2-core host flipped the choice between two loads of similar networks
BF16_MIN_SPEEDUP = 1.2
BF16_PROBE_REPEATS = 3
# bf16 batches are padded to a multiple of this (docs/decisions.md: "bf16 batches padded")
BF16_BATCH_STEP = 16


@lru_cache(maxsize=1)
def cpu_has_amx() -> bool:
    """True when the CPU has AMX bf16 tiles (Linux ``/proc/cpuinfo`` flag ``amx_bf16``)."""
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("flags"):
                    return "amx_bf16" in line.split()
    except OSError:
        pass
    return False


def probe_crops(n_points: int, k: int = 32, seed: int = 0) -> np.ndarray:
    """Deterministic crop-like inputs for warm-up and the bf16 agreement check: points on a
    few random planes and boxes inside the crop box (not uniform noise, which no real crop
    resembles)."""
    rng = np.random.default_rng(seed)
    lo = np.array([b[0] for b in CROP_BOX]) * 0.8
    hi = np.array([b[1] for b in CROP_BOX]) * 0.8
    out = np.empty((k, n_points, 3), np.float32)
    for i in range(k):
        centre = rng.uniform(lo * 0.5, hi * 0.5)
        size = rng.uniform(0.02, 0.08, 3)
        pts = centre + rng.uniform(-1, 1, (n_points, 3)) * size
        face = rng.integers(0, 3, n_points)
        pts[np.arange(n_points), face] = centre[face] + np.sign(rng.uniform(-1, 1, n_points)) * size[face]
        out[i] = np.clip(pts, lo, hi)
    return out


class Scorer:
    """Batched, thread-configurable inference for one loaded model (see module doc)."""

    def __init__(
        self,
        model: nn.Module,
        card: dict,
        spec: Any = None,
        threads: int | None = None,
        bf16: str | bool = "auto",
        chunk: int | None = None,
        path: str = "<memory>",
    ):
        if threads is not None:
            torch.set_num_threads(int(threads))
        self.path, self.card = path, card
        self.model = model.eval()
        self.model.fuse_()
        self.n_points: int = card["n_points"]
        self.type_names: list[str] = list(card["type_names"])
        self.n_types = len(self.type_names)
        # chunks keep the per-neighbour tensors (and knn's N×N distances) cache-sized
        self.chunk = chunk or (32 if card["config"]["grouping"] == "knn" else 200)
        self.mirror_average = False
        mirror = bool(card.get("inference", {}).get("mirror_average", False))
        if chunk is None:
            self.set_mirror_average(mirror)  # halves the default chunk: each goes through the network twice
        else:
            self.mirror_average = mirror  # a caller's chunk is kept as given
        # columns of the gripper spec's types this model scores (for k×n_spec output)
        self.spec_types = list(spec.type_names) if spec is not None else self.type_names
        self.columns = [self.spec_types.index(t) for t in self.type_names]
        self.bf16_error: float | None = None
        self.bf16_speedup: float | None = None  # fp32 time / bf16 time on the probe, where measured
        if bf16 == "auto":
            self.bf16 = cpu_has_amx() and self._bf16_agrees() and self._bf16_faster()
        else:
            self.bf16 = bool(bf16)

    def set_mirror_average(self, on: bool) -> None:
        """Override the card's mirror averaging (off: half the network time, the accuracy of
        the plain network), keeping the chunk size matched to the passes per chunk."""
        on = bool(on)
        if on != self.mirror_average:
            self.chunk = max(1, self.chunk // 2) if on else self.chunk * 2
            self.mirror_average = on

    @property
    def threads(self) -> int:
        return torch.get_num_threads()

    def _validate(self, crops: Any) -> np.ndarray:
        arr = np.asarray(crops)
        if arr.ndim != 3 or arr.shape[1:] != (self.n_points, 3):
            raise InputError(
                f"crops must be k×{self.n_points}×3 (this model's input size), got shape {arr.shape}; "
                f"crop with encode.crop(..., n_points={self.n_points})",
                field="crops",
            )
        if not np.issubdtype(arr.dtype, np.floating):
            raise InputError(f"crops must be float32, got {arr.dtype}", field="crops")
        arr = np.ascontiguousarray(arr, dtype=np.float32)
        if not np.isfinite(arr).all():
            raise InputError("crops contain NaN or infinite coordinates", field="crops")
        return arr

    def _forward(self, x: torch.Tensor, bf16: bool) -> torch.Tensor:
        with torch.inference_mode(), torch.autocast("cpu", dtype=torch.bfloat16, enabled=bf16):
            if not self.mirror_average:
                return torch.softmax(self.model(x).float(), dim=-1)[..., 1]
            probs = torch.softmax(self.model(torch.cat([x, mirror_y(x)])).float(), dim=-1)[..., 1]
            return 0.5 * (probs[: len(x)] + probs[len(x) :])

    def score(self, crops: np.ndarray, bf16: bool | None = None) -> np.ndarray:
        """(k×n_model) success probabilities, one per grasp type of the model, in its order."""
        arr = self._validate(crops)
        use_bf16 = self.bf16 if bf16 is None else bf16
        out = np.empty((len(arr), self.n_types), np.float32)
        x = torch.from_numpy(arr)
        for s in range(0, len(arr), self.chunk):
            part = x[s : s + self.chunk]
            n = len(part)
            if use_bf16 and n % BF16_BATCH_STEP and n < self.chunk:
                pad = min(self.chunk, -(-n // BF16_BATCH_STEP) * BF16_BATCH_STEP) - n
                part = torch.cat([part, part[-1:].expand(pad, -1, -1)])
            out[s : s + n] = self._forward(part, use_bf16)[:n].numpy()
        return out

    def __call__(self, crops: np.ndarray) -> np.ndarray:
        """(k×n_spec) probabilities in the gripper spec's type order, the ``detect`` scorer
        contract; types this model does not score (a 2-type model on a 5-type hand) get 0 so
        the ranking never picks them."""
        scores = self.score(crops)
        if self.columns == list(range(len(self.spec_types))):
            return scores
        full = np.zeros((len(scores), len(self.spec_types)), np.float32)
        full[:, self.columns] = scores
        return full

    def _bf16_agrees(self) -> bool:
        probe = probe_crops(self.n_points)
        ref = self.score(probe, bf16=False)
        low = self.score(probe, bf16=True)
        self.bf16_error = float(np.abs(ref - low).max())
        return self.bf16_error <= BF16_TOLERANCE

    def _bf16_faster(self) -> bool:
        probe = probe_crops(self.n_points, BF16_BATCH_STEP)
        seconds = {}
        for flag in (False, True):
            self.score(probe, bf16=flag)  # first call: kernel compilation, not timed
            times = []
            for _ in range(BF16_PROBE_REPEATS):
                t0 = time.perf_counter()
                self.score(probe, bf16=flag)
                times.append(time.perf_counter() - t0)
            seconds[flag] = min(times)  # the least disturbed by other load
        self.bf16_speedup = seconds[False] / max(seconds[True], 1e-9)
        return self.bf16_speedup >= BF16_MIN_SPEEDUP

    def warm_up(self, k: int = 8) -> None:
        """One forward pass so the first request does not pay for allocator / kernel setup."""
        self.score(probe_crops(self.n_points, k))

    def describe(self) -> dict:
        return {
            "path": self.path,
            "config": self.card["config"]["name"],
            "arch": self.card["arch"],
            "type_names": self.type_names,
            "n_points": self.n_points,
            "params": self.card.get("params"),
            "bf16": self.bf16,
            "bf16_speedup": self.bf16_speedup,
            "mirror_average": self.mirror_average,
            "threads": self.threads,
            "version": self.card.get("version"),
        }
