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
    bases = {f.name: f.base for f in spec.fingers}
    assert np.linalg.norm(bases["finger_b"] - bases["finger_c"]) == pytest.approx(0.072)
    assert bases["finger_b"][0] - bases["thumb"][0] == pytest.approx(0.091)
    assert spec.link_lengths.sum() == pytest.approx(0.134)
    # Open fingers: ≈ 154 mm between the thumb's and the fingers' distal pads (notes).
    thumb, fb = spec.fingers[0], spec.fingers[1]
    tip = lambda f: spec.finger_link_poses(f, "basic")[-1][0]
    gap = (tip(fb)[0] - tip(thumb)[0]) - spec.link_thickness
    assert 0.14 < gap < 0.17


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
