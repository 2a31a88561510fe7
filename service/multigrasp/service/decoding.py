"""Request bodies → (options dict, list of N×3 float64 point arrays), for every encoding.

Encodings of ``POST /grasps`` (chosen by ``Content-Type``):

* ``application/json`` — points as nested lists ``[[x, y, z], …]`` or as
  ``{"data": base64, "shape": [N, 3], "dtype": "float32"}`` (raw little-endian bytes).
* ``multipart/form-data`` — a ``request`` part holding the JSON request without points, and
  one ``cloud`` file part per cloud, in order: ``.npy`` (what the client sends: a memcpy on
  both sides), ``.ply`` or ``.pcd`` (ASCII or binary, as depth-camera drivers write them).
* ``application/msgpack`` — the JSON structure in msgpack; ``data`` may be raw bytes.

Each cloud is one of three kinds (:func:`cloud_kind`), in every encoding:

* **points** — an N×3 (or organised H×W×3) cloud, as above;
* **depth** — a depth image (16-bit PNG in millimetres, or an H×W ``.npy``: uint16 mm or float
  metres; ``depth_scale`` overrides) with pinhole ``intrinsics``, back-projected here
  (:mod:`multigrasp.depth`). JSON: ``"depth": {"data": base64 of the file}``; multipart: the
  cloud's file part (named ``depth`` or ``cloud``);
* **pointcloud2** — a ROS ``sensor_msgs/PointCloud2``: its layout (fields, point_step, …) as
  JSON and its ``data`` bytes (:mod:`multigrasp.pointcloud2`). JSON: ``data`` base64 inside the
  ``pointcloud2`` object (what rosbridge sends); multipart: the raw bytes as the cloud's file
  part (named ``pointcloud2`` or ``cloud``).

Invalid points (NaN, inf, (0, 0, 0), zero-depth pixels) are *kept* here, so every encoding
hands the core the same array, with one point per pixel of an organised cloud or image; the
core drops them under one rule and counts them (``counts.invalid_points``).

Why pure functions on bytes: the body is already bounded by the size-limit middleware, so
parsing in memory is safe, nothing is spooled to disk (request data never touches the disk),
and the decoders can be property-tested without a server.

Memory is bounded by the limits, not by what a body declares (:class:`DecodeBudget`): the
options (data popped) pass the request schema first, so a wrong field is a 422 before any size
is judged; then the cloud count and the sizes all clouds declare are checked before any cloud
is decoded, and every decoder compares the sizes its
header declares (PNG IHDR width × height and bit depth, PointCloud2 height × width, ``.npy``,
PLY and PCD headers, a ``binary_compressed`` PCD's raw size) with what is *left* of the
request's budget — ``max_points`` points over all clouds, ``INFLATE_BYTES_PER_POINT`` ×
``max_points`` bytes inflated from compressed data — before it allocates. JSON and msgpack
may hold at most ``max_points`` + ``EXTRA_CONTAINERS`` arrays and objects (counted before the
JSON parser runs, and by msgpack's hooks as it builds them), and msgpack lengths are bounded by
the body. The peak of one request is documented in the service README ("Memory").

Status codes: a body that cannot be parsed is 400 (:class:`DecodeError`), too many bytes or
points 413 (:class:`TooLarge`), an unknown content type 415 (:class:`UnsupportedMediaType`);
arrays of the wrong shape are 422 (:class:`multigrasp.errors.InputError`).
"""

from __future__ import annotations

import base64
import binascii
import io
import json
from typing import Any

import numpy as np
from pydantic import BaseModel, TypeAdapter, ValidationError

from multigrasp import cloud_io, depth, organised, pointcloud2
from multigrasp.errors import InputError
from multigrasp.service.errors import validation_message
from multigrasp.service.schemas import DepthScale, GraspRequest, Intrinsics, PointCloud2In

JSON_TYPES = ("application/json",)
MSGPACK_TYPES = ("application/msgpack", "application/x-msgpack", "application/vnd.msgpack")
MULTIPART_TYPE = "multipart/form-data"
CLOUD_SUFFIXES = (".npy", ".ply", ".pcd")


class RequestError(InputError):
    """An :class:`InputError` with the HTTP status it maps to."""

    status = 422


class DecodeError(RequestError):
    status = 400
    code = "decode_error"


class TooLarge(RequestError):
    status = 413
    code = "too_large"


class UnsupportedMediaType(RequestError):
    status = 415
    code = "unsupported_media_type"


def media_type(content_type: str | None) -> str:
    return (content_type or "").split(";", 1)[0].strip().lower()


