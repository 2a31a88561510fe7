"""The micro-batcher with the real model: concurrent requests share one model call, each gets
exactly its own rows, and a failing call fails only its own batch."""

from __future__ import annotations

import threading

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.network import load_model
from multigrasp.network.scorer import probe_crops
from multigrasp.service.batching import MicroBatcher


@pytest.fixture(scope="module")
def scorer(model_path):
    return load_model(model_path, load_gripper(), threads=1, bf16=False)


def test_concurrent_requests_are_merged_and_split_back(scorer):
    crops = [probe_crops(scorer.n_points, k, seed=s) for s, k in enumerate((5, 12, 3, 9))]
    alone = [scorer(c) for c in crops]
    batches: list[tuple[int, int]] = []
    batcher = MicroBatcher(
        scorer, max_candidates=64, wait_ms=200, on_batch=lambda n, r: batches.append((n, r))
    )
    batcher.start()
    out: dict[int, np.ndarray] = {}
    barrier = threading.Barrier(len(crops))

    def request(i: int) -> None:
        barrier.wait()
        out[i] = batcher(crops[i], request_id=f"r{i}")

    threads = [threading.Thread(target=request, args=(i,), daemon=True) for i in range(len(crops))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    batcher.stop()
    for i, want in enumerate(alone):
        assert out[i].shape == want.shape
        np.testing.assert_allclose(out[i], want, atol=1e-5)
    assert sum(n for n, _ in batches) == sum(len(c) for c in crops)
    assert max(r for _, r in batches) > 1  # at least two requests shared a model call


def test_oversized_job_is_chunked_and_failures_stay_in_their_batch(scorer):
    big = probe_crops(scorer.n_points, 20, seed=7)
    batcher = MicroBatcher(scorer, max_candidates=8, wait_ms=0).start()
    np.testing.assert_allclose(batcher(big), scorer(big), atol=1e-5)
    bad = np.full((2, scorer.n_points, 3), np.nan, np.float32)  # the scorer refuses NaN crops
    with pytest.raises(ValueError):
        batcher(bad)
    np.testing.assert_allclose(batcher(big[:3]), scorer(big[:3]), atol=1e-5)  # still serving
    batcher.stop()
    with pytest.raises(RuntimeError, match="not running"):
        batcher(big[:1])
