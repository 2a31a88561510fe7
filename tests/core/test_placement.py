"""Finger placement along the approach: the palm backs off until the whole close clears the table."""

from __future__ import annotations

import numpy as np
import pytest
from helpers.scenes import views
from multigrasp.detect import DetectOptions, propose
from multigrasp.errors import InputError
from multigrasp.filters import scene_collision
from multigrasp.gen import Candidates
from multigrasp.gripper import load_gripper
from multigrasp.placement import PlacementOptions, backoffs, place
from multigrasp.testing.scenes import TABLE_PLANE, Box
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
N = SPEC.n_types
PINCHER = SPEC.type_index("pincher")
DOWN = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # columns x, y, z: approach straight down
EYES = [(0.35, -0.45, 0.55), (-0.35, -0.45, 0.55)]


def _sweep_clearance(cands: Candidates, i: int, plane=TABLE_PLANE) -> np.ndarray:
    """(k,) the least height above the plane of type i's whole closing hand at each frame."""
    corners = SPEC.closing_boxes(i).corners().reshape(-1, 3)
    world = cands.positions[:, None] + np.einsum("kij,mj->kmi", cands.rotations, corners)
    return (world @ np.asarray(plane[:3]) + plane[3]).min(axis=1)


def _flat_box(height: float):
    return [Box((0.0, 0.0, height / 2), (0.035, 0.045, height / 2))]


def test_a_flat_box_gets_a_pincher_whose_whole_close_clears_the_table():
    clouds, poses = views(_flat_box(0.015), EYES)
    prop = propose(clouds, poses, DetectOptions(num_candidates=200, table=TABLE_PLANE, max_retries=0), SPEC)
    rows = prop.candidates
    assert prop.mask[:, PINCHER].any()  # a feasible pincher on a 1.5 cm box
    for i in range(N):  # no feasible pair of any type whose close comes within 2 mm of the table
        ok = prop.mask[:, i]
        assert np.all(_sweep_clearance(rows.subset(np.flatnonzero(ok)), i) >= 0.002 - 1e-9)
    feasible = np.flatnonzero(prop.mask[:, PINCHER])
    assert np.all(rows.backoff[feasible] > 0.02)  # at the nominal offset the tips reach 4.3 cm down
    # the fingers still bite: at the deepest of the close they reach ≥ 1 cm past the top
    assert np.all(SPEC.closing_reach(PINCHER) - rows.backoff[feasible] >= 0.01 - 1e-9)
    assert prop.counts["backed_off"] > 0 and prop.counts["no_placement"] > 0
    assert prop.counts["generated"] == 200 * N and prop.counts["candidates"] == 200
    # at the fixed paper offset nothing on this box is feasible: every close dips into the table
    fixed = propose(
        clouds,
        poses,
        DetectOptions(num_candidates=200, table=TABLE_PLANE, max_retries=0, placement=None),
        SPEC,
    )
    assert not fixed.mask.any()


def test_a_tall_box_keeps_its_candidates():
    clouds, poses = views([Box((0.0, 0.0, 0.06), (0.03, 0.04, 0.06))], EYES)
    opts = {"num_candidates": 200, "table": TABLE_PLANE, "max_retries": 0}
    placed = propose(clouds, poses, DetectOptions(**opts), SPEC)
    fixed = propose(clouds, poses, DetectOptions(**opts, placement=None), SPEC)
    n_fixed = int(fixed.mask.sum())
    assert n_fixed > 50
    assert abs(int(placed.mask.sum()) - n_fixed) <= 0.1 * n_fixed
    assert placed.counts["placed_rows"] <= 1.1 * 200


def test_an_object_too_flat_for_any_bite_is_rejected_with_its_own_count():
    # a candidate on a 5 mm slab: no back-off keeps the close 2 mm clear and 1 cm deep
    cands = Candidates(
        np.array([[0.0, 0.0, 0.005], [0.0, 0.0, 0.3]]), np.stack([DOWN, DOWN]), np.zeros(2, int)
    )
    p = place(cands, SPEC, TABLE_PLANE)
    assert not p.types[0].any() and p.types[1].all()
    assert p.counts["no_placement"] == N and p.counts["after_placement"] == N
    assert p.counts["placed_rows"] == 2  # nothing moved: the k rows only