INFLATE_BYTES_PER_POINT = 32  # compressed images and PCDs may inflate to this × max_points bytes
EXTRA_CONTAINERS = 100_000  # JSON / msgpack arrays and objects beyond one per point


class DecodeBudget:
    """What one request may still decode into: points over all its clouds, and bytes inflated
    from compressed data. Each decoder checks the sizes its header declares against what is
    left *before* allocating, and the points it produced are then taken from the budget."""

    def __init__(self, max_points: int, max_clouds: int | None = None):
        self.max_points, self.max_clouds = max_points, max_clouds
        self.points_left = max_points
        self.bytes_left = INFLATE_BYTES_PER_POINT * max_points

    def check_clouds(self, n: int) -> None:
        if self.max_clouds is not None and n > self.max_clouds:
            raise TooLarge(
                f"{n} clouds; the limit is {self.max_clouds} (MULTIGRASP_MAX_CLOUDS)", field="clouds"
            )

    def check_points(self, n: int, field: str) -> None:
        if n > self.points_left:
            used = self.max_points - self.points_left
            raise TooLarge(
                f"{n} points here{f' after {used} in the clouds before' if used else ''}; the limit is "
                f"{self.max_points} per request (voxel-downsample on the robot side or raise MULTIGRASP_MAX_POINTS)",
                field=field,
            )

    def check_declared(self, declared: list[tuple[str, int]]) -> None:
        """What every cloud's header declares, summed, before any cloud is decoded: a request
        of N images that each fit the limit but not together is refused without decoding one."""
        total = 0
        for field, n in declared:
            total += n
            if total > self.points_left:
                raise TooLarge(
                    f"the clouds declare {total} points up to this one; the limit is {self.max_points} per request "
                    "(voxel-downsample on the robot side, send fewer or smaller clouds, or raise "
                    "MULTIGRASP_MAX_POINTS)",
                    field=field,
                )

    def take(self, points: np.ndarray, field: str, inflated: int = 0) -> np.ndarray:
        self.check_points(len(points), field)
        self.points_left -= len(points)
        self.bytes_left = max(0, self.bytes_left - inflated)
        return points

    @property
    def max_containers(self) -> int:
        return self.max_points + EXTRA_CONTAINERS


def decode_request(
    content_type: str | None, body: bytes, max_points: int, max_clouds: int | None = None
) -> tuple[dict[str, Any], list[np.ndarray]]:
    """Split a body into the options dict (clouds without ``points``) and the point arrays.

    The dict is ready for :class:`multigrasp.service.schemas.GraspRequest`; the i-th array
    belongs to ``clouds[i]``. ``max_points`` (all clouds together) and ``max_clouds`` bound
    what is decoded (:class:`DecodeBudget`). Raises a :class:`RequestError` naming the field."""
    kind = media_type(content_type)
    budget = DecodeBudget(max_points, max_clouds)
    if kind in JSON_TYPES or kind.endswith("+json"):
        payload = _loads_json(body, "body", budget)
        arrays = _inline_points(payload, budget)
    elif kind in MSGPACK_TYPES:
        payload = _loads_msgpack(body, budget)
        arrays = _inline_points(payload, budget)
    elif kind == MULTIPART_TYPE:
        payload, arrays = _multipart(content_type or "", body, budget)
    elif not kind:
        raise UnsupportedMediaType(
            "missing Content-Type: send application/json, multipart/form-data or application/msgpack",
            field="Content-Type",
        )
    else:
        raise UnsupportedMediaType(
            f"unsupported Content-Type {kind!r}: send application/json, multipart/form-data "
            "(a `request` JSON part + `cloud` .npy/.ply/.pcd files) or application/msgpack",
            field="Content-Type",
        )
    return payload, arrays


def _too_many_containers(n: int, budget: DecodeBudget, field: str) -> TooLarge:
    return TooLarge(
        f"{n} arrays and objects in the {field}; at most {budget.max_containers} (one per point, "
        f"MULTIGRASP_MAX_POINTS, + {EXTRA_CONTAINERS}): send points as base64 {{data, shape, dtype}} or .npy",
        field=field,
    )


def _translate(exc: InputError) -> RequestError:
    """A core decoder's :class:`InputError` as the HTTP error its ``code`` says (413 for
    ``too_large``, 400 for ``decode_error``, else 422)."""
    kind = {"too_large": TooLarge, "decode_error": DecodeError}.get(exc.code)
    if kind is None:
        return RequestError(exc.message, field=exc.field, code=exc.code)  # e.g. wrong_units
    return kind(exc.message, field=exc.field)


