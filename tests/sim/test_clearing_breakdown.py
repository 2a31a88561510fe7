"""The clearing report's breakdown: which objects stay on the table, and the calibration of
the executed grasps."""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.sim.clearing import breakdown


def _attempt(type_name: str, p: float, held: bool, objects=()) -> dict:
    return {
        "type": type_name,
        "probability": p,
        "outcome": "success" if held else "failure",
        "cause": "success" if held else "not_lifted",
        "held": list(objects),
    }


def test_calibration_is_zero_when_probabilities_match_outcomes_and_large_when_not():
    rng = np.random.default_rng(0)
    honest = [_attempt("pincher", 0.25, bool(h)) for h in rng.random(400) < 0.25]
    proud = [_attempt("pincher", 0.9, bool(h)) for h in rng.random(400) < 0.3]
    good = breakdown.calibration(honest)["pincher"]
    bad = breakdown.calibration(proud)["pincher"]
    assert good["ece"] < 0.05
    assert bad["ece"] == pytest.approx(0.9 - bad["held"], abs=1e-9)  # one bin: |held − predicted|
    assert [b["n"] for b in bad["reliability"]] == [400]


def test_calibration_leaves_out_simulator_failures_and_few_attempts():
    rows = [_attempt("wide_power", 0.8, True) for _ in range(5)]
    rows.append({**_attempt("wide_power", 0.8, False), "cause": "sim_failure:start_penetration"})
    c = breakdown.calibration(rows)
    assert c["wide_power"]["attempts"] == 5 and c["wide_power"]["held"] == 1.0
    assert c["wide_power"]["ece"] is None  # under MIN_CALIBRATION_ATTEMPTS
    assert c["all"]["attempts"] == 5


def test_starting_tops_and_removal_by_size_and_height():
    pytest.importorskip("pybullet")
    flat = {"object_id": "cube", "size_class": "small", "scale": 0.01, "mass": 0.05}
    tall = {"object_id": "cube", "size_class": "medium", "scale": 0.08, "mass": 0.2}
    scene = {
        "objects": [flat, tall],
        "positions": [[0.0, 0.0, 0.005], [0.2, 0.0, 0.04]],
        "quaternions": [[0, 0, 0, 1], [0, 0, 0, 1]],
    }
    tops = breakdown.starting_tops(scene)
    extent = [breakdown_extent(o) for o in scene["objects"]]
    assert tops[0] == pytest.approx(0.005 + extent[0] / 2, abs=0.003)
    assert tops[1] == pytest.approx(0.04 + extent[1] / 2, abs=0.003)
    trial = {"scene": scene, "scene_digest": "d", "attempt_log": [_attempt("pincher", 0.7, True, [1])]}
    b = breakdown.removal_breakdown([trial], {"d": tops})
    assert b["by_size"]["small"]["removed"] == 0 and b["by_size"]["medium"]["removed"] == 1
    assert b["by_top_height"]["< 1.5 cm"]["objects"] == 1 and b["by_top_height"]["< 1.5 cm"]["removed"] == 0
    assert b["by_top_height"]["> 6 cm"]["removed"] == 1


def breakdown_extent(obj: dict) -> float:
    from multigrasp.sim.objects import get_model

    return float(get_model(obj["object_id"]).extent[2] * obj["scale"])
