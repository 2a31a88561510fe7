"""The simulated Robotiq hand: built from the spec, closes and holds like the real one."""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.grasp import DROPPED, HELD, GraspWorld
from multigrasp.sim.hand import Hand
from multigrasp.sim.objects import make_instance, spawn
from multigrasp.sim.world import SimParams, settle
from scipy.spatial.transform import Rotation

SPEC = load_gripper()
# Side grasp of an upright cylinder: approach along world +x, closing along world y,
# hand axis (y of the gripper frame) vertical.
SIDE = np.stack([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], axis=1)


def _link_poses(hand: Hand) -> dict[int, np.ndarray]:
    """World 4×4 pose of every link frame of the simulated hand (−1 = palm)."""
    out = {-1: hand.base_pose()}
    states = hand.p.getLinkStates(hand.body, list(range(hand.p.getNumJoints(hand.body))))
    for j, st in enumerate(states):
        m = np.eye(4)
        m[:3, :3] = Rotation.from_quat(st[5]).as_matrix()
        m[:3, 3] = st[4]
        out[j] = m
    return out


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
            links = _link_poses(world.hand)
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


def test_basic_power_holds_a_heavy_cylinder():
    world, c = _world_with_cylinder(1.5)
    try:
        assert world.attempt(c, SIDE, SPEC.type_index("basic_power")).label == HELD
    finally:
        world.close()


# Top-down: approach straight down, closing along world x.
TOP_DOWN = np.stack([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]], axis=1)


def _world_with_box(half: tuple[float, float, float], mass: float) -> GraspWorld:
    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    inst = make_instance("cube", 2 * max(half), mass)
    inst = type(inst)(inst.model, inst.scale, mass)
    shape = world.p.createCollisionShape(world.p.GEOM_BOX, halfExtents=list(half))
    body = world.p.createMultiBody(mass, shape, basePosition=[0.0, 0.0, half[2] + 0.001])
    world.p.changeDynamics(body, -1, lateralFriction=0.5)
    world.set_object(body)
    settle(world.p, body)
    world.snapshot()
    return world


def test_top_down_pincher_on_a_low_box_clears_the_table():
    """Open fingertips reach 30 mm past the candidate at the pincher's 8.22 cm palm offset,
    so a top-down pinch on a 3.5 cm box keeps them above the table (the old hand's 4.2 cm
    hit it: "no reachable grasp" in clearing)."""
    world = _world_with_box((0.015, 0.025, 0.0175), 0.1)
    try:
        c = np.array([0.0, 0.0, 0.035])
        t = SPEC.type_index("pincher")
        assert not world.pregrasp_collision(c, TOP_DOWN, t)
        corners = SPEC.collision_boxes(t).corners().reshape(-1, 3) @ TOP_DOWN.T + c
        assert corners[:, 2].min() > 0.0
    finally:
        world.close()


def test_pincher_lifts_a_thin_part_with_its_fingertips_only():
    world = _world_with_box((0.005, 0.03, 0.025), 0.1)  # 1 cm thick, 100 g, standing on edge
    try:
        c = np.array([0.0, 0.0, 0.05])
        result = world.attempt(c, TOP_DOWN, SPEC.type_index("pincher"))
        assert result.label == HELD, result
        stages = {
            world.hand.stage_of_link.get(cp[3], -1)
            for cp in world.p.getContactPoints(bodyA=world.hand.body, bodyB=world.obj)
        }
        assert stages == {2}
    finally:
        world.close()