def _validated(adapter: type[BaseModel] | TypeAdapter, value: Any, field: str) -> Any:
    """``value`` through the request schema's own model (strict types, limits), before the
    decoder reads the data it describes; the first problem as a 422 naming the field."""
    try:
        if isinstance(adapter, TypeAdapter):
            return adapter.validate_python(value)
        return adapter.model_validate(value)
    except ValidationError as exc:
        message, path = validation_message(exc)
        where = (field or "body") if path == "body" else f"{field}.{path}".lstrip(".").replace(".[", "[")
        raise RequestError(message, where) from None


_DEPTH_SCALE = TypeAdapter(DepthScale)


# ---------------------------------------------------------------------------- JSON / msgpack
def _loads_json(body: bytes | str, field: str, budget: DecodeBudget | None = None) -> Any:
    if budget is not None:
        raw = body.encode() if isinstance(body, str) else body
        containers = raw.count(b"[") + raw.count(b"{")
        if containers > budget.max_containers:
            raise _too_many_containers(containers, budget, field)
    try:
        return json.loads(body)
    except (ValueError, UnicodeDecodeError) as exc:
        raise DecodeError(f"not valid JSON ({exc})", field=field) from None
    except RecursionError:  # a few kB of "[[[[…" exhaust the parser's stack: a 400, not a 500
        raise DecodeError("JSON nested too deeply", field=field) from None


_MSGPACK_WHY = {
    "StackError": "nested too deeply",
    "ExtraData": "extra bytes after the object",
    "OutOfData": "truncated: the data ends inside an object",
    "FormatError": "a byte that starts no msgpack object",
}


def _loads_msgpack(body: bytes, budget: DecodeBudget) -> Any:
    import msgpack

    seen = [0]

    def counted(value: Any) -> Any:  # called once per array / map as msgpack builds it
        seen[0] += 1
        if seen[0] > budget.max_containers:
            raise _too_many_containers(seen[0], budget, "body")
        return value

    n = len(body)
    try:
        return msgpack.unpackb(
            body,
            raw=False,
            strict_map_key=True,
            list_hook=counted,
            object_hook=counted,
            max_str_len=n,
            max_bin_len=n,
            max_array_len=n,
            max_map_len=n // 2,
            max_ext_len=n,
        )
    except TooLarge:
        raise
    except Exception as exc:  # msgpack raises several unrelated types for bad bytes  # noqa: BLE001
        name = type(exc).__name__
        why = _MSGPACK_WHY.get(name) or depth._reason(exc)
        raise DecodeError(f"not valid msgpack ({why})", field="body") from None


def _clouds(payload: Any, budget: DecodeBudget) -> list[Any]:
    if not isinstance(payload, dict):
        raise InputError("the request must be an object with a `clouds` list", field="body")
    clouds = payload.get("clouds")
    if not isinstance(clouds, list) or not clouds:
        raise InputError("`clouds` must be a non-empty list of {points, camera_pose}", field="clouds")
    return clouds


KINDS = ("points", "depth", "pointcloud2")


def cloud_kind(entry: Any, i: int, inline: bool = True) -> str:
    """Which kind of cloud entry ``i`` is: ``points``, ``depth`` or ``pointcloud2``.

    Inline (JSON/msgpack) the data says it; in multipart (data in the file part) ``intrinsics``
    mark a depth image and a ``pointcloud2`` layout a PointCloud2."""
    if not isinstance(entry, dict):
        raise InputError(
            "each cloud must be an object {points | depth | pointcloud2, camera_pose}", f"clouds[{i}]"
        )
    pc2 = entry.get("pointcloud2")
    if pc2 is not None and not isinstance(pc2, dict):
        raise InputError(
            "must be an object {height, width, fields, point_step, row_step, is_bigendian[, data]}",
            f"clouds[{i}].pointcloud2",
        )
    if inline:
        given = [k for k in ("points", "depth") if entry.get(k) is not None]
        if isinstance(pc2, dict) and pc2.get("data") is not None:
            given.append("pointcloud2")
        elif entry.get("pointcloud2") is not None:
            raise InputError(
                "the PointCloud2 needs its `data` (base64 of msg.data; raw bytes in msgpack)",
                f"clouds[{i}].pointcloud2.data",
            )
        if len(given) > 1:
            raise InputError(
                f"give one of points, depth or pointcloud2, not {' and '.join(given)}", f"clouds[{i}]"
            )
        if not given:
            raise InputError(
                "missing points (nested lists or {data, shape, dtype}); or send a `depth` image with `intrinsics`, "
                "or a `pointcloud2`",
                f"clouds[{i}].points",
            )
        kind = given[0]
    elif entry.get("pointcloud2") is not None:
        kind = "pointcloud2"
    elif entry.get("intrinsics") is not None:
        kind = "depth"
    else:
        kind = "points"
    if kind == "depth" and entry.get("intrinsics") is None:
        raise InputError(
            "a depth image needs the camera's pinhole intrinsics: {fx, fy, cx, cy, width, height} or CameraInfo K",
            f"clouds[{i}].intrinsics",
        )
    if kind != "depth":
        for key in ("intrinsics", "depth_scale"):
            if entry.get(key) is not None:
                raise InputError(
                    f"{key} belongs to a depth image; this cloud is {kind}", f"clouds[{i}].{key}"
                )
    return kind


