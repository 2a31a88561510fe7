"""Depth images → camera-frame points: pinhole intrinsics, 16-bit PNG / ``.npy`` decoding, back-projection.

Why server-side: a depth image is what every RGB-D driver (RealSense, Azure Kinect, Zivid,
ROS ``image_raw`` + ``CameraInfo``) gives, and it is 2–6× smaller on the wire than the cloud
it becomes (2 bytes per pixel against 12). The robot sends the image and its ``CameraInfo``;
the service back-projects, vectorised, in a few milliseconds for 640×480.

Conventions: the *OpenCV* optical frame (x right, y down, z forward), pixel (u, v) = (column,
row) with (0, 0) the centre of the top-left pixel, as in ROS ``CameraInfo``:

    y_n = (v − cy) / fy,   x_n = (u − cx − s·y_n) / fx,   point = z · (x_n, y_n, 1)

with z = depth · ``depth_scale`` (metres per unit: 0.001 for the usual 16-bit millimetre
images, 1.0 for float images in metres) and s the skew K[0][1] (0 for every common camera).
Images must be rectified (no distortion model is applied). Invalid pixels (0, NaN, inf or
negative depth) become NaN points, so a depth image decodes to exactly H·W points in row-major
order — the same points, in the same order, as the organised cloud a driver would publish —
and the assembly drops them under the one rule every encoding shares
(:func:`multigrasp.cloud.valid_rows`). Points are float32, as a driver's cloud is: every
encoding of the same image then carries bit-identical numbers.
"""

from __future__ import annotations

