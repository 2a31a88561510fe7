"""Ranking: the scored (candidate, type) matrix → the list a robot executes, best first.

Why more than the paper's "max entries of S": the paper's ranking returns one entry per
feasible (candidate, type) pair, so the top of the list is often one pose in several grasp
types. A robot whose first grasp fails wants its next options to be *different* grasps. So
the default ranking (``distinct``) returns distinct poses:

1. **Best type per pose.** Each candidate row keeps only its best feasible type (allowed by
   ``grasp_types``, at least ``min_probability``). The other types' probabilities, and which of
   them were feasible, travel with the grasp (``probabilities``, ``feasible``), so a caller that
   cannot execute the best type (arm reach, a mode change it cannot make) still has them. Rows
   the finger placement split one pose into (one per back-off) are one pose: step 2 drops all
   but the best, and ``detect.rank`` gathers the pose's types from all of them.
2. **Suppression.** Going down the list, a pose is dropped when an already kept pose is the
   same grasp: candidate points within ``radius`` *and* hand frames within ``angle_deg``.

What "the same grasp" means (the rule :mod:`multigrasp.history` uses for repeats):

* **Distance** between the sampled points, the point on the object the hand centres on (the
  response's ``contact_point``) — not the palm, which sits a type-dependent d behind it (a power
  and a fingertip grasp at one point have palms 3 cm apart and are still one spot on the
  object), nor the frame the finger placement moved back along the approach.
* **Angle** of the rotation between the two hand frames (columns closing, axis, approach),
  counting a 180° turn about the approach as the same frame: GEN's closing direction is an
  eigenvector whose sign is the solver's (``gen.local_frames``). The 90°-turned sibling GEN
  makes at every point closes across the other axis: a different grasp, kept.

Defaults 2 cm / 20°: GEN's frame radius (candidates closer than it share most of the
neighbourhood their frame comes from) and the frame turn between neighbouring candidates on
a small curved object; the reasoning is in :mod:`multigrasp.history`. ``per_type`` restores the
paper's list: every feasible (candidate, type) pair, no suppression.

Two robot-side options, applied here so every entry point (HTTP, CLI, Python) gets them:

* :class:`ApproachCone` — the approach (+z of the gripper frame) must lie within
  ``max_angle_deg`` of ``direction`` (e.g. top-down only). It depends on the candidate's frame
  alone, not the type, so ``detect`` applies it right after the filters: candidates outside
  the cone are neither cropped nor scored.
* A **tool frame** — the robot's TCP in the palm frame (4×4, palm→tool): the pose the arm is
  commanded to is ``palm_pose @ tool_frame`` (and the same for the pre-grasp). Identity when
  the TCP is the palm frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from multigrasp.cloud import as_pose
from multigrasp.errors import InputError
from multigrasp.history import frame_cosines

DEFAULT_RADIUS = 0.02  # m, between candidate points
DEFAULT_ANGLE_DEG = 20.0  # between hand frames, modulo the 180° turn about the approach
RANKINGS = ("distinct", "per_type")
MAX_TOOL_OFFSET = 2.0  # m: a TCP farther from the palm than this is a unit mistake (mm for m)


@dataclass(frozen=True)
class Suppression:
    """When two poses count as the same grasp (see the module docstring). ``radius`` 0 and
    ``angle_deg`` 0 keep every candidate's best type (one grasp per candidate pose)."""

    radius: float = DEFAULT_RADIUS
    angle_deg: float = DEFAULT_ANGLE_DEG

    def validated(self, field: str = "suppression") -> Suppression:
        if not _number_in(self.radius, 0.0, 1.0):
            raise InputError("must be a distance between 0 and 1 m", f"{field}.radius")
        if not _number_in(self.angle_deg, 0.0, 180.0):
            raise InputError("must be an angle between 0 and 180 degrees", f"{field}.angle_deg")
        return self