@pytest.mark.parametrize("seed", [0, 1])
def test_placement_is_the_least_backoff_that_clears_the_table_and_boxes(seed):
    """On random poses: at the chosen back-off the whole closing hand is ``margin`` clear of
    the table and of declared boxes (the scene check with a negative margin agrees), and one
    step less is not — the answer is the deepest, not merely a safe one."""
    rng = np.random.default_rng(seed)
    k = 60
    pos = rng.uniform([-0.12, -0.12, 0.0], [0.12, 0.12, 0.1], (k, 3))
    rot = Rotation.random(k, random_state=seed).as_matrix()
    rot[:, :, 2] *= np.where(rot[:, 2, 2] > 0, -1.0, 1.0)[:, None]  # approach from above
    rot[:, :, 1] = np.cross(rot[:, :, 2], rot[:, :, 0])
    cands = Candidates(pos, rot, np.zeros(k, np.int64))
    boxes = [{"type": "box", "center": [0.1, 0.0, 0.12], "half_extents": [0.01, 0.2, 0.12]}]
    opt = PlacementOptions()
    back = backoffs(cands, SPEC, TABLE_PLANE, boxes, opt)
    limit = opt.max_backoff(SPEC)
    assert np.isfinite(back).any() and np.isnan(back).any() and (back > 0).any()
    for i in range(N):
        ok = np.flatnonzero(np.isfinite(back[:, i]))
        moved = Candidates(pos[ok] - rot[ok, :, 2] * back[ok, i, None], rot[ok], np.zeros(len(ok), np.int64))
        near, _ = scene_collision(moved, SPEC, TABLE_PLANE, boxes, margin=-(opt.margin - 1e-7))
        assert not near[:, i].any(), SPEC.type_names[i]
        less = ok[(back[ok, i] > 0)]
        less = less[back[less, i] < limit[i] - 1e-9]  # not capped at the limit: on the step grid
        if len(less):
            shallower = Candidates(
                pos[less] - rot[less, :, 2] * (back[less, i, None] - opt.step),
                rot[less],
                np.zeros(len(less), np.int64),
            )
            closer, _ = scene_collision(shallower, SPEC, TABLE_PLANE, boxes, margin=-(opt.margin - 1e-7))
            assert closer[:, i].all(), SPEC.type_names[i]


def test_encompassing_types_stay_at_their_nominal_offset_by_default():
    cands = Candidates(np.array([[0.0, 0.0, 0.08]]), DOWN[None], np.zeros(1, int))
    back = backoffs(cands, SPEC, TABLE_PLANE)
    power = [t.index for t in SPEC.grasp_types if t.grip == "encompassing"]
    assert np.isnan(back[0, power]).all()  # their tips reach 10.6 cm: 8 cm is too low
    more = backoffs(cands, SPEC, TABLE_PLANE, options=PlacementOptions(max_backoff_encompassing=0.04))
    assert np.all((more[0, power] > 0.02) & (more[0, power] <= 0.04))


def test_placement_options_are_checked():
    with pytest.raises(InputError) as err:
        PlacementOptions(margin=-0.001).validated()
    assert err.value.field == "placement.margin"
    with pytest.raises(InputError) as err:
        DetectOptions(placement="deep").validated(SPEC)
    assert err.value.field == "placement"


def test_a_mesh_obstacle_places_the_hand_as_the_same_box_does():
    """A box declared as a box and as its 12-triangle surface: the same back-offs (the
    triangle path of the separating-axis intervals against the box path)."""
    rng = np.random.default_rng(3)
    k = 40
    rot = Rotation.random(k, random_state=7).as_matrix()
    rot[:, :, 2] *= np.where(rot[:, 2, 2] > 0, -1.0, 1.0)[:, None]
    rot[:, :, 1] = np.cross(rot[:, :, 2], rot[:, :, 0])
    cands = Candidates(rng.uniform([-0.1, -0.1, 0.0], [0.1, 0.1, 0.08], (k, 3)), rot, np.zeros(k, np.int64))
    c, h = np.array([0.09, 0.0, 0.1]), np.array([0.02, 0.15, 0.1])
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
    verts = c + signs * h
    faces = [[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1]]
    faces += [[2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]]
    box = [{"type": "box", "center": c.tolist(), "half_extents": h.tolist()}]
    mesh = [{"type": "mesh", "vertices": verts, "faces": faces}]
    a = backoffs(cands, SPEC, TABLE_PLANE, box)
    b = backoffs(cands, SPEC, TABLE_PLANE, mesh)
    free = backoffs(cands, SPEC, TABLE_PLANE)
    assert np.array_equal(np.isnan(a), np.isnan(b))
    assert np.allclose(a[~np.isnan(a)], b[~np.isnan(b)])
    assert not np.array_equal(np.isnan(a), np.isnan(free)) or not np.allclose(
        np.nan_to_num(a), np.nan_to_num(free)
    )
