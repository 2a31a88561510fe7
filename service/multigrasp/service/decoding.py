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

from multigrasp.errors import InputError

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


def decode_request(
    content_type: str | None, body: bytes, max_points: int
) -> tuple[dict[str, Any], list[np.ndarray]]:
    """Split a body into the options dict (clouds without ``points``) and the point arrays.

    The dict is ready for :class:`multigrasp.service.schemas.GraspRequest`; the i-th array
    belongs to ``clouds[i]``. Raises a :class:`RequestError` naming the field."""
    kind = media_type(content_type)
    if kind in JSON_TYPES or kind.endswith("+json"):
        payload = _loads_json(body, "body")
        arrays = _inline_points(payload, max_points)
    elif kind in MSGPACK_TYPES:
        payload = _loads_msgpack(body)
        arrays = _inline_points(payload, max_points)
    elif kind == MULTIPART_TYPE:
        payload, arrays = _multipart(content_type or "", body, max_points)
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
    total = sum(len(a) for a in arrays)
    if total > max_points:
        raise TooLarge(
            f"{total} points in this request; the limit is {max_points} "
            "(voxel-downsample on the robot side or raise MULTIGRASP_MAX_POINTS)",
            field="clouds",
        )
    return payload, arrays


# ---------------------------------------------------------------------------- JSON / msgpack
def _loads_json(body: bytes | str, field: str) -> Any:
    try:
        return json.loads(body)
    except (ValueError, UnicodeDecodeError) as exc:
        raise DecodeError(f"not valid JSON ({exc})", field=field) from None
    except RecursionError:  # a few kB of "[[[[…" exhaust the parser's stack: a 400, not a 500
        raise DecodeError("JSON nested too deeply", field=field) from None


def _loads_msgpack(body: bytes) -> Any:
    import msgpack

    try:
        return msgpack.unpackb(body, raw=False, strict_map_key=True)
    except Exception as exc:  # msgpack raises several unrelated types for bad bytes  # noqa: BLE001
        raise DecodeError(f"not valid msgpack ({type(exc).__name__}: {exc})", field="body") from None


def _clouds(payload: Any) -> list[Any]:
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


def _inline_points(payload: Any, max_points: int | None = None) -> list[np.ndarray]:
    """Pop each cloud's data (``points``, ``depth``, ``pointcloud2.data``) out of the payload
    and decode it to an array."""
    arrays = []
    for i, cloud in enumerate(_clouds(payload)):
        kind = cloud_kind(cloud, i)
        if kind == "points":
            arrays.append(points_from_value(cloud.pop("points"), f"clouds[{i}].points"))
        elif kind == "depth":
            raw = _blob(cloud.pop("depth"), f"clouds[{i}].depth", "a PNG or .npy depth image")
            arrays.append(depth_points(raw, cloud, i, f"clouds[{i}].depth", max_points))
        else:
            layout = cloud["pointcloud2"]
            raw = _blob(layout.pop("data"), f"clouds[{i}].pointcloud2.data", "msg.data", wrapped=False)
            arrays.append(pointcloud2_points(layout, raw, i, max_points))
    return arrays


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


def depth_points(raw: bytes, entry: dict[str, Any], i: int, field: str, max_points: int | None) -> np.ndarray:
    """A depth image's bytes + the entry's intrinsics / depth_scale → (H·W)×3 camera-frame
    points (NaN rows where the depth is invalid). Unreadable bytes are 400, a wrong image or
    intrinsics 422, an image over the point limit 413."""
    from multigrasp import depth

    intr = depth.parse_intrinsics(entry.get("intrinsics"), f"clouds[{i}].intrinsics")
    scale = entry.get("depth_scale")
    if scale is not None and (
        isinstance(scale, bool)
        or not isinstance(scale, (int, float))
        or not scale > 0
        or not np.isfinite(scale)
    ):
        raise InputError(
            "must be a positive number: metres per depth unit (0.001 for millimetres)",
            f"clouds[{i}].depth_scale",
        )
    try:
        image = depth.read_depth_bytes(raw, field, max_pixels=max_points)
        depth.check_size(image.shape, intr, f"clouds[{i}].intrinsics")
        points = depth.backproject(image, intr, scale, field)
    except depth.UndecodableImage as exc:
        raise DecodeError(exc.message, field=exc.field) from None
    except depth.TooManyPixels as exc:
        raise TooLarge(exc.message, field=exc.field) from None
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001 - a malformed image must be a 400, never a 500
        raise DecodeError(f"cannot read the depth image ({type(exc).__name__}: {exc})", field=field) from None
    return np.ascontiguousarray(points, dtype=np.float64)


