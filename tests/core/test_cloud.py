"""Cloud assembly and scene files: merging, cropping, table removal, bad input."""

from __future__ import annotations

import numpy as np
import oracles
import pytest
from helpers.scenes import view, views
from multigrasp import _kernels
from multigrasp.cloud import (
    NORMAL_RADIUS,
    TABLE_THRESHOLD_M,
    SceneCloud,
    assemble,
    pose_to_matrix,
    valid_rows,
    voxel_downsample,
)
from multigrasp.cloud_io import (
    load_scene,
    read_npy_bytes,
    read_npz_bytes,
    read_pcd_bytes,
    read_ply_bytes,
    write_pcd,
    write_ply,
)
from multigrasp.errors import InputError
from multigrasp.testing.scenes import Box, Sphere
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

SPHERE = Sphere((0.0, 0.0, 0.06), 0.06)
EYES = [(0.45, -0.35, 0.45), (-0.45, -0.35, 0.45)]


def test_two_cameras_merge_into_one_consistent_cloud():
    clouds, poses = views([SPHERE], EYES, table=False)
    scene = assemble(clouds, poses, voxel_size=0.0)
    # every merged point lies on the sphere, whichever camera saw it
    r = np.linalg.norm(scene.points - SPHERE.center, axis=1)
    assert np.abs(r - SPHERE.radius).max() < 1e-6
    assert set(np.unique(scene.camera_index)) == {0, 1}
    # where the views overlap, each camera's points have a near neighbour from the other
    a, b = scene.points[scene.camera_index == 0], scene.points[scene.camera_index == 1]
    d, _ = cKDTree(b).query(a)
    normal = (a - SPHERE.center) / SPHERE.radius
    facing = [
        np.einsum(
            "ij,ij->i", normal, (np.asarray(e) - a) / np.linalg.norm(np.asarray(e) - a, axis=1, keepdims=True)
        )
        for e in EYES
    ]
    overlap = (facing[0] > 0.3) & (facing[1] > 0.3)  # the part both cameras face
    assert overlap.sum() > 100 and np.percentile(d[overlap], 95) < 0.004
    # the camera index survives voxelisation and points at a camera that can see the point
    vox = assemble(clouds, poses, voxel_size=0.004)
    normal = (vox.points - SPHERE.center) / SPHERE.radius
    to_cam = vox.camera_positions[vox.camera_index] - vox.points
    assert np.all(np.einsum("ij,ij->i", normal, to_cam) > 0)
    assert vox.counts["after_voxel"] < vox.counts["after_table"] == vox.counts["points_in"]


def test_known_plane_and_ransac_remove_the_table_and_keep_the_box():
    box = Box((0.0, 0.0, 0.03), (0.03, 0.03, 0.03))
    clouds, poses = views([box], EYES, noise=0.0005)
    for table in [(0, 0, 1, 0), (0, 0, -2, 0), "auto"]:
        scene = assemble(clouds, poses, table=table, workspace=((-0.3, -0.3, -0.1), (0.3, 0.3, 0.3)))
        assert scene.table_plane is not None
        assert np.allclose(scene.table_plane, [0, 0, 1, 0], atol=2e-3)  # unit normal toward the cameras
        assert scene.points[:, 2].min() > 0.005  # nothing of the table is left
        assert scene.counts["after_table"] < scene.counts["after_workspace"] / 3
        # the box is still there: its top face and the two visible sides
        on_box = np.all(np.abs(scene.points - box.center) <= np.array(box.half) + 0.002, axis=1)
        assert on_box.mean() > 0.99 and (scene.points[:, 2] > 0.055).sum() > 50


def test_workspace_crop_and_voxel_grid():
    clouds, poses = views([SPHERE], EYES)
    ws = ((-0.05, -0.2, -0.1), (0.2, 0.2, 0.3))
    scene = assemble(clouds, poses, workspace=ws, voxel_size=0.005)
    assert np.all((scene.points >= np.array(ws[0])) & (scene.points <= np.array(ws[1])))
    # at most one point per 5 mm voxel: centroids are at least ~0 apart and well spread
    d, _ = cKDTree(scene.points).query(scene.points, k=2)
    assert np.median(d[:, 1]) > 0.003
    (pts,) = voxel_downsample(np.array([[0.0, 0, 0], [0.001, 0, 0], [0.01, 0, 0]]), 0.005)
    assert len(pts) == 2 and np.allclose(pts[0], [0.0005, 0, 0])


