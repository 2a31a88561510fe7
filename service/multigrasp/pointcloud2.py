"""ROS ``sensor_msgs/PointCloud2`` without ROS: the message's layout (as JSON) + its ``data`` bytes → points.

Why no ROS dependency: the robot side already has the message; what travels is its layout —
``height``, ``width``, ``fields`` (name, offset, datatype, count), ``is_bigendian``,
``point_step``, ``row_step`` — and the raw ``data`` bytes, exactly as the driver laid them out
(padding fields, rgb packed in a float, intensity, ring, …). numpy reads x, y, z straight out of
those bytes with a structured dtype at the fields' offsets: no copy of the other fields, no
Python loop over points.

Rules: x, y, z must be FLOAT32 (7) or FLOAT64 (8) — an integer x is a fixed-point format this
service does not guess the scale of; other fields are ignored; organised clouds (height > 1)
are read row by row honouring ``row_step`` (rows may be padded). The result has height·width
rows in the message's order, NaN points (a driver's invalid pixels) included: the assembly drops
them under the rule every encoding shares.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from multigrasp.cloud_io import check_count
from multigrasp.errors import InputError

# sensor_msgs/PointField datatypes: code → (name, numpy kind+size)
DATATYPES = {
    1: ("INT8", "i1"),
    2: ("UINT8", "u1"),
    3: ("INT16", "i2"),
    4: ("UINT16", "u2"),
    5: ("INT32", "i4"),
    6: ("UINT32", "u4"),
    7: ("FLOAT32", "f4"),
    8: ("FLOAT64", "f8"),
}
BY_NAME = {name: code for code, (name, _) in DATATYPES.items()}


def _get(obj: Any, key: str, default: Any = None) -> Any:
    """A message attribute or a dict key (ROS messages, rosbridge JSON, plain dicts alike)."""
    if isinstance(obj, Mapping):
        return obj.get(key, default)
    return getattr(obj, key, default)


MAX_POINT_STEP = 65535  # bytes per point: far more than any driver's layout (PCL's largest is < 200)
MAX_COUNT = 65535  # elements of one PointField
MAX_SIDE = 2**31 - 1  # height, width: uint32 in the message


def _int(value: Any, field: str, minimum: int = 0, maximum: int = 2**32 - 1) -> int:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, np.integer))
        or not minimum <= int(value) <= maximum
    ):
        raise InputError(f"must be an integer ≥ {minimum} and ≤ {maximum}", field)
    return int(value)


def _bool(value: Any, field: str) -> bool:
    """A JSON boolean only: ``bool("false")`` is True, and a wrong endianness reads every
    coordinate as noise."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)) and int(value) in (0, 1):  # ROS 1 messages carry uint8
        return bool(value)
    raise InputError(f"must be true or false, not {type(value).__name__} {value!r:.20}", field)


def layout_dict(msg: Any) -> dict[str, Any]:
    """The JSON-able layout of a PointCloud2 message, dict or object (the SDK sends this)."""
    fields = []
    for f in _get(msg, "fields") or []:
        fields.append(
            {
                "name": _get(f, "name"),
                "offset": _get(f, "offset"),
                "datatype": _get(f, "datatype"),
                "count": _get(f, "count", 1),
            }
        )
    out = {k: _get(msg, k) for k in ("height", "width", "point_step", "row_step", "is_bigendian")}
    out["fields"] = fields
    return {k: (bool(v) if k == "is_bigendian" else v) for k, v in out.items() if v is not None}


def xyz_dtype(layout: Mapping[str, Any], field: str = "pointcloud2") -> np.dtype:
    """A structured dtype of ``point_step`` bytes holding only x, y, z at their offsets."""
    point_step = _int(layout.get("point_step"), f"{field}.point_step", 1, MAX_POINT_STEP)
    fields = layout.get("fields")
    if not isinstance(fields, Sequence) or isinstance(fields, (str, bytes)):
        raise InputError("must be a list of {name, offset, datatype, count}", f"{field}.fields")
    found: dict[str, tuple[int, str]] = {}
    for i, f in enumerate(fields):
        name = _get(f, "name")
        if not isinstance(name, str):
            raise InputError("every field needs a string name", f"{field}.fields[{i}].name")
        if name not in ("x", "y", "z"):
            continue  # rgb, intensity, ring, padding: ignored
        fname = f"{field}.fields[{i}]"
        if name in found:
            raise InputError(f"field {name!r} appears twice", fname)
        offset = _int(_get(f, "offset"), f"{fname}.offset", 0, MAX_POINT_STEP)
        datatype = _get(f, "datatype")
        if isinstance(datatype, str):
            datatype = BY_NAME.get(datatype.upper(), datatype)
        if (
            isinstance(datatype, bool)
            or not isinstance(datatype, (int, np.integer))
            or int(datatype) not in DATATYPES
        ):
            raise InputError(
                f"unknown datatype {datatype!r}; PointField codes are 1–8 (7 = FLOAT32, 8 = FLOAT64)",
                f"{fname}.datatype",
            )
        type_name, kind = DATATYPES[int(datatype)]
        if kind[0] != "f":
            raise InputError(
                f"{name} is {type_name}; x, y, z must be FLOAT32 (7) or FLOAT64 (8) in metres — convert the "
                "cloud (e.g. pcl::PointXYZ) before sending",
                f"{fname}.datatype",
            )
        _int(
            _get(f, "count", 1), f"{fname}.count", 1, MAX_COUNT
        )  # count > 1 (a vector field): its first element
        size = int(kind[1])
        if offset + size > point_step:
            raise InputError(
                f"{name} at offset {offset} ({size} bytes) does not fit in point_step {point_step}",
                f"{fname}.offset",
            )
        found[name] = (offset, kind)
    missing = [a for a in "xyz" if a not in found]
    if missing:
        names = [_get(f, "name") for f in fields]
        raise InputError(
            f"no {', '.join(missing)} field (fields are {names}); a PointCloud2 for grasping needs x, y, z",
            f"{field}.fields",
        )
    spans = sorted((found[a][0], found[a][0] + int(found[a][1][1])) for a in "xyz")
    if any(b[0] < a[1] for a, b in itertools.pairwise(spans)):
        raise InputError("x, y, z overlap in the point's bytes; check the offsets", f"{field}.fields")
    end = ">" if _bool(layout.get("is_bigendian", False), f"{field}.is_bigendian") else "<"
    return np.dtype(
        {
            "names": ["x", "y", "z"],
            "formats": [end + found[a][1] for a in "xyz"],
            "offsets": [found[a][0] for a in "xyz"],
            "itemsize": point_step,
        }
    )


