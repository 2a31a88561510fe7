"""Every field of ``POST /grasps``, in every encoding, against the live service.

What a user notices: a wrong request gets a 4xx JSON ``{"error": {"code", "message",
"field"}}`` that names the offending field — never a 500, never a hang — with the status the
OpenAPI schema documents for it:

* 400 the bytes cannot be parsed (JSON, base64, msgpack, multipart, ``.npy``/``.ply``/``.pcd``);
* 413 too large (body, points, clouds) — for the body, *before* it has been read;
* 415 an unsupported ``Content-Type`` or cloud-file suffix;
* 422 parsed, but a value is wrong (shape, NaN/inf, pose, units, ranges, types, target).

Decisions pinned here: a cloud in millimetres is **rejected** (422 ``wrong_units``: a scene
wider than 20 m is not metres; guessing a factor of 1000 could silently send the robot to the
wrong place); invalid points (NaN, inf, (0, 0, 0): a depth camera's invalid pixels) are dropped
under one rule in every encoding — JSON, base64, msgpack, .npy/.ply/.pcd, depth images,
PointCloud2 — and counted (``counts.invalid_points``); a cloud with *no* valid point is a 422
(``no_valid_points``) in every encoding.
"""

from __future__ import annotations

import base64
import io
import json
import socket
import time

import httpx
import msgpack
import numpy as np
import pytest
from helpers.server import start_server
from multigrasp.service.schemas import ErrorResponse

TIMEOUT = 60
SMALL = {"num_candidates": 40, "seed": 0, "top_k": 5}


# ------------------------------------------------------------------------------- fixtures
LIMITS = {  # explicit, so the 413/422 cases below do not depend on the shared server's settings
    "MULTIGRASP_MAX_BODY_BYTES": str(4 * 2**20),
    "MULTIGRASP_MAX_POINTS": "150000",
    "MULTIGRASP_MAX_CLOUDS": "8",
    "MULTIGRASP_MAX_CANDIDATES": "4000",
}


@pytest.fixture(scope="module")
def server(model_path, tmp_path_factory):
    """This module's live service, with the limits above (overrides conftest's ``server``)."""
    srv = start_server(model_path, tmp_path_factory.mktemp("validation"), env=LIMITS)
    yield srv
    srv.stop()


@pytest.fixture(scope="module")
def small(scene) -> dict:
    """The conftest scene thinned to ~1/8 of its points: cheap requests, same geometry."""
    return {
        "clouds": [c[::8].copy() for c in scene["clouds"]],
        "poses": [np.asarray(p) for p in scene["poses"]],
    }


@pytest.fixture(scope="module")
def openapi(server) -> dict:
    return httpx.get(f"{server.url}/openapi.json", timeout=TIMEOUT).json()


def entries(small, poses=None) -> list[dict]:
    return [{"camera_pose": np.asarray(p).tolist()} for p in (poses or small["poses"])]


def as_json(small, points=None, **options) -> dict:
    """httpx kwargs: JSON with nested-list points; ``points`` replaces cloud 0's."""
    clouds = entries(small)
    for i, c in enumerate(small["clouds"]):
        clouds[i]["points"] = c.astype(float).tolist()
    if points is not None:
        clouds[0]["points"] = points
    return {"json": {"clouds": clouds, **options}}


def b64(arr: np.ndarray, dtype: str = "float32", shape=None) -> dict:
    arr = np.ascontiguousarray(arr, dtype="<f4" if dtype in ("float32", "<f4") else "<f8")
    return {
        "data": base64.b64encode(arr.tobytes()).decode(),
        "shape": list(shape or arr.shape),
        "dtype": dtype,
    }


def as_b64(small, encoded: dict | None = None, **options) -> dict:
    clouds = entries(small)
    for i, c in enumerate(small["clouds"]):
        clouds[i]["points"] = b64(c)
    if encoded is not None:
        clouds[0]["points"] = encoded
    return {"json": {"clouds": clouds, **options}}


def as_msgpack(payload: object) -> dict:
    return {"content": msgpack.packb(payload), "headers": {"Content-Type": "application/msgpack"}}


def npy(arr: np.ndarray, allow_pickle: bool = False) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr, allow_pickle=allow_pickle)
    return buf.getvalue()


def ply_binary(points: np.ndarray, count: int | None = None) -> bytes:
    points = np.asarray(points, "<f4")
    head = (
        f"ply\nformat binary_little_endian 1.0\nelement vertex {len(points) if count is None else count}\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n"
    )
    return head.encode() + points.tobytes()


def pcd(points: np.ndarray, mode: str = "binary", count: int | None = None) -> bytes:
    points = np.asarray(points, "<f4")
    n = len(points) if count is None else count
    head = (
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        f"WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {mode}\n"
    )
    body = points.tobytes() if mode != "ascii" else "".join(f"{x} {y} {z}\n" for x, y, z in points).encode()
    return head.encode() + body


