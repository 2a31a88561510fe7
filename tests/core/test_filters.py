"""Feasibility filters: cloud collision, points between the fingers, scene, approach."""

from __future__ import annotations

import numpy as np
import oracles
import pytest
from helpers.scenes import box_points, plane_patch, views
from multigrasp.cloud import assemble
from multigrasp.errors import InputError
from multigrasp.filters import (
    approach_ok,
    as_obstacles,
    cloud_collision,
    feasibility,
    points_between_fingers,
    scene_collision,
)
from multigrasp.gen import Candidates, generate
from multigrasp.gripper import load_gripper
from multigrasp.testing.scenes import DEFAULT_OBJECTS, TABLE_PLANE
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
N = SPEC.n_types
DOWN = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # columns x, y, z: approach straight down
INTO_WALL = np.array([[0.0, 0, 1], [0, -1, 0], [1, 0, 0]])  # approach +x, closing along world z


def _cands(positions, rotation):
    positions = np.atleast_2d(np.asarray(positions, float))
    return Candidates(
        positions, np.repeat(rotation[None], len(positions), 0), np.zeros(len(positions), np.int64)
    )


def _max_reach(i):
    """How far beyond c (along the approach) type i's open fingers reach."""
    return SPEC.collision_boxes(i).corners()[..., 2].max()


def test_a_candidate_pushed_into_a_wall_collides_and_one_far_away_does_not():
    wall = plane_patch(half=0.2, spacing=0.004)[:, [2, 0, 1]] + [0.0, 0.0, 0.2]  # the plane x = 0
    cands = _cands([[0.05, 0.0, 0.2], [-0.3, 0.0, 0.2]], INTO_WALL)
    hits = cloud_collision(wall, cands, SPEC)
    assert hits[0].all()  # 5 cm into the wall: every type's palm or fingers are inside it
    assert not hits[1].any()  # 30 cm in front of it: nothing touches
    assert np.all(points_between_fingers(wall, cands, SPEC)[1] == 0)


def test_a_small_box_between_open_fingers_passes_the_point_count_and_an_empty_gap_fails():
    box = box_points((0.0, 0.0, 0.015), (0.015, 0.015, 0.015), spacing=0.003)
    here = _cands([0.0, 0.0, 0.03], DOWN)
    between = points_between_fingers(box, here, SPEC)[0]
    assert np.all(between >= SPEC.min_points_between_fingers)
    assert not cloud_collision(box, here, SPEC).any()  # the 3 cm box fits between open fingers
    empty = points_between_fingers(box + [1.0, 0, 0], here, SPEC)[0]
    assert np.all(empty == 0)
    scene = assemble([box], [np.eye(4)], voxel_size=0)
    feas = feasibility(scene, here, SPEC)
    assert feas.enough_points.all()
    far = assemble([box + [1.0, 0, 0]], [np.eye(4)], voxel_size=0)
    assert not feasibility(far, here, SPEC).enough_points.any()


@pytest.mark.parametrize("method", ["analytic", "pybullet"])
def test_fingers_dipping_into_the_removed_table_are_rejected_and_5cm_higher_passes(method):
    for i in range(N):
        low = _max_reach(i) - 0.02  # candidate height where type i's fingertips go 2 cm into the table
        cands = _cands([[0.0, 0.0, low], [0.0, 0.0, low + 0.05]], DOWN)
        at_palm, on_approach = scene_collision(cands, SPEC, TABLE_PLANE, method=method, approach_step=0.01)
        assert at_palm[0, i] and on_approach[0, i], SPEC.type_names[i]
        assert not at_palm[1, i] and not on_approach[1, i], SPEC.type_names[i]
    # the cloud check alone cannot see it: the table was removed from the cloud
    box = box_points((0.0, 0.0, 0.015), (0.015, 0.015, 0.015))
    deep = _cands([0.0, 0.0, _max_reach(0) - 0.02], DOWN)
    assert not cloud_collision(box[box[:, 2] > 0.008], deep, SPEC)[0, 0]


