"""The scoring budget (``DetectOptions.max_scored``): a bounded, seeded spread of the feasible
candidates goes to EVAL, so the network's cost stays fixed as k grows.

Pure tests of the farthest-point order, then ``detect`` on a ray-cast scene with the shipped
model (``models/default.pt``) and a recording wrapper around it, so the crops each round
scores are counted where they are scored.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from helpers.scenes import views
from multigrasp.budget import DEFAULT_MAX_SCORED, farthest_first
from multigrasp.detect import DetectOptions, detect, propose
from multigrasp.errors import InputError
from multigrasp.gripper import load_gripper
from multigrasp.network import load_model
from multigrasp.testing.scenes import DEFAULT_OBJECTS, TABLE_PLANE

SPEC = load_gripper()
MODEL = Path(__file__).resolve().parents[2] / "models" / "default.pt"
CLOUDS, POSES = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)])


@pytest.fixture(scope="module")
def scorer():
    return load_model(MODEL, SPEC)


class Recording:
    """The shipped model's scorer, remembering how many crops each call scored; ``cap`` bounds
    its probabilities (a model that is never certain: no grasp reaches ``min_probability`` 1)."""

    def __init__(self, scorer, cap: float = 1.0):
        self.scorer, self.cap, self.calls = scorer, cap, []

    def __call__(self, crops: np.ndarray) -> np.ndarray:
        self.calls.append(len(crops))
        return np.minimum(self.scorer(crops), self.cap)


def _options(scorer, **kw) -> DetectOptions:
    base = {"num_candidates": 300, "table": TABLE_PLANE, "top_k": 10, "seed": 3, "max_retries": 0}
    return DetectOptions(**{**base, "n_points": scorer.n_points, **kw})


# ---- pure ----------------------------------------------------------------------------------------
def test_farthest_first_is_spread_seeded_and_puts_repeats_last():
    pts = np.random.default_rng(0).uniform(-0.2, 0.2, (300, 3))
    order = farthest_first(pts, 40, seed=7)
    assert len(set(order.tolist())) == 40
    np.testing.assert_array_equal(order, farthest_first(pts, 40, seed=7))
    assert not np.array_equal(order, farthest_first(pts, 40, seed=8))
    # the farthest-point invariant: no point lies farther from the chosen than two chosen lie apart
    chosen = pts[order]
    gaps = np.linalg.norm(chosen[:, None] - chosen[None], axis=-1)
    cover = np.linalg.norm(pts[:, None] - chosen[None], axis=-1).min(axis=1).max()
    assert gaps[np.triu_indices(40, 1)].min() >= cover - 1e-12
    # a point that coincides with a chosen one (GEN's 90° sibling) is chosen only once the rest are
    twins = np.r_[pts[:5], pts[:5]]
    assert set((farthest_first(twins, 5, seed=1) % 5).tolist()) == {0, 1, 2, 3, 4}
    assert len(farthest_first(pts, 0, seed=0)) == 0 and len(farthest_first(pts[:3], 10, seed=0)) == 3


@pytest.mark.parametrize("bad", [-1, 1.5, True, "8"])
def test_a_negative_or_non_integer_budget_is_refused_naming_the_field(bad):
    with pytest.raises(InputError) as err:
        DetectOptions(max_scored=bad).validated(SPEC)
    assert err.value.field == "max_scored"


# ---- detect with the shipped model ----------------------------------------------------------------
def test_the_budget_never_scores_more_than_max_scored_and_counts_the_rest(scorer):
    every = propose(CLOUDS, POSES, _options(scorer, max_scored=0), SPEC)
    feasible = int(every.mask.any(axis=1).sum())
    assert feasible > 40  # the budgets below have work to do
    for budget in (1, 7, 25, 40):
        rec = Recording(scorer)
        res = detect(CLOUDS, POSES, _options(scorer, max_scored=budget), SPEC, rec)
        assert rec.calls == [res.counts["scored"]] and res.counts["scored"] <= budget
        assert res.counts["scored"] + res.counts["not_scored_budget"] == feasible
        assert res.grasps  # a budget of one still ranks what it scored
    # the same feasible candidates before the budget: the funnel above it is unchanged
    budgeted = propose(CLOUDS, POSES, _options(scorer, max_scored=25), SPEC)
    np.testing.assert_array_equal(budgeted.mask, every.mask)
    assert set(budgeted.crop_index.tolist()) < set(every.crop_index.tolist())


def test_zero_or_none_scores_every_feasible_candidate(scorer):
    for off in (0, None):
        prop = propose(CLOUDS, POSES, _options(scorer, max_scored=off), SPEC)
        np.testing.assert_array_equal(prop.crop_index, np.flatnonzero(prop.mask.any(axis=1)))
        assert prop.counts["not_scored_budget"] == 0
    assert DetectOptions().max_scored == DEFAULT_MAX_SCORED > 0


def test_the_budget_is_seeded_deterministic_and_keeps_a_pose_whole(scorer):
    a = propose(CLOUDS, POSES, _options(scorer, max_scored=30), SPEC)
    b = propose(CLOUDS, POSES, _options(scorer, max_scored=30), SPEC)
    np.testing.assert_array_equal(a.crop_index, b.crop_index)
    np.testing.assert_array_equal(a.crops, b.crops)
    # the rows the finger placement split one pose into are scored together (but for the last one cut)
    src = a.placement.source
    feasible_rows = np.flatnonzero(a.mask.any(axis=1))
    chosen = set(src[a.crop_index].tolist())
    split = [
        p for p in chosen if not set(feasible_rows[src[feasible_rows] == p]) <= set(a.crop_index.tolist())
    ]
    assert len(split) <= 1
    # another seed: other candidates, and its own spread of them
    c = propose(CLOUDS, POSES, _options(scorer, max_scored=30, seed=4), SPEC)
    assert len(c.crop_index) <= 30 and not np.array_equal(c.candidates.positions, a.candidates.positions)


def test_budgeted_top_grasps_are_feasible_scored_and_as_good_as_scoring_all(scorer):
    full = detect(CLOUDS, POSES, _options(scorer, max_scored=0), SPEC, scorer)
    part = detect(CLOUDS, POSES, _options(scorer, max_scored=32), SPEC, scorer)
    prop = part.proposal
    assert len(part.grasps) == 10
    for g in part.grasps:
        assert g.candidate_index in prop.crop_index and prop.mask[g.candidate_index, g.type_index]
        assert g.feasible[g.type_index]
    # a spread of a third of the candidates still finds a grasp the network rates nearly as high
    assert part.grasps[0].probability >= full.grasps[0].probability - 0.05
    assert part.counts["not_scored_budget"] > 0 and full.counts["not_scored_budget"] == 0


def test_every_retry_round_keeps_to_the_budget(scorer):
    rec = Recording(scorer, cap=0.99)
    # nothing reaches probability 1: every round runs, k doubling, each scoring a budget's worth
    opts = _options(scorer, max_scored=20, max_retries=2, min_probability=1.0)
    res = detect(CLOUDS, POSES, opts, SPEC, rec)
    assert res.rounds == 3 and res.num_candidates >= 4 * 300 and res.grasps == []
    assert rec.calls == [20, 20, 20]
    # and a reachable threshold stops at the first round that meets it, as without a budget
    easy = detect(CLOUDS, POSES, replace(opts, min_probability=0.0), SPEC, scorer)
    assert easy.rounds == 1 and easy.grasps