def _inline_points(payload: Any, budget: DecodeBudget) -> list[np.ndarray]:
    """Pop each cloud's data (``points``, ``depth``, ``pointcloud2.data``) out of the payload,
    check what all of them declare against the budget, then decode each to an array."""
    items = []
    for i, cloud in enumerate(_clouds(payload, budget)):
        kind = cloud_kind(cloud, i)
        if kind == "points":
            items.append((kind, i, cloud.pop("points"), cloud, f"clouds[{i}].points"))
        elif kind == "depth":
            raw = _blob(cloud.pop("depth"), f"clouds[{i}].depth", "a PNG or .npy depth image")
            items.append((kind, i, raw, cloud, f"clouds[{i}].depth"))
        else:
            layout = cloud["pointcloud2"]
            raw = _blob(layout.pop("data"), f"clouds[{i}].pointcloud2.data", "msg.data", wrapped=False)
            items.append((kind, i, raw, layout, f"clouds[{i}].pointcloud2"))
    _validated(GraspRequest, payload, "")  # the options, data popped: a 422 comes before any 413
    budget.check_clouds(len(payload["clouds"]))  # before any cloud is decoded
    for kind, i, _, holder, _ in items:  # the schema's verdict on each layout comes before any size
        _check_description(kind, holder, i)
    budget.check_declared([(field, _declared(kind, data, holder)) for kind, _, data, holder, field in items])
    arrays = []
    for kind, i, data, holder, field in items:
        if kind == "points":
            arrays.append(budget.take(points_from_value(data, field, budget), field))
        elif kind == "depth":
            arrays.append(depth_points(data, holder, i, field, budget))
        else:
            arrays.append(pointcloud2_points(holder, data, i, budget))
    return arrays


def _check_description(kind: str, holder: Any, i: int) -> None:
    """What describes a cloud's data (a depth image's intrinsics and depth_scale, a
    PointCloud2's layout) through the request schema's models: a 422 naming the field."""
    if kind == "depth":
        _validated(Intrinsics, holder.get("intrinsics"), f"clouds[{i}].intrinsics")
        if holder.get("depth_scale") is not None:
            _validated(_DEPTH_SCALE, holder["depth_scale"], f"clouds[{i}].depth_scale")
    elif kind == "pointcloud2":
        layout = {k: v for k, v in holder.items() if k != "data"} if isinstance(holder, dict) else holder
        _validated(PointCloud2In, layout, f"clouds[{i}].pointcloud2")