def test_assembly_matches_the_oracles():
    """``assemble``'s compiled merge (transform, crop, table) and voxel grid against the numpy
    references, step by step."""
    clouds, poses = views([SPHERE, Box((0.15, 0.1, 0.02), (0.02, 0.04, 0.02))], EYES, noise=0.001)
    masks = [c[:, 0] > 0 for c in clouds]
    ws = np.array([(-0.25, -0.25, -0.1), (0.25, 0.25, 0.3)])
    plane = np.array([0.0, 0, 1, 0])
    fast = assemble(clouds, poses, table=plane, workspace=ws, masks=masks)
    parts, cams, kept, n_box, inliers = [], [], [], 0, []
    for i, (c, p) in enumerate(zip(clouds, poses)):
        valid = valid_rows(c)
        c, m = (c, masks[i]) if valid is None else (c[valid], masks[i][valid])
        pts, keep, inside, _, table = oracles.transform_filter(
            c, p[:3, :3], p[:3, 3], ws[0], ws[1], True, plane, TABLE_THRESHOLD_M, True
        )
        inliers.append(table)
        parts.append(pts)
        cams.append(np.full(len(pts), i, np.int16))
        kept.append(m[keep])
        n_box += inside
    world = np.concatenate(parts)
    assert fast.counts["after_workspace"] == n_box and fast.counts["after_table"] == len(world)
    points, cam, mask = oracles.voxel_downsample(world, 0.003, np.concatenate(cams), np.concatenate(kept))
    assert np.allclose(fast.points, points, atol=1e-12)
    assert np.array_equal(fast.camera_index, cam)
    assert np.array_equal(fast.target_mask, mask) and 0 < fast.target_mask.sum() < len(fast)
    table = np.concatenate(inliers)
    table = oracles.voxel_downsample(table, 0.003, np.zeros(len(table), np.int64))[0]
    assert len(table) > 100 and np.allclose(fast.table_points, table, atol=1e-12)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_transform_filter_matches_its_oracle(seed):
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-0.5, 0.5, (5000, 3))
    rot = Rotation.random(random_state=seed).as_matrix()
    trans = rng.uniform(-0.2, 0.2, 3)
    lo, hi = np.array([-0.3, -0.25, -0.2]), np.array([0.25, 0.3, 0.35])
    plane = np.r_[rng.normal(size=3), 0.05]
    plane[:3] /= np.linalg.norm(plane[:3])
    for use_box in (True, False):
        for use_plane in (True, False):
            got = _kernels.transform_filter(pts, rot, trans, lo, hi, use_box, plane, 0.01, use_plane)
            ref = oracles.transform_filter(pts, rot, trans, lo, hi, use_box, plane, 0.01, use_plane)
            assert np.array_equal(got[1], ref[1]) and got[2] == ref[2] and got[3] == ref[3]
            assert np.allclose(got[0], ref[0], atol=1e-12) and np.allclose(got[4], ref[4], atol=1e-12)
            assert len(got[4]) > 0 or not use_plane
            assert 0 < got[1].sum() < len(pts) or not (use_box or use_plane)


@pytest.mark.parametrize("seed", [0, 1])
def test_voxel_hash_matches_the_sorting_oracle(seed):
    rng = np.random.default_rng(seed)
    pts = rng.uniform(-0.1, 0.1, (20000, 3))
    cam = rng.integers(0, 3, len(pts)).astype(np.int16)
    mask = rng.random(len(pts)) < 0.1
    got = voxel_downsample(pts, 0.004, cam, mask)
    ref = oracles.voxel_downsample(pts, 0.004, cam, mask)
    assert len(got[0]) == len(ref[0]) < len(pts)
    assert np.allclose(got[0], ref[0], atol=1e-12)
    assert np.array_equal(got[1], ref[1]) and np.array_equal(got[2], ref[2])
    only_cam = voxel_downsample(pts, 0.004, cam)
    assert np.array_equal(only_cam[1], oracles.voxel_downsample(pts, 0.004, cam)[1])