def as_multipart(
    small, files: list[tuple[str, bytes]] | None = None, request: object = None, **options
) -> dict:
    """httpx kwargs: a ``request`` JSON part + one ``cloud`` file part per (filename, bytes)."""
    if files is None:
        files = [(f"c{i}.npy", npy(c)) for i, c in enumerate(small["clouds"])]
    if request is None:
        request = {"clouds": entries(small), **options}
    text = request if isinstance(request, str) else json.dumps(request)
    parts = [("request", ("request.json", text, "application/json"))]
    parts += [("cloud", (name, data, "application/octet-stream")) for name, data in files]
    return {"files": parts}


def replace_file0(small, name: str, data: bytes) -> dict:
    files = [(name, data)] + [(f"c{i}.npy", npy(c)) for i, c in enumerate(small["clouds"][1:], 1)]
    return as_multipart(small, files)


def raw_multipart(boundary: str, body: bytes, header_boundary: str | None = None) -> dict:
    ctype = "multipart/form-data" + (f"; boundary={header_boundary}" if header_boundary else "")
    return {"content": body, "headers": {"Content-Type": ctype}}


def post(server, kwargs: dict) -> httpx.Response:
    return httpx.post(f"{server.url}/grasps", timeout=TIMEOUT, **kwargs)


def check_error(
    openapi: dict, r: httpx.Response, status: int, field: str | None, code: str | None = None
) -> dict:
    """The answer is the documented error shape with this status, field and code."""
    assert r.status_code == status, (r.status_code, r.text[:500])
    assert r.headers["content-type"].startswith("application/json")
    err = ErrorResponse.model_validate(r.json()).error  # exactly {"error": {code, message, field}}
    assert set(r.json()) == {"error"} and set(r.json()["error"]) == {"code", "message", "field"}
    assert err.message and len(err.message) > 10, err
    if field is not None:
        assert err.field == field, (err.field, err.message)
    if code is not None:
        assert err.code == code, (err.code, err.message)
    documented = openapi["paths"]["/grasps"]["post"]["responses"]
    assert str(status) in documented, f"{status} not in the OpenAPI responses of POST /grasps"
    ref = documented[str(status)]["content"]["application/json"]["schema"]["$ref"]
    assert ref.endswith("/ErrorResponse")
    return err.model_dump()


# --------------------------------------------------------------------------- the table
N0 = 500  # points in hand-made clouds


