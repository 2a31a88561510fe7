"""Typed results: a :class:`Grasp` is a palm pose, a grasp type and a probability.

Why numpy arrays and not nested lists: robot code multiplies poses (``T_base_cam @
grasp.matrix``) and reads axes (``grasp.approach``) straight away.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


def _vec(value: Any) -> np.ndarray:
    return np.asarray(value, dtype=np.float64)


@dataclass(frozen=True)
class Grasp:
    """One grasp in the world frame the camera poses were given in.

    ``matrix`` is the 4×4 palm pose at grasp time (palm centre c − d·approach; columns: closing,
    axis, approach, position); ``pregrasp_matrix`` the palm pose before the straight approach.
    ``tool_matrix`` / ``tool_pregrasp_matrix`` are where the robot's TCP goes (``matrix @
    tool_frame``; the palm poses when the request gave no tool frame): command the arm to these.
    ``feasible_types``: the types feasible at this pose, best first (``type`` is the first); with
    ``probabilities`` they are this pose's alternatives when ``type`` cannot be executed.
    """

    id: int
    type: str
    type_index: int
    probability: float
    probabilities: dict[str, float]
    matrix: np.ndarray
    pregrasp_matrix: np.ndarray
    position: np.ndarray
    quaternion: np.ndarray  # x, y, z, w
    contact_point: np.ndarray
    approach: np.ndarray
    closing: np.ndarray
    axis: np.ndarray
    candidate_index: int
    feasible_types: tuple[str, ...] = ()
    tool_matrix: np.ndarray | None = None
    tool_pregrasp_matrix: np.ndarray | None = None
    # m from contact_point back to the palm along −approach: the type's offset, plus the
    # service's finger placement back-off where the close would otherwise touch the table
    palm_offset: float | None = None

    @classmethod
    def from_json(cls, g: dict[str, Any]) -> Grasp:
        return cls(
            id=int(g["id"]),
            type=str(g["type"]),
            type_index=int(g["type_index"]),
            probability=float(g["probability"]),
            probabilities={str(k): float(v) for k, v in g["probabilities"].items()},
            matrix=_vec(g["pose"]["matrix"]),
            pregrasp_matrix=_vec(g["pregrasp"]["matrix"]),
            position=_vec(g["pose"]["position"]),
            quaternion=_vec(g["pose"]["quaternion"]),
            contact_point=_vec(g["contact_point"]),
            approach=_vec(g["approach"]),
            closing=_vec(g["closing"]),
            axis=_vec(g["axis"]),
            candidate_index=int(g["candidate_index"]),
            feasible_types=tuple(str(t) for t in g.get("feasible_types", (g["type"],))),
            # a service without tool frames: the TCP is the palm frame
            tool_matrix=_vec(g.get("tool_pose", g["pose"])["matrix"]),
            tool_pregrasp_matrix=_vec(g.get("tool_pregrasp", g["pregrasp"])["matrix"]),
            palm_offset=float(g["palm_offset"]) if "palm_offset" in g else None,
        )

    @property
    def pregrasp_position(self) -> np.ndarray:
        return self.pregrasp_matrix[:3, 3]

    def alternatives(self) -> list[tuple[str, float]]:
        """(type, probability) of the other types feasible at this pose, best first."""
        return [(t, self.probabilities[t]) for t in self.feasible_types if t != self.type]


@dataclass(frozen=True)
class GraspResult:
    """The ranked grasps (best first) plus what the pipeline did to find them."""

    grasps: list[Grasp]
    request_id: str
    frame_id: str | None
    counts: dict[str, int]
    timings_ms: dict[str, float]
    rounds: int
    num_candidates: int
    model_name: str
    model_version: str
    raw: dict[str, Any] = field(repr=False, compare=False, default_factory=dict)
    # what the service assumed ({"code", "message"}: table_not_found, many_invalid_points,
    # camera_frame) and which scene checks ran (table used, approach-from-below applied/skipped)
    warnings: list[dict[str, str]] = field(default_factory=list)
    checks: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_json(cls, body: dict[str, Any]) -> GraspResult:
        return cls(
            grasps=[Grasp.from_json(g) for g in body["grasps"]],
            request_id=str(body["request_id"]),
            frame_id=body.get("frame_id"),
            counts={k: int(v) for k, v in body["counts"].items()},
            timings_ms={k: float(v) for k, v in body["timings_ms"].items()},
            rounds=int(body["rounds"]),
            num_candidates=int(body["num_candidates"]),
            model_name=str(body["model"]["name"]),
            model_version=str(body["model"]["version"]),
            raw=body,
            warnings=[dict(w) for w in body.get("warnings") or []],
            checks=dict(body.get("checks") or {}),
        )

    def __len__(self) -> int:
        return len(self.grasps)

    def __iter__(self):
        return iter(self.grasps)

    def __getitem__(self, i: int) -> Grasp:
        return self.grasps[i]

    @property
    def warning_codes(self) -> list[str]:
        return [w.get("code", "") for w in self.warnings]

    @property
    def best(self) -> Grasp | None:
        return self.grasps[0] if self.grasps else None