def _declared(kind: str, data: Any, holder: Any, filename: str = ".npy") -> int:
    """The points a cloud's data declares, from headers and layouts alone (0 where they cannot
    be read: its decoder then says why; 0 for nested lists, already parsed and checked as each
    is converted)."""
    if kind == "depth":
        return depth.declared_pixels(data)
    if kind == "pointcloud2":
        h, w = (holder.get("height"), holder.get("width")) if isinstance(holder, dict) else (None, None)
        ok = all(isinstance(v, int) and not isinstance(v, bool) and v > 0 for v in (h, w))
        return h * w if ok else 0
    if isinstance(data, dict):  # {data, shape, dtype}: no more rows than its bytes can hold
        shape, raw = data.get("shape"), data.get("data")
        ok = (
            isinstance(shape, list) and shape and isinstance(shape[0], int) and not isinstance(shape[0], bool)
        )
        size = len(raw) * 3 // 4 if isinstance(raw, (str, bytes, bytearray)) else 0
        return min(max(0, shape[0]), size // 4) if ok else 0
    if isinstance(data, bytes):
        return cloud_io.declared_points(data, filename)
    return 0


def _blob(value: Any, field: str, what: str, wrapped: bool = True) -> bytes:
    """Bytes of a binary value inside JSON/msgpack: ``{"data": base64}`` (``wrapped``) or the
    base64 string itself; raw bytes where msgpack carries them."""
    if wrapped:
        if not isinstance(value, dict) or set(value) - {"data"} or "data" not in value:
            raise InputError(f'must be {{"data": base64 of {what}}}', field)
        value, field = value["data"], f"{field}.data"
    if isinstance(value, (bytes, bytearray)):
        return bytes(value)
    if not isinstance(value, str):
        raise InputError(f"must be base64 of {what} (or raw bytes in msgpack)", field)
    try:
        return base64.b64decode(value, validate=True)
    except (binascii.Error, ValueError):
        raise DecodeError("is not valid base64 (standard alphabet, padded)", field=field) from None


def depth_points(
    raw: bytes, entry: dict[str, Any], i: int, field: str, budget: DecodeBudget | int | None
) -> np.ndarray:
    """A depth image's bytes + the entry's intrinsics / depth_scale → (H·W)×3 camera-frame
    points (NaN rows where the depth is invalid). The intrinsics and depth_scale pass the
    request schema's models first (types, limits), the core checks their meaning
    (:func:`multigrasp.depth.parse_intrinsics`, :func:`multigrasp.depth.backproject`).
    Unreadable bytes are 400, a wrong image or intrinsics 422, an image over the budget 413."""
    budget = _as_budget(budget)
    where = f"clouds[{i}]"
    _check_description("depth", entry, i)
    scale = entry.get("depth_scale")
    try:
        intr = depth.parse_intrinsics(entry.get("intrinsics"), f"{where}.intrinsics")
        image = depth.read_depth_bytes(raw, field, budget.points_left, budget.bytes_left)
        points = depth.backproject(image, intr, scale, field, f"{where}.intrinsics", f"{where}.depth_scale")
    except InputError as exc:
        raise _translate(exc) from None
    except Exception as exc:  # noqa: BLE001 - a malformed image must be a 400, never a 500
        raise DecodeError(
            f"cannot read the depth image ({type(exc).__name__}: {depth._reason(exc)})", field=field
        ) from None
    # float32 as back-projected, marked with its pixel grid: the core's organised fast path
    # reads it in place (no float64 copy of the whole frame)
    return budget.take(organised.as_grid(points, image.shape[:2]), field, image.nbytes)


def pointcloud2_points(layout: Any, raw: bytes, i: int, budget: DecodeBudget | int | None) -> np.ndarray:
    """A PointCloud2 layout + its data bytes → (height·width)×3 points (NaN rows kept). The
    layout passes the request schema's model first (strict types, limits)."""
    budget = _as_budget(budget)
    field = f"clouds[{i}].pointcloud2"
    _check_description("pointcloud2", layout, i)
    try:
        points = pointcloud2.read_pointcloud2(layout, raw, field, budget.points_left)
    except InputError as exc:
        raise _translate(exc) from None
    except Exception as exc:  # noqa: BLE001
        raise DecodeError(
            f"cannot read the PointCloud2 ({type(exc).__name__}: {depth._reason(exc)})", field=field
        ) from None
    height, width = layout.get("height"), layout.get("width")
    if isinstance(height, int) and isinstance(width, int) and height > 1 and height * width == len(points):
        points = organised.as_grid(points, (height, width))  # an organised cloud: its pixel grid goes along
    return budget.take(points, field)


def _as_budget(budget: DecodeBudget | int | None) -> DecodeBudget:
    """A budget, or a plain point limit (``None``: unbounded) for a caller decoding one cloud."""
    if isinstance(budget, DecodeBudget):
        return budget
    return DecodeBudget(2**62 if budget is None else budget)


def points_from_value(value: Any, field: str, budget: DecodeBudget | None = None) -> np.ndarray:
    """Nested lists or an encoded array → N×3 float64 (an encoded array's rows checked against
    the budget before its float64 copy is made)."""
    if isinstance(value, dict):
        return _encoded_array(value, field, budget)
    if not isinstance(value, list):
        raise InputError("points must be a list of [x, y, z] or {data, shape, dtype}", field=field)
    try:  # the parsed lists already hold ≥ 6× these bytes: converting first costs no new bound
        arr = np.asarray(value, dtype=np.float64)
    except (ValueError, TypeError):
        raise InputError(
            "points must be a list of [x, y, z] numbers (rows of length 3)", field=field
        ) from None
    if arr.ndim == 1 and arr.size == 0:
        arr = arr.reshape(0, 3)
    return check_points(arr, field)  # the caller takes the rows from the budget


def _encoded_array(value: dict[str, Any], field: str, budget: DecodeBudget | None = None) -> np.ndarray:
    unknown = set(value) - {"data", "shape", "dtype"}
    if unknown:
        raise InputError(f"unknown keys {sorted(unknown)}; expected data, shape, dtype", field=field)
    data, shape, dtype = value.get("data"), value.get("shape"), value.get("dtype", "float32")
    dtypes = {"float32": "<f4", "<f4": "<f4", "float64": "<f8", "<f8": "<f8"}
    if not isinstance(dtype, str) or dtype not in dtypes:  # a list or dict here is unhashable
        raise InputError(f"dtype must be one of {sorted(dtypes)} (little-endian)", field=f"{field}.dtype")
    if (
        not isinstance(shape, list)
        or len(shape) != 2
        or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in shape)
    ):
        raise InputError("shape must be [N, 3]", field=f"{field}.shape")
    if isinstance(data, str):
        try:
            raw = base64.b64decode(data, validate=True)
        except (binascii.Error, ValueError):
            raise DecodeError(
                "data is not valid base64 (standard alphabet, padded)", field=f"{field}.data"
            ) from None
    elif isinstance(data, (bytes, bytearray)):
        raw = bytes(data)
    else:
        raise InputError("data must be a base64 string (or raw bytes in msgpack)", field=f"{field}.data")
    itemsize = np.dtype(dtypes[dtype]).itemsize
    if len(raw) != shape[0] * shape[1] * itemsize:
        raise DecodeError(
            f"data holds {len(raw)} bytes but shape {shape} of {dtype} needs {shape[0] * shape[1] * itemsize}",
            field=f"{field}.data",
        )
    if budget is not None:  # the bytes match the shape: check the rows before the float64 copy
        budget.check_points(shape[0], field)
    arr = np.frombuffer(raw, dtype=dtypes[dtype]).reshape(shape)
    return check_points(arr.astype(np.float64), field)


