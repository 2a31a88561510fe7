"""Scene files and uploads → (clouds, camera poses), with errors a person can act on.

Why hand-written decoders: open3d reads only from paths, returns an empty cloud (with a
warning on stderr) for a truncated or malformed file, and cannot say which field was
wrong. These decoders take bytes (so the HTTP service reuses them for uploads), read the
x, y, z columns of PLY (ascii / binary, either endianness) and PCD (ascii / binary), and
raise :class:`InputError` naming the problem. Non-finite points (invalid depth pixels in
organised clouds) are dropped by the decoders; ``assemble`` rejects them in arrays.

Clouds are in their camera's frame; a file without a pose gets the identity (the cloud is
then already in the world frame, the camera at the origin).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from multigrasp.errors import InputError

_PLY_TYPES = {
    "char": "i1",
    "int8": "i1",
    "uchar": "u1",
    "uint8": "u1",
    "short": "i2",
    "int16": "i2",
    "ushort": "u2",
    "uint16": "u2",
    "int": "i4",
    "int32": "i4",
    "uint": "u4",
    "uint32": "u4",
    "float": "f4",
    "float32": "f4",
    "double": "f8",
    "float64": "f8",
}


def _finite(points: np.ndarray, field: str, keep_invalid: bool = False) -> np.ndarray:
    """The valid (finite) rows; with ``keep_invalid`` all rows, for a caller that drops and
    counts invalid points itself under :func:`multigrasp.cloud.valid_rows` (the service)."""
    if keep_invalid:
        if len(points) == 0:
            raise InputError("holds no points", field)
        return np.ascontiguousarray(points, dtype=np.float64)
    points = points[np.isfinite(points).all(axis=1)]
    if len(points) == 0:
        raise InputError("holds no valid (finite) points", field)
    return np.ascontiguousarray(points, dtype=np.float64)


def _split_header(data: bytes, end_marker: bytes, field: str, limit: int = 65536) -> tuple[list[str], int]:
    """Header lines up to and including the line starting with ``end_marker``, and the
    offset where the body starts."""
    pos, lines = 0, []
    while True:
        nl = data.find(b"\n", pos)
        if nl < 0 or nl > limit:
            raise InputError(
                f"header has no '{end_marker.decode()}' line; file truncated or not this format", field
            )
        line = data[pos:nl].decode("ascii", errors="replace").strip()
        lines.append(line)
        pos = nl + 1
        if line.startswith(end_marker.decode()):
            return lines, pos


# ---- PLY ----------------------------------------------------------------------------------
def check_count(n: int, max_points: int | None, field: str, what: str = "points") -> None:
    """Refuse a declared size over ``max_points`` (what the request may still decode) before
    anything of that size is allocated: the answer is a 413 (``code`` ``too_large``)."""
    if max_points is not None and n > max_points:
        raise InputError(
            f"declares {n} {what}; this request may decode at most {max_points} more points "
            "(MULTIGRASP_MAX_POINTS over all clouds: voxel-downsample on the robot side or send fewer clouds)",
            field,
            code="too_large",
        )


def _ply_property(parts: list[str], line: str, field: str) -> tuple[str, str]:
    if parts[1] == "list":
        return ("list", parts[-1])
    if len(parts) == 3 and parts[1] in _PLY_TYPES:
        return (parts[2], _PLY_TYPES[parts[1]])
    raise InputError(f"bad property line {line!r}", field)


def _ply_header(data: bytes, field: str) -> tuple[str, list[tuple[str, str]], int, int]:
    """(format, the vertex element's properties, its count, where the body starts)."""
    if not data.startswith(b"ply"):
        raise InputError("is not a PLY file (it must start with 'ply')", field)
    lines, body = _split_header(data, b"end_header", field)
    fmt, elements = None, []
    for line in lines[1:]:
        parts = line.split()
        if not parts or parts[0] in ("comment", "obj_info", "end_header"):
            continue
        if parts[0] == "format" and len(parts) >= 2:
            fmt = parts[1]
        elif parts[0] == "element" and len(parts) == 3:
            if not parts[2].isdigit():
                raise InputError(f"bad element line {line!r}", field)
            elements.append({"name": parts[1], "count": int(parts[2]), "props": []})
        elif parts[0] == "property" and elements:
            elements[-1]["props"].append(_ply_property(parts, line, field))
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise InputError(f"unknown PLY format {fmt!r}", field)
    if not elements or elements[0]["name"] != "vertex":
        raise InputError("the first PLY element must be 'vertex'", field)
    vert = elements[0]
    names = [p[0] for p in vert["props"]]
    if not {"x", "y", "z"} <= set(names) or "list" in names:
        raise InputError("vertex element needs scalar x, y, z properties", field)
    if vert["count"] <= 0:
        raise InputError("has no vertices", field)
    return fmt, vert["props"], vert["count"], body


def _ply_ascii(data: bytes, body: int, props: list[tuple[str, str]], n: int, field: str) -> np.ndarray:
    names = [p[0] for p in props]
    text = data[body:].decode("ascii", errors="replace").split("\n")
    rows = [r for r in text[: n + 1] if r.strip()][:n]
    if len(rows) < n:
        raise InputError(f"truncated: header promises {n} vertices, file holds {len(rows)}", field)
    try:
        table = np.array([r.split()[: len(names)] for r in rows], dtype=np.float64)
    except ValueError:
        raise InputError("vertex rows must be numbers, one vertex per line", field) from None
    if table.ndim != 2 or table.shape[1] != len(names):
        raise InputError("every vertex row needs all properties", field)
    return table[:, [names.index(a) for a in "xyz"]]


def _binary_xyz(data: bytes, body: int, n: int, dtype: np.dtype, what: str, field: str) -> np.ndarray:
    """x, y, z (n×3 float64) of ``n`` packed records of ``dtype`` starting at byte ``body``; a
    file shorter than its header promises is an error saying by how much."""
    need = n * dtype.itemsize
    if len(data) - body < need:
        raise InputError(
            f"truncated: header promises {n} {what} ({need} bytes), file holds {len(data) - body}", field
        )
    rec = np.frombuffer(data, dtype=dtype, count=n, offset=body)
    return np.stack([rec[a].astype(np.float64) for a in "xyz"], axis=1)


def _ply_binary(
    data: bytes, body: int, props: list[tuple[str, str]], n: int, big_endian: bool, field: str
) -> np.ndarray:
    end = ">" if big_endian else "<"
    dtype = np.dtype([(nm, end + t) for nm, t in props])
    return _binary_xyz(data, body, n, dtype, "vertices", field)


def read_ply_bytes(
    data: bytes, field: str = "cloud", keep_invalid: bool = False, max_points: int | None = None
) -> np.ndarray:
    """x, y, z of a PLY file's vertex element (ascii, binary_little_endian/big_endian).
    ``max_points``: the most vertices the caller accepts, checked from the header."""
    fmt, props, n, body = _ply_header(data, field)
    check_count(n, max_points, field, "vertices")
    if fmt == "ascii":
        pts = _ply_ascii(data, body, props, n, field)
    else:
        pts = _ply_binary(data, body, props, n, fmt == "binary_big_endian", field)
    return _finite(pts, field, keep_invalid)


def write_ply(path: str | Path, points: np.ndarray) -> None:
    """Binary little-endian PLY with float32 x, y, z (for examples and tests)."""
    points = np.asarray(points, dtype="<f4")
    header = f"ply\nformat binary_little_endian 1.0\nelement vertex {len(points)}\n"
    header += "property float x\nproperty float y\nproperty float z\nend_header\n"
    Path(path).write_bytes(header.encode() + points.tobytes())


# ---- PCD ----------------------------------------------------------------------------------
def read_pcd_bytes(
    data: bytes, field: str = "cloud", keep_invalid: bool = False, max_points: int | None = None
) -> np.ndarray:
    """x, y, z points of a PCD file (ascii / binary)."""
    return read_pcd_with_viewpoint(data, field, keep_invalid, max_points)[0]


def _pcd_header(data: bytes, field: str) -> tuple[dict[str, list[str]], int]:
    lines, body = _split_header(data, b"DATA", field)
    head = {}
    for line in lines:
        parts = line.split()
        if parts and not parts[0].startswith("#"):
            head[parts[0].upper()] = parts[1:]
    return head, body


def _pcd_layout(
    head: dict[str, list[str]], field: str
) -> tuple[list[str], list[int], list[int], int, str, np.dtype]:
    """(fields, sizes, counts, points, DATA mode, record dtype) of a PCD header."""
    try:
        fields = head["FIELDS"]
        sizes = [int(s) for s in head["SIZE"]]
        types = head["TYPE"]
        count = [int(c) for c in head.get("COUNT", ["1"] * len(fields))]
        npts = int(head["POINTS"][0]) if "POINTS" in head else int(head["WIDTH"][0]) * int(head["HEIGHT"][0])
        mode = head["DATA"][0].lower()
    except (KeyError, IndexError, ValueError):
        raise InputError(
            "PCD header needs FIELDS, SIZE, TYPE, POINTS (or WIDTH/HEIGHT) and DATA", field
        ) from None
    if not (len(fields) == len(sizes) == len(types) == len(count)):
        raise InputError("PCD FIELDS, SIZE, TYPE and COUNT must have the same length", field)
    if not {"x", "y", "z"} <= set(fields):
        raise InputError("PCD needs x, y, z fields", field)
    if npts <= 0:
        raise InputError("has no points", field)
    if any(c < 1 or c > 65535 for c in count) or any(s not in (1, 2, 4, 8) for s in sizes):
        raise InputError(f"PCD SIZE must be 1, 2, 4 or 8 and COUNT 1–65535, got {sizes} / {count}", field)
    kinds = {"F": "f", "I": "i", "U": "u"}
    try:
        dtype = np.dtype(
            [
                (f"{nm}_{i}" if c > 1 else nm, "<" + kinds[t] + str(s), (c,) if c > 1 else ())
                for i, (nm, s, t, c) in enumerate(zip(fields, sizes, types, count))
            ]
        )
    except (KeyError, TypeError):
        raise InputError(f"unsupported PCD TYPE/SIZE {types}/{sizes}", field) from None
    return fields, sizes, count, npts, mode, dtype


def _pcd_ascii(
    data: bytes, body: int, fields: list[str], count: list[int], npts: int, field: str
) -> np.ndarray:
    rows = data[body:].decode("ascii", errors="replace").split()
    width = sum(count)
    if len(rows) < npts * width:
        raise InputError(f"truncated: header promises {npts} points, file holds {len(rows) // width}", field)
    try:
        table = np.array(rows[: npts * width], dtype=np.float64).reshape(npts, width)
    except ValueError:
        raise InputError("point rows must be numbers", field) from None
    offsets = np.cumsum([0] + count[:-1])
    return table[:, [offsets[fields.index(a)] for a in "xyz"]]


def _pcd_binary(data: bytes, body: int, npts: int, dtype: np.dtype, field: str) -> np.ndarray:
    return _binary_xyz(data, body, npts, dtype, "points", field)


def _pcd_viewpoint(values: list[str], field: str) -> np.ndarray:
    try:
        tx, ty, tz, qw, qx, qy, qz = (float(v) for v in values)
    except ValueError:
        raise InputError("VIEWPOINT must be tx ty tz qw qx qy qz", field) from None
    from scipy.spatial.transform import Rotation

    if not abs(np.linalg.norm([qx, qy, qz, qw]) - 1) <= 1e-3:
        raise InputError("VIEWPOINT quaternion must be unit length", field)
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_quat([qx, qy, qz, qw]).as_matrix()
    pose[:3, 3] = (tx, ty, tz)
    return pose


def read_pcd_with_viewpoint(
    data: bytes,
    field: str = "cloud",
    keep_invalid: bool = False,
    max_points: int | None = None,
    max_bytes: int | None = None,
) -> tuple[np.ndarray, np.ndarray | None]:
    """(x, y, z points, 4×4 sensor pose from VIEWPOINT or None) of a PCD file.

    ``max_points`` (points) and ``max_bytes`` (what a ``binary_compressed`` body may inflate
    to) are checked from the header, before anything of that size is allocated."""
    head, body = _pcd_header(data, field)
    fields, sizes, count, npts, mode, dtype = _pcd_layout(head, field)
    check_count(npts, max_points, field)
    if mode == "ascii":
        pts = _pcd_ascii(data, body, fields, count, npts, field)
    elif mode == "binary":
        pts = _pcd_binary(data, body, npts, dtype, field)
    elif mode == "binary_compressed":
        pts = _pcd_compressed(data[body:], npts, fields, sizes, count, dtype, field, max_bytes)
    else:
        raise InputError(
            f"PCD DATA {mode!r} is not supported; save it as ascii, binary or binary_compressed", field
        )
    pose = _pcd_viewpoint(head["VIEWPOINT"], field) if "VIEWPOINT" in head else None
    return _finite(pts, field, keep_invalid), pose


def _pcd_compressed(
    body: bytes, npts: int, fields, sizes, count, dtype, field: str, max_bytes: int | None = None
) -> np.ndarray:
    """PCL's binary_compressed: uint32 compressed size, uint32 raw size, an LZF stream of
    the fields one after another (all x, then all y, …)."""
    from multigrasp import _kernels

    if len(body) < 8:
        raise InputError("truncated binary_compressed PCD (no size header)", field)
    comp, raw = (int(v) for v in np.frombuffer(body, "<u4", 2))
    if raw != npts * dtype.itemsize:
        raise InputError(
            f"binary_compressed PCD holds {raw} bytes, header promises {npts * dtype.itemsize}", field
        )
    if max_bytes is not None and raw > max_bytes:
        raise InputError(
            f"binary_compressed PCD inflates to {raw} bytes; this request may inflate at most {max_bytes} more "
            "(send fewer fields per point, or fewer points)",
            field,
            code="too_large",
        )
    if len(body) - 8 < comp:
        raise InputError(f"truncated: {comp} compressed bytes promised, file holds {len(body) - 8}", field)
    out = _kernels.lzf_decompress(np.frombuffer(body, np.uint8, comp, 8), raw)
    if len(out) != raw:
        raise InputError("corrupt binary_compressed PCD (the LZF stream does not decode)", field)
    cols, offset = {}, 0
    for name, size, t, c in zip(fields, sizes, dtype.descr, count):
        width = size * c * npts
        if name in "xyz":
            col = np.frombuffer(
                out[offset : offset + width].tobytes(), np.dtype(t[1]) if len(t) == 2 else t[1]
            )
            cols[name] = col.reshape(npts, c)[:, 0].astype(np.float64)
        offset += width
    return np.stack([cols[a] for a in "xyz"], axis=1)


def write_pcd(path: str | Path, points: np.ndarray, binary: bool = True) -> None:
    points = np.asarray(points, dtype="<f4")
    header = (
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        f"WIDTH {len(points)}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {len(points)}\n"
        f"DATA {'binary' if binary else 'ascii'}\n"
    )
    body = points.tobytes() if binary else "".join(f"{x} {y} {z}\n" for x, y, z in points).encode()
    Path(path).write_bytes(header.encode() + body)


# ---- NPY / NPZ ----------------------------------------------------------------------------
def _as_points(arr, field: str, keep_invalid: bool = False) -> np.ndarray:
    arr = np.asarray(arr)
    if arr.dtype == object or not np.issubdtype(arr.dtype, np.number):
        raise InputError(f"has dtype {arr.dtype}; give float x, y, z", field)
    if arr.ndim == 3 and arr.shape[-1] == 3:  # organised H×W×3
        arr = arr.reshape(-1, 3)
    if arr.ndim != 2 or arr.shape[1] != 3:
        raise InputError(f"has shape {arr.shape}; give N×3 (or H×W×3) x, y, z in metres", field)
    return _finite(arr.astype(np.float64), field, keep_invalid)


def npy_header(data: bytes) -> tuple[tuple[int, ...], bool, np.dtype]:
    """(shape, fortran_order, dtype) from the header of ``np.save`` bytes, without reading the
    array. Damaged bytes raise whatever numpy's header parser raises (ValueError, SyntaxError…)."""
    fmt = np.lib.format
    buf = io.BytesIO(data)
    version = fmt.read_magic(buf)
    read = fmt.read_array_header_1_0 if version == (1, 0) else fmt.read_array_header_2_0
    return read(buf)


def check_npy(data: bytes, field: str, max_points: int | None, last_axis: int | None = 3) -> None:
    """The ``.npy`` header's shape against the bytes that follow and against ``max_points``
    (a row of ``last_axis`` numbers is one point; ``None``: every element is one, a depth
    image's pixels), before ``np.load`` allocates the declared array. A file it cannot read
    is left to the loader's own error."""
    try:
        shape, _, dtype = npy_header(data)
        header_end = _npy_data_offset(data)
    except Exception:  # noqa: BLE001 - the loader reports unreadable headers
        return
    elements = int(np.prod(shape, dtype=object)) if shape else 1
    points = elements // last_axis if last_axis and shape and shape[-1] == last_axis else elements
    check_count(points, max_points, field)
    need = elements * dtype.itemsize
    if dtype.itemsize and len(data) - header_end != need:
        raise InputError(
            f"is a truncated or padded .npy: its header declares {shape} of {dtype} ({need} bytes), "
            f"{len(data) - header_end} bytes follow",
            field,
            code="decode_error",
        )


def _npy_data_offset(data: bytes) -> int:
    buf = io.BytesIO(data)
    version = np.lib.format.read_magic(buf)
    read = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
    read(buf)
    return buf.tell()


def read_npy_bytes(
    data: bytes, field: str = "cloud", keep_invalid: bool = False, max_points: int | None = None
) -> np.ndarray:
    """An N×3 (or H×W×3) array saved with ``np.save`` (no pickles); ``max_points`` checked
    from the header."""
    check_npy(data, field, max_points)
    try:
        arr = np.load(io.BytesIO(data), allow_pickle=False)
    except Exception as exc:  # noqa: BLE001 - numpy's header parser on damaged bytes raises
        # SyntaxError, tokenize.TokenError, TypeError… as well as ValueError: all mean "not an .npy"
        raise InputError(
            f"is not a readable .npy array ({type(exc).__name__}: {exc}); save it with np.save", field
        ) from None
    return _as_points(arr, field, keep_invalid)


def read_npz_bytes(data: bytes, field: str = "scene") -> tuple[list[np.ndarray], list[np.ndarray | None]]:
    """Clouds and poses from ``points_0, points_1, …`` (+ ``camera_pose_0, …``) or from
    ``points`` (N×3, or C×N×3) + ``camera_poses`` (C×4×4) / ``camera_pose`` (4×4)."""
    try:
        npz = np.load(io.BytesIO(data), allow_pickle=False)
        keys = set(npz.files)
        get = {k: npz[k] for k in keys}
    except Exception as exc:  # noqa: BLE001 - as above, plus zipfile's errors for a damaged archive
        raise InputError(f"is not a readable .npz archive ({type(exc).__name__}: {exc})", field) from None
    clouds, poses = [], []
    if "points_0" in keys:
        i = 0
        while f"points_{i}" in keys:
            clouds.append(_as_points(get[f"points_{i}"], f"{field}.points_{i}"))
            i += 1
        stacked = get.get("camera_poses")
        for j in range(i):
            if f"camera_pose_{j}" in keys:
                poses.append(np.asarray(get[f"camera_pose_{j}"], float))
            elif stacked is not None and len(stacked) == i:
                poses.append(np.asarray(stacked[j], float))
            else:
                poses.append(None)
    elif "points" in keys:
        pts = np.asarray(get["points"])
        stacked = get.get("camera_poses", get.get("camera_pose"))
        if stacked is not None:
            stacked = np.asarray(stacked, float)
            if stacked.shape == (4, 4):
                stacked = stacked[None]
        if pts.ndim == 3 and stacked is not None and len(stacked) == len(pts) and pts.shape[-1] == 3:
            clouds = [_as_points(p, f"{field}.points[{j}]") for j, p in enumerate(pts)]
        else:
            clouds = [_as_points(pts, f"{field}.points")]
        if stacked is None:
            poses = [None] * len(clouds)
        elif len(stacked) != len(clouds):
            raise InputError(f"{len(stacked)} camera poses for {len(clouds)} clouds", f"{field}.camera_poses")
        else:
            poses = list(stacked)
    else:
        raise InputError(
            f"holds keys {sorted(keys)}; expected points_0, points_1, … (+ camera_pose_0, …) "
            "or points + camera_poses",
            field,
        )
    return clouds, poses


def load_scene(path: str | Path) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(clouds, camera poses) from a .ply, .pcd, .npy or .npz file. Poses the file lacks
    are the identity."""
    path = Path(path)
    field = str(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError("no such file", field) from None
    except OSError as exc:
        raise InputError(f"cannot be read ({exc.strerror})", field) from None
    suffix = path.suffix.lower()
    if suffix == ".ply":
        clouds, poses = [read_ply_bytes(data, field)], [None]
    elif suffix == ".pcd":
        pts, pose = read_pcd_with_viewpoint(data, field)
        clouds, poses = [pts], [pose]
    elif suffix == ".npy":
        clouds, poses = [read_npy_bytes(data, field)], [None]
    elif suffix == ".npz":
        clouds, poses = read_npz_bytes(data, field)
    else:
        raise InputError(f"unknown scene format {suffix!r}; use .ply, .pcd, .npy or .npz", field)
    return clouds, [np.eye(4) if p is None else np.asarray(p, float) for p in poses]


__all__ = [
    "check_count",
    "check_npy",
    "declared_points",
    "load_scene",
    "read_npy_bytes",
    "read_npz_bytes",
    "read_pcd_bytes",
    "read_pcd_with_viewpoint",
    "read_ply_bytes",
    "write_pcd",
    "write_ply",
]


def declared_points(data: bytes, filename: str) -> int:
    """The points a cloud file's header declares (0 when it cannot be read: the decoder then
    reports why), read without decoding: what a whole request will cost is known up front."""
    name = filename.lower()
    try:
        if name.endswith(".ply"):
            return _ply_header(data, "cloud")[2]
        if name.endswith(".pcd"):
            return _pcd_layout(_pcd_header(data, "cloud")[0], "cloud")[3]
        shape, _, _ = npy_header(data)
    except Exception:  # noqa: BLE001 - unreadable headers are the decoder's to report
        return 0
    elements = int(np.prod(shape, dtype=object)) if shape else 1
    return elements // 3 if shape and shape[-1] == 3 else elements
