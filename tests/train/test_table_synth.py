"""The support plane's points for training crops: synthesized from the plane and the sample's
cameras, on the plane, within the crops' reach, never under the object, what the service keeps
aside as the table on a real render, and in the crop only when the model asks for it."""

from __future__ import annotations

import numpy as np
import pytest
from helpers.cli import run_cli
from helpers.paths import FIXTURE_SHARD
from helpers.scenes import box_points, sim_box
from multigrasp.cloud import TABLE_THRESHOLD_M, assemble, look_at
from multigrasp.shards import load_shard, off_support_samples
from multigrasp.train.dataset import load_dataset
from multigrasp.train.table_synth import CROP_REACH_M, DepthCamera, synthesize_table
from scipy.spatial import cKDTree

BOX_CENTRE = np.array([0.0, 0.0, 0.02])
BOX_HALF = np.array([0.04, 0.03, 0.02])  # 8 × 6 × 4 cm on the table
EYES = [(0.45, -0.25, 0.4), (-0.2, -0.45, 0.45)]
NOISELESS = DepthCamera(axial_base=0.0, axial_quad=0.0, lateral_px=0.0, dropout=0.0)


def _box_cloud() -> np.ndarray:
    """The box's surface points as a shard holds them: the lowest 8 mm cut with the table."""
    pts = box_points(BOX_CENTRE, BOX_HALF)
    return pts[pts[:, 2] > TABLE_THRESHOLD_M]


def _hidden_by_box(points: np.ndarray, eye: np.ndarray, shrink: float) -> np.ndarray:
    """(M,) bool: the segment from each point to ``eye`` passes through the box shrunk by
    ``shrink`` on every side (slab test: an independent ray cast, not the module's buffer)."""
    lo, hi = BOX_CENTRE - BOX_HALF + shrink, BOX_CENTRE + BOX_HALF - shrink
    d = eye - points
    with np.errstate(divide="ignore", invalid="ignore"):
        t1, t2 = (lo - points) / d, (hi - points) / d
    t_near = np.nanmax(np.minimum(t1, t2), axis=1)
    t_far = np.nanmin(np.maximum(t1, t2), axis=1)
    return (t_near <= t_far) & (t_far > 0) & (t_near < 1)


@pytest.fixture(scope="module")
def box_scene():
    poses = np.array([look_at(np.array(e), BOX_CENTRE) for e in EYES])
    cloud = _box_cloud()
    centres = cloud[np.random.default_rng(0).choice(len(cloud), 6, replace=False)]
    return cloud, poses, centres


def test_synthesized_points_lie_on_the_plane_within_reach_of_a_candidate(box_scene):
    cloud, poses, centres = box_scene
    exact = synthesize_table(cloud, poses, centres, NOISELESS, seed=0)
    assert len(exact) > 5000
    assert np.abs(exact[:, 2]).max() < 1e-9  # noise-free cameras: exactly on z = 0
    reach = np.linalg.norm(exact[:, None, :] - centres[None], axis=2).min(axis=1)
    assert reach.max() < CROP_REACH_M + 0.003  # voxel centroids of pixels within reach
    noisy = synthesize_table(cloud, poses, centres, seed=0)  # the simulator's sensor noise
    assert np.abs(noisy[:, 2]).max() <= TABLE_THRESHOLD_M  # what assembly would call the table
    assert 0.0005 < np.abs(noisy[:, 2]).mean() < 0.003
    # seeded: the same seed gives the same points, another seed other points
    assert np.array_equal(noisy, synthesize_table(cloud, poses, centres, seed=0))
    assert not np.array_equal(noisy, synthesize_table(cloud, poses, centres, seed=1))


def test_no_synthesized_point_lies_under_the_object_or_in_its_shadow(box_scene):
    cloud, poses, centres = box_scene
    table = synthesize_table(cloud, poses, centres, NOISELESS, seed=0)
    foot = np.all(np.abs(table[:, :2] - BOX_CENTRE[:2]) < BOX_HALF[:2], axis=1)
    assert not foot.any()  # none under the object
    # each point is visible from at least one camera (the box shrunk by a voxel: the depth
    # buffer's discs reach about that far past the object's points)
    hidden = np.all([_hidden_by_box(table, p[:3, 3], 0.003) for p in poses], axis=0)
    assert not hidden.any()
    # and not by leaving out more than the shadow: the plane a camera sees past the box grown
    # by 1 cm is covered to within 4.5 mm
    gx, gy = np.meshgrid(np.arange(-0.15, 0.15, 0.002), np.arange(-0.15, 0.15, 0.002))
    plane = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    grown = 0.01
    seen = ~np.all([_hidden_by_box(plane, p[:3, 3], -grown) for p in poses], axis=0)
    seen &= ~np.all(np.abs(plane[:, :2] - BOX_CENTRE[:2]) < BOX_HALF[:2] + grown, axis=1)
    shadowed = np.all([_hidden_by_box(plane, p[:3, 3], 0.0) for p in poses], axis=0)
    assert shadowed.sum() > 500  # the views do leave a shadow to get right
    gap = cKDTree(table[:, :2]).query(plane[seen, :2])[0]
    assert (gap < 0.0045).mean() > 0.995


