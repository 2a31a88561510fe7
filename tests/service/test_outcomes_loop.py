"""bench/outcomes_loop.py's own logic, without its hours of trials: the collection scenes come
from the training split (the clearing scene draws from the test split only, so the benchmark
swaps the lists while it makes them), and the verdict reads non-overlapping intervals.

The whole loop (services, trials, export, fine-tune) is checked by ``--smoke`` (minutes).
"""

from __future__ import annotations

import pytest
from helpers.paths import load_bench_script


@pytest.fixture(scope="module")
def loop():
    return load_bench_script("outcomes_loop")


def test_a_train_split_config_makes_its_scenes_from_training_objects_only(loop, tmp_path):
    from multigrasp.sim.clearing.runner import ClearConfig, _scene, trial_seed
    from multigrasp.sim.objects import load_split

    cfg = ClearConfig(
        urls={}, out=str(tmp_path), systems=["5type"], trials=1, seed=3, n_large=1, n_pile=2, split="train"
    )
    test_cfg = ClearConfig(
        urls={}, out=str(tmp_path), systems=["5type"], trials=1, seed=3, n_large=1, n_pile=2
    )
    assert cfg.fingerprint() != test_cfg.fingerprint()  # a train run never resumes a test run's trials
    scene = _scene(tmp_path, trial_seed(cfg.seed, 0), cfg.n_large, cfg.n_pile, cfg.split)
    ids = [o.object_id for o in scene.objects]
    assert len(ids) == 3 and set(ids) <= set(load_split()["train"])
    assert [p.name for p in (tmp_path / "scenes").glob("*.json")] == [
        f"scene-{trial_seed(3, 0)}-1L2P-train.json"
    ]
    again = _scene(tmp_path, trial_seed(cfg.seed, 0), cfg.n_large, cfg.n_pile, cfg.split)  # cached
    assert [o.object_id for o in again.objects] == ids
    loop.check_split([{"scene": scene.to_json()}], "train")
    with pytest.raises(SystemExit, match="outside the test split"):
        loop.check_split([{"scene": scene.to_json()}], "test")


def test_verdict_needs_intervals_apart(loop):
    assert loop.verdict([0.4, 0.6], [0.61, 0.8]) == "helped"
    assert loop.verdict([0.4, 0.6], [0.2, 0.39]) == "hurt"
    assert loop.verdict([0.4, 0.6], [0.55, 0.9]) == "within noise"
    assert loop.verdict(None, [0.5, 0.6]) == "no data"
    assert loop.overall(["helped", "within noise"]) == "helped"
    assert loop.overall(["helped", "hurt"]) == "mixed"
    assert loop.overall(["within noise", "within noise"]) == "within noise"
