"""The service's engine: a validated request → ``multigrasp.detect.detect`` → response bytes.

Why a separate module: the app (HTTP, admission, auth) and this engine (model, scorer thread,
conversions between the API's pydantic shapes and the core's plain arrays) change for
different reasons. The pydantic schemas stay at the edge: they are converted to the core's
arguments once here, and the core's arrays back to JSON once here.
"""

from __future__ import annotations

import base64
import json
import logging
import re
import time
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from multigrasp.errors import InputError
from multigrasp.service.batching import MicroBatcher
from multigrasp.service.checks import check_target_hit
from multigrasp.service.decoding import TooLarge, decode_request
from multigrasp.service.metrics import Metrics
from multigrasp.service.schemas import GraspRequest, Plane, PoseIn
from multigrasp.service.settings import Settings

log = logging.getLogger("multigrasp.service.engine")


def _poses_json(matrices: np.ndarray) -> list[dict[str, Any]]:
    """m×4×4 poses → JSON dicts. One ``Rotation.from_matrix`` over the whole stack: per-matrix
    calls cost ≈ 0.16 ms each (20 per response at top_k 10), the stacked call as much as one,
    with bit-identical quaternions (bench/latency.py)."""
    matrices = np.asarray(matrices, dtype=np.float64).reshape(-1, 4, 4)
    if not len(matrices):
        return []
    quats = Rotation.from_matrix(matrices[:, :3, :3]).as_quat().tolist()
    return [
        {"position": m[:3, 3].tolist(), "quaternion": q, "matrix": m.tolist()}
        for m, q in zip(matrices, quats)
    ]


