"""Property tests of the decoders that turn untrusted bytes into point arrays.

The contract (ARCHITECTURE.md): bad input raises :class:`multigrasp.errors.InputError` naming
the field, never a crash deep inside numpy. For a service that parses whatever arrives on a
socket this is the line between a 400 and a 500, so it is checked here on *any* bytes — pure
noise, and valid files cut short or with bytes flipped (which get much further into the
parsers) — and on headers built from the formats' own vocabulary with wrong values.
Round trips check that what the decoders accept they read back exactly.

``derandomize=True``: the examples are a fixed function of the test, so CI is reproducible.
"""

from __future__ import annotations

import base64
import io
import json

import msgpack
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from multigrasp import cloud_io
from multigrasp.errors import InputError
from multigrasp.service import decoding
from multigrasp_client.client import encode_request

FAST = settings(
    max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
READERS = {
    "npy": cloud_io.read_npy_bytes,
    "ply": cloud_io.read_ply_bytes,
    "pcd": cloud_io.read_pcd_bytes,
}


def valid_points(arr: np.ndarray) -> None:
    """What a decoder may return: N ≥ 1 finite float64 rows of x, y, z."""
    assert isinstance(arr, np.ndarray) and arr.dtype == np.float64
    assert arr.ndim == 2 and arr.shape[1] == 3 and len(arr) >= 1
    assert np.isfinite(arr).all()


def decodes_or_input_error(reader, data: bytes) -> np.ndarray | None:
    try:
        out = reader(data, "cloud")
    except InputError as exc:
        assert exc.field and exc.message
        return None
    valid_points(out)
    return out


# ---------------------------------------------------------------------------- samples
finite = st.floats(-10, 10, allow_nan=False, width=32)
clouds = arrays(np.float32, st.tuples(st.integers(1, 40), st.just(3)), elements=finite)


def ply_ascii(points: np.ndarray) -> bytes:
    head = f"ply\nformat ascii 1.0\nelement vertex {len(points)}\nproperty float x\nproperty float y\nproperty float z\n"
    rows = "".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in points.astype(float).tolist())
    return (head + "end_header\n" + rows).encode()


def ply_binary(points: np.ndarray, big_endian: bool = False) -> bytes:
    order = ">" if big_endian else "<"
    head = (
        f"ply\nformat binary_{'big' if big_endian else 'little'}_endian 1.0\nelement vertex {len(points)}\n"
        "property float x\nproperty float y\nproperty float z\nproperty uchar red\nend_header\n"
    )
    rec = np.zeros(
        len(points), dtype=[("x", order + "f4"), ("y", order + "f4"), ("z", order + "f4"), ("red", "u1")]
    )
    rec["x"], rec["y"], rec["z"] = points.T
    return head.encode() + rec.tobytes()


def pcd_bytes(points: np.ndarray, mode: str) -> bytes:
    buf = io.BytesIO()
    head = (
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        f"WIDTH {len(points)}\nHEIGHT 1\nPOINTS {len(points)}\nDATA {mode}\n"
    )
    buf.write(head.encode())
    if mode == "binary":
        buf.write(np.asarray(points, "<f4").tobytes())
    else:
        buf.write("".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in points.astype(float).tolist()).encode())
    return buf.getvalue()


def npy_bytes(points: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, points, allow_pickle=False)
    return buf.getvalue()


ENCODERS = {
    "npy": npy_bytes,
    "ply-ascii": ply_ascii,
    "ply-le": ply_binary,
    "ply-be": lambda p: ply_binary(p, True),
    "pcd-ascii": lambda p: pcd_bytes(p, "ascii"),
    "pcd-binary": lambda p: pcd_bytes(p, "binary"),
}
FORMAT_OF = {
    "npy": "npy",
    "ply-ascii": "ply",
    "ply-le": "ply",
    "ply-be": "ply",
    "pcd-ascii": "pcd",
    "pcd-binary": "pcd",
}


