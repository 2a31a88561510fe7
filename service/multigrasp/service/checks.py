"""Semantic checks of a request that need the assembled scene (so they run after detection).

Why refuse a target that holds nothing: "grasp the object in this box" with a box (or mask)
that covers none of the points left after cropping, table removal and downsampling is a
caller's mistake — a box in the wrong frame or units, a mask for another cloud — and an empty
200 would read as "no feasible grasp on that object", sending the robot to look elsewhere.
A 422 that says how many points the scene has, and where they are, points at the fix.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from multigrasp.errors import InputError


def check_target_hit(request: Any, result: Any) -> None:
    """Raise :class:`InputError` (``target.box`` / ``target.mask``) when a target was given,
    the scene has points, and no candidate could be sampled inside the target."""
    target = getattr(request, "target", None)
    if target is None:
        return
    points = np.asarray(result.proposal.scene.points)
    if len(points) == 0 or result.counts.get("generated", 0) > 0:
        return
    lo, hi = points.min(axis=0), points.max(axis=0)
    where = f"the scene's {len(points)} points after preprocessing span {np.round(lo, 3).tolist()} … {np.round(hi, 3).tolist()} m"
    if target.box is not None:
        raise InputError(
            f"target box contains none of the scene's points ({where}); give the box in the world frame "
            "of the camera poses, in metres",
            field="target.box",
            code="empty_target",
        )
    raise InputError(
        "target mask selects none of the points left after preprocessing (workspace, table removal, "
        f"voxels); {where}",
        field="target.mask",
        code="empty_target",
    )
