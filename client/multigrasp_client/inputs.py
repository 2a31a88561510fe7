"""What a camera driver gives, as the client sends it: depth images and ROS PointCloud2 messages.

Why classes and not more ``detect`` arguments: one request may mix cameras (a RealSense depth
image beside a Zivid cloud), so each cloud in ``client.detect([...])`` is an N×3 array, a
:class:`DepthImage` or a :class:`PointCloud2`. Nothing here needs ROS, Pillow or OpenCV: a
depth image travels as the PNG file the caller already has, or as ``.npy`` of the array; a
PointCloud2 as its layout (JSON) and its ``data`` bytes, untouched.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _get(obj: Any, key: str, default: Any = None) -> Any:
    if isinstance(obj, Mapping):
        return obj.get(key, default)
    return getattr(obj, key, default)


def _numbers(value: Any, what: str) -> list[float]:
    """A flat list of finite floats, refusing strings and booleans as the service does."""
    flat = np.ravel(np.asarray(value, dtype=object))
    if any(isinstance(v, (bool, np.bool_, str, bytes)) for v in flat):
        raise ValueError(f"intrinsics: {what} must be numbers, not strings or booleans")
    out = np.asarray(flat, dtype=np.float64)
    if not np.all(np.isfinite(out)):
        raise ValueError(f"intrinsics: {what} must be finite numbers")
    return out.tolist()


def _camera_info(intrinsics: Any) -> dict[str, Any] | None:
    """``K`` (+ width, height) of a CameraInfo message or dict (ROS 1 ``K``/``D``, ROS 2
    ``k``/``d``); a non-zero ``D`` is refused here as the service refuses it: the image is
    not rectified and no distortion model is applied."""
    k = _get(intrinsics, "k", None)
    if k is None:
        k = _get(intrinsics, "K", None)
    if k is None:
        return None
    d = _get(intrinsics, "d", None)
    if d is None:
        d = _get(intrinsics, "D", None)
    if d is not None and len(np.ravel(np.asarray(d, dtype=object))) and any(_numbers(d, "D")):
        raise ValueError(
            "intrinsics: D is not all zeros: this CameraInfo describes an unrectified image; send the rectified "
            "depth image (image_rect / aligned_depth_to_color) with its CameraInfo"
        )
    out: dict[str, Any] = {"K": _numbers(k, "K")}
    for key in ("width", "height"):
        v = _get(intrinsics, key)
        if v:
            out[key] = int(v)
    return out


def intrinsics_json(intrinsics: Any) -> dict[str, Any]:
    """The service's ``Intrinsics`` body — ``{fx, fy, cx, cy[, skew]}`` or ``{K}``, with
    ``width``/``height`` — from ``{fx, fy, cx, cy[, width, height]}``, a dict or ROS 1 / ROS 2
    ``CameraInfo`` message with ``K``/``k`` (its other fields are not sent), or a 3×3 / 9-number K.
    Types are checked as the service checks them, so a bad value fails before the upload."""
    if isinstance(intrinsics, Mapping) and "fx" in intrinsics:
        out: dict[str, Any] = {}
        for key, value in intrinsics.items():
            if key in ("width", "height"):
                if isinstance(value, bool) or int(value) != value:
                    raise ValueError(f"intrinsics: {key} must be a whole number of pixels")
                out[key] = int(value)
            elif key in ("fx", "fy", "cx", "cy", "skew"):
                out[key] = _numbers(value, key)[0]
            else:
                raise ValueError(
                    f"intrinsics: unknown key {key!r}; give fx, fy, cx, cy, width, height (or K)"
                )
        return out
    info = _camera_info(intrinsics)
    if info is not None:
        return info
    arr = _numbers(intrinsics, "K")
    if len(arr) != 9:
        raise ValueError(
            "intrinsics: give {fx, fy, cx, cy, width, height}, a CameraInfo, or the 9 numbers of K"
        )
    return {"K": arr}


@dataclass(frozen=True)
class DepthImage:
    """One depth camera's image and its pinhole intrinsics (rectified).

    ``depth``: an H×W array (uint16 millimetres, or float metres), the bytes of a 16-bit PNG /
    ``.npy`` file, or the path of one. ``depth_scale``: metres per unit when it is not the
    default (0.001 for integer images, 1.0 for float ones; e.g. 0.0001 for a RealSense L515).
    """

    depth: Any
    intrinsics: Any
    depth_scale: float | None = None

    def file(self) -> tuple[str, bytes, str]:
        """(filename, bytes, content type) of the image as it travels."""
        data = self.depth
        if isinstance(data, (str, Path)):
            data = Path(data).read_bytes()
        if isinstance(data, (bytes, bytearray, memoryview)):
            data = bytes(data)
            if data.startswith(PNG_MAGIC):
                return "depth.png", data, "image/png"
            return "depth.npy", data, "application/x-npy"
        arr = np.asarray(data)
        if arr.ndim != 2 or arr.dtype.kind not in "uif":
            raise ValueError(
                f"depth: give an H×W uint16 or float array, got {arr.dtype} of shape {arr.shape}"
            )
        buf = io.BytesIO()
        np.save(buf, np.ascontiguousarray(arr), allow_pickle=False)
        return "depth.npy", buf.getvalue(), "application/x-npy"

    def entry(self) -> dict[str, Any]:
        """The cloud entry's fields other than the image data."""
        out: dict[str, Any] = {"intrinsics": intrinsics_json(self.intrinsics)}
        if self.depth_scale is not None:
            out["depth_scale"] = float(self.depth_scale)
        return out