def test_simulated_links_match_the_filters_boxes_in_every_mode():
    """PyBullet's link AABBs equal the AABBs of the spec's boxes (≤ 2 mm), open, per mode:
    the filters and the simulator share one geometry."""

    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    try:
        pose = np.eye(4)
        pose[:3, :3] = Rotation.from_euler("xyz", [0.3, -0.2, 0.9]).as_matrix()
        pose[:3, 3] = [0.4, -0.3, 1.2]
        world.hand.teleport(pose)
        h = world.hand
        for mode in SPEC.modes:
            h.open(mode)
            world.p.performCollisionDetection()
            boxes = SPEC.finger_boxes(mode)
            links = [-1] + [j for js in h.joints for j in js]
            corners = [SPEC.collision_boxes(0).shifted(SPEC.palm_offsets[0]).corners()[0]] + list(
                boxes.corners()
            )
            for link, box in zip(links, corners):
                world_c = box @ pose[:3, :3].T + pose[:3, 3]
                lo, hi = (np.array(v) for v in world.p.getAABB(h.body, link))
                np.testing.assert_allclose(lo, world_c.min(0), atol=0.002, err_msg=f"{mode} link {link}")
                np.testing.assert_allclose(hi, world_c.max(0), atol=0.002, err_msg=f"{mode} link {link}")
    finally:
        world.close()


def test_simulated_scissor_is_a_tilt_at_the_documented_pivot():

    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    try:
        h, p = world.hand, world.p
        h.teleport(np.eye(4))
        for f, finger in enumerate(SPEC.fingers[1:], start=1):
            info = p.getJointInfo(h.body, h.scissor[f])
            axis = Rotation.from_quat(info[15]).apply(info[13])
            assert abs(abs(axis[0]) - 1.0) < 1e-9  # parallel to the closing direction
            np.testing.assert_allclose(info[14], SPEC.pivot(finger), atol=1e-6)
            tips = []
            for angle in (-0.15, 0.0, 0.19):
                p.resetJointState(h.body, h.scissor[f], angle)
                distal = p.getLinkState(h.body, h.joints[f][-1], computeForwardKinematics=True)
                tip = np.array(distal[4]) + Rotation.from_quat(distal[5]).apply([0, 0, SPEC.link_lengths[-1]])
                tips.append(tip)
            tips = np.array(tips)
            assert np.ptp(tips[:, 0]) < 1e-3 and np.ptp(tips[:, 1]) > 0.03
    finally:
        world.close()


@pytest.mark.parametrize(("name", "end_gap"), [("robotiq_3f", 0.0), ("robotiq_3f_v3", 0.0045)])
def test_simulated_pinch_closes_to_its_pads_meeting_on_air(name, end_gap):
    """Closing on nothing in pinch mode: the A-to-B/C gap falls monotonically and the
    stroke ends where the pads meet, not past them (PyBullet would let them cross). The gap
    is measured between the tips' centres: version 2's parallel pads end with it at 0;
    version 3's pads lean out (the distal coupling), so their inner edges meet while the
    centres stay ~4.5 mm apart (the spec's boxes overlap by the same lean at the edges:
    ``test_pinch_is_a_parallel_jaw``)."""
    from multigrasp.sim.hand import UnderactuatedClose

    spec = load_gripper(name)
    world = GraspWorld(spec, SimParams.fast(), render=False)
    try:
        h, p = world.hand, world.p
        h.open("pincher")
        closer = UnderactuatedClose(h)
        gaps = []
        for k in range(300):  # 1.25 s: the stroke takes ~0.6 s at the close speed
            touching, _ = world._touching()
            closer.step(touching)
            p.stepSimulation()
            if k % 10 == 0:
                links = _link_poses(h)
                tips = [links[js[-1]] @ np.array([0, 0, spec.link_lengths[-1], 1.0]) for js in h.joints]
                local = [np.linalg.solve(links[-1], t)[:3] for t in tips]
                gaps.append(local[1][0] - local[0][0] - spec.link_thickness)
        first = int(np.argmax(np.array(gaps) < end_gap + 0.002))  # the pads arrive
        # falling all the way (the pads pressing on each other jitter by < 0.1 mm)
        assert first > 5 and np.all(np.diff(gaps[: first + 1]) < 1e-4), gaps
        # the distal joint's tracking lags while moving (tip leans in by < 4 mm), then settles
        assert min(gaps) > end_gap - 0.004 and abs(gaps[-1] - end_gap) < 1e-3, gaps
    finally:
        world.close()


