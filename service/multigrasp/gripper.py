"""The gripper as data: a spec file read into a typed :class:`GripperSpec`.

Why a spec file: the collision filters, the points-between-fingers filter, the network's
crop and the PyBullet hand must agree on one geometry. A different hand (another n, other
fingers) is a new ``grippers/NAME.toml``, not new code.

Frame convention — the only place it is defined
-----------------------------------------------
* **gripper frame**: origin at the candidate point ``c``; ``+z`` = approach direction,
  ``+x`` = closing direction (thumb → fingers), ``+y = z × x``. A candidate's rotation
  matrix ``R`` has these axes as its columns, in world coordinates: ``R[:, 0]`` closing,
  ``R[:, 1]`` hand axis, ``R[:, 2]`` approach.
* **palm frame**: same axes, origin at the centre of the palm face, ``c − d·z`` where ``d``
  is the grasp type's palm offset (1.9 cm encompassing, 8.22 cm fingertip).
* **pre-grasp**: palm frame moved a further ``pregrasp_distance`` back along ``−z``.

All boxes this module returns are :class:`Boxes` (centres, rotations, half extents) in the
**gripper frame** of one grasp type, ready for point-in-box tests on clouds already moved
into that frame.
"""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

GRIPPER_DIR = Path(__file__).parent / "grippers"
DEFAULT_GRIPPER = "robotiq_3f_v3"
CLOSING_STEPS = 16  # poses of the close sampled by closing_boxes: < 0.1 mm from the true extremes


class GripperSpecError(ValueError):
    """The gripper spec file is missing, malformed or inconsistent (names the file)."""


@dataclass(frozen=True)
class Boxes:
    """A set of oriented boxes: ``centers`` (m×3), ``rotations`` (m×3×3, box→frame),
    ``half_extents`` (m×3). Plain arrays so filters can test all boxes at once."""

    centers: np.ndarray
    rotations: np.ndarray
    half_extents: np.ndarray

    def __len__(self) -> int:
        return len(self.centers)

    def shifted(self, dz: float) -> Boxes:
        """The same boxes moved by ``dz`` along the frame's z axis."""
        return Boxes(self.centers + np.array([0.0, 0.0, dz]), self.rotations, self.half_extents)

    @staticmethod
    def concat(parts: list[Boxes]) -> Boxes:
        return Boxes(
            np.concatenate([b.centers for b in parts]),
            np.concatenate([b.rotations for b in parts]),
            np.concatenate([b.half_extents for b in parts]),
        )

    def contains(self, points: np.ndarray) -> np.ndarray:
        """Boolean (m×N): point j lies inside box i. ``points`` is N×3 in the boxes' frame."""
        local = np.einsum("mji,mnj->mni", self.rotations, points[None] - self.centers[:, None])
        return np.all(np.abs(local) <= self.half_extents[:, None], axis=-1)

    def corners(self) -> np.ndarray:
        """(m×8×3) box corners, for plots and the exact plane/box scene check."""
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
        local = signs[None] * self.half_extents[:, None]
        return self.centers[:, None] + np.einsum("mij,mkj->mki", self.rotations, local)


@dataclass(frozen=True)
class GraspType:
    """One of the hand's grasp types: an operating mode, a grip and a palm offset."""

    index: int
    name: str
    mode: str
    grip: str  # "encompassing" (power) or "fingertip" (precision)
    palm_offset: float


@dataclass(frozen=True)
class Finger:
    name: str
    base: np.ndarray  # (2,) xy of its scissor pivot (thumb: its base joint), below the palm face
    outward: np.ndarray  # (2,) unit xy direction it leans when open
    scissor_sign: float  # 1: the mode's scissor angle tilts it (B, C); 0: it has no scissor (A)


