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
import math
import re
import struct
import zlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from multigrasp.cloud_io import check_npy, npy_header
from multigrasp.errors import InputError

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
NPY_MAGIC = b"\x93NUMPY"
MM = 0.001  # the default scale of integer depth images: millimetres
MIN_PIXELS = 16  # fewer pixels than this cannot show an object to grasp
MAX_FOV_DEG, MIN_FOV_DEG = 175.0, 0.5  # beyond these a focal length is a typo, not a lens
MAX_DEPTH_M, MIN_DEPTH_M = 20.0, 0.001  # a median depth outside these is a wrong scale
# CameraInfo fields other than K that a robot forwards as they are: accepted, and only D is read
CAMERA_INFO_KEYS = {
    "header", "distortion_model", "D", "d", "R", "r", "P", "p", "binning_x", "binning_y", "roi",
}  # fmt: skip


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
    names: Mapping[str, str] | None = field(default=None, compare=False)  # where fx… came from, for messages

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


def _from_k(
    value: Mapping[str, Any], kname: str, field: str
) -> tuple[float, float, float, float, float, dict]:
    """(fx, fy, cx, cy, skew, where fx/fy came from) of CameraInfo ``K``."""
    if any(value.get(k) is not None for k in ("fx", "fy", "cx", "cy")):
        raise InputError("give either K or fx, fy, cx, cy, not both", field)
    raw = value[kname]
    if isinstance(raw, (str, bytes)) or any(isinstance(v, (bool, str, bytes)) for v in np.ravel(raw)):
        raise InputError(
            "K must be 9 numbers (CameraInfo.K, row-major), not strings or booleans", f"{field}.{kname}"
        )
    try:
        k = np.asarray(raw, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise InputError("K must be 9 numbers (CameraInfo.K, row-major)", f"{field}.{kname}") from None
    if k.shape != (9,) or not np.all(np.isfinite(k)):
        raise InputError("K must be 9 finite numbers (CameraInfo.K, row-major)", f"{field}.{kname}")
    if not (k[3] == 0 and k[6] == 0 and k[7] == 0 and k[8] == 1):
        raise InputError(
            "K must be [fx, s, cx, 0, fy, cy, 0, 0, 1] (a pinhole camera matrix, row-major)",
            f"{field}.{kname}",
        )
    names = {"fx": f"{field}.{kname}[0]", "fy": f"{field}.{kname}[4]", "cx": f"{field}.{kname}[2]"}
    names["cy"] = f"{field}.{kname}[5]"
    return float(k[0]), float(k[4]), float(k[2]), float(k[5]), float(k[1]), names


def _from_four(value: Mapping[str, Any], field: str) -> tuple[float, float, float, float, float, dict]:
    missing = [k for k in ("fx", "fy", "cx", "cy") if value.get(k) is None]
    if missing:
        raise InputError(f"missing {', '.join(missing)} (pixels); or give CameraInfo K", field)
    fx, fy = _number(value["fx"], f"{field}.fx"), _number(value["fy"], f"{field}.fy")
    cx, cy = _number(value["cx"], f"{field}.cx"), _number(value["cy"], f"{field}.cy")
    skew = 0.0 if value.get("skew") is None else _number(value["skew"], f"{field}.skew")
    return fx, fy, cx, cy, skew, {a: f"{field}.{a}" for a in ("fx", "fy", "cx", "cy")}


def _check_distortion(value: Mapping[str, Any], field: str) -> None:
    """No distortion model is applied, so a CameraInfo whose D is not all zeros belongs to an
    unrectified image: refused, with the fix."""
    dname = "D" if "D" in value else "d" if "d" in value else None
    if dname is None or value[dname] is None:
        return
    raw = value[dname]
    if isinstance(raw, (str, bytes)) or any(isinstance(v, (bool, str, bytes)) for v in np.ravel(raw)):
        raise InputError("D must be a list of numbers (CameraInfo.D)", f"{field}.{dname}")
    try:
        d = np.asarray(raw, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise InputError("D must be a list of numbers (CameraInfo.D)", f"{field}.{dname}") from None
    if np.any(d != 0):
        model = value.get("distortion_model") or "a distortion model"
        raise InputError(
            f"D is not all zeros ({model}): this CameraInfo describes an unrectified image, and no distortion "
            "is applied here. Send the rectified depth image (e.g. the driver's image_rect / "
            "aligned_depth_to_color topic) with its CameraInfo, whose D is all zeros",
            f"{field}.{dname}",
        )


def _as_mapping(value: Any, field: str) -> Mapping[str, Any]:
    if isinstance(value, CameraIntrinsics):
        return {
            "fx": value.fx,
            "fy": value.fy,
            "cx": value.cx,
            "cy": value.cy,
            "width": value.width,
            "height": value.height,
            "skew": value.skew,
        }
    if isinstance(value, Mapping):
        return value
    if any(isinstance(v, (bool, str, bytes)) for v in np.ravel(np.asarray(value, dtype=object))):
        raise InputError("give {fx, fy, cx, cy, width, height} or the 9 numbers of CameraInfo K", field)
    try:
        return {"K": np.asarray(value, dtype=np.float64).reshape(-1).tolist()}
    except (TypeError, ValueError):
        raise InputError(
            "give {fx, fy, cx, cy, width, height} or the 9 numbers of CameraInfo K", field
        ) from None


def parse_intrinsics(value: Any, field: str = "intrinsics") -> CameraIntrinsics:
    """A :class:`CameraIntrinsics`, a dict ``{fx, fy, cx, cy[, width, height, skew]}``, a dict
    with the ROS ``CameraInfo`` matrix ``K`` (or ``k``: 9 numbers, row-major) instead of the
    four numbers — a whole ROS 1 / ROS 2 ``CameraInfo`` as a dict included (its ``D`` must be
    all zeros: the image is rectified; ``P``, ``R``, ``roi``, … are accepted and not used) —
    or a 3×3 matrix → validated :class:`CameraIntrinsics`.

    Focal lengths must be positive (a negative fx is a mirrored image, zero divides by zero)."""
    value = _as_mapping(value, field)
    known = {"fx", "fy", "cx", "cy", "width", "height", "K", "k", "skew"} | CAMERA_INFO_KEYS
    unknown = sorted(map(str, set(value) - known))
    if unknown:
        raise InputError(
            f"unknown keys {unknown}; expected fx, fy, cx, cy, width, height (or K, or a whole CameraInfo)",
            field,
        )
    _check_distortion(value, field)
    kname = "K" if "K" in value else "k" if "k" in value else None
    fx, fy, cx, cy, skew, names = _from_k(value, kname, field) if kname else _from_four(value, field)
    for name, v in (("fx", fx), ("fy", fy)):
        if not v > 0:
            raise InputError(
                f"focal length {name} = {v:g} must be positive (pixels; from CameraInfo K or the driver's "
                "intrinsics; a mirrored image must be flipped before sending)",
                names[name],
            )
    return CameraIntrinsics(
        fx,
        fy,
        cx,
        cy,
        _size(value.get("width"), f"{field}.width"),
        _size(value.get("height"), f"{field}.height"),
        skew,
        names,
    )


def check_size(
    shape: tuple[int, int], intr: CameraIntrinsics, field: str, image_field: str = "depth"
) -> None:
    """The image is the size the intrinsics are for (a 1280×720 CameraInfo with a 640×480
    image would put every point in the wrong place), large enough to hold an object, and the
    intrinsics are those of a lens (field of view, principal point) for an image this size —
    so a typo in them is named as such instead of surfacing as points in the wrong units."""
    h, w = shape
    if (intr.width is not None and intr.width != w) or (intr.height is not None and intr.height != h):
        raise InputError(
            f"depth image is {w}×{h} (width×height) but the intrinsics are for {intr.width}×{intr.height}: "
            "send the CameraInfo of this stream (or scale fx, fy, cx, cy with the image)",
            field,
        )
    if h * w < MIN_PIXELS or min(h, w) < 2:
        raise InputError(
            f"depth image is only {w}×{h} pixels: too small to see an object; send the camera's whole depth frame",
            image_field,
        )
    for name, focal, size in (("fx", intr.fx, w), ("fy", intr.fy, h)):
        fov = math.degrees(2 * math.atan(size / (2 * focal)))
        if not MIN_FOV_DEG <= fov <= MAX_FOV_DEG:
            raise InputError(
                f"focal length {name} = {focal:.6g} px gives a {fov:.3g}° field of view over {size} pixels: not a "
                f"camera lens. Check the intrinsics (pixels, from this stream's CameraInfo K; {name} ≈ {size} for a "
                "common depth camera)",
                _name(intr, name, field),
            )
    for name, centre, size in (("cx", intr.cx, w), ("cy", intr.cy, h)):
        if not -size <= centre <= 2 * size:
            raise InputError(
                f"principal point {name} = {centre:.6g} px lies far outside the {w}×{h} image (expected ≈ "
                f"{size / 2:g}): check the intrinsics (pixels, from this stream's CameraInfo K)",
                _name(intr, name, field),
            )


def _name(intr: CameraIntrinsics, key: str, field: str) -> str:
    where = dict(intr.names or {})
    if key in where:
        return where[key]
    return f"{field}.{key}"


def default_scale(dtype: np.dtype) -> float:
    """Metres per depth unit when the caller gives none: millimetres for integer images,
    metres for float ones (the RealSense / Kinect / ROS ``16UC1`` vs ``32FC1`` conventions)."""
    return MM if np.issubdtype(dtype, np.integer) else 1.0


def read_depth_bytes(
    data: bytes, field: str = "depth", max_pixels: int | None = None, max_bytes: int | None = None
) -> np.ndarray:
    """A depth image file's bytes → H×W array (uint16/int32 or float32/float64), by magic bytes:
    a 16-bit grayscale PNG (Pillow decodes it) or an ``.npy`` of shape H×W.

    ``max_pixels`` (and for a PNG ``max_bytes``, what its pixels may inflate to) are checked
    from the header, before the pixels are decoded."""
    if data.startswith(PNG_MAGIC):
        return _read_png(data, field, max_pixels, max_bytes)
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


def _too_many(pixels: int, max_pixels: int | None, field: str, size: str = "") -> None:
    if max_pixels is not None and pixels > max_pixels:
        raise TooManyPixels(
            f"depth image of {size or pixels} pixels; this request may decode at most {max_pixels} more points "
            "(MULTIGRASP_MAX_POINTS over all clouds: send a smaller image, or fewer)",
            field,
        )


_PNG_COLOURS = {0: "grayscale", 2: "RGB", 3: "palette", 4: "grayscale+alpha", 6: "RGBA"}
_OBJECT_REPR = re.compile(r"<[^<>]* at 0x[0-9a-fA-F]+>")


def _reason(exc: BaseException) -> str:
    """An exception's message without Python object reprs (``<_io.BytesIO object at 0x…>``)."""
    text = _OBJECT_REPR.sub("the data", str(exc)).strip()
    return text or type(exc).__name__


def png_header(data: bytes, field: str = "depth") -> tuple[int, int, int, int]:
    """(width, height, bit depth, colour type) from a PNG's IHDR chunk, its CRC checked: what
    a decoder would allocate, read before anything is decoded."""
    ihdr = data[8:33]
    if len(ihdr) < 25 or ihdr[4:8] != b"IHDR":
        raise UndecodableImage("is not a readable PNG: no IHDR chunk after the signature (truncated?)", field)
    (length,) = struct.unpack(">I", ihdr[:4])
    if length != 13:
        raise UndecodableImage(f"is not a readable PNG: its IHDR chunk is {length} bytes, not 13", field)
    (crc,) = struct.unpack(">I", ihdr[21:25])
    if zlib.crc32(ihdr[4:21]) != crc:
        raise UndecodableImage(
            "is not a readable PNG: the IHDR chunk's CRC is wrong (damaged in transit?)", field
        )
    width, height, bit_depth, colour = struct.unpack(">IIBB", ihdr[8:18])
    if width == 0 or height == 0:
        raise UndecodableImage(f"is not a readable PNG: it declares {width}×{height} pixels", field)
    return width, height, bit_depth, colour


def declared_pixels(data: bytes) -> int:
    """The pixels a PNG or ``.npy`` depth image's header declares (0 when it cannot be read:
    the decoder then reports why), read without decoding."""
    try:
        if data.startswith(PNG_MAGIC):
            w, h, _, _ = png_header(data)
            return w * h
        shape, _, _ = npy_header(data)
    except Exception:  # noqa: BLE001 - unreadable headers are the decoder's to report
        return 0
    return int(np.prod(shape, dtype=object)) if shape else 1


def _read_png(data: bytes, field: str, max_pixels: int | None, max_bytes: int | None) -> np.ndarray:
    from PIL import Image, PngImagePlugin

    w, h, bits, colour = png_header(data, field)
    _too_many(w * h, max_pixels, field, f"{w}×{h} = {w * h}")
    if bits != 16 or colour != 0:
        raise InputError(
            f"PNG is {bits}-bit {_PNG_COLOURS.get(colour, f'colour type {colour}')}; a depth PNG is "
            "single-channel 16-bit (millimetres). An 8-bit or colour image cannot hold depth (was the RGB "
            "image sent?)",
            field,
        )
    if max_bytes is not None and 2 * w * h > max_bytes:
        raise TooManyPixels(
            f"PNG of {w}×{h} pixels inflates to {2 * w * h} bytes; this request may inflate at most {max_bytes} more",
            field,
        )
    # a depth image carries no text worth inflating: keep Pillow's text chunks small
    PngImagePlugin.MAX_TEXT_CHUNK = PngImagePlugin.MAX_TEXT_MEMORY = 1 << 16
    try:
        img = Image.open(io.BytesIO(data), formats=["PNG"])
        img.load()
        arr = np.asarray(img)
    except (OSError, ValueError, SyntaxError, Image.DecompressionBombError) as exc:
        raise UndecodableImage(f"PNG data cannot be decoded ({_reason(exc)})", field) from None
    if arr.shape != (h, w):
        raise InputError(f"PNG decodes to shape {arr.shape}; expected {h}×{w} single-channel", field)
    return arr


DEPTH_DTYPES = ("uint16", "int16", "uint32", "int32", "float32", "float64")


def _read_npy(data: bytes, field: str, max_pixels: int | None) -> np.ndarray:
    try:
        shape, _, dtype = npy_header(data)
    except Exception as exc:  # noqa: BLE001 - numpy's header parser raises many types on damaged bytes
        raise UndecodableImage(
            f"is not a readable .npy ({type(exc).__name__}: {_reason(exc)})", field
        ) from None
    if len(shape) != 2:
        raise InputError(f"depth .npy has shape {shape}; give an H×W array (one depth per pixel)", field)
    if dtype.name not in DEPTH_DTYPES or dtype.byteorder == ">":
        raise InputError(
            f"depth .npy has dtype {dtype.str} ({dtype}); give little-endian uint16 (millimetres) or float32 "
            "(metres)",
            field,
        )
    _too_many(
        int(shape[0]) * int(shape[1]), max_pixels, field, f"{shape[1]}×{shape[0]} = {shape[0] * shape[1]}"
    )
    check_npy(data, field, None, last_axis=None)
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # noqa: BLE001 - e.g. a truncated body
        raise UndecodableImage(
            f"is not a readable .npy ({type(exc).__name__}: {_reason(exc)})", field
        ) from None
    return arr


def as_depth(value: Any, field: str = "depth") -> np.ndarray:
    """An H×W array of depth (integer or float), or file bytes (PNG / .npy)."""
    if isinstance(value, (bytes, bytearray, memoryview)):
        return read_depth_bytes(bytes(value), field)
    arr = np.asarray(value)
    if arr.ndim != 2:
        raise InputError(f"depth image has shape {arr.shape}; give H×W (one depth per pixel)", field)
    if arr.dtype.name not in DEPTH_DTYPES:
        raise InputError(
            f"depth image has dtype {arr.dtype}; give uint16 (millimetres) or float32 (metres)", field
        )
    return arr


def _check_scale(
    z: np.ndarray, dtype: np.dtype, depth_scale: float | None, field: str, scale_field: str
) -> None:
    """The depths are those of a camera (median between ``MIN_DEPTH_M`` and ``MAX_DEPTH_M``):
    a wrong ``depth_scale``, a float image in millimetres or an integer one in another unit
    is named here, before it becomes a cloud in the wrong units."""
    sample = z.reshape(-1)[:: max(1, z.size // 20000)]
    sample = sample[np.isfinite(sample)]
    if not len(sample):
        return
    median = float(np.median(sample))
    if MIN_DEPTH_M <= median <= MAX_DEPTH_M:
        return
    unit = "metres" if dtype.kind == "f" else "millimetres"
    if depth_scale is not None:
        why = f"depth_scale {depth_scale:g} makes the median depth {median:.3g} m"
        raise InputError(
            f"{why}: depth_scale is metres per depth unit (0.001 for millimetres, 1 for metres)",
            scale_field,
            code="wrong_units",
        )
    raise InputError(
        f"the median depth is {median:.3g} m reading this {dtype} image as {unit} (the default for its dtype): "
        "give depth_scale, metres per depth unit (e.g. 0.001 for a float image in millimetres, 0.0001 for "
        "a 16-bit image in 0.1 mm)",
        field,
        code="wrong_units",
    )


def backproject(
    depth: np.ndarray,
    intrinsics: CameraIntrinsics | Mapping[str, Any],
    depth_scale: float | None = None,
    field: str = "depth",
    intrinsics_field: str = "intrinsics",
    scale_field: str = "depth_scale",
) -> np.ndarray:
    """Depth image (H×W) → (H·W)×3 float32 points in the camera frame, row-major; invalid
    pixels (0, negative, NaN, inf) are NaN rows. Vectorised: one pass of array arithmetic.

    This is where ``depth_scale`` is checked (a positive finite number giving camera-like
    depths), for every caller alike; the ``*_field`` names say where each value came from."""
    intr = (
        intrinsics
        if isinstance(intrinsics, CameraIntrinsics)
        else parse_intrinsics(intrinsics, intrinsics_field)
    )
    depth = as_depth(depth, field)
    check_size(depth.shape, intr, intrinsics_field, field)
    if depth_scale is not None and (
        isinstance(depth_scale, bool)
        or not isinstance(depth_scale, (int, float, np.integer, np.floating))
        or not (np.isfinite(depth_scale) and depth_scale > 0)
    ):
        raise InputError(
            "must be a positive number: metres per depth unit (0.001 for millimetres)", scale_field
        )
    scale = default_scale(depth.dtype) if depth_scale is None else float(depth_scale)
    h, w = depth.shape
    # z in float32 exactly as a driver computes it, so a float32 image in metres and the 16-bit
    # image in millimetres it was made from (× 0.001 in float32) give bit-identical points
    with np.errstate(over="ignore", invalid="ignore"):
        z = depth.astype(np.float32) * np.float32(scale)
    z[~(z > 0) | ~np.isfinite(z)] = np.nan  # NaN compares False: NaN stays NaN
    _check_scale(z, depth.dtype, depth_scale, field, scale_field)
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
    "declared_pixels",
    "default_scale",
    "parse_intrinsics",
    "png_header",
    "read_depth_bytes",
]