def _number_in(value: object, lo: float, hi: float) -> bool:
    """A real number (not a bool) in [lo, hi]."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        return False
    return math.isfinite(float(value)) and lo <= float(value) <= hi


@dataclass(frozen=True)
class ApproachCone:
    """Allowed approach directions: within ``max_angle_deg`` of ``direction`` (world frame,
    any length; the direction the hand moves in, e.g. (0, 0, −1) for top-down)."""

    direction: np.ndarray
    max_angle_deg: float = 30.0

    def validated(self, field: str = "approach") -> ApproachCone:
        d = np.asarray(self.direction, dtype=np.float64)
        if d.shape != (3,) or not np.all(np.isfinite(d)) or not np.linalg.norm(d) > 1e-9:
            raise InputError(
                "give a non-zero, finite 3-vector (world frame), e.g. [0, 0, -1]", f"{field}.direction"
            )
        if not _number_in(self.max_angle_deg, 0.0, 180.0):
            raise InputError("must be an angle between 0 and 180 degrees", f"{field}.max_angle_deg")
        return self

    @property
    def unit(self) -> np.ndarray:
        d = np.asarray(self.direction, dtype=np.float64)
        return d / np.linalg.norm(d)

    def contains(self, rotations: np.ndarray) -> np.ndarray:
        """(k bool) the candidates (k×3×3 frames) whose approach lies inside the cone."""
        cos_limit = math.cos(math.radians(float(self.max_angle_deg)))
        return rotations[:, :, 2] @ self.unit >= cos_limit - 1e-12


def as_tool_frame(value: object, field: str = "tool_frame") -> np.ndarray:
    """A palm→tool transform (4×4, a (position, quaternion xyzw) pair, a dict or a 7-vector)
    → a validated 4×4 rigid matrix; None → the identity (the TCP is the palm frame)."""
    if value is None:
        return np.eye(4)
    m = as_pose(value, field, frame="palm→tool")
    far = float(np.max(np.abs(m[:3, 3])))
    if not far <= MAX_TOOL_OFFSET:
        pose_form = isinstance(value, dict) or (isinstance(value, (tuple, list)) and len(value) == 2)
        raise InputError(
            f"the TCP lies {far:.3g} m from the palm along an axis; give metres, at most {MAX_TOOL_OFFSET} m",
            f"{field}.position" if pose_form else field,
        )
    return m


def frame_angles(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(m×p degrees) rotation angle between hand frames ``a`` (m×3×3) and ``b`` (p×3×3),
    counting a 180° turn about the approach as the same frame."""
    return np.degrees(np.arccos(np.clip(frame_cosines(a, b), -1.0, 1.0)))


def suppress(
    positions: np.ndarray, rotations: np.ndarray, order: np.ndarray, rule: Suppression, limit: int
) -> np.ndarray:
    """Greedy suppression: walk ``order`` (best first) and keep a pose unless a kept one is the
    same grasp under ``rule``; stop after ``limit`` kept. Returns the kept indices, best first.

    A k-d tree answers "which poses lie within the radius" once per kept pose, so the cost
    grows with what is returned, not with the square of what was scored."""
    order = np.asarray(order, dtype=np.int64)
    if rule.radius <= 0 or rule.angle_deg <= 0 or len(order) == 0:
        return order[:limit]
    tree = cKDTree(positions)
    dropped = np.zeros(len(positions), bool)
    kept: list[int] = []
    for i in order:
        if dropped[i]:
            continue
        kept.append(int(i))
        if len(kept) >= limit:
            break
        near = np.asarray(tree.query_ball_point(positions[i], rule.radius * (1 + 1e-9)), dtype=np.int64)
        near = near[~dropped[near]]
        if len(near):
            same = frame_angles(rotations[i][None], rotations[near])[0] <= rule.angle_deg + 1e-9
            dropped[near[same]] = True
    return np.asarray(kept, dtype=np.int64)


def select(
    scores: np.ndarray,
    positions: np.ndarray,
    rotations: np.ndarray,
    top_k: int,
    ranking: str = "distinct",
    rule: Suppression | None = None,
) -> list[tuple[int, int]]:
    """(row, type) pairs to return, best first. ``scores`` (f×n) holds −inf where a pair may
    not be returned (infeasible, a masked type, below ``min_probability``); ``positions`` /
    ``rotations`` are the f rows' candidate points and frames."""
    f, n = scores.shape
    if ranking == "per_type":
        flat = np.argsort(-scores, axis=None, kind="stable")[:top_k]
        pairs = [divmod(int(i), n) for i in flat]
        return [(r, t) for r, t in pairs if np.isfinite(scores[r, t])]
    if ranking != "distinct":
        raise InputError(f"must be one of {', '.join(RANKINGS)}", "ranking")
    if f == 0:
        return []
    best_type = np.argmax(scores, axis=1)
    best = scores[np.arange(f), best_type]
    rows = np.flatnonzero(np.isfinite(best))
    rows = rows[np.argsort(-best[rows], kind="stable")]
    kept = suppress(positions, rotations, rows, rule or Suppression(), top_k)
    return [(int(r), int(best_type[r])) for r in kept]


def pose_conflicts(positions: np.ndarray, rotations: np.ndarray, rule: Suppression) -> int:
    """How many pairs of the given poses are the same grasp under ``rule`` (0 for a distinct
    list): the check a caller (and the tests) can run on any returned list."""
    if len(positions) < 2:
        return 0
    dist = np.linalg.norm(positions[:, None] - positions[None], axis=-1)
    ang = frame_angles(rotations, rotations)
    same = (dist <= rule.radius) & (ang <= rule.angle_deg)
    return int(np.triu(same, 1).sum())


__all__ = [
    "DEFAULT_ANGLE_DEG",
    "DEFAULT_RADIUS",
    "MAX_TOOL_OFFSET",
    "RANKINGS",
    "ApproachCone",
    "Suppression",
    "as_tool_frame",
    "frame_angles",
    "pose_conflicts",
    "select",
    "suppress",
]