@dataclass(frozen=True)
class PointCloud2:
    """A ``sensor_msgs/PointCloud2``'s layout and data, without ROS: build it with
    :meth:`from_msg` (a ROS 1/2 message, a rosbridge dict, or any object with the same
    attributes) or from the pieces."""

    fields: Sequence[Any]
    data: bytes
    point_step: int
    width: int
    height: int = 1
    row_step: int | None = None
    is_bigendian: bool = False

    @classmethod
    def from_msg(cls, msg: Any) -> PointCloud2:
        data = _get(msg, "data")
        if isinstance(data, str):  # rosbridge JSON: base64
            data = base64.b64decode(data)
        elif not isinstance(data, (bytes, bytearray, memoryview)):
            data = bytes(np.asarray(data, dtype=np.uint8))  # a ROS 2 array('B') or list of ints
        return cls(
            fields=list(_get(msg, "fields") or []),
            data=bytes(data),
            point_step=int(_get(msg, "point_step")),
            width=int(_get(msg, "width")),
            height=int(_get(msg, "height", 1) or 1),
            row_step=None if _get(msg, "row_step") is None else int(_get(msg, "row_step")),
            is_bigendian=bool(_get(msg, "is_bigendian", False)),
        )

    def layout(self) -> dict[str, Any]:
        fields = [
            {
                "name": str(_get(f, "name")),
                "offset": int(_get(f, "offset")),
                "datatype": _get(f, "datatype")
                if isinstance(_get(f, "datatype"), str)
                else int(_get(f, "datatype")),
                "count": int(_get(f, "count", 1) or 1),
            }
            for f in self.fields
        ]
        out: dict[str, Any] = {
            "height": int(self.height),
            "width": int(self.width),
            "fields": fields,
            "is_bigendian": bool(self.is_bigendian),
            "point_step": int(self.point_step),
        }
        if self.row_step is not None:
            out["row_step"] = int(self.row_step)
        return out


def as_input(cloud: Any) -> Any:
    """A cloud argument as one of the three kinds: a PointCloud2-shaped message or dict →
    :class:`PointCloud2`; DepthImage / PointCloud2 as they are; anything else an array."""
    if isinstance(cloud, (DepthImage, PointCloud2)):
        return cloud
    if _get(cloud, "point_step") is not None and _get(cloud, "fields") is not None:
        return PointCloud2.from_msg(cloud)
    return cloud


__all__ = ["DepthImage", "PointCloud2", "as_input", "intrinsics_json"]
