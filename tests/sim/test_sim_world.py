"""The labelling world between samples: each new object must rest on the support plane.

Regression: every attempt ends with the plane–object collision pairs disabled (support
removed), and PyBullet reuses a removed body's id for the next body, filter pairs included.
Every other object then fell through the plane and was "grasped" in free fall."""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.grasp import PARK, GraspWorld
from multigrasp.sim.label import place_object
from multigrasp.sim.objects import sample_instance


@pytest.fixture(scope="module")
def world():
    w = GraspWorld(load_gripper(), render=False)
    yield w
    w.close()


def test_objects_rest_on_the_plane_after_attempts_on_earlier_objects(world):
    rng = np.random.default_rng(3)
    ids = []
    for object_id in ["cube", "duck", "cube", "random_007", "duck"]:
        inst = sample_instance(object_id, rng, size_class="medium")
        body = place_object(world, inst, rng)
        ids.append(body)
        z = world.p.getBasePositionAndOrientation(body)[0][2]
        assert world.resting_on_plane(), f"{object_id} (body {body}) is at z = {z:.3f} m, not on the plane"
        assert 0.0 < z < 0.2
        # an attempt ends with the support removed: the pairs stay disabled for this id
        top = world.p.getAABB(body)[1][2]
        result = world.attempt(
            np.array([*world.p.getBasePositionAndOrientation(body)[0][:2], top]),
            np.diag([1.0, -1.0, -1.0]),
            3,
        )  # basic precision from above
        assert not result.reason.startswith("sim_failure"), result
    assert len(set(ids)) < len(ids)  # PyBullet did reuse an id: the case that used to fail


def test_an_object_below_the_plane_is_not_resting(world):
    world.p.resetBasePositionAndOrientation(world.obj, [0, 0, -1.0], [0, 0, 0, 1])
    assert not world.resting_on_plane()


def test_a_new_object_settles_with_the_hand_parked_away(world):
    rng = np.random.default_rng(5)
    place_object(world, sample_instance("cube", rng, size_class="medium"), rng)
    z = world.p.getBasePositionAndOrientation(world.obj)[0][2]
    world.attempt(np.array([0.0, 0.0, world.p.getAABB(world.obj)[1][2]]), np.diag([1.0, -1.0, -1.0]), 3)
    inst = sample_instance("duck", rng, size_class="medium")
    from multigrasp.sim.objects import spawn

    new = spawn(world.p, inst, (0.0, 0.0, 0.1))
    world.set_object(new)
    hand_at = np.array(world.p.getBasePositionAndOrientation(world.hand.body)[0])
    assert np.linalg.norm(hand_at - PARK[:3, 3]) < 1e-6, hand_at  # not left over the drop point
    assert z > 0
