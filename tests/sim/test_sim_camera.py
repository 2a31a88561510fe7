"""Rendered depth → points: on the object's surface, a plane stays a plane, noise is bounded."""

from __future__ import annotations

import numpy as np
import pytest
from helpers.scenes import sim_box
from multigrasp.sim import camera
from multigrasp.sim.world import SimParams, add_plane, connect

CENTRE = np.array([0.03, -0.02, 0.04])
HALF = np.array([0.04, 0.03, 0.04])  # an 8 × 6 × 8 cm box resting on the plane


@pytest.fixture(scope="module")
def scene():
    p = connect(SimParams(), render=True)
    plane = add_plane(p)
    box = sim_box(p, HALF, CENTRE)
    yield p, plane, box
    p.disconnect()


def _box_distance(points: np.ndarray) -> np.ndarray:
    """Unsigned distance of points to the surface of the axis-aligned box."""
    q = np.abs(points - CENTRE) - HALF
    outside = np.linalg.norm(np.maximum(q, 0), axis=1)
    inside = np.minimum(q.max(axis=1), 0)
    return np.abs(outside + inside)


def _view(p, eye):
    pose = camera.look_at(np.array(eye), CENTRE)
    depth, seg = camera.render_depth(p, pose)
    return pose, depth, seg


def test_egl_renderer_loads_headless(scene):
    p, _, _ = scene
    assert camera.enable_egl(p)  # the CPU (llvmpipe) EGL path this machine has


def test_noise_free_points_lie_on_the_object_surface(scene):
    p, _, box = scene
    for eye in [(0.5, -0.3, 0.45), (-0.3, -0.5, 0.5)]:
        pose, depth, seg = _view(p, eye)
        pts = camera.depth_to_points(depth, pose, mask=seg == box)
        assert len(pts) > 2000
        assert np.percentile(_box_distance(pts), 99) < 0.002
        assert _box_distance(pts).max() < 0.005


def test_plane_is_a_plane(scene):
    p, plane, _ = scene
    pose, depth, seg = _view(p, (0.5, -0.3, 0.45))
    pts = camera.depth_to_points(depth, pose, mask=seg == plane)
    assert len(pts) > 50_000
    assert np.abs(pts[:, 2]).max() < 1e-3
    noisy = camera.depth_to_points(camera.add_noise(depth, np.random.default_rng(0)), pose, mask=seg == plane)
    # least-squares plane through the noisy points: normal ≈ +z, residual a few mm
    centred = noisy - noisy.mean(0)
    normal = np.linalg.svd(centred[::10], full_matrices=False)[2][-1]
    assert abs(abs(normal[2]) - 1) < 1e-3
    assert np.std(centred @ normal) < 0.004


def test_noise_is_realistic_not_destructive(scene):
    p, _, box = scene
    pose, depth, seg = _view(p, (0.5, -0.3, 0.45))
    noisy = camera.add_noise(depth, np.random.default_rng(1))
    obj = seg == box
    kept = (noisy > 0) & obj
    assert 0.85 < kept.sum() / obj.sum() < 0.995  # dropout, mostly at edges
    pts = camera.depth_to_points(noisy, pose, mask=obj)
    d = _box_distance(pts)
    assert 0.0005 < np.median(d) < 0.004


def test_noise_is_seeded(scene):
    p, _, _ = scene
    _, depth, _ = _view(p, (0.5, -0.3, 0.45))
    a = camera.add_noise(depth, np.random.default_rng(5))
    b = camera.add_noise(depth, np.random.default_rng(5))
    np.testing.assert_array_equal(a, b)


def test_view_pair_is_54_degrees_apart_in_azimuth():
    poses = camera.view_pair(CENTRE, np.random.default_rng(3))
    d = [pose[:3, 3] - CENTRE for pose in poses]
    az = [np.arctan2(v[1], v[0]) for v in d]
    assert np.rad2deg((az[1] - az[0]) % (2 * np.pi)) == pytest.approx(54.0, abs=1e-6)
    for pose in poses:  # optical axis points at the target
        ray = CENTRE - pose[:3, 3]
        assert np.dot(ray / np.linalg.norm(ray), pose[:3, 2]) == pytest.approx(1.0, abs=1e-9)


def test_table_scene_is_what_a_robot_sends():
    from multigrasp.cloud import assemble
    from multigrasp.sim.scenes import render_table_scene

    scene = render_table_scene(seed=1, n_objects=3, max_points_per_view=40_000)
    assert sorted(scene) == ["camera_pose_0", "camera_pose_1", "points_0", "points_1"]
    clouds = [scene["points_0"], scene["points_1"]]
    poses = [scene["camera_pose_0"], scene["camera_pose_1"]]
    for cloud, pose in zip(clouds, poses):
        assert cloud.dtype == np.float32 and cloud.shape[1] == 3
        assert np.all(cloud[:, 2] > 0)  # camera frame: in front of the camera
        world = cloud @ pose[:3, :3].T + pose[:3, 3]
        assert np.percentile(world[:, 2], 1) > -0.01  # nothing below the table
    merged = assemble(clouds, poses, table="auto")
    assert abs(merged.table_plane[2]) > 0.999 and len(merged.points) > 1000  # table found, objects left