def _pts(n=N0, seed=1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return (rng.uniform(-0.1, 0.1, (n, 3)) + [0, 0, 0.6]).astype(np.float32)


def _with_nan(arr: np.ndarray, rows) -> np.ndarray:
    arr = arr.copy()
    arr[rows, 1] = np.nan
    return arr


def _raw_points(small, rows: str) -> dict:
    """JSON text whose cloud 0 points are ``rows`` verbatim (inf/NaN are not JSON values)."""
    text = json.dumps(as_json(small, points="__ROWS__")["json"]).replace('"__ROWS__"', rows)
    return {"content": text.encode(), "headers": {"Content-Type": "application/json"}}


def _deep(n: int) -> bytes:
    return b'{"clouds": [{"points": ' + b"[" * n + b"]" * n + b"}]}"


def _npy_truncated(small):
    data = npy(small["clouds"][0])
    return data[: len(data) // 2]


def _pose(small, i, matrix):
    kw = as_json(small)
    kw["json"]["clouds"][i]["camera_pose"] = matrix
    return kw


def _scaled(small):
    m = np.asarray(small["poses"][0]).copy()
    m[:3, :3] *= 2.0
    return _pose(small, 0, m.tolist())


def _mirrored(small):
    m = np.asarray(small["poses"][0]).copy()
    m[:3, 0] *= -1
    return _pose(small, 0, m.tolist())


def _last_row(small):
    m = np.asarray(small["poses"][0]).copy()
    m[3] = [0, 0, 1, 1]
    return _pose(small, 0, m.tolist())


def _no_pose(small):
    kw = as_json(small)
    del kw["json"]["clouds"][1]["camera_pose"]
    return kw


def _msgpack_nan_pose(small):
    clouds = [
        {
            "points": {"data": _pts().tobytes(), "shape": [N0, 3]},
            "camera_pose": {"position": [0.0, 0.0, float("nan")], "quaternion": [0.0, 0.0, 0.0, 1.0]},
        }
    ]
    return as_msgpack({"clouds": clouds})


def _msgpack_nan_points(small):
    clouds = [
        {
            "points": {"data": _with_nan(_pts(), slice(None)).tobytes(), "shape": [N0, 3]},
            "camera_pose": np.eye(4).tolist(),
        }
    ]
    return as_msgpack({"clouds": clouds})


def _frames(small):
    kw = as_json(small)
    kw["json"]["clouds"][0]["frame_id"] = "world"
    kw["json"]["clouds"][1]["frame_id"] = "base_link"
    return kw


def _mm(small):
    kw = as_json(small)
    kw["json"]["clouds"][0]["points"] = (small["clouds"][0] * 1000).astype(float).tolist()
    return kw


def _mask(small, flags_fn):
    return as_json(small, target={"mask": [flags_fn(len(c)) for c in small["clouds"]]})


def _extra_files(small):
    files = [(f"c{i}.npy", npy(c)) for i, c in enumerate(small["clouds"])] + [("c2.npy", npy(_pts()))]
    return as_multipart(small, files)


def _fewer_files(small):
    return as_multipart(small, [("c0.npy", npy(small["clouds"][0]))])


def _points_in_request(small):
    req = {"clouds": entries(small)}
    req["clouds"][0]["points"] = [[0, 0, 0]]
    return as_multipart(small, request=req)


def _extra_part(small):
    kw = as_multipart(small)
    kw["files"].append(("comment", ("note.txt", b"hi", "text/plain")))
    return kw


def _no_request_part(small):
    kw = as_multipart(small)
    kw["files"] = kw["files"][1:]
    return kw


def _multipart_bytes(small, close: bool = True) -> bytes:
    b = "XyZ"
    body = (
        f'--{b}\r\nContent-Disposition: form-data; name="request"\r\n\r\n'
        + json.dumps({"clouds": entries(small)[:1]})
        + f'\r\n--{b}\r\nContent-Disposition: form-data; name="cloud"; filename="c.npy"\r\n\r\n'
    ).encode() + npy(small["clouds"][0])
    return body + (f"\r\n--{b}--\r\n".encode() if close else b"")


def _too_many_clouds(small):
    pts = small["clouds"][0][:50]
    clouds = [{"points": b64(pts), "camera_pose": np.asarray(small["poses"][0]).tolist()} for _ in range(9)]
    return {"json": {"clouds": clouds}}


def _too_many_points(small):  # LIMITS: 150 000 points
    big = np.zeros((150_001, 3), np.float32)
    return {"json": {"clouds": [{"points": b64(big), "camera_pose": np.eye(4).tolist()}]}}


# (id, kwargs builder(small), status, field, code or None)
CASES = [
    # --- points, JSON nested lists ------------------------------------------------------
    ("json-empty-cloud", lambda s: as_json(s, points=[]), 422, "clouds[0].points", None),
    ("json-rows-of-two", lambda s: as_json(s, points=[[0.0, 0.0]] * 5), 422, "clouds[0].points", None),
    ("json-ragged-rows", lambda s: as_json(s, points=[[0, 0, 0], [1, 2]]), 422, "clouds[0].points", None),
    ("json-strings", lambda s: as_json(s, points=[[0, 0, "z"]]), 422, "clouds[0].points", None),
    ("json-points-a-number", lambda s: as_json(s, points=3), 422, "clouds[0].points", None),
    ("json-points-missing", lambda s: {"json": {"clouds": entries(s)}}, 422, "clouds[0].points", None),
    ("json-3d-array", lambda s: as_json(s, points=[[[0, 0, 0]]]), 422, "clouds[0].points", None),
    (  # some invalid points are dropped (tests/service/test_inputs_http.py); none valid is a 422
        "json-inf",
        lambda s: _raw_points(s, "[[-1e400, 0.2, 0.6], [1e400, 0, 0.6]]"),
        422,
        "clouds[0].points",
        "no_valid_points",
    ),
    (
        "json-nan-literal",
        lambda s: _raw_points(s, "[[NaN, 0.2, 0.6], [NaN, 0, 0.6], [0, 0, 0]]"),
        422,
        "clouds[0].points",
        "no_valid_points",
    ),
    # --- points, base64 ---------------------------------------------------------------------
    ("b64-empty", lambda s: as_b64(s, b64(np.zeros((0, 3)))), 422, "clouds[0].points", None),
    ("b64-four-columns", lambda s: as_b64(s, b64(np.zeros((10, 4)))), 422, "clouds[0].points", None),
    (
        "b64-1d-shape",
        lambda s: as_b64(s, {**b64(np.zeros((10, 3))), "shape": [30]}),
        422,
        "clouds[0].points.shape",
        None,
    ),
    (
        "b64-negative-shape",
        lambda s: as_b64(s, {**b64(np.zeros((10, 3))), "shape": [-10, -3]}),
        422,
        "clouds[0].points.shape",
        None,
    ),
    (
        "b64-int-dtype",
        lambda s: as_b64(s, {**b64(np.zeros((10, 3))), "dtype": "int32"}),
        422,
        "clouds[0].points.dtype",
        None,
    ),
    (
        "b64-big-endian",
        lambda s: as_b64(s, {**b64(np.zeros((10, 3))), "dtype": ">f4"}),
        422,
        "clouds[0].points.dtype",
        None,
    ),
    (
        "b64-bad-alphabet",
        lambda s: as_b64(s, {**b64(np.zeros((10, 3))), "data": "!!not*base64!!"}),
        400,
        "clouds[0].points.data",
        "decode_error",
    ),
    (
        "b64-truncated",
        lambda s: as_b64(s, {**b64(_pts()), "data": b64(_pts())["data"][:-8]}),
        400,
        "clouds[0].points.data",
        "decode_error",
    ),
    (
        "b64-short-for-shape",
        lambda s: as_b64(s, b64(_pts(), shape=[N0 + 1, 3])),
        400,
        "clouds[0].points.data",
        None,
    ),
    (
        "b64-huge-shape",
        lambda s: as_b64(s, b64(_pts(), shape=[2**62, 3])),
        400,
        "clouds[0].points.data",
        None,
    ),
    (
        "b64-data-a-number",
        lambda s: as_b64(s, {**b64(_pts()), "data": 12}),
        422,
        "clouds[0].points.data",
        None,
    ),
    ("b64-unknown-key", lambda s: as_b64(s, {**b64(_pts()), "order": "F"}), 422, "clouds[0].points", None),
    (
        "b64-nan",
        lambda s: as_b64(s, b64(_with_nan(_pts(), slice(None)))),
        422,
        "clouds[0].points",
        "no_valid_points",
    ),
    (
        "b64-inf-float64",
        lambda s: as_b64(s, b64(np.full((5, 3), np.inf), dtype="float64")),
        422,
        "clouds[0].points",
        None,
    ),
    # --- msgpack ------------------------------------------------------------------------------
    (
        "msgpack-garbage",
        lambda s: {"content": b"\xc1\xc1\xc1", "headers": {"Content-Type": "application/msgpack"}},
        400,
        "body",
        "decode_error",
    ),
    (
        "msgpack-truncated",
        lambda s: {
            "content": msgpack.packb({"clouds": [{"points": [[0, 0, 0]]}]})[:-3],
            "headers": {"Content-Type": "application/msgpack"},
        },
        400,
        "body",
        None,
    ),
    ("msgpack-not-a-map", lambda s: as_msgpack([1, 2, 3]), 422, "body", None),
    ("msgpack-nan-points", _msgpack_nan_points, 422, "clouds[0].points", None),
    ("msgpack-nan-pose", _msgpack_nan_pose, 422, "clouds[0].camera_pose.position", None),
    (
        "msgpack-bytes-wrong-length",
        lambda s: as_msgpack(
            {"clouds": [{"points": {"data": b"\0" * 7, "shape": [1, 3]}, "camera_pose": np.eye(4).tolist()}]}
        ),
        400,
        "clouds[0].points.data",
        None,
    ),
    # --- .npy -------------------------------------------------------------------------------------
    (
        "npy-empty",
        lambda s: replace_file0(s, "c0.npy", npy(np.zeros((0, 3), np.float32))),
        400,
        "cloud[0]",
        None,
    ),
    (
        "npy-four-columns",
        lambda s: replace_file0(s, "c0.npy", npy(np.zeros((10, 4), np.float32))),
        400,
        "cloud[0]",
        None,
    ),
    (
        "npy-complex",
        lambda s: replace_file0(s, "c0.npy", npy(np.zeros((10, 3), np.complex64))),
        400,
        "cloud[0]",
        None,
    ),
    ("npy-strings", lambda s: replace_file0(s, "c0.npy", npy(np.full((10, 3), "ab"))), 400, "cloud[0]", None),
    ("npy-bool", lambda s: replace_file0(s, "c0.npy", npy(np.ones((10, 3), bool))), 400, "cloud[0]", None),
    (
        "npy-pickle",
        lambda s: replace_file0(s, "c0.npy", npy(np.array([{"x": 1}] * 3, dtype=object), True)),
        400,
        "cloud[0]",
        None,
    ),
    (
        "npy-truncated",
        lambda s: replace_file0(s, "c0.npy", _npy_truncated(s)),
        400,
        "cloud[0]",
        "decode_error",
    ),
    (
        "npy-not-npy",
        lambda s: replace_file0(s, "c0.npy", b"PK\x03\x04 definitely not numpy"),
        400,
        "cloud[0]",
        None,
    ),
    (  # the same 422 as every other encoding (it was a 400 while files alone dropped NaN)
        "npy-all-nan",
        lambda s: replace_file0(s, "c0.npy", npy(np.full((10, 3), np.nan, np.float32))),
        422,
        "clouds[0].points",
        "no_valid_points",
    ),
    # --- .ply ---------------------------------------------------------------------------------------
    (
        "ply-not-ply",
        lambda s: replace_file0(s, "c0.ply", b"solid cube\nfacet normal 0 0 1\n"),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-no-end-header",
        lambda s: replace_file0(s, "c0.ply", b"ply\nformat ascii 1.0\nelement vertex 3\n"),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-truncated-binary",
        lambda s: replace_file0(s, "c0.ply", ply_binary(_pts(), count=N0 + 100)),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-zero-vertices",
        lambda s: replace_file0(s, "c0.ply", ply_binary(_pts()[:0])),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-no-z",
        lambda s: replace_file0(
            s,
            "c0.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
        ),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-ascii-words",
        lambda s: replace_file0(
            s,
            "c0.ply",
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float"
            b" x\nproperty float y\nproperty float z\nend_header\n"
            b"a b c\n",
        ),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-bad-count",
        lambda s: replace_file0(s, "c0.ply", b"ply\nformat ascii 1.0\nelement vertex lots\nend_header\n"),
        400,
        "cloud[0]",
        None,
    ),
    (
        "ply-unknown-format",
        lambda s: replace_file0(
            s, "c0.ply", ply_binary(_pts()).replace(b"binary_little_endian", b"binary_middle_endian")
        ),
        400,
        "cloud[0]",
        None,
    ),
    # --- .pcd -------------------------------------------------------------------------------------------
    ("pcd-truncated", lambda s: replace_file0(s, "c0.pcd", pcd(_pts(), count=N0 * 2)), 400, "cloud[0]", None),
    (
        "pcd-ascii-truncated",
        lambda s: replace_file0(s, "c0.pcd", pcd(_pts()[:5], "ascii", count=9)),
        400,
        "cloud[0]",
        None,
    ),
    (
        "pcd-compressed",
        lambda s: replace_file0(s, "c0.pcd", pcd(_pts(), "binary_compressed")),
        400,
        "cloud[0]",
        None,
    ),
    ("pcd-no-header", lambda s: replace_file0(s, "c0.pcd", b"\x00\x01\x02" * 100), 400, "cloud[0]", None),
    (
        "pcd-no-xyz",
        lambda s: replace_file0(s, "c0.pcd", pcd(_pts()).replace(b"FIELDS x y z", b"FIELDS r g b")),
        400,
        "cloud[0]",
        None,
    ),
    (
        "pcd-bad-viewpoint",
        lambda s: replace_file0(
            s, "c0.pcd", pcd(_pts()).replace(b"VIEWPOINT 0 0 0 1 0 0 0", b"VIEWPOINT 0 0 0 5 0 0 0")
        ),
        400,
        "cloud[0]",
        None,
    ),
    # --- multipart structure ---------------------------------------------------------------------
    (
        "mp-unknown-suffix",
        lambda s: replace_file0(s, "c0.xyz", b"0 0 0\n"),
        415,
        "cloud[0]",
        "unsupported_media_type",
    ),
    ("mp-more-files-than-entries", _extra_files, 422, "cloud", None),
    ("mp-fewer-files-than-entries", _fewer_files, 422, "cloud", None),
    ("mp-points-in-request", _points_in_request, 422, "clouds[0].points", None),
    ("mp-extra-part", _extra_part, 422, "body", None),
    ("mp-no-request-part", _no_request_part, 422, "request", None),
    (
        "mp-request-not-json",
        lambda s: as_multipart(s, request="{clouds: oops"),
        400,
        "request",
        "decode_error",
    ),
    ("mp-no-boundary", lambda s: raw_multipart("XyZ", _multipart_bytes(s)), 400, "Content-Type", None),
    (
        "mp-truncated",
        lambda s: raw_multipart("XyZ", _multipart_bytes(s, close=False), "XyZ"),
        400,
        "body",
        None,
    ),
    # --- the body as a whole ----------------------------------------------------------------------
    (
        "text-plain",
        lambda s: {"content": b"0 0 0", "headers": {"Content-Type": "text/plain"}},
        415,
        "Content-Type",
        "unsupported_media_type",
    ),
    (
        "no-content-type",
        lambda s: {"content": b"{}", "headers": {"Content-Type": ""}},
        415,
        "Content-Type",
        None,
    ),
    (
        "json-malformed",
        lambda s: {"content": b'{"clouds": [', "headers": {"Content-Type": "application/json"}},
        400,
        "body",
        "decode_error",
    ),
    (
        "json-not-utf8",
        lambda s: {"content": b"\xff\xfe{}", "headers": {"Content-Type": "application/json"}},
        400,
        "body",
        None,
    ),
    (
        "json-deeply-nested",
        lambda s: {"content": _deep(100_000), "headers": {"Content-Type": "application/json"}},
        400,
        "body",
        "decode_error",
    ),
    ("json-top-level-list", lambda s: {"json": [1, 2]}, 422, "body", None),
    ("json-no-clouds", lambda s: {"json": {"num_candidates": 10}}, 422, "clouds", None),
    ("json-empty-clouds", lambda s: {"json": {"clouds": []}}, 422, "clouds", None),
    ("json-unknown-field", lambda s: as_json(s, candidates=10), 422, "candidates", None),
    ("too-many-clouds", _too_many_clouds, 413, "clouds", "too_large"),
    ("too-many-points", _too_many_points, 413, "clouds[0].points", "too_large"),
    # --- camera poses ------------------------------------------------------------------------------
    ("pose-missing-more-clouds-than-poses", _no_pose, 422, "clouds[1].camera_pose", None),
    ("pose-scaled-rotation", _scaled, 422, "clouds[0].camera_pose", None),
    ("pose-mirror", _mirrored, 422, "clouds[0].camera_pose", None),
    ("pose-last-row", _last_row, 422, "clouds[0].camera_pose", None),
    ("pose-3x3", lambda s: _pose(s, 0, np.eye(3).tolist()), 422, "clouds[0].camera_pose", None),
    (
        "pose-zero-quaternion",
        lambda s: _pose(s, 0, {"position": [0, 0, 0.5], "quaternion": [0, 0, 0, 0]}),
        422,
        "clouds[0].camera_pose.quaternion",
        None,
    ),
    (  # found by schemathesis: |q| overflowed to inf and q/|q| to zeros inside scipy (a 500)
        "pose-quaternion-overflows",
        lambda s: _pose(s, 0, {"position": [0, 0, 0.5], "quaternion": [1e200, 0, 0, 1]}),
        422,
        "clouds[0].camera_pose",
        None,
    ),
    (
        "pose-short-quaternion",
        lambda s: _pose(s, 0, {"position": [0, 0, 0.5], "quaternion": [0, 0, 1]}),
        422,
        "clouds[0].camera_pose",
        None,
    ),
    ("pose-string", lambda s: _pose(s, 0, "identity"), 422, "clouds[0].camera_pose", None),
    ("frames-differ", _frames, 422, "clouds", None),
    # --- units ------------------------------------------------------------------------------------
    ("cloud-in-millimetres", _mm, 422, "clouds[0].points", "wrong_units"),
    # --- options -------------------------------------------------------------------------------------
    ("k-one", lambda s: as_json(s, num_candidates=1), 422, "num_candidates", None),
    ("k-negative", lambda s: as_json(s, num_candidates=-5), 422, "num_candidates", None),
    ("k-fraction", lambda s: as_json(s, num_candidates=10.5), 422, "num_candidates", None),
    ("k-text", lambda s: as_json(s, num_candidates="many"), 422, "num_candidates", None),
    ("k-over-limit", lambda s: as_json(s, num_candidates=4001), 422, "num_candidates", None),
    ("top-k-zero", lambda s: as_json(s, top_k=0), 422, "top_k", None),
    ("top-k-huge", lambda s: as_json(s, top_k=10_001), 422, "top_k", None),
    ("min-probability-high", lambda s: as_json(s, min_probability=1.5), 422, "min_probability", None),
    ("min-probability-negative", lambda s: as_json(s, min_probability=-0.1), 422, "min_probability", None),
    ("max-retries-high", lambda s: as_json(s, max_retries=6), 422, "max_retries", None),
    ("seed-negative", lambda s: as_json(s, seed=-1), 422, "seed", None),
    ("seed-too-big", lambda s: as_json(s, seed=2**32), 422, "seed", None),
    ("voxel-too-big", lambda s: as_json(s, voxel_size=0.5), 422, "voxel_size", None),
    ("grasp-type-unknown", lambda s: as_json(s, grasp_types=["claw"]), 422, "grasp_types", None),
    ("grasp-types-empty", lambda s: as_json(s, grasp_types=[]), 422, "grasp_types", None),
    ("grasp-types-a-string", lambda s: as_json(s, grasp_types="pincher"), 422, "grasp_types", None),
    ("table-unknown", lambda s: as_json(s, table="flat"), 422, "table", None),
    ("table-zero-normal", lambda s: as_json(s, table={"a": 0, "b": 0, "c": 0, "d": 1}), 422, "table", None),
    (
        "workspace-inverted",
        lambda s: as_json(s, workspace={"min": [1, 1, 1], "max": [0, 0, 0]}),
        422,
        "workspace",
        None,
    ),
    (
        "workspace-holds-nothing",
        lambda s: as_json(s, workspace={"min": [5, 5, 5], "max": [6, 6, 6]}),
        422,
        "workspace",
        None,
    ),
    (
        "target-box-holds-nothing",
        lambda s: as_json(s, **SMALL, target={"box": {"min": [3, 3, 3], "max": [4, 4, 4]}}),
        422,
        "target.box",
        "empty_target",
    ),
    ("target-mask-all-false", lambda s: _mask(s, lambda n: [False] * n), 422, "target.mask", "empty_target"),
    ("target-mask-wrong-length", lambda s: _mask(s, lambda n: [True] * (n - 1)), 422, "target.mask[0]", None),
    (
        "target-box-and-mask",
        lambda s: as_json(s, target={"box": {"min": [0, 0, 0], "max": [1, 1, 1]}, "mask": [[True]]}),
        422,
        "target",
        None,
    ),
    (
        "obstacle-negative-size",
        lambda s: as_json(
            s, obstacles=[{"type": "box", "center": [0, 0, 0], "half_extents": [0.1, -0.1, 0.1]}]
        ),
        422,
        "obstacles[0].box.half_extents",
        None,
    ),
    (
        "obstacle-unknown-type",
        lambda s: as_json(s, obstacles=[{"type": "sphere", "radius": 1}]),
        422,
        "obstacles[0]",
        None,
    ),
]


# ---------------------------------------------------------- strict types and likely causes
INTR = {"fx": 500.0, "fy": 500.0, "cx": 31.5, "cy": 23.5}


def _depth_png(mm: np.ndarray) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.asarray(mm, np.uint16)).save(buf, format="PNG")
    return buf.getvalue()


def _depth(entry_extra: dict, image: bytes | None = None) -> dict:
    """One JSON depth cloud: a 64×48 image at 0.6 m (or ``image``) + ``entry_extra``."""
    data = image if image is not None else _depth_png(np.full((48, 64), 600))
    entry = {"depth": {"data": base64.b64encode(data).decode()}, "intrinsics": dict(INTR), **entry_extra}
    return {"json": {"clouds": [entry], **SMALL}}


def _pc2(
    small, extra: dict | None = None, field_extra: dict | None = None, big_endian_data: bool = False
) -> dict:
    pts = np.asarray(small["clouds"][0], ">f4" if big_endian_data else "<f4")
    fields = [
        {"name": a, "offset": 4 * j, "datatype": 7, "count": 1, **(field_extra or {})}
        for j, a in enumerate("xyz")
    ]
    layout = {"height": 1, "width": len(pts), "point_step": 12, "fields": fields, "is_bigendian": False}
    layout = {**layout, **(extra or {}), "data": base64.b64encode(pts.tobytes()).decode()}
    return {
        "json": {
            "clouds": [{"pointcloud2": layout, "camera_pose": np.asarray(small["poses"][0]).tolist()}],
            **SMALL,
        }
    }


def _camera_info(d: list[float]) -> dict:
    """A whole ROS 2 CameraInfo as rosbridge sends it."""
    return {
        "header": {"stamp": {"sec": 1, "nanosec": 2}, "frame_id": "camera_depth_optical_frame"},
        "height": 48,
        "width": 64,
        "distortion_model": "plumb_bob",
        "d": d,
        "k": [500.0, 0.0, 31.5, 0.0, 500.0, 23.5, 0.0, 0.0, 1.0],
        "r": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        "p": [500.0, 0.0, 31.5, 0.0, 0.0, 500.0, 23.5, 0.0, 0.0, 0.0, 1.0, 0.0],
        "binning_x": 0,
        "binning_y": 0,
        "roi": {"x_offset": 0, "y_offset": 0, "height": 0, "width": 0, "do_rectify": False},
    }


STRICT_CASES = [
    (
        "pc2-bigendian-string",
        lambda s: _pc2(s, {"is_bigendian": "false"}),
        422,
        "clouds[0].pointcloud2.is_bigendian",
        None,
    ),
    (
        "pc2-wrong-endianness",
        lambda s: _pc2(s, big_endian_data=True),
        422,
        "clouds[0].pointcloud2.is_bigendian",
        None,
    ),
    (
        "pc2-count-2^63",
        lambda s: _pc2(s, field_extra={"count": 2**63}),
        422,
        "clouds[0].pointcloud2.fields[0].count",
        None,
    ),
    (
        "pc2-point-step-2^40",
        lambda s: _pc2(s, {"point_step": 2**40}),
        422,
        "clouds[0].pointcloud2.point_step",
        None,
    ),
    ("pc2-width-string", lambda s: _pc2(s, {"width": "5"}), 422, "clouds[0].pointcloud2.width", None),
    (
        "pc2-declares-more-than-the-limit",
        lambda s: _pc2(s, {"height": 1000, "width": 1000}),
        413,
        "clouds[0].pointcloud2",
        "too_large",
    ),
    (
        "K-as-strings",
        lambda s: _depth({"intrinsics": {"K": [str(v) for v in [500, 0, 31.5, 0, 500, 23.5, 0, 0, 1]]}}),
        422,
        "clouds[0].intrinsics.K[0]",
        None,
    ),
    (
        "fx-boolean",
        lambda s: _depth({"intrinsics": {**INTR, "fx": True}}),
        422,
        "clouds[0].intrinsics.fx",
        None,
    ),
    (
        "camera-info-distorted",
        lambda s: _depth({"intrinsics": _camera_info([0.1, -0.2, 0.0, 0.0, 0.0])}),
        422,
        "clouds[0].intrinsics.d",
        None,
    ),
    (
        "depth-scale-1e30",
        lambda s: _depth({"depth_scale": 1e30}),
        422,
        "clouds[0].depth_scale",
        "wrong_units",
    ),
    ("depth-scale-string", lambda s: _depth({"depth_scale": "0.001"}), 422, "clouds[0].depth_scale", None),
    (
        "depth-uint64",
        lambda s: _depth({}, npy(np.full((48, 64), 600, np.uint64))),
        422,
        "clouds[0].depth",
        None,
    ),
    ("cx-1e9", lambda s: _depth({"intrinsics": {**INTR, "cx": 1e9}}), 422, "clouds[0].intrinsics.cx", None),
    (
        "fx-1e-300",
        lambda s: _depth({"intrinsics": {**INTR, "fx": 1e-300}}),
        422,
        "clouds[0].intrinsics.fx",
        None,
    ),
    (
        "depth-1x1",
        lambda s: _depth({"intrinsics": {**INTR, "cx": 0.0, "cy": 0.0}}, _depth_png(np.full((1, 1), 600))),
        422,
        "clouds[0].depth",
        None,
    ),
    ("num-candidates-bool", lambda s: as_json(s, num_candidates=True), 422, "num_candidates", None),
    ("num-candidates-float", lambda s: as_json(s, num_candidates=40.0), 422, "num_candidates", None),
    ("seed-string", lambda s: as_json(s, seed="1"), 422, "seed", None),
    (
        "mask-ints",
        lambda s: as_json(s, target={"mask": [[1] * len(c) for c in s["clouds"]]}),
        422,
        "target.mask[0][0]",
        None,
    ),
]


@pytest.mark.parametrize(
    ("builder", "status", "field", "code"), [c[1:] for c in STRICT_CASES], ids=[c[0] for c in STRICT_CASES]
)
def test_strict_types_and_likely_causes_are_field_named(server, small, openapi, builder, status, field, code):
    """Booleans are booleans, numbers numbers; a wrong byte order, depth scale, principal point or
    focal length is named as such (never "divide by 1000"), and no message shows a Python repr."""
    r = post(server, builder(small))
    err = check_error(openapi, r, status, field, code)
    message = err["message"]
    assert "0x" not in message and "object at" not in message and "millimetres?" not in message, err


def test_a_whole_camera_info_is_accepted(server, small):
    """A ROS 2 CameraInfo with D all zeros (a rectified stream), P, R, roi and header: K is used."""
    rng = np.random.default_rng(0)
    mm = np.full((48, 64), 600) + rng.integers(0, 30, (48, 64))
    r = post(server, _depth({"intrinsics": _camera_info([0.0] * 5)}, _depth_png(mm)))
    assert r.status_code in (200, 422), r.text
    if r.status_code == 422:  # a 64×48 patch may hold nothing graspable; the intrinsics passed
        assert not r.json()["error"]["field"].startswith("clouds[0].intrinsics"), r.text


@pytest.mark.parametrize(
    ("builder", "status", "field", "code"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_bad_request_gets_documented_4xx_naming_the_field(
    server, small, openapi, builder, status, field, code
):
    check_error(openapi, post(server, builder(small)), status, field, code)


def test_every_error_status_is_documented_with_the_error_schema(openapi):
    responses = openapi["paths"]["/grasps"]["post"]["responses"]
    for status in ("400", "401", "408", "413", "415", "422", "503", "504"):
        assert responses[status]["content"]["application/json"]["schema"]["$ref"].endswith(
            "/ErrorResponse"
        ), status
    body = openapi["components"]["schemas"]["ErrorBody"]
    assert {"code", "message", "field"} <= set(body["properties"])


def test_service_still_answers_after_every_bad_request(server, small):
    """After the whole table of bad requests the same process gives a normal answer."""
    r = post(server, as_json(small, **SMALL))
    assert r.status_code == 200, r.text
    assert r.json()["grasps"]


# ----------------------------------------------------------- what is accepted, precisely
def test_invalid_depth_pixels_in_files_are_dropped(server, small):
    """A depth camera's invalid pixels (NaN) in an .npy/.pcd are dropped, not an error; the
    response's points_in says how many points were used."""
    c0 = small["clouds"][0]
    bad = _with_nan(c0, slice(0, 100))
    for name, data in (("c0.npy", npy(bad)), ("c0.pcd", pcd(bad)), ("c0.ply", ply_binary(bad))):
        r = post(server, {**replace_file0(small, name, data)} | {})
        assert r.status_code == 200, (name, r.text[:300])
        expected = len(c0) - 100 + len(small["clouds"][1])
        assert r.json()["counts"]["points_in"] == expected, name


def test_organised_npy_cloud_is_flattened(server, small):
    c0 = small["clouds"][0]
    n = len(c0) // 10 * 10
    organised = c0[:n].reshape(10, n // 10, 3)
    r = post(server, {**replace_file0(small, "c0.npy", npy(organised))})
    assert r.status_code == 200, r.text[:300]
    assert r.json()["counts"]["points_in"] == n + len(small["clouds"][1])


# ------------------------------------------------------------------ 413 before reading
def test_oversized_body_refused_from_its_header_before_it_is_sent(server):
    """Content-Length over MULTIGRASP_MAX_BODY_BYTES (4 MiB here): the answer
    comes back although not one byte of the body was sent."""
    host, port = server.url.removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=10) as sock:
        sock.sendall(
            b"POST /grasps HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: 104857600\r\n\r\n"
        )
        t0 = time.monotonic()
        data = b""
        while b"\r\n\r\n" not in data or not data.rstrip().endswith(b"}"):
            chunk = sock.recv(65536)
            if not chunk:
                break
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    assert head.startswith(b"HTTP/1.1 413"), data[:300]
    err = json.loads(body)["error"]
    assert (
        err["code"] == "too_large"
        and err["field"] == "body"
        and "MULTIGRASP_MAX_BODY_BYTES" in err["message"]
    )
    assert time.monotonic() - t0 < 10  # the socket timeout: it did not wait for the 100 MB


def test_oversized_chunked_body_refused_while_streaming(server):
    """No Content-Length (chunked upload): refused once the streamed bytes pass the limit."""
    sent = [0]

    def chunks():
        for _ in range(64):  # up to 8 MiB; the limit is 4 MiB
            sent[0] += 2**17
            yield b" " * 2**17

    try:
        r = httpx.post(
            f"{server.url}/grasps",
            content=chunks(),
            headers={"Content-Type": "application/json"},
            timeout=TIMEOUT,
        )
    except (httpx.WriteError, httpx.RemoteProtocolError, httpx.ReadError):
        pytest.fail("the server dropped the connection instead of answering 413")
    assert r.status_code == 413 and r.json()["error"]["code"] == "too_large", r.text[:300]