def check_points(arr: np.ndarray, field: str) -> np.ndarray:
    """Shape (and numeric dtype) check only; finiteness, units and emptiness are the core's."""
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(f"points must have shape (N, 3), got {tuple(arr.shape)}", field=field)
    if not np.issubdtype(arr.dtype, np.number) or np.issubdtype(arr.dtype, np.complexfloating):
        raise InputError(f"points must be real numbers, got dtype {arr.dtype}", field=field)
    return np.ascontiguousarray(arr, dtype=np.float64)


# ---------------------------------------------------------------------------------- multipart
FILE_PARTS = ("cloud", "depth", "pointcloud2")


def _multipart(
    content_type: str, body: bytes, budget: DecodeBudget
) -> tuple[dict[str, Any], list[np.ndarray]]:
    from python_multipart.multipart import parse_options_header

    _, params = parse_options_header(content_type)
    boundary = params.get(b"boundary")
    if not boundary:
        raise DecodeError("multipart body without a boundary in Content-Type", field="Content-Type")
    parts = parse_multipart(body, boundary)
    requests = [p for p in parts if p.name == "request"]
    clouds = [p for p in parts if p.name in FILE_PARTS]  # one per cloud entry, in order
    others = sorted({p.name for p in parts} - {"request", *FILE_PARTS})
    if others:
        raise InputError(
            f"unknown multipart parts {others}; expected `request` and one file part per cloud "
            "(`cloud`, `depth` or `pointcloud2`)",
            field="body",
        )
    if len(requests) != 1:
        raise InputError("exactly one `request` part (the JSON options) is required", field="request")
    payload = _loads_json(requests[0].data, "request", budget)
    entries = _clouds(payload, budget)
    if len(clouds) != len(entries):
        raise InputError(
            f"{len(clouds)} file parts (`cloud`/`depth`/`pointcloud2`) for {len(entries)} entries in "
            "request.clouds: send one file per cloud, in order",
            field="cloud",
        )
    kinds = [_part_kind(entry, part, i) for i, (entry, part) in enumerate(zip(entries, clouds))]
    _validated(GraspRequest, payload, "")  # the options (the data is in the parts): 422 before any 413
    budget.check_clouds(len(payload["clouds"]))  # before any cloud is decoded
    for i, (kind, entry) in enumerate(zip(kinds, entries)):
        _check_description(kind, entry.get("pointcloud2") if kind == "pointcloud2" else entry, i)
    budget.check_declared(
        [
            (f"{part.name}[{i}]", _declared(kind, part.data, entry.get("pointcloud2"), part.filename or ""))
            for i, (kind, entry, part) in enumerate(zip(kinds, entries, clouds))
        ]
    )
    return payload, [
        _decode_part(entry, part, i, budget) for i, (entry, part) in enumerate(zip(entries, clouds))
    ]


