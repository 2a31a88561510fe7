"""The service's engine: a validated request → ``multigrasp.detect.detect`` → response bytes.

Why a separate module: the app (HTTP, admission, auth) and this engine (model, scorer thread,
conversions between the API's pydantic shapes and the core's plain arrays) change for
different reasons. The pydantic schemas stay at the edge: they are converted to the core's
arguments once here, and the core's arrays back to JSON once here.
"""

from __future__ import annotations

import base64
import io
import json
import logging
import re
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np
from PIL import Image
from scipy.spatial.transform import Rotation

from multigrasp.detect import DetectionResult, DetectOptions, detect, warm_up_scene
from multigrasp.errors import InputError
from multigrasp.gripper import GripperSpec, load_gripper
from multigrasp.history import History, from_failures
from multigrasp.placement import PlacementOptions
from multigrasp.ranking import ApproachCone, Suppression
from multigrasp.segments import SegmentOptions
from multigrasp.service.batching import MicroBatcher
from multigrasp.service.checks import check_target_hit
from multigrasp.service.decoding import decode_request
from multigrasp.service.metrics import Metrics
from multigrasp.service.schemas import GraspRequest, Plane, PoseIn
from multigrasp.service.settings import Settings

if TYPE_CHECKING:
    from multigrasp.cloud import SceneCloud
    from multigrasp.network import Scorer

log = logging.getLogger("multigrasp.service.engine")


@dataclass(frozen=True)
class Served:
    """One answered ``POST /grasps``, as the engine hands it to every subscriber.

    ``response`` is a read-only view of the response so far, with what earlier subscribers
    returned already merged in (the recent-requests buffer sees the store's ``outcome_id``);
    it is live only during the call (the engine moves ``grasps`` out to serialise them), so a
    subscriber keeps references to what it needs."""

    request_id: str | None
    request: GraspRequest
    arrays: list[np.ndarray]  # the decoded clouds, camera frame
    result: DetectionResult
    response: Mapping[str, Any]
    model: Mapping[str, str]  # name and version of the loaded model
    spec: GripperSpec
    n_points: int  # points per crop the model reads


@dataclass(frozen=True)
class Subscriber:
    """A feature that sees every answered request: ``fn(served)`` runs in the request thread
    after detection and returns response fields to add (or ``None``). ``timing``, if set, is
    the ``timings_ms`` key its own time is reported under."""

    name: str
    fn: Callable[[Served], Mapping[str, Any] | None]
    timing: str | None = None


def _poses_json(matrices: np.ndarray) -> list[dict[str, Any]]:
    """m×4×4 poses → JSON dicts, with one ``Rotation.from_matrix`` over the whole stack (one
    call per matrix costs as much as the stacked call each, for identical quaternions)."""
    matrices = np.asarray(matrices, dtype=np.float64).reshape(-1, 4, 4)
    if not len(matrices):
        return []
    quats = Rotation.from_matrix(matrices[:, :3, :3]).as_quat().tolist()
    return [
        {"position": m[:3, 3].tolist(), "quaternion": q, "matrix": m.tolist()}
        for m, q in zip(matrices, quats)
    ]


