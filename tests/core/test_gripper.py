"""The gripper spec: the one hand that filters, crop and simulator share."""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.gripper import GRIPPER_DIR, GripperSpecError, load_gripper

PAPER_TYPES = ["wide_power", "wide_precision", "basic_power", "basic_precision", "pincher"]


@pytest.fixture(scope="module")
def spec():
    return load_gripper()


def test_types_in_paper_order_with_paper_offsets(spec):
    assert spec.type_names == PAPER_TYPES
    offsets = dict(zip(spec.type_names, spec.palm_offsets))
    assert offsets["wide_power"] == offsets["basic_power"] == pytest.approx(0.019)
    for name in ("wide_precision", "basic_precision", "pincher"):
        assert offsets[name] == pytest.approx(0.0822)
    grips = {t.name: t.grip for t in spec.grasp_types}
    assert grips["pincher"] == "fingertip" and grips["basic_power"] == "encompassing"


def test_robotiq_dimensions(spec):
    """The CAD-derived Robotiq 3F numbers (docs/gripper.md): finger bases, palm, links."""
    bases = {f.name: f.base for f in spec.fingers}
    assert np.linalg.norm(bases["finger_b"] - bases["finger_c"]) == pytest.approx(0.072)
    assert bases["finger_b"][0] - bases["thumb"][0] == pytest.approx(0.091)
    np.testing.assert_allclose(spec.palm_size, [0.133, 0.130, 0.105])  # closing × lateral × depth
    np.testing.assert_allclose(spec.link_lengths, [0.0573, 0.039, 0.038])
    assert spec.pivot_depth == pytest.approx(0.0294) and spec.base_link == pytest.approx(0.020)
    # Open: proximal and middle lean 29.25° outward, the distal link is parallel to the approach.
    for finger in spec.fingers:
        u, _, z = spec.finger_axes(finger, "basic")
        dirs = [d for _, d in spec.finger_link_poses(finger, "basic")]
        for d in dirs[:2]:
            assert np.degrees(np.arctan2(d @ u, d @ z)) == pytest.approx(29.25, abs=0.05)
        np.testing.assert_allclose(dirs[2], z, atol=1e-12)
    # Open pad-to-pad gap A ↔ B/C ≈ 170 mm (CAD).
    tip = lambda f: spec.fingertip(f, "basic")
    gap = (tip(spec.fingers[1])[0] - tip(spec.fingers[0])[0]) - spec.link_thickness
    assert gap == pytest.approx(0.170, abs=0.002)


def _reach(spec, mode: str, joints=None) -> float:
    """How far past the palm face the fingers reach (max z of their boxes)."""
    return float(spec.finger_boxes(mode, joints).corners()[..., 2].max())


@pytest.mark.parametrize("mode", ["basic", "wide", "pincher"])
def test_open_reach_and_reach_over_the_free_close(spec, mode):
    assert _reach(spec, mode) == pytest.approx(0.1125, abs=0.002)
    assert max(_reach(spec, mode, q) for q in spec.closing_sweep(mode)) == pytest.approx(0.125, abs=0.003)


def test_scissor_is_a_tilt_about_the_closing_direction(spec):
    """The pivot sits 29.4 mm below the palm face under B and C; turning the scissor moves
    the tips sideways only: their position along the closing direction stays put (< 1 mm)."""
    for finger in spec.fingers[1:]:
        np.testing.assert_allclose(spec.pivot(finger), [0.0455, finger.base[1], -0.0294])
        tips = {m: spec.fingertip(finger, m) for m in spec.modes}
        for m in ("wide", "pincher"):
            assert abs(tips[m][0] - tips["basic"][0]) < 1e-3
            assert abs(tips[m][1] - tips["basic"][1]) > 0.01
        # + spreads away from the centre plane, − turns toward it
        assert abs(tips["wide"][1]) > abs(tips["basic"][1]) > abs(tips["pincher"][1])


def _tip_boxes(spec, mode, q):
    """Corners of the distal boxes of thumb, B, C (in spec order) at joints ``q``."""
    corners = spec.finger_boxes(mode, q).corners()
    per = len(spec.link_lengths)
    return [corners[per * f + per - 1] for f in range(len(spec.fingers))]