import io
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from multigrasp.cloud_io import npy_header
from multigrasp.errors import InputError

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
NPY_MAGIC = b"\x93NUMPY"
MM = 0.001  # the default scale of integer depth images: millimetres


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics of a rectified depth image (pixels)."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int | None = None
    height: int | None = None
    skew: float = 0.0

    @property
    def K(self) -> np.ndarray:
        return np.array([[self.fx, self.skew, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])


def _number(value: Any, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputError("must be a number (pixels)", field)
    v = float(value)
    if not np.isfinite(v):
        raise InputError("must be finite", field)
    return v


def _size(value: Any, field: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 1 <= int(value) <= 65535:
        raise InputError("must be a whole number of pixels between 1 and 65535", field)
    return int(value)


def parse_intrinsics(value: Any, field: str = "intrinsics") -> CameraIntrinsics:
    """A :class:`CameraIntrinsics`, a dict ``{fx, fy, cx, cy[, width, height]}``, a dict with
    the ROS ``CameraInfo`` matrix ``K`` (or ``k``: 9 numbers, row-major) instead of the four
    numbers, or a 3×3 matrix → validated :class:`CameraIntrinsics`.

    Focal lengths must be positive (a negative fx is a mirrored image, zero divides by zero)."""
    if isinstance(value, CameraIntrinsics):
        value = {
            "fx": value.fx,
            "fy": value.fy,
            "cx": value.cx,
            "cy": value.cy,
            "width": value.width,
            "height": value.height,
            "skew": value.skew,
        }
    if not isinstance(value, Mapping):
        try:
            value = {"K": np.asarray(value, dtype=np.float64).reshape(-1).tolist()}
        except (TypeError, ValueError):
            raise InputError(
                "give {fx, fy, cx, cy, width, height} or the 9 numbers of CameraInfo K", field
            ) from None
    known = {"fx", "fy", "cx", "cy", "width", "height", "K", "k", "skew"}
    unknown = sorted(set(value) - known)
    if unknown:
        raise InputError(f"unknown keys {unknown}; expected fx, fy, cx, cy, width, height (or K)", field)
    kname = "K" if "K" in value else "k" if "k" in value else None
    skew = 0.0
    if kname is not None:
        if any(value.get(k) is not None for k in ("fx", "fy", "cx", "cy")):
            raise InputError("give either K or fx, fy, cx, cy, not both", field)
        try:
            k = np.asarray(value[kname], dtype=np.float64).reshape(-1)
        except (TypeError, ValueError):
            raise InputError("K must be 9 numbers (CameraInfo.K, row-major)", f"{field}.{kname}") from None
        if k.shape != (9,) or not np.all(np.isfinite(k)):
            raise InputError("K must be 9 finite numbers (CameraInfo.K, row-major)", f"{field}.{kname}")
        if not (k[3] == 0 and k[6] == 0 and k[7] == 0 and k[8] == 1):
            raise InputError(
                "K must be [fx, s, cx, 0, fy, cy, 0, 0, 1] (a pinhole camera matrix, row-major)",
                f"{field}.{kname}",
            )
        fx, skew, cx, fy, cy = k[0], k[1], k[2], k[4], k[5]
        names = {"fx": f"{field}.{kname}[0]", "fy": f"{field}.{kname}[4]"}
    else:
        missing = [k for k in ("fx", "fy", "cx", "cy") if value.get(k) is None]
        if missing:
            raise InputError(f"missing {', '.join(missing)} (pixels); or give CameraInfo K", field)
        fx, fy = _number(value["fx"], f"{field}.fx"), _number(value["fy"], f"{field}.fy")
        cx, cy = _number(value["cx"], f"{field}.cx"), _number(value["cy"], f"{field}.cy")
        if value.get("skew") is not None:
            skew = _number(value["skew"], f"{field}.skew")
        names = {"fx": f"{field}.fx", "fy": f"{field}.fy"}
    for name, v in (("fx", fx), ("fy", fy)):
        if not v > 0:
            raise InputError(
                f"focal length {name} = {v:g} must be positive (pixels; from CameraInfo K or the driver's "
                "intrinsics; a mirrored image must be flipped before sending)",
                names[name],
            )
    return CameraIntrinsics(
        float(fx),
        float(fy),
        float(cx),
        float(cy),
        _size(value.get("width"), f"{field}.width"),
        _size(value.get("height"), f"{field}.height"),
        float(skew),
    )


def check_size(shape: tuple[int, int], intr: CameraIntrinsics, field: str) -> None:
    """The image is the size the intrinsics are for (a 1280×720 CameraInfo with a 640×480
    image would put every point in the wrong place)."""
    h, w = shape
    if (intr.width is not None and intr.width != w) or (intr.height is not None and intr.height != h):
        raise InputError(
            f"depth image is {w}×{h} (width×height) but the intrinsics are for {intr.width}×{intr.height}: "
            "send the CameraInfo of this stream (or scale fx, fy, cx, cy with the image)",
            field,
        )


def default_scale(dtype: np.dtype) -> float:
    """Metres per depth unit when the caller gives none: millimetres for integer images,
    metres for float ones (the RealSense / Kinect / ROS ``16UC1`` vs ``32FC1`` conventions)."""
    return MM if np.issubdtype(dtype, np.integer) else 1.0


def read_depth_bytes(data: bytes, field: str = "depth", max_pixels: int | None = None) -> np.ndarray:
    """A depth image file's bytes → H×W array (uint16/int32 or float32/float64), by magic bytes:
    a 16-bit grayscale PNG (Pillow decodes it) or an ``.npy`` of shape H×W.

    ``max_pixels`` is checked from the header, before the pixels are decoded."""
    if data.startswith(PNG_MAGIC):
        return _read_png(data, field, max_pixels)
    if data.startswith(NPY_MAGIC):
        return _read_npy(data, field, max_pixels)
    raise UndecodableImage(
        "is neither a PNG nor an .npy depth image; send a 16-bit grayscale PNG (millimetres) or an .npy H×W array",
        field,
    )


class UndecodableImage(InputError):
    """The bytes are not a readable image (the service answers 400)."""

    code = "decode_error"


class TooManyPixels(InputError):
    """A depth image over the point limit, found from its header (the service answers 413)."""

    code = "too_large"


def _too_many(pixels: int, max_pixels: int | None, field: str) -> None:
    if max_pixels is not None and pixels > max_pixels:
        raise TooManyPixels(
            f"depth image of {pixels} pixels; the limit is {max_pixels} points (send a smaller image, "
            "or raise MULTIGRASP_MAX_POINTS)",
            field,
        )


def _read_png(data: bytes, field: str, max_pixels: int | None) -> np.ndarray:
    from PIL import Image, UnidentifiedImageError

    try:
        img = Image.open(io.BytesIO(data), formats=["PNG"])
    except Image.DecompressionBombError:
        _too_many(2**63, max_pixels, field)
        raise InputError("PNG is too large to decode", field) from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        raise UndecodableImage(f"is not a readable PNG ({exc})", field) from None
    w, h = img.size
    _too_many(w * h, max_pixels, field)
    if img.mode not in ("I;16", "I;16B", "I;16L", "I"):
        raise InputError(
            f"PNG has mode {img.mode!r}; a depth PNG is single-channel 16-bit (millimetres). An 8-bit or colour "
            "image cannot hold depth (was the RGB image sent?)",
            field,
        )
    try:
        img.load()
        arr = np.asarray(img)
    except (OSError, ValueError, SyntaxError) as exc:  # truncated or corrupt image data
        raise UndecodableImage(f"PNG data cannot be decoded ({exc})", field) from None
    if arr.shape != (h, w):
        raise InputError(f"PNG decodes to shape {arr.shape}; expected {h}×{w} single-channel", field)
    return arr


def _read_npy(data: bytes, field: str, max_pixels: int | None) -> np.ndarray:
    try:
        shape, _, dtype = npy_header(data)
    except Exception as exc:  # noqa: BLE001 - numpy's header parser raises many types on damaged bytes
        raise UndecodableImage(f"is not a readable .npy ({type(exc).__name__}: {exc})", field) from None
    if len(shape) != 2:
        raise InputError(f"depth .npy has shape {shape}; give an H×W array (one depth per pixel)", field)
    if dtype.kind not in "uif" or dtype.itemsize > 8:
        raise InputError(
            f"depth .npy has dtype {dtype}; give uint16 (millimetres) or float32 (metres)", field
        )
    _too_many(int(shape[0]) * int(shape[1]), max_pixels, field)
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # noqa: BLE001 - e.g. a truncated body
        raise UndecodableImage(f"is not a readable .npy ({type(exc).__name__}: {exc})", field) from None
    return arr


def as_depth(value: Any, field: str = "depth") -> np.ndarray:
    """An H×W array of depth (integer or float), or file bytes (PNG / .npy)."""
    if isinstance(value, (bytes, bytearray, memoryview)):
        return read_depth_bytes(bytes(value), field)
    arr = np.asarray(value)
    if arr.ndim != 2:
        raise InputError(f"depth image has shape {arr.shape}; give H×W (one depth per pixel)", field)
    if arr.dtype.kind not in "uif":
        raise InputError(
            f"depth image has dtype {arr.dtype}; give uint16 (millimetres) or float32 (metres)", field
        )
    return arr


def backproject(
    depth: np.ndarray,
    intrinsics: CameraIntrinsics | Mapping[str, Any],
    depth_scale: float | None = None,
    field: str = "depth",
) -> np.ndarray:
    """Depth image (H×W) → (H·W)×3 float32 points in the camera frame, row-major; invalid
    pixels (0, negative, NaN, inf) are NaN rows. Vectorised: one pass of array arithmetic."""
    intr = (
        intrinsics if isinstance(intrinsics, CameraIntrinsics) else parse_intrinsics(intrinsics, "intrinsics")
    )
    depth = as_depth(depth, field)
    check_size(depth.shape, intr, "intrinsics")
    scale = default_scale(depth.dtype) if depth_scale is None else float(depth_scale)
    if not (np.isfinite(scale) and scale > 0):
        raise InputError("depth_scale (metres per depth unit) must be a positive number", "depth_scale")
    h, w = depth.shape
    # z in float32 exactly as a driver computes it, so a float32 image in metres and the 16-bit
    # image in millimetres it was made from (× 0.001 in float32) give bit-identical points
    z = depth.astype(np.float32) * np.float32(scale)
    z[~(z > 0) | ~np.isfinite(z)] = np.nan  # NaN compares False: NaN stays NaN
    yn = (np.arange(h, dtype=np.float64) - intr.cy) / intr.fy  # per row
    xn = (np.arange(w, dtype=np.float64)[None, :] - intr.cx - intr.skew * yn[:, None]) / intr.fx  # H×W (skew)
    out = np.empty((h, w, 3), np.float32)
    z64 = z.astype(np.float64)
    out[..., 0] = xn * z64
    out[..., 1] = yn[:, None] * z64
    out[..., 2] = z
    return out.reshape(-1, 3)


__all__ = [
    "CameraIntrinsics",
    "TooManyPixels",
    "UndecodableImage",
    "as_depth",
    "backproject",
    "check_size",
    "default_scale",
    "parse_intrinsics",
    "read_depth_bytes",
]
