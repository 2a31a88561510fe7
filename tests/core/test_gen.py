"""GEN on analytic clouds: the frames a user would see on planes, cylinders, spheres, boxes."""

from __future__ import annotations

import numpy as np
import pytest
from helpers.scenes import view, views
from multigrasp.cloud import assemble
from multigrasp.errors import InputError
from multigrasp.gen import generate
from multigrasp.testing.scenes import Box, Cylinder, Sphere


def _orthonormal_proper(r: np.ndarray) -> None:
    assert np.allclose(np.einsum("kji,kjl->kil", r, r), np.eye(3), atol=1e-9)
    assert np.allclose(np.linalg.det(r), 1.0, atol=1e-9)


def test_plane_approach_is_antiparallel_to_the_camera_facing_normal():
    cloud, pose = view([], eye=(0.25, -0.35, 0.6))
    scene = assemble([cloud], [pose], workspace=((-0.15, -0.15, -0.01), (0.15, 0.15, 0.01)))
    cands = generate(scene, 100, seed=3)
    assert len(cands) == 100
    # the plane's normal toward the camera is +z: every approach points straight down into it
    assert np.all(cands.rotations[:, :, 2] @ [0, 0, 1] < -0.999)
    _orthonormal_proper(cands.rotations)


def test_cylinder_closing_is_perpendicular_to_its_axis_and_hand_axis_parallel():
    cyl = Cylinder((0.0, 0.0), 0.04, 0.2)
    clouds, poses = views([cyl], eyes=[(0.6, 0.15, 0.1), (0.45, -0.4, 0.12)], target=(0, 0, 0.1), table=False)
    scene = assemble(clouds, poses)
    # the side both cameras face (azimuth within ±68°): neighbourhoods there are complete; at a
    # silhouette they are one-sided and the frame tilts by up to ~25° (as in GPD)
    cands = generate(scene, 120, seed=1, target_box=((0.015, -1, 0.04), (1, 1, 0.16)))
    first, turned = cands.rotations[0::2], cands.rotations[1::2]
    axis = np.array([0.0, 0.0, 1.0])
    assert np.all(np.abs(first[:, :, 0] @ axis) < 0.1)  # closing around the circumference
    assert np.all(np.abs(first[:, :, 1] @ axis) > 0.99)  # hand axis along the cylinder
    radial = cands.positions[0::2].copy()
    radial[:, 2] = 0
    radial /= np.linalg.norm(radial, axis=1, keepdims=True)
    assert np.all(np.einsum("ki,ki->k", first[:, :, 2], radial) < -0.97)  # approach into the surface
    # the second candidate of each pair is the first turned 90° about the approach
    assert np.allclose(turned[:, :, 2], first[:, :, 2])
    assert np.allclose(turned[:, :, 0], first[:, :, 1]) and np.allclose(turned[:, :, 1], -first[:, :, 0])
    assert np.all(np.abs(turned[:, :, 0] @ axis) > 0.99)


def test_sphere_and_box_corner_frames_are_orthonormal_and_proper():
    sphere = Sphere((0.0, 0.0, 0.05), 0.05)
    clouds, poses = views([sphere], eyes=[(0.4, -0.3, 0.5), (-0.4, -0.3, 0.5)], table=False)
    _orthonormal_proper(generate(assemble(clouds, poses), 200, seed=0).rotations)
    box = Box((0.0, 0.0, 0.04), (0.05, 0.03, 0.04), yaw=0.4)
    clouds, poses = views([box], eyes=[(0.4, -0.3, 0.5), (-0.3, -0.4, 0.45)], table=False)
    scene = assemble(clouds, poses)
    cands = generate(scene, 200, seed=0, target_box=((-1, -1, 0.065), (1, 1, 0.1)))
    assert len(cands) == 200
    _orthonormal_proper(cands.rotations)
    # approaches never point back out toward a camera (into the surface, away from it)
    to_cam = np.array([p[:3, 3] for p in poses])[scene.camera_index[cands.point_index]] - cands.positions
    assert np.all(np.einsum("ki,ki->k", cands.rotations[:, :, 2], to_cam) < 0)


def test_same_seed_same_candidates_and_target_restrictions():
    clouds, poses = views(
        [Sphere((0.0, 0.0, 0.05), 0.05), Box((0.15, 0.0, 0.03), (0.03, 0.03, 0.03))], eyes=[(0.4, -0.4, 0.5)]
    )
    scene = assemble(clouds, poses, table=(0, 0, 1, 0))
    a, b = generate(scene, 80, seed=7), generate(scene, 80, seed=7)
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.rotations, b.rotations)
    assert not np.array_equal(a.positions, generate(scene, 80, seed=8).positions)
    box = ((0.1, -0.1, 0.0), (0.3, 0.1, 0.1))
    only = generate(scene, 40, seed=0, target_box=box)
    assert np.all((only.positions >= box[0]) & (only.positions <= box[1]))
    mask = scene.points[:, 0] < 0.08
    assert np.all(generate(scene, 40, seed=0, target_mask=mask).positions[:, 0] < 0.08)
    assert len(generate(scene, 40, seed=0, target_mask=np.zeros(len(scene.points), bool))) == 0


@pytest.mark.parametrize("k", [0, 1, 2.5, "ten"])
def test_bad_number_of_candidates_is_an_input_error(k):
    cloud, pose = view([], eye=(0.0, -0.3, 0.5))
    scene = assemble([cloud], [pose])
    with pytest.raises(InputError) as err:
        generate(scene, k)
    assert err.value.field == "num_candidates"


def test_bad_target_box_is_an_input_error():
    cloud, pose = view([], eye=(0.0, -0.3, 0.5))
    scene = assemble([cloud], [pose])
    with pytest.raises(InputError) as err:
        generate(scene, 10, target_box=((0, 0, 0), (-1, 1, 1)))
    assert err.value.field == "target.box"
    with pytest.raises(InputError):
        generate(scene, 10, target_mask=np.ones(3, bool))


def test_candidates_are_drawn_where_the_hand_fits_and_stay_seeded():
    """Weighted sampling draws few candidates from the band just above the table (where the
    open hand meets it for every type) and from sparse fringes, and the same seed still gives
    the same candidates."""
    from multigrasp.testing.scenes import VGA, render_frame

    frame = render_frame(VGA, seed=1)
    scene = assemble([frame.points()], [frame.pose], table="auto")
    low = lambda c: float(np.mean(c.positions[:, 2] < 0.03))
    uniform = generate(scene, 2000, seed=0, weighted=False)
    weighted = generate(scene, 2000, seed=0)
    assert low(uniform) > 0.1 and low(weighted) < low(uniform) / 4
    again = generate(scene, 2000, seed=0)
    np.testing.assert_array_equal(weighted.point_index, again.point_index)
    np.testing.assert_array_equal(weighted.rotations, again.rotations)
    assert not np.array_equal(weighted.point_index, generate(scene, 2000, seed=1).point_index)
    # no table: nothing to weigh by height
    flat = assemble(
        [frame.points()], [frame.pose], table=None, workspace=((-0.2, -0.2, 0.01), (0.2, 0.2, 0.3))
    )
    assert np.mean(generate(flat, 400, seed=0).positions[:, 2] < 0.03) > 0
