"""TF: known points land at known gripper-frame coordinates; the crop is exact."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import oracles
from helpers.scenes import views
from multigrasp.cloud import assemble
from multigrasp.detect import DetectOptions, propose
from multigrasp.encode import CROP_BOX, crop, crop_points
from multigrasp.gen import Candidates, generate
from multigrasp.gripper import load_gripper
from multigrasp.testing.scenes import DEFAULT_OBJECTS, TABLE_PLANE
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

C = np.array([0.3, -0.2, 0.1])
R = Rotation.from_euler("zyx", [0.7, -0.4, 1.9]).as_matrix()


def _one(c=C, r=R):
    return Candidates(c[None], r[None], np.zeros(1, np.int64))


def _sorted(a):
    return a[np.lexsort(a.T[::-1])]


def _both(points, cands, n, seed=0):
    """The compiled crop and its numpy oracle: they must be identical."""
    fast = crop(points, cands, n_points=n, seed=seed)
    ref = oracles.crop(points, cands, n, seed=seed)
    assert np.array_equal(fast[1], ref[1])
    assert np.allclose(fast[0], ref[0], atol=1e-6)
    return fast


def test_known_points_map_to_known_gripper_coordinates_and_the_crop_is_exact():
    local = np.array(
        [
            [0.0, 0.0, 0.0],
            [0.05, -0.03, 0.1],
            [-0.0895, 0.0755, -0.0845],
            [0.0895, -0.0755, 0.1545],  # inside
            [0.0905, 0.0, 0.0],
            [0.0, -0.0765, 0.0],
            [0.0, 0.0, -0.0855],
            [0.0, 0.0, 0.1555],  # just outside
            [0.5, 0.5, 0.5],
        ]
    )
    world = C + local @ R.T  # p = c + R q
    crops, valid = _both(world, _one(), n=4)
    assert valid.tolist() == [True] and crops.dtype == np.float32 and crops.shape == (1, 4, 3)
    assert np.allclose(_sorted(crops[0]), _sorted(local[:4]), atol=1e-6)
    # all cropped points respect the box strictly
    lo, hi = CROP_BOX
    assert np.all((crops[0] > lo) & (crops[0] < hi))


def test_fewer_points_are_repeated_and_more_are_subsampled_without_repeats():
    rng = np.random.default_rng(0)
    local = rng.uniform(CROP_BOX[0] * 0.99, CROP_BOX[1] * 0.99, (300, 3))
    world = C + local @ R.T
    few, _ = _both(world[:7], _one(), n=64)
    assert len(np.unique(few[0], axis=0)) == 7  # every point, repeated
    many, _ = _both(world, _one(), n=128)
    assert len(np.unique(many[0], axis=0)) == 128  # no point twice
    assert cKDTree(local).query(many[0])[0].max() < 1e-6  # each one a real point, in its frame
    a, _ = crop(world, _one(), n_points=128, seed=3)
    b, _ = crop(world, _one(), n_points=128, seed=3)
    assert np.array_equal(a, b)


def test_an_empty_crop_is_invalid_not_an_error():
    far = C + np.array([[1.0, 1.0, 1.0]])
    crops, valid = _both(far, _one(), n=16)
    assert valid.tolist() == [False] and not crops.any()
    crops, valid = crop(np.zeros((0, 3)), _one(), n_points=16)
    assert valid.tolist() == [False]


def test_crops_of_a_scene_for_many_candidates():
    clouds, poses = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)])
    scene = assemble(clouds, poses, table=TABLE_PLANE)
    cands = generate(scene, 50, seed=1)
    crops, valid = _both(scene.points, cands, n=256, seed=4)
    assert crops.shape == (50, 256, 3) and valid.all()
    # the candidate point itself is at the origin of its frame: the crop holds points near it
    assert np.all(np.linalg.norm(crops, axis=2).min(axis=1) < 0.01)


def test_crop_resample_matches_its_oracle_on_random_inputs():
    """Random candidates around a random cloud: crops with fewer and more points than N, and
    empty ones, point for point as the numpy reference."""
    rng = np.random.default_rng(7)
    points = rng.uniform(-0.25, 0.25, (6000, 3))
    k = 60
    cands = Candidates(
        rng.uniform(-0.45, 0.45, (k, 3)),
        Rotation.random(k, random_state=7).as_matrix(),
        np.zeros(k, np.int64),
    )
    crops, valid = _both(points, cands, n=128, seed=5)
    local = np.einsum("knj,kji->kni", points[None] - cands.positions[:, None], cands.rotations)
    inside = np.all((local > CROP_BOX[0]) & (local < CROP_BOX[1]), axis=2).sum(axis=1)
    assert (inside == 0).any() and ((0 < inside) & (inside < 128)).any() and (inside > 128).any()
    assert np.array_equal(valid, inside > 0)
    assert np.all((crops[valid] > CROP_BOX[0]) & (crops[valid] < CROP_BOX[1]))


def test_the_crop_holds_the_table_when_the_table_is_known_and_the_model_asks_for_it(tmp_path):
    from multigrasp.network import build_model, load_model, resolve_config, save_model  # torch: heavy

    spec = load_gripper()
    clouds, poses = views(DEFAULT_OBJECTS, [(0.4, -0.6, 0.6), (-0.4, -0.6, 0.6)])
    opts = {"num_candidates": 60, "table": TABLE_PLANE, "max_retries": 0}
    free = propose(clouds, poses, DetectOptions(**opts), spec)
    table = propose(clouds, poses, DetectOptions(**opts, table_in_crop=True), spec)
    assert len(table.scene.table_points) > 100  # the plane's inliers, kept aside by assembly
    assert np.array_equal(free.crop_index, table.crop_index)  # same candidates, other crops

    def on_table(prop) -> float:  # share of crop points within 2 mm of the table plane
        c = prop.candidates.positions[prop.crop_index]
        r = prop.candidates.rotations[prop.crop_index]
        world = c[:, None] + np.einsum("kij,knj->kni", r, prop.crops.astype(np.float64))
        return float((np.abs(world @ TABLE_PLANE[:3] + TABLE_PLANE[3]) < 0.002).mean())

    assert on_table(free) == 0.0 and on_table(table) > 0.05
    assert len(crop_points(free.scene, False)) == len(free.scene.points)
    # the property is the model's: recorded in its config, False for the table-free default
    for flag in (False, True):
        path = tmp_path / f"m{flag}.pt"
        config = replace(resolve_config("compact"), table_in_crop=flag)
        model = build_model(config, spec.n_types)
        save_model(path, model, type_names=spec.type_names, gripper_name=spec.name, gripper_hash=spec.hash)
        assert load_model(path, spec).card["config"]["table_in_crop"] is flag
