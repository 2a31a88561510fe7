"""Grasp history: lower the scores of candidates that repeat a grasp that just failed.

Why: the paper's own named weakness is "no notion of grasp history" — its robot tried the
same grasp on the same object three times in a row and the trial ended. The network sees
one cloud and cannot know what was tried; the caller does. A request may carry its recent
failed attempts (the palm pose it executed, as returned, and the grasp type, in the world
frame of the camera poses); every (candidate, type) pair of the same type whose grasp is
within ``radius`` and ``angle`` of a failure has its probability multiplied by ``factor``
once per matching failure. Applied after EVAL and before ranking (:func:`multigrasp.detect.detect`).

What "the same grasp" means here:

* **Same spot**: the candidate point c (the point on the object the hand is centred on), not
  the palm: the palm sits d behind c (8.2 cm for fingertip types), so a 20° tilt about the same
  spot moves the palm ≈ 3 cm. The failure's c is recovered from its palm pose and its type's
  palm offset (c = palm + d·approach), exactly inverting ``GripperSpec.palm_pose``.
* **Same direction**: the rotation angle between the two hand frames, counting a 180° turn
  about the approach as the same frame — GEN's closing direction is an eigenvector whose
  sign is the solver's, not chosen (``gen.local_frames``), so two candidates at one spot
  with the same approach come out flipped about half of the time. The 90°-turned sibling
  GEN makes at every point is *not* the same grasp (it closes across the other axis).

Defaults, and why:

* ``radius`` 2 cm — GEN's frame radius (``gen.FRAME_RADIUS``): candidates closer than that
  share most of the neighbourhood their frame is estimated from, so GEN itself cannot tell
  them apart; a pile object (3–10 cm) keeps its other parts available.
* ``angle`` 20° — the frame turn between neighbouring candidates on a curved small object
  (a 3 cm radius cylinder's normal turns ≈ 19° per centimetre along it); an approach from
  another side, or the 90° sibling, is a different grasp.
* ``factor`` 0.5 per matching failure — one failure halves the score: a repeat the network
  rated 0.9 (→ 0.45) falls below any comparable fresh grasp, yet still beats a poor one
  (0.3), because the simulated (and real) outcome of one grasp is noisy and one failure is
  weak evidence; two failures quarter it.

Pure numpy on arrays: no HTTP, no spec object (palm offsets and type names are passed in).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from multigrasp.errors import InputError

DEFAULT_RADIUS = 0.02  # m
DEFAULT_ANGLE_DEG = 20.0
DEFAULT_FACTOR = 0.5
MAX_FAILURES = 100


@dataclass(frozen=True)
class History:
    """Recent failures as arrays: candidate points ``points`` (m×3, world), hand frames
    ``rotations`` (m×3×3, columns closing, axis, approach), ``types`` (m type indices), and
    the matching rule."""

    points: np.ndarray
    rotations: np.ndarray
    types: np.ndarray
    radius: float = DEFAULT_RADIUS
    angle_deg: float = DEFAULT_ANGLE_DEG
    factor: float = DEFAULT_FACTOR

    def __len__(self) -> int:
        return len(self.points)

    def validated(self, n_types: int) -> History:
        m = len(self.points)
        if self.points.shape != (m, 3) or self.rotations.shape != (m, 3, 3) or self.types.shape != (m,):
            raise InputError(
                "failures need m×3 points, m×3×3 rotations and m type indices", "history.failures"
            )
        if m and (self.types.min() < 0 or self.types.max() >= n_types):
            raise InputError(f"type indices must be in [0, {n_types})", "history.failures")
        if not (math.isfinite(self.radius) and self.radius >= 0):
            raise InputError("must be a distance ≥ 0 (metres)", "history.radius")
        if not (math.isfinite(self.angle_deg) and 0 <= self.angle_deg <= 180):
            raise InputError("must be an angle between 0 and 180 degrees", "history.angle_deg")
        if not (math.isfinite(self.factor) and 0 <= self.factor <= 1):
            raise InputError("must be between 0 (drop repeats) and 1 (no effect)", "history.factor")
        return self


def _grasp_pose(pose, field: str) -> np.ndarray:
    """A 4×4 palm pose, or position + quaternion xyzw (dict, pair or 7-vector), → 4×4."""
    from multigrasp.cloud import as_pose

    return as_pose(dict(pose) if isinstance(pose, Mapping) else pose, field, frame="palm→world")


def from_failures(
    failures: Sequence[tuple[object, str]],
    type_names: Sequence[str],
    palm_offsets: np.ndarray,
    radius: float = DEFAULT_RADIUS,
    angle_deg: float = DEFAULT_ANGLE_DEG,
    factor: float = DEFAULT_FACTOR,
    field: str = "history.failures",
) -> History:
    """(palm pose, type name) pairs — the ``pose`` and ``type`` of grasps the service
    returned and the robot executed without success — → :class:`History`. Errors name
    ``{field}[i].pose`` / ``{field}[i].type``."""
    names = list(type_names)
    if len(failures) > MAX_FAILURES:
        raise InputError(f"{len(failures)} failures; send at most the {MAX_FAILURES} most recent", field)
    points, rotations, types = [], [], []
    for i, (pose, name) in enumerate(failures):
        if name not in names:
            raise InputError(
                f"unknown grasp type {name!r}; choose from {', '.join(names)}", f"{field}[{i}].type"
            )
        t = names.index(name)
        m = _grasp_pose(pose, f"{field}[{i}].pose")
        rot = m[:3, :3]
        points.append(m[:3, 3] + rot[:, 2] * float(palm_offsets[t]))  # c = palm + d·approach
        rotations.append(rot)
        types.append(t)
    return History(
        np.array(points, float).reshape(-1, 3),
        np.array(rotations, float).reshape(-1, 3, 3),
        np.array(types, np.int64),
        float(radius),
        float(angle_deg),
        float(factor),
    ).validated(len(names))


def frame_cosines(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(m×p) cosine of the rotation angle between hand frames ``a`` (m×3×3) and ``b`` (p×3×3),
    counting a 180° turn about the approach as the same frame: a hand closes the same way
    turned over, so for "is this the same grasp" the closer of the two counts."""
    # trace(Aᵀ B) = 1 + 2 cos θ; the frame turned 180° about z negates the x and y columns
    same = np.einsum("mij,pij->mp", a[..., 2:], b[..., 2:])
    other = np.einsum("mij,pij->mp", a[..., :2], b[..., :2])
    return (same + np.abs(other) - 1.0) / 2.0


