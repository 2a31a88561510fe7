"""The organised-input fast path: depth images and organised clouds on their pixel grid.

One rendered frame (:func:`multigrasp.testing.scenes.render_frame`: noise, holes, flying
pixels, a mounting plate beside the table) sent as a depth PNG (through the service's real
decoder), as an organised cloud and as an unorganised one, scored by the shipped model.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from multigrasp import _kernels as _k
from multigrasp.cloud import NORMAL_RADIUS, assemble
from multigrasp.detect import DetectOptions, detect
from multigrasp.gripper import load_gripper
from multigrasp.organised import GridCloud, as_grid, grid_of, lattice, pixel_spacing, stride_for
from multigrasp.service.decoding import depth_points
from multigrasp.testing.scenes import Camera, frame_pose, render_frame

MODEL = Path(__file__).resolve().parents[2] / "models" / "default.pt"
# 640×480 at a 1280×720 camera's pixel pitch: the lattice keeps every 2nd pixel at 3 mm voxels
CAMERA = Camera(640, 480, 600.0, 600.0)


@pytest.fixture(scope="module")
def frame():
    return render_frame(CAMERA, seed=0)


@pytest.fixture(scope="module")
def encodings(frame):
    """The frame as the service receives it three ways."""
    png = depth_points(frame.png(), {"intrinsics": CAMERA.intrinsics()}, 0, "clouds[0].depth", None)
    return {"depth_png": png, "organised": frame.organised(), "unorganised": frame.points()}


@pytest.fixture(scope="module")
def scorer():
    from multigrasp.network import load_model

    return load_model(MODEL, load_gripper())


def test_a_grid_cloud_is_a_view_and_its_slices_are_plain_arrays():
    pts = np.arange(4 * 5 * 3, dtype=np.float32).reshape(20, 3)
    g = as_grid(pts, (4, 5))
    assert isinstance(g, GridCloud) and g.grid == (4, 5) and np.shares_memory(g, pts)
    assert grid_of(g) == (4, 5) and grid_of(g[::2]) is None and grid_of(g + 1) is None
    assert grid_of(pts.reshape(4, 5, 3)) == (4, 5) and grid_of(pts) is None
    with pytest.raises(ValueError, match="4×4 grid"):
        as_grid(pts, (4, 4))


def test_the_stride_keeps_the_lattice_no_coarser_than_the_voxels(frame):
    grid = frame.organised()
    spacing = pixel_spacing(grid)
    z = np.nanmedian(grid[..., 2])
    assert spacing == pytest.approx(z / CAMERA.fx, rel=0.35)  # the sideways pixel pitch, not the depth noise
    for voxel in (0.002, 0.003, 0.005):
        s = stride_for(grid, voxel)
        assert s >= 1 and s * spacing <= voxel and (s + 1) * spacing > voxel or s == 8
    assert stride_for(grid, 0.0) == 1
    assert stride_for(np.full((10, 10, 3), np.nan, np.float32), 0.003) == 1  # nothing to measure: every pixel


def test_the_lattice_reads_the_whole_frame_once_for_its_counts(frame, encodings):
    """The fast path transforms only the lattice but counts every invalid pixel of the frame,
    exactly as the unorganised path does."""
    org = encodings["organised"]
    world, index, invalid, _, stride = lattice(org.reshape(-1, 3), org.shape[:2], frame.pose, 0.003)
    flat = org.reshape(-1, 3)
    assert stride == 2 and invalid == int((~np.isfinite(flat[:, 2])).sum())
    rows, cols = np.divmod(index, CAMERA.width)
    assert np.all(rows % stride == 0) and np.all(cols % stride == 0)
    np.testing.assert_allclose(world, flat[index] @ frame.pose[:3, :3].T + frame.pose[:3, 3], atol=1e-6)
    fast = assemble([org], [frame.pose], table="auto")
    slow = assemble([encodings["unorganised"]], [frame.pose], table="auto")
    assert fast.counts["organised_clouds"] == 1 and "organised_clouds" not in slow.counts
    assert fast.counts["points_in"] == slow.counts["points_in"] == len(encodings["unorganised"])
    assert fast.counts["invalid_points"] == invalid
    np.testing.assert_allclose(fast.table_plane, slow.table_plane, atol=2e-3)


def test_an_organised_mask_follows_the_lattice(frame, encodings):
    org = encodings["organised"]
    mask = np.zeros(org.shape[:2], bool)
    mask[200:300, 250:400] = True  # a window of pixels: the target
    scene = assemble([org], [frame.pose], table="auto", masks=[mask])
    pix = org[mask]
    pix = pix[np.isfinite(pix[:, 2])] @ frame.pose[:3, :3].T + frame.pose[:3, 3]
    picked = scene.points[scene.target_mask]
    assert len(picked) > 10
    lo, hi = pix.min(axis=0) - 0.004, pix.max(axis=0) + 0.004
    assert np.all((picked >= lo) & (picked <= hi))


def test_depth_png_organised_and_unorganised_clouds_give_grasps_of_the_same_quality(frame, encodings, scorer):
    """Depth PNG and organised cloud: the same points, so the same grasps exactly. The
    unorganised cloud takes the other path (every point, radius normals): the same scene to
    within the table plane's fit, feasible counts within 5 %, and the same grasp types lead."""
    spec = load_gripper()
    out = {}
    for name, cloud in encodings.items():
        runs = []
        for seed in (0, 1, 2):
            opts = DetectOptions(
                seed=seed, num_candidates=400, max_retries=0, top_k=20, n_points=scorer.n_points
            )
            runs.append(detect([cloud], [frame.pose], opts, spec, scorer.score))
        out[name] = runs
    for a, b in zip(out["depth_png"], out["organised"]):
        assert a.counts == b.counts
        assert [(g.candidate_index, g.type_index, g.probability) for g in a.grasps] == [
            (g.candidate_index, g.type_index, g.probability) for g in b.grasps
        ]
    for a, b in zip(out["organised"], out["unorganised"]):
        assert abs(a.counts["after_voxel"] - b.counts["after_voxel"]) <= 0.01 * b.counts["after_voxel"]
    feas = {n: sum(r.counts["feasible_candidates"] for r in runs) for n, runs in out.items()}
    assert feas["organised"] > 0.2 * 1200  # the frame has grasps at all
    assert abs(feas["unorganised"] - feas["organised"]) <= 0.05 * feas["organised"]
    types = {n: Counter(g.type_name for r in runs for g in r.grasps) for n, runs in out.items()}
    lead = {n: {t for t, _ in c.most_common(2)} for n, c in types.items()}
    assert lead["organised"] == lead["unorganised"]
    assert types["organised"].most_common(1)[0][0] == types["unorganised"].most_common(1)[0][0]