@pytest.mark.parametrize(("name", "end_gap"), [("robotiq_3f", 0.0), ("robotiq_3f_v3", -0.0040)])
def test_pinch_is_a_parallel_jaw(name, end_gap):
    """B and C side by side form one jaw opposite A: over the free close the A-to-B/C pad
    gap falls strictly to contact, B and C stay within ±5 mm of touching, and the jaw stays
    centred on the hand's centre plane. With version 3's distal coupling the pads lean out
    while closing, so at the stroke's end (the pad faces meeting) the boxes' inner edges
    overlap by 4 mm; version 2's parallel pads end exactly in contact."""
    spec = load_gripper(name)
    sweep = spec.closing_sweep("pincher")
    gaps, bc = [], []
    for q in sweep:
        a, b, c = _tip_boxes(spec, "pincher", q)
        gaps.append(min(b[:, 0].min(), c[:, 0].min()) - a[:, 0].max())
        bc.append(b[:, 1].min() - c[:, 1].max())
        assert (b[:, 1].mean() + c[:, 1].mean()) / 2 == pytest.approx(0.0, abs=1e-9)
    assert np.all(np.diff(gaps) < 0)
    assert gaps[0] == pytest.approx(0.170, abs=0.003) and gaps[-1] == pytest.approx(end_gap, abs=5e-4)
    assert all(-0.005 <= g <= 0.005 for g in bc)
    jaw = 2 * abs(spec.fingertip(spec.fingers[1], "pincher")[1]) + spec.link_width  # across the tip faces
    assert jaw == pytest.approx(0.060, abs=0.003)


def test_wide_spreads_the_tips_and_basic_keeps_them_parallel(spec):
    for q in spec.closing_sweep("wide"):
        _, b, c = _tip_boxes(spec, "wide", q)
        assert b[:, 1].min() - c[:, 1].max() >= 0.070
    for q in spec.closing_sweep("basic"):
        for f in spec.fingers[1:]:
            for start, d in spec.finger_link_poses(f, "basic", q):
                assert start[1] == pytest.approx(f.base[1]) and d[1] == pytest.approx(0.0)
    # only the pinch's fingers close onto each other, so only its stroke is cut short
    assert spec.stroke_limit("pincher") < spec.stroke_limit("basic") == spec.stroke_limit("wide")


def test_boxes_are_proper_and_shifted_by_palm_offset(spec):
    for i in range(spec.n_types):
        boxes = spec.collision_boxes(i)
        r = boxes.rotations
        assert np.allclose(np.einsum("mji,mjk->mik", r, r), np.eye(3), atol=1e-12)
        assert np.allclose(np.linalg.det(r), 1.0)
        # The palm face sits at z = -d in the gripper frame: the palm box ends there.
        palm_top = boxes.centers[0, 2] + boxes.half_extents[0, 2]
        assert palm_top == pytest.approx(-spec.palm_offsets[i])


def test_wide_spreads_and_pincher_closes_the_finger_pair(spec):
    def pair_tip_gap(mode: str) -> float:
        tips = [spec.finger_link_poses(f, mode)[-1][0] for f in spec.fingers[1:]]
        return abs(tips[0][1] - tips[1][1])

    assert pair_tip_gap("wide") > pair_tip_gap("basic") > pair_tip_gap("pincher")


def test_a_point_between_open_fingers_is_swept_not_colliding(spec):
    i = spec.type_index("basic_power")
    p = np.array([[0.0, 0.0, 0.03]])  # just past the contact point, on the hand's axis
    assert not spec.collision_boxes(i).contains(p).any()
    assert spec.swept_boxes(i).contains(p).any()
    palm_point = np.array([[0.0, 0.0, -0.05]])
    assert spec.collision_boxes(i).contains(palm_point).any()


def test_a_second_gripper_is_a_new_spec_file(tmp_path):
    text = (GRIPPER_DIR / "robotiq_3f.toml").read_text()
    head, _, _ = text.partition("[[grasp_types]]")
    two = head + (
        '[[grasp_types]]\nname = "pinch"\nmode = "pincher"\ngrip = "fingertip"\npalm_offset = 0.05\n'
        '[[grasp_types]]\nname = "wrap"\nmode = "basic"\ngrip = "encompassing"\npalm_offset = 0.02\n'
    )
    path = tmp_path / "two_types.toml"
    path.write_text(two)
    other = load_gripper(path)
    assert other.n_types == 2 and other.type_names == ["pinch", "wrap"]
    assert other.hash != load_gripper().hash
    assert len(other.collision_boxes(1)) == len(load_gripper().collision_boxes(0))


def test_bad_spec_names_the_file(tmp_path):
    with pytest.raises(GripperSpecError, match="not found"):
        load_gripper("no_such_hand")
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\n')
    with pytest.raises(GripperSpecError, match="bad.toml"):
        load_gripper(bad)
    worse = tmp_path / "worse.toml"
    worse.write_text("name = [unclosed\n")
    with pytest.raises(GripperSpecError, match="worse.toml"):
        load_gripper(worse)