@st.composite
def mutated(draw, encoder_name: str) -> bytes:
    """A valid file, then cut short, bytes overwritten, or bytes inserted."""
    data = bytearray(ENCODERS[encoder_name](draw(clouds)))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["cut", "flip", "insert", "dup"]))
        pos = draw(st.integers(0, max(0, len(data) - 1)))
        if op == "cut":
            del data[pos:]
        elif op == "flip" and data:
            data[pos] = draw(st.integers(0, 255))
        elif op == "insert":
            data[pos:pos] = draw(st.binary(min_size=1, max_size=8))
        else:
            data += data[pos : pos + 16]
    return bytes(data)


# ------------------------------------------------------------ any bytes: array or error
@pytest.mark.parametrize("fmt", sorted(READERS))
@FAST
@given(data=st.binary(max_size=512))
def test_any_bytes_give_points_or_input_error(fmt, data):
    decodes_or_input_error(READERS[fmt], data)


@pytest.mark.parametrize("fmt", sorted(READERS))
@FAST
@given(data=st.binary(max_size=256))
def test_any_bytes_after_a_valid_magic(fmt, data):
    """Noise after the bytes that select the parser ('ply', a PCD header, the .npy magic)."""
    prefix = {"npy": b"\x93NUMPY\x01\x00", "ply": b"ply\n", "pcd": b"VERSION 0.7\nFIELDS x y z\n"}[fmt]
    decodes_or_input_error(READERS[fmt], prefix + data)


@pytest.mark.parametrize("encoder", sorted(ENCODERS))
@FAST
@given(data=st.data())
def test_damaged_files_give_points_or_input_error(encoder, data):
    decodes_or_input_error(READERS[FORMAT_OF[encoder]], data.draw(mutated(encoder)))


@pytest.mark.parametrize("encoder", sorted(ENCODERS))
@FAST
@given(data=st.data())
def test_damaged_uploads_are_400_through_the_service_reader(encoder, data):
    """What a multipart upload goes through: any damage is a 400 naming the part."""
    name = "c." + FORMAT_OF[encoder]
    try:
        out = decoding.read_cloud_bytes(data.draw(mutated(encoder)), name, "", "cloud[0]")
    except decoding.RequestError as exc:
        assert exc.status == 400 and exc.field == "cloud[0]" and exc.code == "decode_error"
    else:
        valid_points(out)


# headers made of the format's own words with wrong values: the paths noise rarely reaches
pcd_word = st.sampled_from(
    ["x", "y", "z", "rgb", "F", "I", "U", "1", "2", "3", "4", "8", "0", "-1", "16", "x"]
)


@FAST
@given(
    fields=st.lists(pcd_word, min_size=1, max_size=5),
    sizes=st.lists(pcd_word, min_size=1, max_size=5),
    types=st.lists(pcd_word, min_size=1, max_size=5),
    count=st.lists(pcd_word, min_size=1, max_size=5),
    points=st.sampled_from(["3", "0", "-2", "many", "99999999999"]),
    mode=st.sampled_from(["ascii", "binary", "binary_compressed", ""]),
    viewpoint=st.sampled_from(["0 0 0 1 0 0 0", "0 0 0 0 0 0 0", "a b c", "1 2 3", "nan 0 0 1 0 0 0"]),
    body=st.binary(max_size=64),
)
def test_pcd_headers_with_wrong_values(fields, sizes, types, count, points, mode, viewpoint, body):
    head = (
        f"FIELDS {' '.join(fields)}\nSIZE {' '.join(sizes)}\nTYPE {' '.join(types)}\nCOUNT {' '.join(count)}\n"
        f"VIEWPOINT {viewpoint}\nPOINTS {points}\nDATA {mode}\n"
    )
    decodes_or_input_error(cloud_io.read_pcd_bytes, head.encode() + body)


ply_type = st.sampled_from(["float", "double", "uchar", "int", "list", "float32", "half", "x"])