class Engine:
    """Model + gripper spec + micro-batching scorer of one worker process."""

    on_served: Any = None  # called with every answered detection (multigrasp.outcomes stores it)

    def __init__(self, settings: Settings, metrics: Metrics, spec: Any, scorer: Any):
        self.settings = settings
        self.metrics = metrics
        self.spec = spec
        self.scorer = scorer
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
    def load(cls, settings: Settings, metrics: Metrics) -> Engine:
        from multigrasp.gripper import load_gripper
        from multigrasp.network import load_model

        spec = load_gripper(settings.gripper)
        scorer = load_model(settings.model_path, spec, threads=settings.torch_threads or None)
        if settings.mirror_average is not None:  # the operator's latency / accuracy trade-off
            scorer.set_mirror_average(settings.mirror_average)
        return cls(settings, metrics, spec, scorer)

    def _on_batch(self, candidates: int, requests: int) -> None:
        self.metrics.batch_size.observe(candidates)
        self.metrics.batch_requests.observe(requests)

    def close(self) -> None:
        self.batcher.stop()

    # ---- warm-up and card ------------------------------------------------------------------
    def warmup(self) -> None:
        """One real detection on a synthetic box-on-a-table scene: compiles the numba kernels,
        builds the gripper grids and runs the model once, so ``/readyz`` means *fast*.

        The scene and the uploaded body are camera-sized (≈ 100 000 points, k = 400; a
        2 × 150 000-point multipart ``.npy`` body through the decoder): with a small scene the
        first real request still paid ≈ 60 ms for first-time imports and heap growth (decode
        24 ms instead of 3 ms, GEN, normals and voxelling ≈ 1.5× their usual time:
        bench/latency.py ``cold_first_request_timings_ms``)."""
        self._warm_decode()
        rng = np.random.default_rng(0)
        g = np.linspace(-0.2, 0.2, 300)
        xx, yy = np.meshgrid(g, g)
        table = np.c_[xx.ravel(), yy.ravel(), np.zeros(xx.size)]
        u = rng.uniform(-1, 1, (20000, 3)) * [0.03, 0.04, 0.05]
        face = rng.integers(0, 3, len(u))
        u[np.arange(len(u)), face] = np.sign(u[np.arange(len(u)), face]) * np.array([0.03, 0.04, 0.05])[face]
        box = u + [0, 0, 0.05]
        world = np.r_[table, box[box[:, 2] > 0.001]]
        cam = np.eye(4)
        cam[:3, :3] = Rotation.from_euler("x", 180, degrees=True).as_matrix()  # looking down
        cam[:3, 3] = [0.0, 0.0, 0.7]
        local = (world - cam[:3, 3]) @ cam[:3, :3]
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
        the multipart parser, the npy fast path, buffers of a real upload's size)."""
        import io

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
        # a depth PNG (imports Pillow) and a PointCloud2, so the first camera's request is not the slow one
        from PIL import Image

        side = int(min(48, np.sqrt(self.settings.max_points / 2)))  # both clouds within the point limit
        if side < 1:
            return
        png = io.BytesIO()
        Image.fromarray(np.full((side, side), 600, np.uint16)).save(png, format="PNG")
        layout = {
            "height": side,
            "width": side,
            "point_step": 12,
            "row_step": 12 * side,
            "fields": [{"name": a, "offset": 4 * j, "datatype": 7, "count": 1} for j, a in enumerate("xyz")],
        }
        entries = [
            {
                "depth": {"data": base64.b64encode(png.getvalue()).decode()},
                "intrinsics": {"fx": 50.0, "fy": 50.0, "cx": side / 2, "cy": side / 2},
            },
            {
                "pointcloud2": {
                    **layout,
                    "data": base64.b64encode(np.ones((side * side, 3), "<f4").tobytes()).decode(),
                }
            },
        ]
        payload, _ = decode_request(
            "application/json", json.dumps({"clouds": entries}).encode(), self.settings.max_points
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
        payload, arrays = decode_request(content_type, body, self.settings.max_points)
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

    def _check(self, request: GraspRequest, arrays: list[np.ndarray]) -> None:
        s = self.settings
        if len(request.clouds) > s.max_clouds:
            raise TooLarge(f"{len(request.clouds)} clouds; the limit is {s.max_clouds}", field="clouds")
        if request.num_candidates > s.max_candidates:
            raise InputError(
                f"{request.num_candidates} candidates asked; the limit is {s.max_candidates} "
                "(MULTIGRASP_MAX_CANDIDATES)",
                field="num_candidates",
            )
        # the gripper's types are the core's to check (DetectOptions.validated); the model's are ours
        types = request.grasp_types
        if (
            types is not None
            and set(types) <= set(self.spec.type_names)
            and not set(types) & set(self.scorer.type_names)
        ):
            raise InputError(
                f"the loaded model scores only {', '.join(self.scorer.type_names)}", field="grasp_types"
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

    def _options(self, request: GraspRequest, arrays: list[np.ndarray]) -> Any:
        from multigrasp.detect import DetectOptions

        table: Any = request.table
        if table == "none":
            table = None
        if isinstance(table, Plane):
            table = (table.a, table.b, table.c, table.d)
        target = request.target
        return DetectOptions(
            num_candidates=request.num_candidates,
            grasp_types=list(request.grasp_types) if request.grasp_types else None,
            workspace=None if request.workspace is None else [request.workspace.min, request.workspace.max],
            table=table,
            voxel_size=request.voxel_size,
            target_box=None if target is None or target.box is None else [target.box.min, target.box.max],
            target_mask=None
            if target is None or target.mask is None
            else [np.asarray(m, dtype=bool) for m in target.mask],
            top_k=request.top_k,
            min_probability=request.min_probability,
            max_retries=request.max_retries,
            seed=request.seed,
            obstacles=[o.model_dump() for o in request.obstacles] or None,
            n_points=self.scorer.n_points,  # crop only as many points as the model reads
            segments=self._segments(request),
            history=self._history(request),
        )

    @staticmethod
    def _segments(request: GraspRequest) -> Any:
        from multigrasp.segments import SegmentOptions

        seg = request.segments
        if seg is None or not seg.enabled:
            return None
        return SegmentOptions(eps=seg.eps, min_points=seg.min_points)

    def _history(self, request: GraspRequest) -> Any:
        from multigrasp.history import from_failures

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
        """Run the pipeline; the response as a JSON-ready dict."""
        from multigrasp.detect import detect

        self._check(request, arrays)
        poses = [
            np.eye(4)
            if c.camera_pose is None  # camera frame only: documented identity
            else c.camera_pose.model_dump()
            if hasattr(c.camera_pose, "model_dump")
            else c.camera_pose
            for c in request.clouds
        ]
        options = self._options(request, arrays)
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
        if record and self.on_served is not None:
            self.on_served(self, request, arrays, result, out, request_id)
        if record:
            self.metrics.observe_detection(
                out["timings_ms"], out["counts"], out["rounds"], [g["type"] for g in out["grasps"]]
            )
        return out

    def response(
        self, result: Any, request: GraspRequest, request_id: str | None, total_ms: float
    ) -> dict[str, Any]:
        names = list(self.spec.type_names)
        grasps = []
        # palm and pre-grasp poses of all grasps in one conversion (see _poses_json)
        poses = _poses_json([(g.palm_pose, g.pregrasp_pose) for g in result.grasps])
        for rank, g in enumerate(result.grasps):
            rot = np.asarray(g.rotation, dtype=np.float64)
            grasps.append(
                {
                    "id": rank,
                    "type": g.type_name,
                    "type_index": int(g.type_index),
                    "probability": float(g.probability),
                    "probabilities": {n: float(p) for n, p in zip(names, np.asarray(g.probabilities))},
                    "pose": poses[2 * rank],
                    "pregrasp": poses[2 * rank + 1],
                    "contact_point": np.asarray(g.position, dtype=np.float64).tolist(),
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


def scene_report(scene: Any, request: GraspRequest) -> tuple[list[dict[str, str]], dict[str, Any]]:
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