@pytest.mark.parametrize("seed", [0, 1])
def test_grid_knn_and_radius_normals_match_their_oracles(seed):
    """GEN's neighbour query and the PCA normals on a random cloud: a noisy surface (defined
    normals) plus scattered points (sparse neighbourhoods), against scipy."""
    rng = np.random.default_rng(seed)
    surface = rng.uniform(-0.05, 0.05, (3000, 3)) * [1, 1, 0] + rng.normal(0, 0.0005, (3000, 3))
    pts = np.concatenate([surface, rng.uniform(-0.06, 0.06, (1000, 3))])
    cams = np.array([[0.0, 0.0, 0.5], [0.3, 0.0, 0.3]])
    scene = SceneCloud(pts, rng.integers(0, 2, len(pts)), cams, None, {})
    idx = rng.choice(len(pts), 500, replace=False)
    dist, nn = scene.neighbours(idx, 24, 0.008)
    ref_dist, ref_nn = oracles.grid_knn(pts, idx, 24, 0.008)
    assert np.array_equal(nn, ref_nn) and np.isinf(dist).any() and np.isfinite(dist).any()
    assert np.allclose(dist, ref_dist, atol=1e-12)
    normals = scene.normals_at(idx)
    ref = oracles.radius_normals(pts, idx, NORMAL_RADIUS, cams[scene.camera_index[idx]])
    assert np.allclose(normals, ref, atol=1e-6)
    assert 0.5 < (np.linalg.norm(normals, axis=1) > 0).mean() < 1


def test_pose_forms_agree():
    rot = Rotation.from_euler("xyz", [0.3, -0.2, 1.1])
    m = pose_to_matrix([0.1, 0.2, 0.3], rot.as_quat())
    assert np.allclose(m[:3, :3], rot.as_matrix()) and np.allclose(m[:3, 3], [0.1, 0.2, 0.3])
    cloud, pose = view([SPHERE], EYES[0], table=False)
    quat = Rotation.from_matrix(pose[:3, :3]).as_quat()
    a = assemble([cloud], [pose], voxel_size=0)
    b = assemble([cloud], [(pose[:3, 3], quat)], voxel_size=0)
    c = assemble([cloud], [{"position": pose[:3, 3], "quaternion": 2 * quat}], voxel_size=0)  # normalised
    assert np.allclose(a.points, b.points) and np.allclose(a.points, c.points)


GOOD = np.random.default_rng(0).uniform(-0.1, 0.1, (50, 3))


@pytest.mark.parametrize(
    ("clouds", "poses", "field"),
    [
        ([], [], "clouds"),
        ([np.zeros((0, 3))], [np.eye(4)], "clouds[0].points"),
        ([GOOD[:, :2]], [np.eye(4)], "clouds[0].points"),
        ([np.array([["a", "b", "c"]])], [np.eye(4)], "clouds[0].points"),
        (
            [np.full((5, 3), np.nan)],
            [np.eye(4)],
            "clouds[0].points",
        ),  # no valid point (some invalid ones are dropped)
        ([GOOD, np.array([[0, np.inf, 0], [0.0, 0.0, 0.0]])], [np.eye(4), np.eye(4)], "clouds[1].points"),
        ([GOOD * 1000], [np.eye(4)], "clouds[0].points"),  # millimetres
        ([GOOD, GOOD], [np.eye(4)], "camera_poses"),
        ([GOOD], [np.diag([2.0, 2, 2, 1])], "clouds[0].camera_pose"),  # scale is not a rotation
        ([GOOD], [np.diag([1.0, 1, -1, 1])], "clouds[0].camera_pose"),  # mirror
        ([GOOD], [np.ones((3, 3))], "clouds[0].camera_pose"),
        ([GOOD], [([0, 0, 0], [0, 0, 0, 0])], "clouds[0].camera_pose.quaternion"),
        ([GOOD], [([0, 0, np.nan], [0, 0, 0, 1])], "clouds[0].camera_pose.position"),
    ],
)
def test_bad_input_names_the_field(clouds, poses, field):
    with pytest.raises(InputError) as err:
        assemble(clouds, poses)
    assert err.value.field == field
    assert isinstance(err.value, ValueError) and len(err.value.message) > 10


def test_millimetre_cloud_says_how_to_fix_it():
    with pytest.raises(InputError, match="divide by 1000"):
        assemble([GOOD * 1000], [np.eye(4)])