@FAST
@given(
    fmt=st.sampled_from(["ascii", "binary_little_endian", "binary_big_endian", "binary"]),
    count=st.sampled_from(["1", "0", "-3", "2", "lots", "99999999999"]),
    props=st.lists(st.tuples(ply_type, st.sampled_from(["x", "y", "z", "red"])), min_size=0, max_size=5),
    element=st.sampled_from(["vertex", "face"]),
    body=st.binary(max_size=64)
    | st.sampled_from([b"1 2 3\n", b"1 2\n", b"nan inf -inf\n", b"0 0 0\n0 0 0\n"]),
)
def test_ply_headers_with_wrong_values(fmt, count, props, element, body):
    lines = [f"property {t} {n}" if t != "list" else f"property list uchar int {n}" for t, n in props]
    head = "\n".join(["ply", f"format {fmt} 1.0", f"element {element} {count}", *lines, "end_header", ""])
    decodes_or_input_error(cloud_io.read_ply_bytes, head.encode() + body)


@FAST
@given(
    arr=arrays(
        st.sampled_from([np.float32, np.float64, np.int16, np.uint8, np.bool_, np.complex64, np.float16]),
        st.tuples(st.integers(0, 4), st.integers(0, 4), st.integers(1, 4)) | st.tuples(st.integers(0, 6)),
    )
)
def test_npy_of_any_dtype_and_shape(arr):
    """Wrong dtypes/shapes are InputErrors; through the service's reader complex is refused
    too (cloud_io itself would drop the imaginary part)."""
    data = npy_bytes(arr)
    try:
        decoding.read_cloud_bytes(data, "c.npy", "", "cloud[0]")
    except decoding.RequestError as exc:
        assert exc.status == 400 and exc.field == "cloud[0]"
    else:
        assert arr.dtype.kind in "fiu" and arr.shape[-1] == 3 and arr.ndim in (2, 3)


# -------------------------------------------------------------------- the service decoders
CONTENT_TYPES = [
    "application/json",
    "application/msgpack",
    "multipart/form-data; boundary=B",
    "text/plain",
    None,
]


@pytest.mark.parametrize("content_type", CONTENT_TYPES, ids=str)
@FAST
@given(body=st.binary(max_size=400))
def test_any_body_decodes_or_raises_a_request_error(content_type, body):
    try:
        payload, points = decoding.decode_request(content_type, body, max_points=10_000)
    except InputError as exc:
        assert getattr(exc, "status", 422) in (400, 413, 415, 422) and exc.field
        return
    assert isinstance(payload, dict) and isinstance(payload.get("clouds"), list)
    assert len(points) == len(payload["clouds"])
    for arr in points:
        assert arr.dtype == np.float64 and arr.ndim == 2 and arr.shape[1] == 3


json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-(2**70), 2**70) | st.floats() | st.text(max_size=8),
    lambda kids: st.lists(kids, max_size=4) | st.dictionaries(st.text(max_size=8), kids, max_size=4),
    max_leaves=24,
)
point_values = st.one_of(
    json_values,
    st.lists(st.lists(json_values, max_size=4), max_size=4),
    st.fixed_dictionaries(
        {"data": st.text(max_size=24) | st.binary(max_size=24) | json_values},
        optional={
            "shape": json_values | st.lists(st.integers(-3, 40), max_size=3),
            "dtype": json_values | st.sampled_from(["float32", "<f8", "float16"]),
            "order": json_values,
        },
    ),
)


@FAST
@given(points=point_values, pose=json_values)
def test_any_json_structure_decodes_or_raises_a_request_error(points, pose):
    payload = {"clouds": [{"points": points, "camera_pose": pose}]}
    for ctype, body in (
        (
            "application/json",
            json.dumps(payload, allow_nan=True).encode() if not _has_bytes(points) else None,
        ),
        ("application/msgpack", _packb_or_none(payload)),
    ):
        if body is None:
            continue
        try:
            _, arrays_ = decoding.decode_request(ctype, body, max_points=10_000)
        except InputError as exc:
            assert exc.field and getattr(exc, "status", 422) in (400, 413, 415, 422)
            continue
        assert len(arrays_) == 1 and arrays_[0].ndim == 2 and arrays_[0].shape[1] == 3


def _packb_or_none(payload) -> bytes | None:
    try:
        return msgpack.packb(payload)
    except OverflowError:  # msgpack has no integers beyond 64 bits
        return None


def _has_bytes(value) -> bool:
    if isinstance(value, bytes):
        return True
    if isinstance(value, dict):
        return any(_has_bytes(v) for v in value.values())
    if isinstance(value, list):
        return any(_has_bytes(v) for v in value)
    return False