def point_count(layout: Mapping[str, Any], field: str = "pointcloud2") -> int:
    """height × width, validated (for the size limit, before any decoding)."""
    if not isinstance(layout, Mapping):
        raise InputError(
            "must be an object {height, width, fields, point_step, row_step, is_bigendian}", field
        )
    h = _int(layout.get("height"), f"{field}.height", 1, MAX_SIDE)
    w = _int(layout.get("width"), f"{field}.width", 1, MAX_SIDE)
    return h * w


def read_pointcloud2(
    layout: Mapping[str, Any], data: bytes, field: str = "pointcloud2", max_points: int | None = None
) -> np.ndarray:
    """(height·width)×3 float64 x, y, z from a PointCloud2 layout and its ``data`` bytes.

    ``max_points`` (what the caller accepts) is checked from height × width before anything
    is allocated; every size is then checked against the bytes given."""
    n = point_count(layout, field)
    check_count(n, max_points, f"{field}", "points (height × width)")
    h, w = int(layout["height"]), int(layout["width"])
    dtype = xyz_dtype(layout, field)
    step = dtype.itemsize
    row_step = layout.get("row_step")
    row_step = step * w if row_step is None else _int(row_step, f"{field}.row_step", 1)
    if row_step < step * w:
        raise InputError(
            f"row_step {row_step} is less than point_step × width = {step} × {w} = {step * w}",
            f"{field}.row_step",
        )
    if not isinstance(data, (bytes, bytearray, memoryview)):
        raise InputError("data must be the message's bytes", f"{field}.data")
    if len(data) != row_step * h:
        raise InputError(
            f"data holds {len(data)} bytes but row_step × height = {row_step} × {h} = {row_step * h} "
            f"(point_step {step} × width {w} per row): the layout does not describe these bytes",
            f"{field}.data",
        )
    buf = np.frombuffer(data, np.uint8)
    if row_step != step * w:  # padded rows: keep each row's points, drop the padding
        buf = np.ascontiguousarray(buf.reshape(h, row_step)[:, : step * w]).reshape(-1)
    rec = np.frombuffer(buf, dtype=dtype, count=n)
    out = _xyz(rec)
    _check_byte_order(out, rec, field)
    return out


def _xyz(rec: np.ndarray) -> np.ndarray:
    out = np.empty((len(rec), 3), np.float64)
    with np.errstate(invalid="ignore", over="ignore"):  # a driver's NaN pixels are kept as NaN
        for j, a in enumerate("xyz"):
            out[:, j] = rec[a]
    return out


PLAUSIBLE_M = 1e3  # no coordinate of a camera's cloud is this far, in metres


def _check_byte_order(out: np.ndarray, rec: np.ndarray, field: str) -> None:
    """Coordinates that are nonsense in the declared byte order but a plausible scene in the
    other are a wrong ``is_bigendian``: named as such, not as points in the wrong units."""
    sample = out[:: max(1, len(out) // 4096)]
    with np.errstate(invalid="ignore", over="ignore"):
        finite = sample[np.isfinite(sample).all(axis=1)]
        if not len(finite) or float(np.abs(finite).max()) < PLAUSIBLE_M:
            return
        swapped = _xyz(rec[:: max(1, len(out) // 4096)].view(rec.dtype.newbyteorder()))
        fine = swapped[np.isfinite(swapped).all(axis=1)]
        plausible = len(fine) and float(np.abs(fine).max()) < PLAUSIBLE_M
    if plausible:
        declared = "big" if rec.dtype["x"].byteorder == ">" else "little"
        other = "little" if declared == "big" else "big"
        raise InputError(
            f"read as {declared}-endian the coordinates reach {float(np.abs(finite).max()):.3g} m; read as "
            f"{other}-endian they are a scene within {float(np.abs(fine).max()):.3g} m: is_bigendian should be "
            f"{str(other == 'big').lower()} (the message's own flag)",
            f"{field}.is_bigendian",
        )


__all__ = ["DATATYPES", "layout_dict", "point_count", "read_pointcloud2", "xyz_dtype"]