def test_the_approach_from_the_pregrasp_is_checked_not_only_the_palm_pose():
    # a thin bar at z = 0 and a hand approaching straight down to just under it: the palm
    # pose is free, but the straight way from the pre-grasp pose goes through the bar
    bar = [{"type": "box", "center": [0.0, 0.0, 0.0], "half_extents": [0.3, 0.01, 0.005]}]
    for i in range(N):
        top = SPEC.palm_offsets[i] + SPEC.palm_size[2]  # the palm's back face, behind c
        cand = _cands([0.0, 0.0, -top - 0.02], DOWN)
        at_palm, on_app = scene_collision(cand, SPEC, None, bar)
        assert not at_palm[0, i] and on_app[0, i], SPEC.type_names[i]
        assert SPEC.pregrasp_distance > 0.03


def test_analytic_scene_check_agrees_with_pybullet():
    rng = np.random.default_rng(5)
    k = 24
    pos = rng.uniform([-0.15, -0.15, 0.0], [0.15, 0.15, 0.2], (k, 3))
    rot = Rotation.random(k, random_state=3).as_matrix()
    cands = Candidates(pos, rot, np.zeros(k, np.int64))
    obstacles = [
        {"type": "box", "center": [0.12, 0.0, 0.1], "half_extents": [0.01, 0.25, 0.1]},
        {
            "type": "box",
            "center": [-0.1, 0.1, 0.05],
            "half_extents": [0.03, 0.02, 0.05],
            "quaternion": [0, 0, 0.38, 0.92],
        },
    ]
    ref = scene_collision(cands, SPEC, TABLE_PLANE, obstacles, method="pybullet", approach_step=0.005)
    fast = scene_collision(cands, SPEC, TABLE_PLANE, obstacles, method="analytic")
    assert ref[0].sum() > 10 and (~ref[0]).sum() > 10  # both outcomes are exercised
    assert np.array_equal(ref[0], fast[0])  # palm pose: exact
    # along the approach PyBullet samples poses every 5 mm; the analytic sweep is exact:
    # PyBullet must lie between the analytic answers with ±3 mm margins, and agree almost always
    inner = scene_collision(cands, SPEC, TABLE_PLANE, obstacles, method="analytic", margin=0.003)[1]
    outer = scene_collision(cands, SPEC, TABLE_PLANE, obstacles, method="analytic", margin=-0.003)[1]
    assert np.all(inner <= ref[1]) and np.all(ref[1] <= outer)
    assert (ref[1] != fast[1]).mean() < 0.02


def test_mesh_obstacles_use_pybullet():
    # a triangle-mesh slab covering the workspace at z = 0.05, like a shelf
    v = np.array([[-1, -1, 0.05], [1, -1, 0.05], [1, 1, 0.05], [-1, 1, 0.05]], float)
    mesh = [{"type": "mesh", "vertices": v, "faces": [[0, 1, 2], [0, 2, 3]]}]
    cands = _cands([[0.0, 0.0, 0.0], [0.0, 0.0, 0.3]], DOWN)
    _, on_app = scene_collision(cands, SPEC, None, mesh)
    assert on_app[0].all() and not on_app[1].any()


def test_no_approach_from_below_the_table():
    up = DOWN * [1, -1, -1]  # approach +z: from below
    cands = Candidates(np.zeros((2, 3)), np.stack([DOWN, up]), np.zeros(2, np.int64))
    assert approach_ok(cands, TABLE_PLANE).tolist() == [True, False]
    assert approach_ok(cands, None).all()


def test_compiled_cloud_filters_match_the_oracle():
    clouds, poses = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)])
    scene = assemble(clouds, poses, table=TABLE_PLANE)
    cands = generate(scene, 60, seed=2)
    fast = feasibility(scene, cands, SPEC)
    collides, between = oracles.cloud_filters(scene.points, cands, SPEC)
    assert np.array_equal(fast.cloud_collision, collides)
    assert np.abs(fast.points_between - between).max() <= 1  # float rounding on box faces
    assert np.array_equal(fast.enough_points, between >= SPEC.min_points_between_fingers)
    assert 0 < fast.counts["after_scene"] < fast.counts["after_collision"] < fast.counts["generated"]


