"""Routes of the web page and the small JSON endpoints it reads.

Always on (part of the API, useful to any client):

* ``GET /gripper`` — the gripper spec the running service uses: per grasp type its mode,
  grip, palm offset and the open hand's collision boxes in the gripper frame
  (:meth:`GripperSpec.collision_boxes`), plus the pre-grasp distance. The page draws the
  hands from this, so a new kinematic description shows up without touching the page.
* ``GET /stats`` — ``/metrics``'s health numbers as JSON (:mod:`.stats`); guarded like
  ``/metrics`` (``MULTIGRASP_AUTH_METRICS``).

With ``MULTIGRASP_UI=true`` (the default):

* ``GET /ui/`` — the page (static files inside the package, no network access needed);
  ``GET /ui/static/…`` its scripts; ``GET /ui/config`` says whether a key is needed.
  These hold no data and need no key: a browser cannot send a header when it loads a page.
* ``GET /ui/example-scene.npz`` — the bundled example scene, for "try it without code".
* ``GET /requests/recent`` — the last answered requests, newest first (:mod:`.recent`);
  ``GET /requests/recent/{request_id}`` — one of them with its display cloud.

Every data endpoint takes the same ``Authorization: Bearer KEY`` as ``POST /grasps``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

from fastapi import APIRouter, Depends, Query, Request
from fastapi.responses import FileResponse, RedirectResponse, Response

from multigrasp.gripper import GripperSpec, load_gripper
from multigrasp.service.auth import ApiKey, MetricsKey
from multigrasp.service.deps import MetricsDep, SettingsDep, StateDep
from multigrasp.service.errors import ERROR_RESPONSES, error_response
from multigrasp.service.schemas import ErrorResponse
from multigrasp.service.ui.recent import RecentRequests

STATIC_DIR = Path(__file__).parent / "static"
EXAMPLE_SCENE = Path(__file__).resolve().parents[2] / "examples" / "scene.npz"
# the page runs only its own files: no inline script, no other origin
PAGE_HEADERS = {
    "Content-Security-Policy": "default-src 'self'; script-src 'self'; style-src 'self'; "
    "img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'",
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Cache-Control": "no-cache",
}


def _responses(*codes: int) -> dict[int | str, dict[str, Any]]:
    extra = {404: {"model": ErrorResponse, "description": "not among the recent requests this worker keeps"}}
    return {c: extra.get(c) or ERROR_RESPONSES[c] for c in codes}


async def _spec(request: Request, state: StateDep) -> GripperSpec:
    """The engine's spec once the model is loaded (the object the filters use); before that
    the same file, read once."""
    if state.engine is not None:
        return state.engine.spec
    cached = getattr(request.app.state, "ui_gripper_spec", None)
    if cached is None:
        cached = load_gripper(state.settings.gripper)
        request.app.state.ui_gripper_spec = cached
    return cached


async def _recent(request: Request) -> RecentRequests:
    return request.app.state.ui_recent


GripperSpecDep = Annotated[GripperSpec, Depends(_spec)]
RecentDep = Annotated[RecentRequests, Depends(_recent)]


def gripper_json(spec: GripperSpec) -> dict[str, Any]:
    """The spec as JSON: what a viewer needs to draw each grasp type's open hand."""
    types = []
    for t in spec.grasp_types:
        boxes = spec.collision_boxes(t.index)
        types.append(
            {
                "index": t.index,
                "name": t.name,
                "mode": t.mode,
                "grip": t.grip,
                "palm_offset": float(t.palm_offset),
                "collision_boxes": {
                    "centers": boxes.centers.tolist(),
                    "rotations": boxes.rotations.tolist(),
                    "half_extents": boxes.half_extents.tolist(),
                },
            }
        )
    return {
        "name": spec.name,
        "version": spec.version,
        "hash": spec.hash,
        "pregrasp_distance": float(spec.pregrasp_distance),
        "frames": {
            "gripper": "origin at the candidate point c; +z approach, +x closing (thumb -> fingers), +y = z x x",
            "palm": "the response's `pose`: the gripper frame moved back by palm_offset along -z",
            "pregrasp": "the response's `pregrasp`: the palm frame moved back a further pregrasp_distance",
            "boxes": "collision_boxes are in the gripper frame: p = rotations[i] @ p_box + centers[i], "
            "|p_box| <= half_extents[i] (metres; rotations row-major)",
        },
        "types": types,
    }


info_router = APIRouter(tags=["ops"])
page_router = APIRouter(tags=["ui"])


@info_router.get("/gripper", responses=_responses(401))
async def gripper(_: ApiKey, spec: GripperSpecDep) -> dict[str, Any]:
    """The gripper spec the service uses: per grasp type its mode, palm offset and the open
    hand's collision boxes in the gripper frame; the pre-grasp distance."""
    return gripper_json(spec)


@info_router.get("/stats", responses=_responses(401))
async def stats(request: Request, _: MetricsKey, metrics: MetricsDep) -> dict[str, Any]:
    """Health in JSON, from the same samples as ``/metrics``: POST /grasps rate, p50/p95
    latency, 4xx/5xx, queue depth, the loaded model."""
    body, _content_type = metrics.exposition()
    out = request.app.state.ui_stats.summary(body.decode())
    outcomes = getattr(request.app.state, "outcomes", None)
    out["outcomes_enabled"] = bool(outcomes is not None and outcomes.enabled)
    return out


@page_router.get("/ui", include_in_schema=False)
async def page_redirect() -> Response:
    return RedirectResponse("ui/", status_code=307)  # relative: works behind a path prefix too


@page_router.get("/ui/", include_in_schema=False)
async def page() -> Response:
    return FileResponse(STATIC_DIR / "index.html", media_type="text/html", headers=PAGE_HEADERS)


@page_router.get("/ui/config", include_in_schema=False)
async def page_config(settings: SettingsDep) -> dict[str, Any]:
    """What the page must know before it has a key: whether it needs one."""
    return {"auth_required": settings.api_key is not None}


@page_router.get("/ui/example-scene.npz", include_in_schema=False)
async def example_scene(_: ApiKey) -> Response:
    """The bundled example scene (``points_i`` + ``camera_pose_i``), for trying the service."""
    return FileResponse(EXAMPLE_SCENE, media_type="application/octet-stream", filename="scene.npz")


@page_router.get("/requests/recent", responses=_responses(401, 422))
async def recent(
    _: ApiKey,
    buf: RecentDep,
    limit: Annotated[int | None, Query(ge=1, le=1000, description="at most this many, newest first")] = None,
) -> dict[str, Any]:
    """The last requests this worker answered, newest first: ranked grasps, timings, counts."""
    return {
        "capacity": buf.capacity,
        "max_points": buf.max_points,
        "requests": [e.summary() for e in buf.latest(limit)],
    }


@page_router.get("/requests/recent/{request_id}", responses=_responses(401, 404, 422))
async def recent_one(request_id: str, _: ApiKey, buf: RecentDep) -> dict[str, Any]:
    """One recent request with its cloud (downsampled, world frame, base64 float32)."""
    entry = buf.get(request_id)
    if entry is None:
        return error_response(
            404,
            "not_found",
            f"request {request_id!r} is not among the last {buf.capacity} "
            "requests this worker answered (MULTIGRASP_UI_RECENT)",
            "request_id",
        )
    return entry.detail()