class Engine:
    """Model + gripper spec + micro-batching scorer of one worker process; ``subscribers``
    run in order on every answered request (``create_app`` chooses them)."""

    def __init__(
        self,
        settings: Settings,
        metrics: Metrics,
        spec: GripperSpec,
        scorer: Scorer,
        subscribers: tuple[Subscriber, ...] = (),
    ):
        self.settings = settings
        self.metrics = metrics
        self.spec = spec
        self.scorer = scorer
        self.subscribers = tuple(subscribers)
        card = scorer.card
        self.config_name = str(card.get("config", {}).get("name", "?"))
        self.model_ref = {
            "name": str(card.get("name") or settings.model_path.stem),
            "version": str(card.get("version", "?")),
        }
        self.batcher = MicroBatcher(
            scorer,
            max_candidates=settings.batch_max_candidates,
            wait_ms=settings.batch_wait_ms,
            on_batch=self._on_batch,
        ).start()

    @classmethod
    def load(cls, settings: Settings, metrics: Metrics, subscribers: tuple[Subscriber, ...] = ()) -> Engine:
        from multigrasp.network import load_model  # torch: imported by the loader thread only

        spec = load_gripper(settings.gripper)
        scorer = load_model(settings.model_path, spec, threads=settings.torch_threads or None)
        if settings.mirror_average is not None:  # the operator's latency / accuracy trade-off
            scorer.set_mirror_average(settings.mirror_average)
        return cls(settings, metrics, spec, scorer, subscribers)

    def _on_batch(self, candidates: int, requests: int) -> None:
        self.metrics.batch_size.observe(candidates)
        self.metrics.batch_requests.observe(requests)

    def close(self) -> None:
        self.batcher.stop()

    # ---- warm-up and card ------------------------------------------------------------------
    def warmup(self) -> None:
        """One real detection on the synthetic box-on-a-table scene (``detect.warm_up_scene``,
        camera-sized) and camera-sized bodies through the decoder: compiles the numba kernels,
        builds the gripper grids, runs the model and makes the first-time imports and heap
        growth, so ``/readyz`` means *fast* (docs/decisions.md, "Warm-up")."""
        self._warm_decode()
        local, cam = warm_up_scene()
        # request defaults (table "auto": RANSAC), so the paths a request takes are warm;
        # the second round uses a known plane and a target box for the remaining paths
        for extra in (
            {},
            {
                "table": {"a": 0, "b": 0, "c": 1, "d": 0},
                "target": {"box": {"min": [-0.1] * 3, "max": [0.1] * 3}},
            },
        ):
            request = GraspRequest.model_validate(
                {
                    "clouds": [{"camera_pose": cam.tolist()}],
                    "num_candidates": 400 if not extra else 40,
                    **extra,
                }
            )
            self.detect(request, [local], record=False)

    def _warm_decode(self, clouds: int = 2, points: int = 150_000) -> None:
        """A client-shaped multipart ``.npy`` body through :func:`decode_request` (imports,
        the multipart parser, the npy fast path, buffers of a real upload's size), then a
        depth PNG and a PointCloud2, so the first camera's request is not the slow one."""
        points = max(1, min(points, self.settings.max_points // clouds))
        buf = io.BytesIO()
        np.save(buf, np.full((points, 3), 0.5, np.float32), allow_pickle=False)
        entries = json.dumps({"clouds": [{"camera_pose": np.eye(4).tolist()}] * clouds}).encode()
        head = b'--warmup\r\nContent-Disposition: form-data; name="%s"; filename="%s"\r\nContent-Type: %s\r\n\r\n'
        body = head % (b"request", b"request.json", b"application/json") + entries + b"\r\n"
        for i in range(clouds):
            body += head % (b"cloud", b"cloud_%d.npy" % i, b"application/x-npy") + buf.getvalue() + b"\r\n"
        payload, _ = decode_request(
            "multipart/form-data; boundary=warmup", body + b"--warmup--\r\n", self.settings.max_points
        )
        GraspRequest.model_validate(payload)
        side = int(min(48, np.sqrt(self.settings.max_points / 2)))  # both clouds within the point limit
        if side >= 1:
            payload, _ = decode_request(
                "application/json",
                json.dumps({"clouds": _camera_entries(side)}).encode(),
                self.settings.max_points,
            )
            GraspRequest.model_validate(payload)

    def card_json(self) -> dict[str, Any]:
        card = dict(self.scorer.card)
        return {
            "name": self.model_ref["name"],
            "version": self.model_ref["version"],
            "gripper": {"name": self.spec.name, "hash": self.spec.hash, "types": list(self.spec.type_names)},
            "model": {k: v for k, v in card.items() if k not in ("state_dict",)},
            "scorer": self.scorer.describe() | {"path": str(self.settings.model_path)},
            "api_version": "1",
        }

    # ---- one request ---------------------------------------------------------------------
    def handle(self, content_type: str | None, body: bytes, request_id: str | None) -> bytes:
        """Decode, validate, detect, serialise: runs in a request worker thread."""
        t0 = time.perf_counter()
        payload, arrays = decode_request(
            content_type, body, self.settings.max_points, self.settings.max_clouds
        )
        request = GraspRequest.model_validate(payload)
        decode_ms = (time.perf_counter() - t0) * 1e3
        out = self.detect(request, arrays, request_id=request_id)
        out["timings_ms"]["decode"] = decode_ms
        # the grasp list is the bulk of the bytes: encode it first so that its cost is part of
        # the reported ``serialise`` time, then splice it into the (small) envelope
        t1 = time.perf_counter()
        grasps = json.dumps(out.pop("grasps"), separators=(",", ":"), allow_nan=False)
        out["timings_ms"]["serialise"] = (
            out["timings_ms"].get("serialise", 0.0) + (time.perf_counter() - t1) * 1e3
        )
        rest = json.dumps(out, separators=(",", ":"), allow_nan=False)
        return ('{"grasps":' + grasps + "," + rest[1:]).encode()

    def _check_limits(self, request: GraspRequest) -> None:
        """This service's candidate limit (``MULTIGRASP_MAX_CANDIDATES``) and what a request
        must say consistently about its frames. The cloud count is the decoder's to check
        (before it decodes a cloud), the options' meaning the core's (``DetectOptions.validated``)."""
        s = self.settings
        if request.num_candidates > s.max_candidates:
            raise InputError(
                f"{request.num_candidates} candidates asked; the limit is {s.max_candidates} "
                "(MULTIGRASP_MAX_CANDIDATES)",
                field="num_candidates",
            )
        posed = [c.camera_pose is not None for c in request.clouds]
        if any(posed) and not all(posed):
            i = posed.index(False)
            raise InputError(
                "missing camera pose: give every cloud its camera→world pose, or none of them (then the points "
                "stay in the camera frame: identity)",
                field=f"clouds[{i}].camera_pose",
            )
        frames = {c.frame_id for c in request.clouds if c.frame_id is not None}
        if len(frames) > 1:
            raise InputError(
                f"camera poses are given in different frames {sorted(frames)}; express them in one",
                field="clouds",
            )

    def _check_model_types(self, options: DetectOptions) -> None:
        """After the core accepted the types for the gripper: the loaded model must score one."""
        types = options.grasp_types
        if types is not None and not set(types) & set(self.scorer.type_names):
            raise InputError(
                f"the loaded model scores only {', '.join(self.scorer.type_names)}", field="grasp_types"
            )

    def _options(self, request: GraspRequest) -> DetectOptions:
        """The request as the core's options, checked by the core (unknown types, obstacles,
        segments, history) and then against the model."""
        table: str | tuple[float, float, float, float] | Plane | None = request.table
        if table == "none":
            table = None
        if isinstance(table, Plane):
            table = (table.a, table.b, table.c, table.d)
        target = request.target
        options = DetectOptions(
            num_candidates=request.num_candidates,
            grasp_types=list(request.grasp_types) if request.grasp_types else None,
            workspace=None if request.workspace is None else [request.workspace.min, request.workspace.max],
            table=table,
            voxel_size=request.voxel_size,
            placement=PlacementOptions(margin=request.placement_margin),
            auto_workspace=request.auto_workspace,
            target_box=None if target is None or target.box is None else [target.box.min, target.box.max],
            target_mask=None
            if target is None or target.mask is None
            else [np.asarray(m, dtype=bool) for m in target.mask],
            top_k=request.top_k,
            min_probability=request.min_probability,
            max_retries=request.max_retries,
            seed=request.seed,
            max_scored=request.max_scored,
            obstacles=[o.model_dump() for o in request.obstacles] or None,
            n_points=self.scorer.n_points,  # crop only as many points as the model reads
            # the table's points in the crop only for a model trained that way (its config)
            table_in_crop=bool(self.scorer.card.get("config", {}).get("table_in_crop", False)),
            segments=self._segments(request),
            history=self._history(request),
            **self._ranking(request),
        ).validated(self.spec)
        self._check_model_types(options)
        return options

    @staticmethod
    def _ranking(request: GraspRequest) -> dict[str, Any]:
        """The ranking options (``multigrasp.ranking``) as ``DetectOptions`` keywords."""
        cone, tool = request.approach, request.tool_frame
        return {
            "ranking": request.ranking,
            "suppression": Suppression(request.suppression.radius, request.suppression.angle_deg),
            "approach": None
            if cone is None
            else ApproachCone(np.asarray(cone.direction), cone.max_angle_deg),
            "tool_frame": tool.model_dump() if isinstance(tool, PoseIn) else tool,
        }

    @staticmethod
    def _segments(request: GraspRequest) -> SegmentOptions | None:
        seg = request.segments
        if seg is None or not seg.enabled:
            return None
        return SegmentOptions(eps=seg.eps, min_points=seg.min_points)

    def _history(self, request: GraspRequest) -> History | None:
        h = request.history
        if h is None or not h.failures:
            return None
        failures = [
            (f.pose.model_dump() if isinstance(f.pose, PoseIn) else f.pose, f.type) for f in h.failures
        ]
        return from_failures(
            failures,
            self.spec.type_names,
            self.spec.palm_offsets,
            radius=h.radius,
            angle_deg=h.angle_deg,
            factor=h.factor,
        )

    def detect(
        self,
        request: GraspRequest,
        arrays: list[np.ndarray],
        request_id: str | None = None,
        record: bool = True,
    ) -> dict[str, Any]:
        """Run the pipeline; the response as a JSON-ready dict. ``record``: hand the answer to
        the subscribers and the metrics (the warm-up does not)."""
        self._check_limits(request)
        poses = [_pose_of(c.camera_pose) for c in request.clouds]
        options = self._options(request)
        t0 = time.perf_counter()
        try:
            result = detect(arrays, poses, options, self.spec, self.batcher)
        except InputError as exc:
            exc.field = _kind_field(exc.field, request)
            raise
        check_target_hit(request, result)  # a target holding no points is the caller's mistake: 422
        total_ms = (time.perf_counter() - t0) * 1e3
        t1 = time.perf_counter()
        out = self.response(result, request, request_id, total_ms)
        out["timings_ms"]["serialise"] = (time.perf_counter() - t1) * 1e3  # handle() adds the JSON encoding
        if record:
            self._publish(request, arrays, result, out, request_id)
            self.metrics.observe_detection(
                out["timings_ms"], out["counts"], out["rounds"], [g["type"] for g in out["grasps"]]
            )
        return out

    def _publish(
        self,
        request: GraspRequest,
        arrays: list[np.ndarray],
        result: DetectionResult,
        out: dict[str, Any],
        request_id: str | None,
    ) -> None:
        """Call the subscribers in order, merging the fields each returns into ``out``. A
        subscriber that raises is logged and passed over: a feature never fails a request."""
        if not self.subscribers:
            return
        served = Served(
            request_id,
            request,
            arrays,
            result,
            MappingProxyType(out),
            self.model_ref,
            self.spec,
            self.scorer.n_points,
        )
        for sub in self.subscribers:
            t0 = time.perf_counter()
            try:
                added = sub.fn(served)
            except Exception:
                log.exception("a subscriber of answered requests failed", extra={"subscriber": sub.name})
                continue
            if added:
                out.update(added)
            if sub.timing is not None:
                out["timings_ms"][sub.timing] = (time.perf_counter() - t0) * 1e3

    def response(
        self, result: DetectionResult, request: GraspRequest, request_id: str | None, total_ms: float
    ) -> dict[str, Any]:
        names = list(self.spec.type_names)
        grasps = []
        # palm, pre-grasp and the TCP's two poses of all grasps in one conversion (see _poses_json)
        poses = _poses_json(
            [
                (
                    g.palm_pose,
                    g.pregrasp_pose,
                    _or(g.tool_pose, g.palm_pose),
                    _or(g.tool_pregrasp_pose, g.pregrasp_pose),
                )
                for g in result.grasps
            ]
        )
        for rank, g in enumerate(result.grasps):
            rot = np.asarray(g.rotation, dtype=np.float64)
            probs = np.asarray(g.probabilities)
            feasible = np.flatnonzero(g.feasible) if g.feasible is not None else np.array([g.type_index])
            grasps.append(
                {
                    "id": rank,
                    "type": g.type_name,
                    "type_index": int(g.type_index),
                    "probability": float(g.probability),
                    "probabilities": {n: float(p) for n, p in zip(names, probs)},
                    "feasible_types": [
                        names[t] for t in feasible[np.argsort(-probs[feasible], kind="stable")]
                    ],
                    "pose": poses[4 * rank],
                    "pregrasp": poses[4 * rank + 1],
                    "tool_pose": poses[4 * rank + 2],
                    "tool_pregrasp": poses[4 * rank + 3],
                    "contact_point": np.asarray(g.position, dtype=np.float64).tolist(),
                    "palm_offset": float(self.spec.palm_offsets[g.type_index] + getattr(g, "backoff", 0.0)),
                    "approach": rot[:, 2].tolist(),
                    "closing": rot[:, 0].tolist(),
                    "axis": rot[:, 1].tolist(),
                    "candidate_index": int(g.candidate_index),
                }
            )
        frame = next((c.frame_id for c in request.clouds if c.frame_id is not None), None)
        counts = {k: int(v) for k, v in result.counts.items()}
        if "after_voxel" in counts:
            counts["after_preprocess"] = counts["after_voxel"]
        warnings, checks = scene_report(result.proposal.scene, request)
        return {
            "request_id": request_id or "",
            "frame_id": frame,
            "grasps": grasps,
            "counts": counts,
            "timings_ms": stage_timings(result.timings, total_ms),
            "rounds": int(result.rounds),
            "num_candidates": int(result.num_candidates),
            "model": dict(self.model_ref),
            "warnings": warnings,
            "checks": checks,
        }


def _pose_of(pose: PoseIn | list[list[float]] | None) -> np.ndarray | dict[str, Any] | list[list[float]]:
    """A cloud's camera pose as the core takes it; none given: the documented identity."""
    if pose is None:
        return np.eye(4)
    return pose.model_dump() if hasattr(pose, "model_dump") else pose


def _camera_entries(side: int) -> list[dict[str, Any]]:
    """Two ``side``²-pixel clouds as a camera sends them: a 16-bit depth PNG with intrinsics
    and a PointCloud2 (the warm-up's decoder paths)."""
    png = io.BytesIO()
    Image.fromarray(np.full((side, side), 600, np.uint16)).save(png, format="PNG")
    layout = {
        "height": side,
        "width": side,
        "point_step": 12,
        "row_step": 12 * side,
        "fields": [{"name": a, "offset": 4 * j, "datatype": 7, "count": 1} for j, a in enumerate("xyz")],
    }
    points = base64.b64encode(np.ones((side * side, 3), "<f4").tobytes()).decode()
    return [
        {
            "depth": {"data": base64.b64encode(png.getvalue()).decode()},
            "intrinsics": {"fx": 50.0, "fy": 50.0, "cx": side / 2, "cy": side / 2},
        },
        {"pointcloud2": {**layout, "data": points}},
    ]


def _or(value: Any, default: Any) -> Any:
    """``value`` unless it is None (a grasp made without a tool frame: the palm's poses)."""
    return default if value is None else value


def _kind_field(field: str | None, request: GraspRequest) -> str | None:
    """``clouds[i].points`` of the core → ``clouds[i].depth`` / ``.pointcloud2`` when that is
    what cloud i was sent as (the core only ever sees points)."""
    m = re.match(r"^clouds\[(\d+)\]\.points$", field or "")
    if m and int(m.group(1)) < len(request.clouds):
        c = request.clouds[int(m.group(1))]
        if c.pointcloud2 is not None:
            return f"clouds[{m.group(1)}].pointcloud2"
        if c.intrinsics is not None:
            return f"clouds[{m.group(1)}].depth"
    return field


def scene_report(scene: SceneCloud, request: GraspRequest) -> tuple[list[dict[str, str]], dict[str, Any]]:
    """The response's ``warnings`` (the core's, plus what the service assumed) and ``checks``
    (which table was used, and so whether approaches from below it were refused)."""
    warnings = [dict(w) for w in getattr(scene, "warnings", [])]
    if all(c.camera_pose is None for c in request.clouds):
        warnings.append(
            {
                "code": "camera_frame",
                "message": "no camera pose given: the identity is assumed, so points and grasps are in the camera "
                "frame (x right, y down, z forward); send camera_pose for grasps in the robot's frame",
            }
        )
    plane = scene.table_plane
    if request.table is None or request.table == "none":
        table = "none"
    elif request.table == "auto":
        table = "found" if plane is not None else "not_found"
    else:
        table = "given"
    checks = {
        "table": table,
        "table_plane": None if plane is None else [float(v) for v in plane],
        "approach_from_below": "applied" if plane is not None else "skipped",
    }
    return warnings, checks


# the core's timing keys → the API's (and the metrics') stage names
STAGE_KEYS = {
    "assembly_ms": "preprocess",
    "gen_ms": "gen",
    "filters_ms": "filters",
    "tf_ms": "encode",
    "eval_ms": "score",
}


def stage_timings(core: dict[str, float], total_ms: float) -> dict[str, float]:
    """The five paper stages under stable names, the core's finer timings after them."""
    out = {name: float(core.get(key, 0.0)) for key, name in STAGE_KEYS.items()}
    for key, value in core.items():
        if key not in STAGE_KEYS and key != "total_ms":
            out[key.removesuffix("_ms")] = float(value)
    out["total"] = total_ms
    return out