def test_bad_table_workspace_and_voxel():
    for kw, field in [
        ({"table": "floor"}, "table"),
        ({"table": (0, 0, 0, 1)}, "table"),
        ({"workspace": ((0, 0, 0), (-1, 1, 1))}, "workspace"),
        ({"voxel_size": -1}, "voxel_size"),
    ]:
        with pytest.raises(InputError) as err:
            assemble([GOOD], [np.eye(4)], **kw)
        assert err.value.field == field


# ---- scene files -------------------------------------------------------------------------
def test_scene_files_round_trip(tmp_path):
    clouds, poses = views([SPHERE], EYES)
    pts = clouds[0].astype(np.float32).astype(np.float64)
    write_ply(tmp_path / "a.ply", pts)
    write_pcd(tmp_path / "b.pcd", pts, binary=True)
    write_pcd(tmp_path / "c.pcd", pts[:500], binary=False)
    np.save(tmp_path / "d.npy", pts)
    np.savez(
        tmp_path / "e.npz",
        points_0=clouds[0],
        points_1=clouds[1],
        camera_pose_0=poses[0],
        camera_pose_1=poses[1],
    )
    np.savez(tmp_path / "f.npz", points=clouds[0], camera_poses=poses[0][None])
    for name in ("a.ply", "b.pcd", "d.npy"):
        got, got_poses = load_scene(tmp_path / name)
        assert len(got) == 1 and np.allclose(got[0], pts, atol=1e-6) and np.allclose(got_poses[0], np.eye(4))
    got, _ = load_scene(tmp_path / "c.pcd")
    assert np.allclose(got[0], pts[:500], atol=1e-6)
    got, got_poses = load_scene(tmp_path / "e.npz")
    assert len(got) == 2 and np.allclose(got_poses[1], poses[1]) and np.allclose(got[1], clouds[1])
    got, got_poses = load_scene(tmp_path / "f.npz")
    assert len(got) == 1 and np.allclose(got_poses[0], poses[0])
    ascii_ply = (
        b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        b"property float z\nproperty uchar red\nend_header\n0 0 0 255\n1 2 3 0\n"
    )
    assert np.allclose(read_ply_bytes(ascii_ply), [[0, 0, 0], [1, 2, 3]])


def test_organised_clouds_lose_their_invalid_pixels():
    grid = np.zeros((4, 5, 3))
    grid[..., 2] = 1.0
    grid[0, 0] = np.nan
    import io

    buf = io.BytesIO()
    np.save(buf, grid)
    assert read_npy_bytes(buf.getvalue()).shape == (19, 3)


@pytest.mark.parametrize(
    ("reader", "data"),
    [
        (read_ply_bytes, b"not a ply"),
        (
            read_ply_bytes,
            b"ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
            b"property float y\nproperty float z\nend_header\n" + b"\0" * 20,
        ),  # truncated
        (
            read_ply_bytes,
            (
                b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                b"property float z\nend_header\n0 0 0\n1 1 1\n"
            ),
        ),  # truncated ascii
        (
            read_ply_bytes,
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
        ),  # no y, z
        (read_ply_bytes, b"ply\nformat ascii 1.0\nelement vertex 1\n"),  # no end_header
        (
            read_pcd_bytes,
            b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\n"
            b"POINTS 5\nDATA binary\n" + b"\0" * 12,
        ),
        (
            read_pcd_bytes,
            b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n",
        ),
        (read_pcd_bytes, b"FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n0 0\n"),
        (read_npy_bytes, b"\x93NUMPY garbage"),
        (read_npz_bytes, b"PK\x03\x04 truncated zip"),
    ],
)
def test_malformed_files_are_input_errors(reader, data):
    with pytest.raises(InputError):
        reader(data)