def test_synthesized_points_match_the_services_table_points_on_a_render():
    """The same views, assembled as the service assembles them (its table inliers, voxelised:
    ``SceneCloud.table_points``), beside the points synthesized from its cloud and cameras."""
    from multigrasp.sim import camera  # PyBullet: heavy
    from multigrasp.sim.world import SimParams, add_plane, connect

    p = connect(SimParams(), render=True)
    try:
        add_plane(p)
        sim_box(p, BOX_HALF, BOX_CENTRE)
        sim_box(p, (0.05, 0.01, 0.006), (-0.02, 0.09, 0.006))  # a flat one, below the table cut
        rng = np.random.default_rng(3)
        poses = camera.view_pair(BOX_CENTRE, rng)
        clouds = []
        for pose in poses:
            depth, _ = camera.render_depth(p, pose)
            clouds.append(camera.depth_to_points(camera.add_noise(depth, rng), np.eye(4)))
    finally:
        p.disconnect()
    scene = assemble(clouds, poses, table=(0.0, 0.0, 1.0, 0.0), voxel_size=0.003)
    centres = scene.points[rng.choice(len(scene.points), 8, replace=False)]
    made = synthesize_table(scene.points, np.array(poses), centres, seed=0)

    def near(q: np.ndarray) -> np.ndarray:
        return q[np.linalg.norm(q[:, None, :] - centres[None], axis=2).min(axis=1) < 0.15]

    serve, made = near(scene.table_points), near(made)
    assert 0.85 < len(made) / len(serve) < 1.15  # the same density: voxels of noisy pixels
    assert abs(np.std(made[:, 2]) - np.std(serve[:, 2])) < 0.0006
    # the same holes: few of either set's points lack a counterpart within 4.5 mm
    assert (cKDTree(made[:, :2]).query(serve[:, :2])[0] > 0.0045).mean() < 0.04
    assert (cKDTree(serve[:, :2]).query(made[:, :2])[0] > 0.0045).mean() < 0.01


def _world_heights(ds, shard: str) -> np.ndarray:
    """Rows × points: each crop point's height above the table, from the shard's candidate
    frames (rows rebuilt as the dataset keeps them; checked against its labels)."""
    d = load_shard(shard)
    labels = d["labels"].copy()
    labels[d["cand_collided"].astype(bool)] = -1
    off = off_support_samples(d["points"], d["point_offsets"])[d["cand_sample"]]
    keep = (labels >= 0).any(1) & ~off
    assert np.array_equal(labels[keep], ds.labels)
    pos, rot = d["cand_positions"][keep].astype(np.float64), d["cand_rotations"][keep].astype(np.float64)
    return pos[:, None, 2] + np.einsum("kj,knj->kn", rot[:, 2, :], ds.crops.astype(np.float64))


def test_a_training_crop_holds_synthesized_table_points_only_when_the_model_asks(tmp_path):
    free = load_dataset(FIXTURE_SHARD, 256, cache_dir=tmp_path, progress=False)
    table = load_dataset(FIXTURE_SHARD, 256, cache_dir=tmp_path, progress=False, table_in_crop=True)
    assert np.array_equal(free.labels, table.labels) and np.array_equal(free.sample, table.sample)
    h_free, h_table = _world_heights(free, FIXTURE_SHARD), _world_heights(table, FIXTURE_SHARD)
    # the shards' points start above the table threshold: nothing on the plane without the table
    assert (np.abs(h_free) < 0.005).sum() == 0
    on_plane = (np.abs(h_table) < TABLE_THRESHOLD_M).mean(axis=1)
    assert (on_plane > 0).mean() > 0.9 and on_plane.mean() > 0.2
    # a second load reads the cache: the same crops
    again = load_dataset(FIXTURE_SHARD, 256, cache_dir=tmp_path, progress=False, table_in_crop=True)
    assert np.array_equal(again.crops, table.crops)


def test_a_model_trained_with_the_table_in_its_crops_says_so_and_resumes_only_its_own_run(tmp_path):
    """``TrainOptions.table_in_crop`` (``multigrasp train --table-in-crop``): the model's config
    records it, so the service crops the table for it; a table-free run beside it with the same
    data and output name never resumes from its checkpoint."""
    from multigrasp.network import load_model  # torch: heavy
    from multigrasp.train.trainer import TrainOptions, train

    out = tmp_path / "m.pt"
    common = {"data": str(FIXTURE_SHARD), "out": str(out), "epochs": 1, "split": "random"}
    common |= {"cache_dir": str(tmp_path / "c"), "progress": False, "threads": 1}
    card = train(TrainOptions(**common, table_in_crop=True, gripper="robotiq_3f"))
    assert card["config"]["table_in_crop"] is True
    assert load_model(out).card["config"]["table_in_crop"] is True
    free = train(TrainOptions(**(common | {"epochs": 2})))  # a resume would start at epoch 1 of 2
    assert free["config"]["table_in_crop"] is False and len(free["history"]) == 2
    assert free["history"][0] != card["history"][0]


def test_the_train_command_takes_the_table_and_evaluate_crops_as_the_model_was_trained(tmp_path):
    from multigrasp.network import load_model  # torch: heavy

    out = tmp_path / "cli.pt"
    env = {"MULTIGRASP_CACHE_DIR": str(tmp_path / "cache")}
    args = ["--data", str(FIXTURE_SHARD), "--out", str(out), "--epochs", "1", "--split", "random"]
    res = run_cli("train", *args, "--threads", "1", "--table-in-crop", "--gripper", "robotiq_3f", env=env)
    assert res.returncode == 0, res.stderr
    assert load_model(out).card["config"]["table_in_crop"] is True
    res = run_cli("evaluate", str(out), "--data", str(FIXTURE_SHARD), "--split", "random", env=env)
    assert res.returncode == 0, res.stderr
    cached = sorted(p.name for p in (tmp_path / "cache" / "crop-cache").glob("*.npz"))
    assert len(cached) == 1 and "-table" in cached[0]  # both crops with the table, from one cache
    res = run_cli("train", *args, "--gripper", "no_such_hand", env=env)
    assert res.returncode == 2 and "no_such_hand" in res.stderr and "Traceback" not in res.stderr