def matches(positions: np.ndarray, rotations: np.ndarray, n_types: int, history: History) -> np.ndarray:
    """(k×n int) how many failures each (candidate, type) pair repeats: same type, candidate
    points within ``radius``, frames within ``angle_deg`` (up to a turn of 180° about the
    approach)."""
    k = len(positions)
    out = np.zeros((k, n_types), np.int64)
    if k == 0 or len(history) == 0:
        return out
    near = np.linalg.norm(positions[:, None] - history.points[None], axis=-1) <= history.radius  # k×m
    cos_limit = math.cos(math.radians(history.angle_deg))
    aligned = frame_cosines(rotations, history.rotations) >= cos_limit - 1e-12
    hit = near & aligned
    for t in np.unique(history.types):
        out[:, t] = hit[:, history.types == t].sum(axis=1)
    return out


def apply(
    scores: np.ndarray,
    positions: np.ndarray,
    rotations: np.ndarray,
    history: History,
    feasible: np.ndarray | None = None,
) -> tuple[np.ndarray, int]:
    """Scores (k×n) × ``factor``^(matching failures); and how many pairs were lowered
    (counting only ``feasible`` ones when given: the pairs ranking can return)."""
    m = matches(positions, rotations, scores.shape[1], history)
    out = np.asarray(scores, np.float64) * np.power(history.factor, m)
    hit = (m > 0) & (history.factor < 1.0)
    if feasible is not None:
        hit &= feasible
    return out, int(hit.sum())


__all__ = [
    "DEFAULT_ANGLE_DEG",
    "DEFAULT_FACTOR",
    "DEFAULT_RADIUS",
    "MAX_FAILURES",
    "History",
    "apply",
    "frame_cosines",
    "from_failures",
    "matches",
]