def _part_kind(entry: Any, part: Part, i: int) -> str:
    """The kind of cloud entry ``i`` whose data is ``part``, with the entry and the part's name
    checked to agree."""
    kind = cloud_kind(entry, i, inline=False)
    inline = "data" if kind == "pointcloud2" else kind
    holder = entry.get("pointcloud2") if kind == "pointcloud2" else entry
    if isinstance(holder, dict) and holder.get(inline) is not None:
        where = f"clouds[{i}].pointcloud2.data" if kind == "pointcloud2" else f"clouds[{i}].{kind}"
        raise InputError(f"the data comes from the i-th file part: omit {inline} here", field=where)
    for other in ("points", "depth"):
        if other != kind and entry.get(other) is not None:
            raise InputError(
                f"this cloud is {kind} (from its file part): omit {other}", f"clouds[{i}].{other}"
            )
    if part.name != "cloud" and part.name != kind:
        hint = {
            "depth": "clouds[i].intrinsics",
            "pointcloud2": "clouds[i].pointcloud2 (the layout)",
            "points": "neither intrinsics nor a pointcloud2 layout",
        }
        raise InputError(
            f"a `{part.name}` part for a {kind} entry: a {part.name} file needs {hint[part.name]} "
            f"in request.clouds[{i}]",
            field=f"{part.name}[{i}]",
        )
    return kind


def _decode_part(entry: Any, part: Part, i: int, budget: DecodeBudget) -> np.ndarray:
    kind = _part_kind(entry, part, i)
    field = f"{part.name}[{i}]"
    if kind == "depth":
        return depth_points(part.data, entry, i, field, budget)
    if kind == "pointcloud2":
        return pointcloud2_points(entry["pointcloud2"], part.data, i, budget)
    points = read_cloud_bytes(part.data, part.filename or "", part.content_type, field, True, budget)
    return budget.take(points, field)


class Part:
    __slots__ = ("content_type", "data", "filename", "name")

    def __init__(self) -> None:
        self.name = ""
        self.filename: str | None = None
        self.content_type = ""
        self.data = b""


def parse_multipart(body: bytes, boundary: bytes) -> list[Part]:
    """All parts of a multipart body, in memory (python-multipart's streaming parser)."""
    from python_multipart.exceptions import MultipartParseError
    from python_multipart.multipart import MultipartParser, parse_options_header

    parts: list[Part] = []
    chunks: list[bytes] = []
    headers: dict[bytes, bytes] = {}
    field, value = [b""], [b""]

    def on_part_begin() -> None:
        parts.append(Part())
        chunks.clear()
        headers.clear()

    def on_header_field(data: bytes, start: int, end: int) -> None:
        field[0] += data[start:end]

    def on_header_value(data: bytes, start: int, end: int) -> None:
        value[0] += data[start:end]

    def on_header_end() -> None:
        headers[field[0].lower()] = value[0]
        field[0], value[0] = b"", b""

    def on_headers_finished() -> None:
        _, opts = parse_options_header(headers.get(b"content-disposition", b""))
        part = parts[-1]
        part.name = opts.get(b"name", b"").decode("utf-8", "replace")
        fname = opts.get(b"filename")
        part.filename = fname.decode("utf-8", "replace") if fname is not None else None
        part.content_type = headers.get(b"content-type", b"").decode("latin-1").lower()

    def on_part_data(data: bytes, start: int, end: int) -> None:
        chunks.append(data[start:end])

    def on_part_end() -> None:
        parts[-1].data = b"".join(chunks)

    ended = [False]

    def on_end() -> None:
        ended[0] = True

    parser = MultipartParser(
        boundary,
        callbacks={
            "on_part_begin": on_part_begin,
            "on_header_field": on_header_field,
            "on_header_value": on_header_value,
            "on_header_end": on_header_end,
            "on_headers_finished": on_headers_finished,
            "on_part_data": on_part_data,
            "on_part_end": on_part_end,
            "on_end": on_end,
        },
    )
    try:
        parser.write(body)
        parser.finalize()
    except MultipartParseError as exc:
        raise DecodeError(f"malformed multipart body ({exc})", field="body") from None
    if not ended[0]:
        raise DecodeError("truncated multipart body (no closing boundary)", field="body")
    return parts