def _free_close(spec, mode: str, steps: int = 480) -> dict:
    """Close the hand on nothing (parked far from the table) and record, every 8 steps, the
    joint angles, the stages, the closest approach of two fingers and how far a distal link
    reaches behind the palm face."""
    from multigrasp.sim.hand import UnderactuatedClose

    world = GraspWorld(spec, SimParams.fast(), render=False)
    try:
        h, p = world.hand, world.p
        h.open(mode)
        closer = UnderactuatedClose(h)
        joints = [j for js in h.joints for j in js]
        half = np.array([spec.link_thickness, spec.link_width, 0.0]) / 2
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (0.0, 1.0)])
        out = {"q": [], "stage": [], "gap": [], "depth": []}
        for k in range(steps):
            touching, _ = world._touching()
            closer.step(touching)
            p.stepSimulation()
            if k % 8:
                continue
            out["q"].append(np.array([s[0] for s in p.getJointStates(h.body, joints)]).reshape(-1, 3))
            out["stage"].append(list(closer.stage))
            gap = min(
                (
                    c[8]
                    for a, b in ((0, 1), (0, 2), (1, 2))
                    for la in h.joints[a]
                    for lb in h.joints[b]
                    for c in p.getClosestPoints(h.body, h.body, 0.01, la, lb)
                ),
                default=0.01,
            )
            out["gap"].append(gap)
            links = _link_poses(h)
            inv = np.linalg.inv(links[-1])
            deepest = 0.0
            for js in h.joints:
                m = inv @ links[js[-1]]
                local = corners * (half + [0, 0, spec.link_lengths[-1]])
                deepest = max(deepest, -float((local @ m[:3, :3].T + m[:3, 3])[:, 2].min()))
            out["depth"].append(deepest)
        return {k: np.array(v) for k, v in out.items()}
    finally:
        world.close()


@pytest.mark.parametrize("gripper", ["robotiq_3f", "robotiq_3f_v3"])
def test_a_free_close_follows_the_linkage_and_curls_in_front_of_the_palm(gripper):
    """The real hand's free close (docs/gripper.md, Under-actuated close): joint_1 turns with
    the distal joint coupled to it until the distal joint reaches its outer limit, then the
    finger curls at joint_2 to 90°, the distal joint staying at its limit. Checked: the distal
    pads do not lag inward behind the linkage, and the stall detector does not take the joint_2
    held in stage 0 for a blocked one (which curled joint_3 at once and drove the distal links
    into the palm)."""
    spec = load_gripper(gripper)
    run = _free_close(spec, "basic", steps=720)
    q, stage = run["q"], run["stage"]
    stage0 = np.all(stage == 0, axis=1)
    # stage 0: the distal tilt follows the linkage within 1° (v3: outward, to −3.8° in [J])
    tilt = np.degrees(q[stage0].sum(-1))
    want = np.degrees([[q1 + spec.distal_angle(q1, 0.0) for q1 in row] for row in q[stage0][..., 0]])
    assert np.abs(tilt - want).max() < 1.0, (tilt - want).max()
    if spec.distal_coupling is not None:
        assert abs(tilt.min() - -3.8) < 1.0, tilt.min()
    # the end: joint_1 at the linkage's stop, joint_2 at 90°, joint_3 at its outer limit
    end = np.degrees(q[-1])
    stop = spec.coupled_stop() or spec.joint_limits[0][1]
    np.testing.assert_allclose(end[:, 0], np.degrees(stop), atol=1.0)
    np.testing.assert_allclose(end[:, 1], np.degrees(spec.joint_limits[1][1]), atol=1.0)
    np.testing.assert_allclose(end[:, 2], np.degrees(spec.joint_limits[2][0]), atol=1.0)
    assert stage[-1].tolist() == [1, 1, 1]  # never the distal curl in free air
    assert run["depth"].max() < 0.001  # no distal link behind the palm face