def pointcloud2_points(layout: Any, raw: bytes, i: int, max_points: int | None) -> np.ndarray:
    """A PointCloud2 layout + its data bytes → (height·width)×3 points (NaN rows kept)."""
    from multigrasp import pointcloud2

    field = f"clouds[{i}].pointcloud2"
    n = pointcloud2.point_count(layout, field)
    if max_points is not None and n > max_points:
        raise TooLarge(f"PointCloud2 of {n} points (height × width); the limit is {max_points}", field=field)
    try:
        return pointcloud2.read_pointcloud2(layout, raw, field)
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001
        raise DecodeError(f"cannot read the PointCloud2 ({type(exc).__name__}: {exc})", field=field) from None


def points_from_value(value: Any, field: str) -> np.ndarray:
    """Nested lists or an encoded array → N×3 float64."""
    if isinstance(value, dict):
        return _encoded_array(value, field)
    if not isinstance(value, list):
        raise InputError("points must be a list of [x, y, z] or {data, shape, dtype}", field=field)
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (ValueError, TypeError):
        raise InputError(
            "points must be a list of [x, y, z] numbers (rows of length 3)", field=field
        ) from None
    if arr.ndim == 1 and arr.size == 0:
        arr = arr.reshape(0, 3)
    return check_points(arr, field)


def _encoded_array(value: dict[str, Any], field: str) -> np.ndarray:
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
    content_type: str, body: bytes, max_points: int | None = None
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
    payload = _loads_json(requests[0].data, "request")
    entries = _clouds(payload)
    if len(clouds) != len(entries):
        raise InputError(
            f"{len(clouds)} file parts (`cloud`/`depth`/`pointcloud2`) for {len(entries)} entries in "
            "request.clouds: send one file per cloud, in order",
            field="cloud",
        )
    arrays = []
    for i, (entry, part) in enumerate(zip(entries, clouds)):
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
        field = f"{part.name}[{i}]"
        if part.name != "cloud" and part.name != kind:
            hint = {
                "depth": "clouds[i].intrinsics",
                "pointcloud2": "clouds[i].pointcloud2 (the layout)",
                "points": "neither intrinsics nor a pointcloud2 layout",
            }
            raise InputError(
                f"a `{part.name}` part for a {kind} entry: a {part.name} file needs {hint[part.name]} "
                f"in request.clouds[{i}]",
                field=field,
            )
        if kind == "depth":
            arrays.append(depth_points(part.data, entry, i, field, max_points))
        elif kind == "pointcloud2":
            arrays.append(pointcloud2_points(entry["pointcloud2"], part.data, i, max_points))
        else:
            arrays.append(
                read_cloud_bytes(part.data, part.filename or "", part.content_type, field, keep_invalid=True)
            )
    return payload, arrays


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
    data: bytes, filename: str, content_type: str, field: str, keep_invalid: bool = False
) -> np.ndarray:
    """A cloud file's bytes → N×3 float64, by file suffix (or content type), with the core's
    decoders (:mod:`multigrasp.cloud_io`: organised H×W×3 arrays are flattened). Non-finite
    points are dropped, or with ``keep_invalid`` kept for the core to drop and count (what the
    service does). Anything wrong with the file's content is a 400."""
    from multigrasp import cloud_io

    name = filename.lower()
    if name.endswith(".npy") or content_type in ("application/x-npy", "application/npy"):
        fast = _npy_fast_path(data, keep_invalid)
        if fast is not None:
            return fast
        reader = cloud_io.read_npy_bytes
    elif name.endswith(".ply"):
        reader = cloud_io.read_ply_bytes
    elif name.endswith(".pcd"):
        reader = cloud_io.read_pcd_bytes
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
    if reader is cloud_io.read_npy_bytes and _npy_is_complex(data):
        raise DecodeError(f"{filename or 'file'} holds complex numbers; give real x, y, z", field=field)
    try:
        points = reader(data, field, keep_invalid=keep_invalid)
    except InputError as exc:
        raise DecodeError(f"{filename or 'file'} {exc.message}", field=field) from None
    except Exception as exc:  # noqa: BLE001 — a malformed file must be a 400, never a 500
        raise DecodeError(f"cannot read {filename!r} ({type(exc).__name__}: {exc})", field=field) from None
    return check_points(np.asarray(points), field)


def _npy_is_complex(data: bytes) -> bool:
    """Whether an .npy header declares a complex dtype (``astype(float)`` would silently drop
    the imaginary part). Unreadable headers are left to the reader's own error."""
    from multigrasp.cloud_io import npy_header

    try:
        _, _, dtype = npy_header(data)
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
    return np.ascontiguousarray(flat, dtype=np.float64)