# -------------------------------------------------------------------------- round trips
@pytest.mark.parametrize("encoder", sorted(ENCODERS))
@FAST
@given(points=clouds)
def test_file_round_trip(encoder, points):
    out = READERS[FORMAT_OF[encoder]](ENCODERS[encoder](points), "cloud")
    np.testing.assert_array_equal(out, points.astype(np.float64))


@FAST
@given(points=clouds, binary=st.booleans())
def test_writers_round_trip(tmp_path_factory, points, binary):
    d = tmp_path_factory.mktemp("rt")
    cloud_io.write_ply(d / "a.ply", points)
    cloud_io.write_pcd(d / "a.pcd", points, binary=binary)
    (ply_pts,), _ = cloud_io.load_scene(d / "a.ply")
    (pcd_pts,), poses = cloud_io.load_scene(d / "a.pcd")
    expect = points.astype(np.float64)
    np.testing.assert_array_equal(ply_pts, expect)
    np.testing.assert_allclose(pcd_pts, expect, rtol=1e-6, atol=1e-6)  # ascii writes %g-ish text
    np.testing.assert_array_equal(poses[0], np.eye(4))


@FAST
@given(points=clouds, dtype=st.sampled_from(["float32", "<f4", "float64", "<f8"]))
def test_base64_and_msgpack_round_trip(points, dtype):
    pose = np.eye(4).tolist()
    arr = points.astype("<f4" if dtype in ("float32", "<f4") else "<f8")
    enc = {"data": base64.b64encode(arr.tobytes()).decode(), "shape": list(arr.shape), "dtype": dtype}
    _, (via_json,) = decoding.decode_request(
        "application/json", json.dumps({"clouds": [{"points": enc, "camera_pose": pose}]}), 10**6
    )
    raw = {"data": arr.tobytes(), "shape": list(arr.shape), "dtype": dtype}
    _, (via_msgpack,) = decoding.decode_request(
        "application/msgpack", msgpack.packb({"clouds": [{"points": raw, "camera_pose": pose}]}), 10**6
    )
    np.testing.assert_array_equal(via_json, arr.astype(np.float64))
    np.testing.assert_array_equal(via_msgpack, arr.astype(np.float64))


@FAST
@given(a=clouds, b=clouds, encoding=st.sampled_from(["npy", "json"]))
def test_client_encoding_round_trips_through_the_server_decoder(a, b, encoding):
    """What the SDK sends is what the server decodes: points exactly, poses and options intact."""
    poses = [np.eye(4), np.eye(4)]
    poses[1][:3, 3] = [0.1, 0.2, 0.3]
    kw = encode_request([a, b], poses, {"top_k": 3, "seed": 7}, encoding=encoding, frame_id="world")
    if encoding == "json":
        ctype, body = kw["headers"]["Content-Type"], kw["content"]
    else:
        import httpx

        request = httpx.Request("POST", "http://x/grasps", files=kw["files"])
        ctype, body = request.headers["content-type"], request.read()
    payload, (da, db) = decoding.decode_request(ctype, body, 10**6)
    np.testing.assert_array_equal(da, a.astype(np.float64))
    np.testing.assert_array_equal(db, b.astype(np.float64))
    assert payload["top_k"] == 3 and payload["seed"] == 7
    assert [c["frame_id"] for c in payload["clouds"]] == ["world", "world"]
    np.testing.assert_array_equal(np.asarray(payload["clouds"][1]["camera_pose"]), poses[1])


@FAST
@given(points=clouds, nan_rows=st.lists(st.integers(0, 39), max_size=10))
def test_files_drop_exactly_the_non_finite_rows(points, nan_rows):
    rows = sorted({r for r in nan_rows if r < len(points)})
    assume(len(rows) < len(points))
    bad = points.copy()
    bad[rows, 2] = np.inf
    keep = np.setdiff1d(np.arange(len(points)), rows)
    for encoder in ("npy", "ply-le", "pcd-binary"):
        out = READERS[FORMAT_OF[encoder]](ENCODERS[encoder](bad), "cloud")
        np.testing.assert_array_equal(out, points[keep].astype(np.float64))