def read_cloud_bytes(
    data: bytes,
    filename: str,
    content_type: str,
    field: str,
    keep_invalid: bool = False,
    budget: DecodeBudget | int | None = None,
) -> np.ndarray:
    """A cloud file's bytes → N×3 float64, by file suffix (or content type), with the core's
    decoders (:mod:`multigrasp.cloud_io`: organised H×W×3 arrays are flattened). Non-finite
    points are dropped, or with ``keep_invalid`` kept for the core to drop and count (what the
    service does). The header's point count is checked against ``budget`` before decoding.
    Anything wrong with the file's content is a 400, a file over the budget a 413."""
    budget = _as_budget(budget)
    left, inflate = budget.points_left, budget.bytes_left
    name = filename.lower()
    if name.endswith(".npy") or content_type in ("application/x-npy", "application/npy"):
        return _read_npy_cloud(data, filename, field, keep_invalid, left)
    if name.endswith(".ply"):
        reader = cloud_io.read_ply_bytes
    elif name.endswith(".pcd"):

        def reader(data: bytes, field: str, keep_invalid: bool, max_points: int | None) -> np.ndarray:
            return cloud_io.read_pcd_with_viewpoint(data, field, keep_invalid, max_points, inflate)[0]
    elif name.endswith((".png", ".tif", ".tiff")):
        raise InputError(
            f"{filename!r} is an image: for a depth image give request.clouds[i].intrinsics "
            "({fx, fy, cx, cy, width, height} or CameraInfo K)",
            field=field,
        )
    else:
        raise UnsupportedMediaType(
            f"cloud file {filename!r}: name it *.npy, *.ply or *.pcd (that is how its format is chosen)",
            field=field,
        )
    return _read_with(reader, data, filename, field, keep_invalid, left)


def _read_npy_cloud(data: bytes, filename: str, field: str, keep_invalid: bool, left: int) -> np.ndarray:
    try:
        cloud_io.check_npy(data, field, left)
    except InputError as exc:
        raise _translate(exc) from None
    fast = _npy_fast_path(data, keep_invalid)
    if fast is not None:
        return fast
    if _npy_is_complex(data):
        raise DecodeError(f"{filename or 'file'} holds complex numbers; give real x, y, z", field=field)
    return _read_with(cloud_io.read_npy_bytes, data, filename, field, keep_invalid, left)


def _read_with(
    reader: Any, data: bytes, filename: str, field: str, keep_invalid: bool, left: int
) -> np.ndarray:
    try:
        points = reader(data, field, keep_invalid, left)
    except InputError as exc:
        if exc.code == "too_large":
            raise TooLarge(f"{filename or 'file'} {exc.message}", field=field) from None
        raise DecodeError(f"{filename or 'file'} {exc.message}", field=field) from None
    except Exception as exc:  # noqa: BLE001 — a malformed file must be a 400, never a 500
        raise DecodeError(
            f"cannot read {filename!r} ({type(exc).__name__}: {depth._reason(exc)})", field=field
        ) from None
    return check_points(np.asarray(points), field)


def _npy_is_complex(data: bytes) -> bool:
    """Whether an .npy header declares a complex dtype (``astype(float)`` would silently drop
    the imaginary part). Unreadable headers are left to the reader's own error."""
    try:
        _, _, dtype = cloud_io.npy_header(data)
    except Exception:  # noqa: BLE001
        return False
    return np.issubdtype(dtype, np.complexfloating)


def _npy_fast_path(data: bytes, keep_invalid: bool = False) -> np.ndarray | None:
    """The common case — a float N×3 (or H×W×3) array with only finite points — without
    ``cloud_io``'s per-row finiteness filter (14 ms + 14 ms per 640×480 cloud for the row-wise
    reduction and the boolean copy; one whole-array ``isfinite().all()`` is 0.15 ms:
    bench/wire_formats.py). Anything else (NaN pixels to drop, bad shapes, corrupt files) goes
    to ``cloud_io.read_npy_bytes``, which has the same result and the error messages."""
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception:  # noqa: BLE001 — the slow path reports it properly
        return None
    if (
        not isinstance(arr, np.ndarray)
        or arr.dtype.kind != "f"
        or arr.shape[-1:] != (3,)
        or arr.ndim not in (2, 3)
    ):
        return None
    flat = arr.reshape(-1, 3)
    if len(flat) == 0 or not (keep_invalid or np.isfinite(flat).all()):
        return None
    out = np.ascontiguousarray(flat, dtype=np.float64)
    return organised.as_grid(out, arr.shape[:2]) if arr.ndim == 3 else out  # H×W×3: organised