@pytest.mark.parametrize("seed", [0, 1])
def test_gripper_bits_match_the_oracle_on_random_inputs(seed):
    """Random points (a noisy box and a scatter) and randomly turned candidates near them:
    both outcomes of the collision test and a range of counts between the fingers."""
    rng = np.random.default_rng(seed)
    box = box_points((0.0, 0.0, 0.03), (0.02, 0.03, 0.03), spacing=0.004) + rng.normal(0, 0.001, (1, 3))
    points = np.concatenate([box, rng.uniform(-0.4, 0.4, (200, 3))])
    k = 80
    cands = Candidates(
        rng.uniform(-0.25, 0.25, (k, 3)),
        Rotation.random(k, random_state=seed).as_matrix(),
        np.zeros(k, np.int64),
    )
    collides, between = oracles.cloud_filters(points, cands, SPEC)
    assert np.array_equal(cloud_collision(points, cands, SPEC), collides)
    got = points_between_fingers(points, cands, SPEC)
    assert np.array_equal(got == -1, between == -1)
    assert np.abs(got - between).max() <= 1  # float rounding on box faces
    assert collides.any() and not collides.all() and (between > 0).any()


def test_feasibility_counts_are_a_funnel():
    clouds, poses = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6)])
    scene = assemble(clouds, poses, table=TABLE_PLANE)
    feas = feasibility(scene, generate(scene, 40, seed=0), SPEC)
    c = feas.counts
    assert c["generated"] == 40 * N and feas.mask.shape == (40, N)
    assert (
        c["generated"]
        >= c["after_collision"]
        >= c["after_point_count"]
        >= c["after_approach"]
        >= c["after_scene"]
    )
    assert c["after_scene"] == feas.mask.sum()


@pytest.mark.parametrize(
    "obstacles",
    [
        [{"type": "cone"}],
        [{"type": "box", "center": [0, 0], "half_extents": [1, 1, 1]}],
        [{"type": "box", "center": [0, 0, 0], "half_extents": [1, -1, 1]}],
        [{"type": "box", "center": [0, 0, 0], "half_extents": [1, 1, 1], "quaternion": [0, 0, 0, 0]}],
        [{"type": "mesh", "vertices": [[0, 0, 0]], "faces": [[0, 1, 2]]}],
    ],
)
def test_bad_obstacles_are_input_errors(obstacles):
    with pytest.raises(InputError) as err:
        as_obstacles(obstacles)
    assert err.value.field.startswith("obstacles[0]")


@pytest.mark.parametrize("seed", [0, 1])
def test_the_closing_sweep_at_the_palm_agrees_with_pybullet_on_random_poses(seed):
    """Random poses whose hands end near the table and a box: the whole closing hand at the
    palm pose, analytic against PyBullet, exactly; and the close rejects poses the open hand
    alone would pass (its fingertips dip 1.2 cm deeper mid-stroke)."""
    rng = np.random.default_rng(seed)
    k = 40
    rot = Rotation.random(k, random_state=seed + 10).as_matrix()
    rot[:, :, 2] *= np.where(rot[:, 2, 2] > 0, -1.0, 1.0)[:, None]  # approach from above
    rot[:, :, 1] = np.cross(rot[:, :, 2], rot[:, :, 0])
    types = rng.integers(0, N, k)
    reach = np.array([_max_reach(t) for t in types])
    pos = np.c_[rng.uniform(-0.1, 0.1, (k, 2)), reach * -rot[:, 2, 2] + rng.uniform(-0.01, 0.015, k)]
    cands = Candidates(pos, rot, np.zeros(k, np.int64))
    box = [{"type": "box", "center": [0.12, 0.0, 0.05], "half_extents": [0.02, 0.2, 0.05]}]
    ref = scene_collision(cands, SPEC, TABLE_PLANE, box, method="pybullet", approach_step=0.01)
    fast = scene_collision(cands, SPEC, TABLE_PLANE, box, method="analytic")
    assert np.array_equal(ref[0], fast[0])
    assert ref[0].any() and not ref[0].all()
    # the open hand at the palm pose alone (the old check) passes some of what the close rejects
    open_hit = np.stack([SPEC.collision_boxes(i).corners().reshape(-1, 3) for i in range(N)])
    lowest = (pos[:, None, None] + np.einsum("kij,nmj->knmi", rot, open_hit))[..., 2].min(axis=2)
    table_only = scene_collision(cands, SPEC, TABLE_PLANE, method="analytic")[0]
    assert (table_only & (lowest > 0.001)).any()