@pytest.mark.parametrize("gripper", ["robotiq_3f", "robotiq_3f_v3"])
def test_in_pinch_the_fingers_press_on_each_other_instead_of_passing_through(gripper):
    """The hand collides with itself: over a pinch close B and C stay side by side and A's
    pad stops on theirs (without self-collision they pass into each other), and pressing on
    each other is not a reason to curl."""
    spec = load_gripper(gripper)
    run = _free_close(spec, "pincher", steps=360)
    gap = run["gap"]
    assert gap.min() > -0.0025, gap.min()  # the pads arriving at speed sink in briefly
    assert gap[-len(gap) // 4 :].min() > -0.001, gap  # then pressed on each other: within 1 mm
    assert np.all(run["stage"] == 0)
    np.testing.assert_allclose(run["q"][-1][:, 0], spec.stroke_limit("pincher"), atol=np.radians(3.0))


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
    head, tail = text.split("\n[actuation]")  # the table, not a comment naming it
    rest = tail.split("\n[", 1)  # any tables after [actuation] stay
    bad.write_text(head + ("\n[" + rest[1] if len(rest) > 1 else "\n"))
    spec = load_gripper(bad)
    world = GraspWorld(SPEC, SimParams.fast(), render=False)
    try:
        with pytest.raises(GripperSpecError, match="noact.toml"):
            Hand.spawn(world.p, spec)
    finally:
        world.close()


def test_version_3_adds_the_linkage_and_version_2_stays_the_hand_its_models_know():
    """Models refuse a gripper of another hash, so the linkage went into a new spec file: the
    shipped models are version 3's (the default), and version 2 stays byte for byte the spec
    the models of models/v2/ were trained for."""
    import json

    from helpers.paths import ROOT

    v2, v3 = load_gripper("robotiq_3f"), load_gripper("robotiq_3f_v3")
    assert SPEC.hash == v3.hash == json.loads((ROOT / "models" / "default.json").read_text())["gripper_hash"]
    assert (
        v2.hash
        == json.loads((ROOT / "models" / "v2" / "default.json").read_text())["gripper_hash"]
        != v3.hash
    )
    assert v2.distal_coupling is None and v3.distal_coupling == pytest.approx(148 / 140, abs=1e-4)
    # the linkage's stop: 66.2° of the ROS joint_1 (0.0495 rad at open) [J]
    ros = np.degrees(v3.coupled_stop() - v3.open_joints[0] + 0.0495)
    assert abs(ros - 70 / 148 * 140) < 1.0
    assert v3.stroke_limit("basic") == v3.coupled_stop()
    q = v3.free_close(v3.coupled_stop())
    assert abs(np.degrees(q.sum()) - -3.8) < 1.0  # the pads lean out at the end of the swing
    # everything else is version 2's
    for name in ("palm_size", "link_lengths", "open_joints", "joint_limits", "palm_offsets"):
        np.testing.assert_array_equal(getattr(v3, name), getattr(v2, name))
    assert v3.modes == v2.modes and v3.type_names == v2.type_names


def test_datagen_makes_version_3_data_by_default_under_its_own_hash_and_refuses_to_mix(tmp_path):
    from multigrasp.errors import InputError
    from multigrasp.shards import list_shards, load_shard
    from multigrasp.sim.datagen import DatagenConfig, run

    tiny = {
        "seed": 3,
        "shards": 1,
        "candidates_per_shard": 2,
        "max_samples_per_shard": 2,
        "k": 40,
        "max_kept": 2,
    }
    run(DatagenConfig(out=str(tmp_path), **tiny), workers=0, progress=False, log=lambda m: None)
    meta = load_shard(list_shards(tmp_path)[0])["meta_dict"]
    assert (meta["gripper"], meta["gripper_hash"]) == ("robotiq_3f_v3", load_gripper("robotiq_3f_v3").hash)
    with pytest.raises(InputError, match="gripper"):  # version 2 never mixes into version 3's folder
        run(
            DatagenConfig(out=str(tmp_path), gripper="robotiq_3f", **tiny),
            workers=0,
            progress=False,
            log=lambda m: None,
        )