@pytest.mark.parametrize("workspace", [None, ((-0.3, -0.25, -0.05), (0.3, 0.25, 0.4))])
def test_with_one_plane_both_paths_give_the_filters_the_same_scene(frame, encodings, workspace):
    """Given the same plane, an organised cloud and its unorganised copy give the same scene
    point for point: the lattice only finds the table; what survives it is read at every pixel,
    as the unorganised path reads it (a lattice alone keeps fewer voxels of surfaces seen at a
    grazing angle, and GEN then samples another mix of an object's sides and tops)."""
    plane = assemble([encodings["unorganised"]], [frame.pose], table="auto").table_plane
    fast = assemble([encodings["organised"]], [frame.pose], table=plane, workspace=workspace)
    slow = assemble([encodings["unorganised"]], [frame.pose], table=plane, workspace=workspace)
    skip = {"points_received", "invalid_points", "organised_clouds"}
    assert {k: v for k, v in fast.counts.items() if k not in skip} == {
        k: v for k, v in slow.counts.items() if k not in skip
    }
    assert np.array_equal(fast.points, slow.points) and np.array_equal(fast.camera_index, slow.camera_index)
    assert np.array_equal(fast.graspable, slow.graspable) if workspace is None else fast.graspable is None
    # each scene point's pixel is one of the points its voxel averaged
    flat = encodings["organised"].reshape(-1, 3).astype(np.float64)
    seen = flat[fast.pixel_index] @ frame.pose[:3, :3].T + frame.pose[:3, 3]
    assert np.all(np.abs(seen - fast.points) <= fast.voxel_size + 1e-9)


def _angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ok = (np.linalg.norm(a, axis=1) > 0) & (np.linalg.norm(b, axis=1) > 0)
    return np.degrees(np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", a[ok], b[ok])), 0.0, 1.0)))


def test_grid_normals_agree_with_the_radius_normals_and_face_the_camera(frame, encodings):
    """An organised scene's normals come from its pixel grid (the same 1 cm ball, read from the
    pixels around each point's own): close to the cell grid's radius normals on the same
    points, as often defined, and toward the camera."""
    scene = assemble([encodings["organised"]], [frame.pose], table="auto")
    assert scene.pixel_frames is not None and scene.pixel_index is not None
    idx = np.random.default_rng(0).choice(np.flatnonzero(scene.graspable), 3000, replace=False)
    grid = scene.normals_at(idx)
    sorted_pts, starts, dims, lo, cell, _ = scene._normal_grid()
    cams = scene.camera_positions[scene.camera_index[idx]]
    radius = _k.radius_normals(scene.points, sorted_pts, starts, dims, lo, cell, idx, NORMAL_RADIUS, cams)
    ang = _angles(grid, radius)
    assert np.median(ang) < 2.0 and np.percentile(ang, 90) < 6.0
    defined = np.linalg.norm(grid, axis=1) > 0
    assert defined.mean() > 0.97 and abs(defined.mean() - (np.linalg.norm(radius, axis=1) > 0).mean()) < 0.02
    assert np.allclose(np.linalg.norm(grid[defined], axis=1), 1.0)
    view = cams - scene.points[idx]
    assert np.all(np.einsum("ij,ij->i", grid[defined], view[defined]) >= 0)


def test_a_mixed_scene_takes_each_cameras_normals_from_its_own_layout(frame, encodings):
    """An organised camera beside an unorganised one: the first's points get grid normals, the
    second's exactly the radius normals it would get alone."""
    other = frame_pose(azimuth_deg=-60.0)
    second = render_frame(CAMERA, seed=0, pose=other).points()
    scene = assemble([encodings["organised"], second], [frame.pose, other], table="auto")
    assert scene.pixel_frames[0] is not None and scene.pixel_frames[1] is None
    assert np.all((scene.pixel_index >= 0) == (scene.camera_index == 0))
    idx = np.flatnonzero(scene.camera_index == 1)[::7]
    sorted_pts, starts, dims, lo, cell, _ = scene._normal_grid()
    cams = scene.camera_positions[scene.camera_index[idx]]
    want = _k.radius_normals(scene.points, sorted_pts, starts, dims, lo, cell, idx, NORMAL_RADIUS, cams)
    assert np.array_equal(scene.normals_at(idx), want)
    mine = np.flatnonzero(scene.camera_index == 0)[::7]
    cams = scene.camera_positions[scene.camera_index[mine]]
    radius = _k.radius_normals(scene.points, sorted_pts, starts, dims, lo, cell, mine, NORMAL_RADIUS, cams)
    grid = scene.normals_at(mine)
    assert not np.array_equal(grid, radius) and np.median(_angles(grid, radius)) < 2.0
