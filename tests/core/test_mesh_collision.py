"""Mesh obstacles in the scene check: the exact box–triangle test against PyBullet's reference.

Real components: the real gripper geometry, PyBullet ``p.DIRECT`` with the meshes as concave
triangle meshes (``filters.scene_collision_pybullet``), random candidate poses around
meshes of several shapes (a closed box, a tetrahedron, an open bin, a shelf slab).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from multigrasp.filters import SCENE_MARGIN, scene_collision
from multigrasp.gen import Candidates
from multigrasp.gripper import load_gripper
from multigrasp.mesh_collision import mesh_depth, triangles
from multigrasp.testing.scenes import TABLE_PLANE
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
DOWN = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])  # approach straight down
CONTACT_TOLERANCE = 1e-3  # m: how close to first contact PyBullet's answer may differ


def cube_mesh(center, half, quat=(0, 0, 0, 1)) -> dict:
    """A closed box as 12 triangles (outward winding does not matter to either check)."""
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float) * half
    v = Rotation.from_quat(quat).apply(corners) + center
    faces = [
        [0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
        [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3],
    ]  # fmt: skip
    return {"type": "mesh", "vertices": v, "faces": faces}


def scene_meshes() -> list[dict]:
    tetra = {
        "type": "mesh",
        "vertices": np.array(
            [[-0.12, 0.08, 0.02], [-0.04, 0.1, 0.03], [-0.09, 0.16, 0.02], [-0.08, 0.11, 0.12]]
        ),
        "faces": [[0, 1, 2], [0, 1, 3], [1, 2, 3], [0, 2, 3]],
    }
    # an open bin: floor and four walls, no lid
    lo, hi = np.array([0.02, -0.14, 0.0]), np.array([0.14, -0.04, 0.07])
    bx = [[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]]
    verts = np.array([[x, y, lo[2]] for x, y in bx] + [[x, y, hi[2]] for x, y in bx])
    walls = [[0, 1, 5], [0, 5, 4], [1, 2, 6], [1, 6, 5], [2, 3, 7], [2, 7, 6], [3, 0, 4], [3, 4, 7]]
    bin_ = {"type": "mesh", "vertices": verts, "faces": [[0, 1, 2], [0, 2, 3], *walls]}
    shelf = {
        "type": "mesh",
        "vertices": np.array([[-0.2, -0.2, 0.16], [0.2, -0.2, 0.16], [0.2, 0.0, 0.17], [-0.2, 0.0, 0.17]]),
        "faces": [[0, 1, 2], [0, 2, 3]],
    }
    return [cube_mesh((0.1, 0.1, 0.05), (0.03, 0.04, 0.05), (0, 0, 0.38, 0.92)), tetra, bin_, shelf]


def random_candidates(seed: int, k: int) -> Candidates:
    rng = np.random.default_rng(seed)
    pos = rng.uniform([-0.3, -0.3, 0.0], [0.3, 0.3, 0.35], (k, 3))
    rot = Rotation.random(k, random_state=seed).as_matrix()
    return Candidates(pos, rot, np.zeros(k, np.int64))


def at_first_contact(cands: Candidates, meshes: list[dict], table=None) -> np.ndarray:
    """(k×n) the pairs whose analytic palm-pose answer changes when the contact margin moves
    by ± ``CONTACT_TOLERANCE``: the hand is within that distance of first contact."""
    inner = scene_collision(cands, SPEC, table, meshes, margin=SCENE_MARGIN + CONTACT_TOLERANCE)[0]
    outer = scene_collision(cands, SPEC, table, meshes, margin=SCENE_MARGIN - CONTACT_TOLERANCE)[0]
    return inner != outer


@pytest.mark.parametrize("seed", [0, 1])
def test_analytic_mesh_check_agrees_with_pybullet_on_random_poses(seed):
    cands = random_candidates(seed, 60)
    meshes = scene_meshes()
    # PyBullet's convex–triangle contacts carry shape margins (its triangles act a little
    # thicker than they are): within a millimetre of first contact its answer is not exact,
    # elsewhere both agree
    for table in (None, TABLE_PLANE):
        near = at_first_contact(cands, meshes, table)
        assert near.mean() < 0.05
        ref = scene_collision(cands, SPEC, table, meshes, method="pybullet", approach_step=0.005)
        fast = scene_collision(cands, SPEC, table, meshes, method="analytic")
        if table is None:  # both outcomes are exercised by the meshes alone
            assert min(ref[0].sum(), (~ref[0]).sum(), ref[1].sum(), (~ref[1]).sum()) > 10
        assert np.array_equal(ref[0][~near], fast[0][~near])  # palm pose
        # PyBullet samples the approach every 5 mm, the analytic sweep is continuous: PyBullet
        # lies between the analytic answers with ±3 mm margins, and they agree almost always
        inner = scene_collision(cands, SPEC, table, meshes, method="analytic", margin=0.003)[1]
        outer = scene_collision(cands, SPEC, table, meshes, method="analytic", margin=-0.003)[1]
        assert np.all(inner <= ref[1]) and np.all(ref[1] <= outer)
        assert (ref[1] != fast[1]).mean() < 0.02


def test_palm_depth_agrees_with_pybullet_near_the_surface():
    """Candidates straight down onto a closed mesh box at heights around first contact:
    PyBullet and the analytic test flip at the same height (to the contact tolerance)."""
    cube = cube_mesh((0.0, 0.0, 0.05), (0.15, 0.15, 0.05))  # wider than the open hand
    reach = SPEC.collision_boxes(0).corners()[..., 2].max()  # fingertips beyond c along +z
    z = 0.1 + reach + np.linspace(-0.02, 0.02, 81)  # fingertips 2 cm into the lid … 2 cm above it
    cands = Candidates(
        np.c_[np.zeros_like(z), np.zeros_like(z), z],
        np.repeat(DOWN[None], len(z), 0),
        np.zeros(len(z), np.int64),
    )
    ref = scene_collision(cands, SPEC, None, [cube], method="pybullet")[0]
    fast = scene_collision(cands, SPEC, None, [cube], method="analytic")[0]
    near = at_first_contact(cands, [cube])
    assert ref[:, 0].any() and not ref[:, 0].all() and near.sum() < 0.1 * near.size
    assert np.array_equal(ref[~near], fast[~near])


def test_a_box_wholly_inside_a_closed_mesh_touches_no_triangle():
    """A mesh is a surface: a box inside it is not a collision, one crossing its surface is."""
    cube = cube_mesh((0.0, 0.0, 0.0), (0.5, 0.5, 0.5))
    tris = triangles([(cube["vertices"], np.asarray(cube["faces"]))])
    boxes = SPEC.collision_boxes(0)
    inside = np.zeros((1, 3))
    crossing = np.array([[0.5, 0.0, 0.0]])
    palm_in, _ = mesh_depth(boxes, inside, DOWN[None], tris, 0.0)
    palm_cross, _ = mesh_depth(boxes, crossing, DOWN[None], tris, 0.0)
    assert palm_in[0] < 0 < palm_cross[0]


def test_mesh_obstacles_need_no_pybullet():
    """The serving install has no simulator: the scene check with a mesh runs with PyBullet
    made unimportable, and answers as it does here."""
    code = (
        "import sys; sys.modules['pybullet'] = None\n"
        "import numpy as np\n"
        "from multigrasp.filters import scene_collision\n"
        "from multigrasp.gen import Candidates\n"
        "from multigrasp.gripper import load_gripper\n"
        "v = np.array([[-1, -1, 0.05], [1, -1, 0.05], [1, 1, 0.05], [-1, 1, 0.05]], float)\n"
        "mesh = [{'type': 'mesh', 'vertices': v, 'faces': [[0, 1, 2], [0, 2, 3]]}]\n"
        "down = np.array([[1.0, 0, 0], [0, -1, 0], [0, 0, -1]])\n"
        "c = Candidates(np.array([[0.0, 0, 0], [0, 0, 0.3]]), np.stack([down, down]), np.zeros(2, np.int64))\n"
        "_, on_app = scene_collision(c, load_gripper(), None, mesh)\n"
        "print(on_app[0].all(), on_app[1].any())\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=False)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["True", "False"]