@dataclass(frozen=True)
class GripperSpec:
    """A gripper read from its spec file. Geometry helpers return arrays, not objects.

    Every finger is a chain: scissor pivot (``pivot_depth`` below the palm face) → base
    link (``base_link`` along the finger's approach) → knuckle ``joint_1`` → proximal →
    ``joint_2`` → middle → ``joint_3`` → distal. The scissor tilts a finger about an axis
    parallel to the closing direction (x), so its closing plane stays parallel to x–z: the
    tips move sideways (y), never along the closing direction."""

    name: str
    version: str
    source: Path
    palm_size: np.ndarray
    pregrasp_distance: float
    min_points_between_fingers: int
    modes: dict[str, float]  # mode -> scissor angle (rad); + spreads B and C apart
    fingers: tuple[Finger, ...]
    pivot_depth: float
    scissor_limits: np.ndarray  # (2,)
    base_link: float
    link_lengths: np.ndarray
    link_thickness: float
    link_width: float
    open_joints: np.ndarray
    joint_limits: np.ndarray  # (3, 2), in the convention of ``open_joints``
    grasp_types: tuple[GraspType, ...]
    actuation: dict[str, float] = field(default_factory=dict)
    raw_text: str = ""
    # the robot's TCP in the palm frame (4×4, palm→tool) from an optional [tool] table
    # (position, quaternion xyzw); None: the TCP is the palm frame. A request's tool_frame wins.
    tool_frame: np.ndarray | None = None

    # ---- identity -------------------------------------------------------------------
    @property
    def n_types(self) -> int:
        return len(self.grasp_types)

    @property
    def type_names(self) -> list[str]:
        return [t.name for t in self.grasp_types]

    @cached_property
    def palm_offsets(self) -> np.ndarray:
        """(n,) palm offset d per grasp type, in the spec's order."""
        return np.array([t.palm_offset for t in self.grasp_types])

    @cached_property
    def hash(self) -> str:
        """sha256 of the spec file's bytes: model files and datasets record it."""
        return hashlib.sha256(self.raw_text.encode()).hexdigest()[:16]

    def type_index(self, name: str) -> int:
        for t in self.grasp_types:
            if t.name == name:
                return t.index
        raise GripperSpecError(f"unknown grasp type {name!r}; known: {', '.join(self.type_names)}")

    # ---- kinematics ---------------------------------------------------------------------
    def scissor_angle(self, finger: Finger, mode: str) -> float:
        """The scissor joint angle of ``finger`` in ``mode`` (0 for the thumb)."""
        return float(self.modes[mode] * finger.scissor_sign)

    def tilt(self, finger: Finger, mode: str) -> np.ndarray:
        """3×3 rotation of the scissor: about the closing direction x, turning the finger's
        approach axis away from the centre plane (y = 0) for a positive angle."""
        a = -np.sign(finger.base[1]) * self.scissor_angle(finger, mode)
        c, s = np.cos(a), np.sin(a)
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])

    def pivot(self, finger: Finger) -> np.ndarray:
        """The finger's scissor pivot (the thumb's base joint) in the palm frame."""
        return np.array([finger.base[0], finger.base[1], -self.pivot_depth])

    def finger_axes(self, finger: Finger, mode: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors (U outward, T knuckle axis, Z finger approach) of a finger's closing
        plane in the palm frame, for an operating mode (the scissor tilts T and Z about x)."""
        r = self.tilt(finger, mode)
        u = r @ np.array([finger.outward[0], finger.outward[1], 0.0])
        z = r @ np.array([0.0, 0.0, 1.0])
        return u, np.cross(z, u), z

    def knuckle(self, finger: Finger, mode: str) -> np.ndarray:
        """Where ``joint_1`` sits: ``base_link`` from the pivot along the finger's approach."""
        return self.pivot(finger) + self.base_link * self.finger_axes(finger, mode)[2]

    def finger_link_poses(
        self, finger: Finger, mode: str, joints: np.ndarray | None = None
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """(start point, unit direction) of each link in the palm frame, for joint angles
        ``joints`` (default: open). A joint angle > 0 turns the finger inward (closing)."""
        q = self.open_joints if joints is None else np.asarray(joints, float)
        u, _, z = self.finger_axes(finger, mode)
        point = self.knuckle(finger, mode)
        out, alpha = [], 0.0
        for length, qk in zip(self.link_lengths, q):
            alpha -= qk  # lean from the finger's approach toward +u
            direction = np.sin(alpha) * u + np.cos(alpha) * z
            out.append((point.copy(), direction))
            point = point + length * direction
        return out

    def fingertip(self, finger: Finger, mode: str, joints: np.ndarray | None = None) -> np.ndarray:
        """The centre of the distal link's end face."""
        start, d = self.finger_link_poses(finger, mode, joints)[-1]
        return start + self.link_lengths[-1] * d

    @property
    def distal_coupling(self) -> float | None:
        """``[actuation] distal_coupling``: how far ``joint_3`` turns outward per unit of
        ``joint_1`` in a free close (the linkage's ratio); None where the spec has none: the
        distal link is then kept parallel to the approach and ``joint_1`` closes to its limit."""
        c = self.actuation.get("distal_coupling")
        return None if c is None else float(c)

    def distal_angle(self, q1: float, q2: float) -> float:
        """``joint_3`` of a finger whose distal joint follows the linkage (not curled) at
        ``joint_1`` = ``q1`` and ``joint_2`` = ``q2``."""
        c = self.distal_coupling
        if c is None:
            return -(q1 + q2)
        o = self.open_joints
        return float(o[2] - c * (q1 - o[0]) - (q2 - o[1]))

    def coupled_stop(self) -> float | None:
        """``joint_1`` at which a coupled distal joint reaches its outer limit in a free close:
        the linkage stops the proximal link there and the finger starts to curl (None without
        a coupling)."""
        c = self.distal_coupling
        if c is None:
            return None
        o, lo3 = self.open_joints, float(self.joint_limits[2][0])
        return float(min(self.joint_limits[0][1], o[0] + (o[2] - lo3) / c))

    def free_close(self, q1: float) -> np.ndarray:
        """Joint angles of a finger closing on nothing before its proximal link is stopped:
        ``joint_1`` at ``q1``, the middle link straight on, the distal joint following the
        linkage (:meth:`distal_angle`: joint_3 ≈ −joint_1, the pads near parallel)."""
        q2 = float(self.open_joints[1])
        return np.array([q1, q2, self.distal_angle(q1, q2)])

    def _pads_meet(self, mode: str) -> float:
        """``joint_1`` at which the thumb's and the other fingers' distal pads meet on the
        hand's centre plane x = 0 in a free close (bisection: monotonic in q1)."""
        lo, hi = float(self.open_joints[0]), float(self.joint_limits[0][1])

        def inner_x(f: Finger, q1: float) -> float:  # the pad face's distance from x = 0
            u, _, _ = self.finger_axes(f, mode)
            return (
                float(self.fingertip(f, mode, self.free_close(q1))[0] * np.sign(u[0]))
                - self.link_thickness / 2
            )

        if inner_x(self.fingers[0], hi) > 0:
            return hi
        for _ in range(60):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if inner_x(self.fingers[0], mid) > 0 else (lo, mid)
        return lo

    @cached_property
    def _strokes(self) -> dict[str, float]:
        out = {}
        for mode in self.modes:
            tips = [self.fingertip(f, mode) for f in self.fingers]
            thumb_y = tips[0][1]
            # opposing fingers whose open tips overlap sideways would meet: their stroke ends
            # where the pads touch (the real pinch stops there; PyBullet would let them pass)
            meet = any(abs(t[1] - thumb_y) < self.link_width for f, t in zip(self.fingers[1:], tips[1:]))
            end = self.coupled_stop() or float(self.joint_limits[0][1])
            out[mode] = min(self._pads_meet(mode), end) if meet else end
        return out

    def stroke_limit(self, mode: str) -> float:
        """The largest ``joint_1`` a finger reaches in ``mode``: the joint limit (or the
        :meth:`coupled_stop`), or in a mode whose fingers close onto each other (pinch) the
        angle at which the pads meet."""
        return self._strokes[mode]

    def closing_sweep(self, mode: str, steps: int = 64) -> np.ndarray:
        """(steps, 3) joint angles of a free close from open to the mode's stroke limit."""
        return np.array(
            [self.free_close(q) for q in np.linspace(self.open_joints[0], self.stroke_limit(mode), steps)]
        )

    # ---- geometry in the palm frame ----------------------------------------------------
    def _palm_box(self) -> Boxes:
        half = self.palm_size / 2
        return Boxes(np.array([[0.0, 0.0, -half[2]]]), np.eye(3)[None], half[None])

    def finger_boxes(self, mode: str, joints: np.ndarray | None = None) -> Boxes:
        """One box per link of every finger (thumb first), at ``joints`` (default open)."""
        centers, rots, halves = [], [], []
        for finger in self.fingers:
            _, t, _ = self.finger_axes(finger, mode)
            for (start, d), length in zip(self.finger_link_poses(finger, mode, joints), self.link_lengths):
                perp = np.cross(t, d)  # in the closing plane, ⟂ to the link
                centers.append(start + d * length / 2)
                rots.append(np.stack([perp, t, d], axis=1))
                halves.append([self.link_thickness / 2, self.link_width / 2, length / 2])
        return Boxes(np.array(centers), np.array(rots), np.array(halves))

    def _swept_boxes(self, mode: str) -> Boxes:
        """Per finger, in its closing plane, the box its pad sweeps in a free close: from
        its open inner face to the hand's centre plane, across its width, from the palm
        face to the highest its tip reaches on the way (above the open reach)."""
        centers, rots, halves = [], [], []
        sweep = self.closing_sweep(mode)
        for finger in self.fingers:
            u, t, z = self.finger_axes(finger, mode)
            pivot = self.pivot(finger)
            tips = np.array([self.fingertip(finger, mode, q) for q in sweep]) - pivot
            inner = tips[0] @ u - self.link_thickness / 2  # open inner face, along u
            centre_plane = -pivot[0] / u[0]  # where the finger's u axis meets x = 0
            lo_u, hi_u = min(centre_plane, inner), max(centre_plane, inner)
            lo_z, hi_z = self.pivot_depth / z[2], float((tips @ z).max())  # palm face .. top
            centers.append(pivot + (lo_u + hi_u) / 2 * u + (lo_z + hi_z) / 2 * z)
            rots.append(np.stack([u, t, z], axis=1))
            halves.append([(hi_u - lo_u) / 2, self.link_width / 2, (hi_z - lo_z) / 2])
        return Boxes(np.array(centers), np.array(rots), np.array(halves))

    # ---- per grasp type, in the gripper frame -------------------------------------------
    @cached_property
    def _collision_per_type(self) -> tuple[Boxes, ...]:
        return tuple(
            Boxes.concat([self._palm_box(), self.finger_boxes(t.mode)]).shifted(-t.palm_offset)
            for t in self.grasp_types
        )

    @cached_property
    def _swept_per_type(self) -> tuple[Boxes, ...]:
        return tuple(self._swept_boxes(t.mode).shifted(-t.palm_offset) for t in self.grasp_types)

    def collision_boxes(self, type_index: int) -> Boxes:
        """Palm + open fingers of grasp type ``type_index``, in its gripper frame."""
        return self._collision_per_type[type_index]

    @cached_property
    def _closing_per_type(self) -> tuple[Boxes, ...]:
        out = []
        for t in self.grasp_types:
            sweep = self.closing_sweep(t.mode, CLOSING_STEPS)
            parts = [self._palm_box()] + [self.finger_boxes(t.mode, q) for q in sweep]
            out.append(Boxes.concat(parts).shifted(-t.palm_offset))
        return tuple(out)

    def closing_boxes(self, type_index: int) -> Boxes:
        """Palm + every finger link at ``CLOSING_STEPS`` poses of a free close from open to
        the mode's stroke limit, in the type's gripper frame: everything the hand occupies at
        the palm pose from opening to closing. The close dips deeper than the open hand
        (the proximal link passes the vertical mid-stroke), so a scene check or a placement
        that looked at the open hand only would let the fingertips jam on the table."""
        return self._closing_per_type[type_index]

    @cached_property
    def _closing_hulls(self) -> tuple[np.ndarray, ...]:
        from scipy.spatial import ConvexHull

        out = []
        for i in range(self.n_types):
            corners = self.closing_boxes(i).corners().reshape(-1, 3)
            out.append(corners[ConvexHull(corners).vertices])
        return tuple(out)

    def closing_hull(self, type_index: int) -> np.ndarray:
        """(H×3) vertices of the convex hull of :meth:`closing_boxes` (gripper frame): a
        plane's closest approach to the whole closing hand is its closest hull vertex."""
        return self._closing_hulls[type_index]

    def closing_reach(self, type_index: int) -> float:
        """How far past the candidate point (along the approach) the fingers reach at the
        deepest of the close, at the type's nominal palm offset."""
        return float(self.closing_hull(type_index)[:, 2].max())

    def swept_boxes(self, type_index: int) -> Boxes:
        """The volume the fingers sweep while closing, in the type's gripper frame."""
        return self._swept_per_type[type_index]

    def palm_pose(
        self, position: np.ndarray, rotation: np.ndarray, type_index: int, backoff=0.0
    ) -> np.ndarray:
        """4×4 world pose of the palm frame for a candidate (c, R) and a grasp type; with
        ``backoff`` (placement along the approach) the palm sits that much further back."""
        d = self.palm_offsets[type_index] + np.asarray(backoff, float)[..., None]
        return _pose(position - rotation[..., :, 2] * d, rotation)

    def pregrasp_pose(
        self, position: np.ndarray, rotation: np.ndarray, type_index: int, backoff=0.0
    ) -> np.ndarray:
        """4×4 world pose of the palm frame at the pre-grasp, further back along −approach."""
        d = self.palm_offsets[type_index] + self.pregrasp_distance + np.asarray(backoff, float)[..., None]
        return _pose(position - rotation[..., :, 2] * d, rotation)


def _pose(position: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    out = np.zeros(rotation.shape[:-2] + (4, 4))
    out[..., :3, :3] = rotation
    out[..., :3, 3] = position
    out[..., 3, 3] = 1.0
    return out


def _tool_frame(table: dict | None, path: Path) -> np.ndarray | None:
    """The optional ``[tool]`` table (``position`` m, ``quaternion`` xyzw: the TCP in the palm
    frame) → a 4×4 palm→tool matrix."""
    if table is None:
        return None
    from scipy.spatial.transform import Rotation

    try:
        pos = np.asarray(table["position"], float).reshape(3)
        quat = np.asarray(table.get("quaternion", [0.0, 0.0, 0.0, 1.0]), float).reshape(4)
        if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(quat))):
            raise ValueError("not finite")
        out = np.eye(4)
        out[:3, :3] = Rotation.from_quat(quat).as_matrix()  # normalised; a zero quaternion raises
        out[:3, 3] = pos
        return out
    except (KeyError, TypeError, ValueError) as exc:
        raise GripperSpecError(
            f"gripper spec {path}: [tool] needs position (m) and quaternion xyzw ({exc})"
        ) from exc


def bundled_gripper(spec_hash: str) -> GripperSpec | None:
    """The bundled spec (``grippers/*.toml``) whose hash is ``spec_hash``, the default first;
    None if none is. Why: shards and model files record only the hash of the hand they were
    made for, and a tool reading them can then use that hand without being told its name."""
    names = [DEFAULT_GRIPPER] + sorted(
        p.stem for p in GRIPPER_DIR.glob("*.toml") if p.stem != DEFAULT_GRIPPER
    )
    for name in names:
        spec = load_gripper(name)
        if spec.hash == spec_hash:
            return spec
    return None


def load_gripper(name_or_path: str | Path = DEFAULT_GRIPPER) -> GripperSpec:
    """Read ``grippers/NAME.toml`` (or a path) into a validated :class:`GripperSpec`."""
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = GRIPPER_DIR / f"{name_or_path}.toml"
    try:
        text = path.read_text()
        data = tomllib.loads(text)
    except FileNotFoundError as exc:
        known = ", ".join(p.stem for p in GRIPPER_DIR.glob("*.toml"))
        raise GripperSpecError(f"gripper spec {path} not found (bundled: {known})") from exc
    except tomllib.TOMLDecodeError as exc:
        raise GripperSpecError(f"gripper spec {path} is not valid TOML: {exc}") from exc
    try:
        modes = {k: float(v["scissor"]) for k, v in data["modes"].items()}
        fingers = tuple(
            Finger(
                f["name"],
                np.array(f["base"], float),
                np.array(f["outward"], float) / np.linalg.norm(f["outward"]),
                float(f["scissor_sign"]),
            )
            for f in data["fingers"]
        )
        types = tuple(
            GraspType(i, t["name"], t["mode"], t["grip"], float(t["palm_offset"]))
            for i, t in enumerate(data["grasp_types"])
        )
        shape = data["finger_shape"]
        scissor = data["scissor"]
        spec = GripperSpec(
            name=data["name"],
            version=str(data.get("version", "1")),
            source=path,
            palm_size=np.array(data["palm"]["size"], float),
            pregrasp_distance=float(data["approach"]["pregrasp_distance"]),
            min_points_between_fingers=int(data["approach"]["min_points_between_fingers"]),
            modes=modes,
            fingers=fingers,
            pivot_depth=float(scissor["pivot_depth"]),
            scissor_limits=np.array(scissor["limits"], float),
            base_link=float(shape["base_link"]),
            link_lengths=np.array(shape["link_lengths"], float),
            link_thickness=float(shape["thickness"]),
            link_width=float(shape["width"]),
            open_joints=np.array(shape["open_joints"], float),
            joint_limits=np.array(shape["joint_limits"], float).reshape(-1, 2),
            grasp_types=types,
            actuation={k: float(v) for k, v in data.get("actuation", {}).items()},
            raw_text=text,
            tool_frame=_tool_frame(data.get("tool"), path),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise GripperSpecError(f"gripper spec {path} is malformed: missing or bad {exc}") from exc
    for t in types:
        if t.mode not in modes:
            raise GripperSpecError(f"gripper spec {path}: type {t.name!r} uses unknown mode {t.mode!r}")
        if t.grip not in ("encompassing", "fingertip"):
            raise GripperSpecError(f"gripper spec {path}: type {t.name!r} has grip {t.grip!r}")
    if len(set(spec.type_names)) != spec.n_types or spec.n_types == 0:
        raise GripperSpecError(f"gripper spec {path}: grasp type names must be unique and non-empty")
    if not len(spec.open_joints) == len(spec.link_lengths) == len(spec.joint_limits):
        raise GripperSpecError(
            f"gripper spec {path}: open_joints, joint_limits and link_lengths differ in length"
        )
    lo, hi = spec.joint_limits[:, 0], spec.joint_limits[:, 1]
    if np.any(spec.open_joints < lo - 1e-9) or np.any(spec.open_joints > hi + 1e-9):
        raise GripperSpecError(f"gripper spec {path}: open_joints lie outside joint_limits")
    for mode, angle in modes.items():
        if not spec.scissor_limits[0] <= angle <= spec.scissor_limits[1]:
            raise GripperSpecError(
                f"gripper spec {path}: mode {mode!r} scissor {angle} outside [scissor] limits"
            )
    return spec


__all__ = ["Boxes", "GraspType", "GripperSpec", "GripperSpecError", "load_gripper"]
