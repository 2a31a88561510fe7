"""The simulated Robotiq hand: built from the spec, closes and holds like the real one."""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.grasp import DROPPED, HELD, GraspWorld
from multigrasp.sim.hand import Hand
from multigrasp.sim.objects import make_instance, spawn
from multigrasp.sim.world import SimParams, settle

SPEC = load_gripper()
# Side grasp of an upright cylinder: approach along world +x, closing along world y,
# hand axis (y of the gripper frame) vertical.
SIDE = np.stack([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], axis=1)


def _world_with_cylinder(mass: float) -> tuple[GraspWorld, np.ndarray]:
    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    inst = make_instance("cylinder", 0.16, mass)  # radius 3.2 cm, height 16 cm
    body = spawn(world.p, inst, (0.0, 0.0, 0.0805))
    world.set_object(body)
    settle(world.p, body)
    world.snapshot()
    c = np.array([-inst.extent[0] / 2, 0.0, 0.08])  # on the surface, facing the hand
    return world, c


def test_hand_links_follow_the_spec_in_every_mode():
    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    try:
        pose = np.eye(4)
        pose[:3, 3] = [0.1, -0.2, 0.7]
        world.hand.teleport(pose)
        for mode in SPEC.modes:
            world.hand.open(mode)
            links = world.hand.link_poses()
            for f, finger in enumerate(SPEC.fingers):
                for k, (start, direction) in enumerate(SPEC.finger_link_poses(finger, mode)):
                    m = links[world.hand.joints[f][k]]
                    np.testing.assert_allclose(m[:3, 3] - pose[:3, 3], start, atol=1e-6)
                    np.testing.assert_allclose(m[:3, 2], direction, atol=1e-6)
    finally:
        world.close()


@pytest.mark.parametrize("type_name", SPEC.type_names)
def test_closes_on_a_cylinder_and_holds_it_in_every_type(type_name):
    world, c = _world_with_cylinder(0.3)
    try:
        t = SPEC.type_index(type_name)
        assert not world.pregrasp_collision(c, SIDE, t)
        result = world.attempt(c, SIDE, t)
        assert result.label == HELD, result
    finally:
        world.close()


def test_power_grasp_wraps_precision_grasp_uses_fingertips():
    """The palm offset selects the grip: at 1.9 cm proximal links touch, at 8.22 cm only distal."""
    world, c = _world_with_cylinder(0.3)
    try:
        touched = {}
        for name in ("basic_power", "basic_precision"):
            t = SPEC.type_index(name)
            assert world.attempt(c, SIDE, t).label == HELD
            stages = set()
            for contact in world.p.getContactPoints(bodyA=world.hand.body, bodyB=world.obj):
                stages.add(world.hand.stage_of_link.get(contact[3], -1))
            touched[name] = stages
        assert 0 in touched["basic_power"] or -1 in touched["basic_power"]
        assert touched["basic_precision"] <= {2}
    finally:
        world.close()


def test_heavy_object_held_by_power_dropped_by_pincher():
    world, c = _world_with_cylinder(3.0)
    try:
        assert world.attempt(c, SIDE, SPEC.type_index("basic_power")).label == HELD
        assert world.attempt(c, SIDE, SPEC.type_index("pincher")).label == DROPPED
    finally:
        world.close()


def test_grasp_far_from_any_object_fails():
    world, c = _world_with_cylinder(0.3)
    try:
        far = c + np.array([0.0, 0.4, 0.0])
        for t in range(SPEC.n_types):
            assert world.attempt(far, SIDE, t).label == DROPPED
    finally:
        world.close()


def test_attempts_are_bit_identical_when_repeated():
    world, c = _world_with_cylinder(1.0)
    try:
        t = SPEC.type_index("wide_precision")
        a = world.attempt(c, SIDE, t)
        pa = world.p.getBasePositionAndOrientation(world.obj)
        b = world.attempt(c, SIDE, t)
        pb = world.p.getBasePositionAndOrientation(world.obj)
        assert (a.label, a.steps) == (b.label, b.steps)
        assert pa == pb
    finally:
        world.close()


def test_spec_without_actuation_is_a_clear_error(tmp_path):
    from multigrasp.gripper import GripperSpecError

    text = SPEC.source.read_text()
    bad = tmp_path / "noact.toml"
    bad.write_text(text.split("[actuation]")[0])
    spec = load_gripper(bad)
    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    try:
        with pytest.raises(GripperSpecError, match="noact.toml"):
            Hand.spawn(world.p, spec)
    finally:
        world.close()
