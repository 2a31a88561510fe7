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
DEFAULT_GRIPPER = "robotiq_3f"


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
    base: np.ndarray  # (2,) xy on the palm face
    outward: np.ndarray  # (2,) unit xy direction it leans when open, before scissor
    scissor_sign: float


@dataclass(frozen=True)
class GripperSpec:
    """A gripper read from its spec file. Geometry helpers return arrays, not objects."""

    name: str
    version: str
    source: Path
    palm_size: np.ndarray
    pregrasp_distance: float
    min_points_between_fingers: int
    modes: dict[str, float]  # mode -> scissor angle (rad)
    fingers: tuple[Finger, ...]
    link_lengths: np.ndarray
    link_thickness: float
    link_width: float
    open_joints: np.ndarray
    grasp_types: tuple[GraspType, ...]
    actuation: dict[str, float] = field(default_factory=dict)
    raw_text: str = ""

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
    def finger_axes(self, finger: Finger, mode: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors (U outward, T tangential, Z approach) of a finger's closing plane
        in the palm frame, for an operating mode (the scissor turns U about z)."""
        ang = self.modes[mode] * finger.scissor_sign
        c, s = np.cos(ang), np.sin(ang)
        ox, oy = finger.outward
        u = np.array([c * ox - s * oy, s * ox + c * oy, 0.0])
        z = np.array([0.0, 0.0, 1.0])
        return u, np.cross(z, u), z

    def finger_link_poses(
        self, finger: Finger, mode: str, joints: np.ndarray | None = None
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """(start point, unit direction) of each link in the palm frame, for joint angles
        ``joints`` (default: open). A joint angle > 0 turns the finger inward (closing)."""
        q = self.open_joints if joints is None else np.asarray(joints, float)
        u, _, z = self.finger_axes(finger, mode)
        point = np.array([finger.base[0], finger.base[1], 0.0])
        out, alpha = [], 0.0
        for length, qk in zip(self.link_lengths, q):
            alpha -= qk  # lean from +z toward +u
            direction = np.sin(alpha) * u + np.cos(alpha) * z
            out.append((point.copy(), direction))
            point = point + length * direction
        return out

    # ---- geometry in the palm frame ----------------------------------------------------
    def _palm_box(self) -> Boxes:
        half = self.palm_size / 2
        return Boxes(np.array([[0.0, 0.0, -half[2]]]), np.eye(3)[None], half[None])

    def _finger_boxes(self, mode: str) -> Boxes:
        centers, rots, halves = [], [], []
        for finger in self.fingers:
            _, t, _ = self.finger_axes(finger, mode)
            for (start, d), length in zip(self.finger_link_poses(finger, mode), self.link_lengths):
                perp = np.cross(t, d)  # in the closing plane, ⟂ to the link
                centers.append(start + d * length / 2)
                rots.append(np.stack([perp, t, d], axis=1))
                halves.append([self.link_thickness / 2, self.link_width / 2, length / 2])
        return Boxes(np.array(centers), np.array(rots), np.array(halves))

    def _swept_boxes(self, mode: str) -> Boxes:
        """Per finger, the box it sweeps while closing: from its open inner face to the
        hand's centre line, across its width, from the palm face to its open tip."""
        centers, rots, halves = [], [], []
        for finger in self.fingers:
            u, t, z = self.finger_axes(finger, mode)
            links = self.finger_link_poses(finger, mode)
            tip = links[-1][0] + links[-1][1] * self.link_lengths[-1]
            base = np.array([finger.base[0], finger.base[1], 0.0])
            inner = (tip - base) @ u - self.link_thickness / 2  # open inner face, along u
            centre_line = -(base @ u)  # where u meets the hand's axis (distance from base)
            lo, hi = min(centre_line, inner), max(centre_line, inner)
            mid_u = (lo + hi) / 2
            centers.append(base + mid_u * u + np.array([0.0, 0.0, tip[2] / 2]))
            rots.append(np.stack([u, t, z], axis=1))
            halves.append([(hi - lo) / 2, self.link_width / 2, tip[2] / 2])
        return Boxes(np.array(centers), np.array(rots), np.array(halves))

    # ---- per grasp type, in the gripper frame -------------------------------------------
    @cached_property
    def _collision_per_type(self) -> tuple[Boxes, ...]:
        return tuple(
            Boxes.concat([self._palm_box(), self._finger_boxes(t.mode)]).shifted(-t.palm_offset)
            for t in self.grasp_types
        )

    @cached_property
    def _swept_per_type(self) -> tuple[Boxes, ...]:
        return tuple(self._swept_boxes(t.mode).shifted(-t.palm_offset) for t in self.grasp_types)

    def collision_boxes(self, type_index: int) -> Boxes:
        """Palm + open fingers of grasp type ``type_index``, in its gripper frame."""
        return self._collision_per_type[type_index]

    def swept_boxes(self, type_index: int) -> Boxes:
        """The volume the fingers sweep while closing, in the type's gripper frame."""
        return self._swept_per_type[type_index]

    def palm_pose(self, position: np.ndarray, rotation: np.ndarray, type_index: int) -> np.ndarray:
        """4×4 world pose of the palm frame for a candidate (c, R) and a grasp type."""
        return _pose(position - rotation[..., :, 2] * self.palm_offsets[type_index], rotation)

    def pregrasp_pose(self, position: np.ndarray, rotation: np.ndarray, type_index: int) -> np.ndarray:
        """4×4 world pose of the palm frame at the pre-grasp, further back along −approach."""
        d = self.palm_offsets[type_index] + self.pregrasp_distance
        return _pose(position - rotation[..., :, 2] * d, rotation)


def _pose(position: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    out = np.zeros(rotation.shape[:-2] + (4, 4))
    out[..., :3, :3] = rotation
    out[..., :3, 3] = position
    out[..., 3, 3] = 1.0
    return out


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
        spec = GripperSpec(
            name=data["name"],
            version=str(data.get("version", "1")),
            source=path,
            palm_size=np.array(data["palm"]["size"], float),
            pregrasp_distance=float(data["approach"]["pregrasp_distance"]),
            min_points_between_fingers=int(data["approach"]["min_points_between_fingers"]),
            modes=modes,
            fingers=fingers,
            link_lengths=np.array(shape["link_lengths"], float),
            link_thickness=float(shape["thickness"]),
            link_width=float(shape["width"]),
            open_joints=np.array(shape["open_joints"], float),
            grasp_types=types,
            actuation={k: float(v) for k, v in data.get("actuation", {}).items()},
            raw_text=text,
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
    if len(spec.open_joints) != len(spec.link_lengths):
        raise GripperSpecError(f"gripper spec {path}: open_joints and link_lengths differ in length")
    return spec


__all__ = ["Boxes", "GraspType", "GripperSpec", "GripperSpecError", "load_gripper"]