def test_load_scene_errors(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        load_scene(tmp_path / "missing.ply")
    (tmp_path / "x.xyz").write_text("0 0 0\n")
    with pytest.raises(InputError, match="unknown scene format"):
        load_scene(tmp_path / "x.xyz")
    np.savez(tmp_path / "bad.npz", cloud=np.zeros((3, 3)))
    with pytest.raises(InputError, match="expected points_0"):
        load_scene(tmp_path / "bad.npz")


def test_binary_compressed_pcd_written_by_open3d(tmp_path):
    import open3d as o3d

    rng = np.random.default_rng(1)
    pts = rng.normal(size=(3000, 3)).astype(np.float32)
    pts[:1000] = np.round(pts[:1000], 1)  # repetitive data, so the LZF stream has back-references
    pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts.astype(np.float64)))
    pc.colors = o3d.utility.Vector3dVector(rng.random((3000, 3)))
    o3d.io.write_point_cloud(str(tmp_path / "c.pcd"), pc, compressed=True)
    data = (tmp_path / "c.pcd").read_bytes()
    assert b"DATA binary_compressed" in data
    assert np.array_equal(read_pcd_bytes(data), pts.astype(np.float64))
    head, _, body = data.partition(b"DATA binary_compressed\n")
    broken = head + b"DATA binary_compressed\n" + body[:8] + bytes(len(body) - 8)
    with pytest.raises(InputError, match="corrupt|LZF"):
        read_pcd_bytes(broken)
    with pytest.raises(InputError, match="truncated"):
        read_pcd_bytes(data[: len(data) // 2])


def test_a_damaged_npy_header_is_an_input_error():
    import io

    buf = io.BytesIO()
    np.save(buf, np.zeros((4, 3)))
    raw = bytearray(buf.getvalue())
    raw[20:30] = b"{'descr': "[:10]  # garble the header dict: numpy raises SyntaxError inside
    for data in (bytes(raw), bytes(raw[:40]), b"\x93NUMPY\x01\x00\x10\x00{'descr': '<f8', 'fortran_o"):
        with pytest.raises(InputError):
            read_npy_bytes(data)


def test_normals_face_the_camera_and_match_the_oracle():
    clouds, poses = views([SPHERE], EYES)
    scene = assemble(clouds, poses, table=(0, 0, 1, 0))
    idx = np.arange(len(scene))
    fast = scene.normals_at(idx)
    ref = oracles.radius_normals(scene.points, idx, NORMAL_RADIUS, scene.camera_positions[scene.camera_index])
    assert np.allclose(np.abs(np.einsum("ij,ij->i", fast, ref)), np.linalg.norm(fast, axis=1) ** 2, atol=1e-9)
    defined = np.linalg.norm(fast, axis=1) > 0
    assert defined.mean() > 0.95  # zero only where < 3 neighbours or all on a line
    outward = (scene.points - SPHERE.center) / SPHERE.radius
    assert np.median(np.einsum("ij,ij->i", fast[defined], outward[defined])) > 0.99
    # a lone pair of points has no surface: its normal is undefined (zero), not invented
    pair = assemble([np.array([[0.0, 0, 1], [0.001, 0, 1]])], [np.eye(4)], voxel_size=0)
    assert not pair.normals_at(np.arange(2)).any()


# ---- the table on the whole cloud, its inliers, its extent -------------------------------------
@pytest.fixture(scope="module")
def frame():
    """A 640×480 frame of a cluttered table with a robot's mounting plate beside it, the floor
    below, and a real sensor's noise, holes and flying pixels."""
    from multigrasp.testing.scenes import VGA, render_frame

    return render_frame(VGA, seed=0)


def _world(frame) -> np.ndarray:
    pts = frame.points().astype(np.float64)
    return pts @ frame.pose[:3, :3].T + frame.pose[:3, 3]


def test_a_tight_workspace_never_hides_the_table(frame):
    """The table is found on the whole cloud, so a workspace around one object keeps it:
    the table is cut and its plane is known (approaches from below are refused)."""
    obj = frame.objects[0]
    centre = np.asarray(obj.center if hasattr(obj, "center") else (*obj.center_xy, 0.0))
    ws = (centre - [0.06, 0.06, 0.02], centre + [0.06, 0.06, 0.2])
    scene = assemble([frame.points()], [frame.pose], table="auto", workspace=ws)
    assert scene.table_plane is not None and not [w for w in scene.warnings if w["code"] == "table_not_found"]
    assert np.allclose(scene.table_plane, [0, 0, 1, 0], atol=3e-3)
    assert scene.points[:, 2].min() > TABLE_THRESHOLD_M - 1e-9
    assert np.all((scene.points >= ws[0]) & (scene.points <= ws[1]))
    assert scene.counts["after_table"] < scene.counts["after_workspace"]


@pytest.mark.parametrize("voxel", [0.002, 0.003, 0.005, 0.008])
def test_the_table_rule_answers_the_same_for_a_frame_and_its_voxelised_copy(frame, voxel):
    """The rule counts 1 cm cells, not points: the table is accepted and an object alone
    refused, on the raw frame and on its voxelised copy alike; and
    table="auto" finds the table on both (the floor, the largest plane of an even-density
    copy, makes way for the table above it)."""
    from multigrasp.cloud import accept_table, fit_table_ransac

    world = _world(frame)
    cams = frame.pose[:3, 3][None]
    (vox,) = voxel_downsample(world, voxel)
    table = fit_table_ransac(world[np.abs(world[:, 2]) < 0.02])
    for pts in (world, vox):
        plane, why = accept_table(pts, table, cams)
        assert why is None and np.allclose(plane, [0, 0, 1, 0], atol=3e-3)
    obj = world[(world[:, 2] > 0.01) & (world[:, 1] < 0.26)]
    (obj_vox,) = voxel_downsample(obj, voxel)
    for pts in (obj, obj_vox):
        assert accept_table(pts, fit_table_ransac(pts, seed=0), cams)[0] is None
    raw = frame.points().astype(np.float64)
    for pts in (raw, voxel_downsample(raw, voxel)[0]):  # as sent: camera frame, voxelised by the robot
        scene = assemble([pts], [frame.pose], table="auto", voxel_size=0.0)
        assert np.allclose(scene.table_plane, [0, 0, 1, 0], atol=3e-3), voxel


def test_table_points_are_the_support_planes_inliers_voxelised(frame):
    for table in ("auto", (0.0, 0.0, 1.0, 0.0)):
        scene = assemble([frame.points()], [frame.pose], table=table, voxel_size=0.004)
        tp = scene.table_points
        plane = scene.table_plane
        assert len(tp) > 1000 and np.abs(tp @ plane[:3] + plane[3]).max() <= TABLE_THRESHOLD_M + 1e-9
        world = _world(frame)
        inliers = world[np.abs(world @ plane[:3] + plane[3]) <= TABLE_THRESHOLD_M]
        assert len(tp) == pytest.approx(len(voxel_downsample(inliers, 0.004)[0]), rel=0.01)
        assert len(tp) < len(inliers) / 2  # voxelised, not the raw frame's inliers
        assert not np.isin(tp[:, 2], scene.points[:, 2]).all()  # kept aside, not in the scene
    none = assemble([frame.points()], [frame.pose], table=None)
    assert none.table_points.shape == (0, 3) and none.graspable is None


def test_a_point_beside_the_table_is_never_a_contact_point_under_the_auto_workspace(frame):
    from multigrasp.detect import DetectOptions, propose

    (x0, _), (x1, y1) = frame.table_xy
    margin = 0.03  # the extent's margin and half a cell
    for seed in (0, 1, 2):
        prop = propose(
            [frame.points()], [frame.pose], DetectOptions(seed=seed, num_candidates=400, max_retries=0)
        )
        scene = prop.scene
        beside = scene.points[:, 1] > y1 + margin
        assert beside.sum() > 1000 and not scene.graspable[beside].any()  # the plate is in the cloud…
        assert scene.counts["outside_table_extent"] >= beside.sum()
        assert "outside_table_extent" in [w["code"] for w in scene.warnings]
        c = prop.candidates.positions
        assert len(c) and np.all((c[:, 0] > x0 - margin) & (c[:, 0] < x1 + margin) & (c[:, 1] < y1 + margin))
    # off: the plate is grasped again
    off = propose(
        [frame.points()],
        [frame.pose],
        DetectOptions(seed=0, num_candidates=400, max_retries=0, auto_workspace=False),
    )
    assert off.scene.graspable is None and (off.candidates.positions[:, 1] > y1 + margin).any()
    # a given workspace is the caller's extent: the table's is not applied
    ws = ((-1.0, -1.0, -0.1), (1.0, 1.0, 0.5))
    given = assemble([frame.points()], [frame.pose], table="auto", workspace=ws)
    assert given.graspable is None and "outside_table_extent" not in given.counts


def test_a_given_plane_with_no_inliers_leaves_every_point_graspable():
    """A known plane out of the cameras' view: no table points, so no extent to judge by."""
    pts = np.random.default_rng(0).uniform(0.1, 0.6, (50, 3))
    scene = assemble([pts], [np.eye(4)], table=(1.0, 0.0, 0.0, 0.5), voxel_size=0.0)
    assert len(scene.table_points) == 0 and scene.graspable is not None and scene.graspable.all()
    assert scene.counts["outside_table_extent"] == 0 and len(scene) == 50
