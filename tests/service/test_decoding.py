"""Request decoders without a server: every encoding gives the same arrays; bad bytes → 400."""

from __future__ import annotations

import base64
import io
import json

import httpx
import msgpack
import numpy as np
import pytest
from multigrasp import cloud_io
from multigrasp.errors import InputError
from multigrasp.service.decoding import (
    DecodeError,
    TooLarge,
    UnsupportedMediaType,
    decode_request,
    read_cloud_bytes,
)
from multigrasp_client.client import encode_request

RNG = np.random.default_rng(0)
CLOUDS = [
    RNG.uniform(-0.3, 0.3, (500, 3)).astype(np.float32),
    RNG.uniform(-0.3, 0.3, (300, 3)).astype(np.float32),
]
POSES = [np.eye(4), np.eye(4)]


def npy(arr: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, arr)
    return buf.getvalue()


def as_multipart(kwargs: dict) -> tuple[str, bytes]:
    req = httpx.Request("POST", "http://x/grasps", files=kwargs["files"])
    return req.headers["content-type"], req.read()


def test_every_encoding_decodes_to_the_same_arrays():
    ctype, body = as_multipart(encode_request(CLOUDS, POSES, {"top_k": 3}, "npy"))
    forms = [(ctype, body)]
    kw = encode_request(CLOUDS, POSES, {"top_k": 3}, "json")
    forms.append(("application/json", kw["content"]))
    entries = [
        {
            "points": {"data": base64.b64encode(c.tobytes()).decode(), "shape": list(c.shape)},
            "camera_pose": p.tolist(),
        }
        for c, p in zip(CLOUDS, POSES)
    ]
    forms.append(("application/json; charset=utf-8", json.dumps({"clouds": entries, "top_k": 3}).encode()))
    packed = [
        {"points": {"data": c.tobytes(), "shape": list(c.shape), "dtype": "<f4"}, "camera_pose": p.tolist()}
        for c, p in zip(CLOUDS, POSES)
    ]
    forms.append(("application/msgpack", msgpack.packb({"clouds": packed, "top_k": 3})))
    for ctype, body in forms:
        payload, arrays = decode_request(ctype, body, max_points=10_000)
        assert payload["top_k"] == 3 and all("points" not in c for c in payload["clouds"])
        for got, want in zip(arrays, CLOUDS):
            assert got.dtype == np.float64
            np.testing.assert_array_equal(got, want.astype(np.float64))


def test_npy_fast_path_matches_cloud_io():
    organised = RNG.uniform(-1, 1, (4, 5, 3)).astype(np.float32)
    with_nan = CLOUDS[0].copy()
    with_nan[[3, 7]] = np.nan
    for arr in (CLOUDS[0], organised, with_nan, CLOUDS[1].astype(np.float64)):
        data = npy(arr)
        np.testing.assert_array_equal(
            read_cloud_bytes(data, "c.npy", "", "cloud[0]"), cloud_io.read_npy_bytes(data)
        )
    assert len(read_cloud_bytes(npy(with_nan), "c.npy", "", "cloud[0]")) == len(with_nan) - 2


def test_ply_and_pcd_files(tmp_path):
    for suffix, writer in ((".ply", cloud_io.write_ply), (".pcd", cloud_io.write_pcd)):
        path = tmp_path / f"c{suffix}"
        writer(path, CLOUDS[0].astype(np.float64))
        got = read_cloud_bytes(path.read_bytes(), path.name, "", "cloud[0]")
        np.testing.assert_allclose(got, CLOUDS[0], atol=1e-6)


@pytest.mark.parametrize(
    ("ctype", "body", "error", "field"),
    [
        ("application/json", b"{", DecodeError, "body"),
        ("application/msgpack", b"\xc1\xff", DecodeError, "body"),
        ("text/csv", b"1,2,3", UnsupportedMediaType, "Content-Type"),
        (None, b"{}", UnsupportedMediaType, "Content-Type"),
        ("multipart/form-data", b"--x\r\n", DecodeError, "Content-Type"),
        (
            "multipart/form-data; boundary=x",
            b'--x\r\nContent-Disposition: form-data; name="request"\r\n\r\n{',
            DecodeError,
            "body",
        ),
        ("application/json", b'{"clouds": []}', InputError, "clouds"),
        (
            "application/json",
            b'{"clouds": [{"points": [[1, 2]], "camera_pose": []}]}',
            InputError,
            "clouds[0].points",
        ),
        (
            "application/json",
            b'{"clouds": [{"points": {"data": "AAAA", "shape": [1, 3]}}]}',
            DecodeError,
            "clouds[0].points.data",
        ),
    ],
)
def test_bad_bodies_name_the_field(ctype, body, error, field):
    with pytest.raises(error) as info:
        decode_request(ctype, body, max_points=10_000)
    assert info.value.field == field


def test_truncated_npy_is_a_decode_error():
    data = npy(CLOUDS[0])
    with pytest.raises(DecodeError) as info:
        read_cloud_bytes(data[: len(data) // 2], "c.npy", "", "cloud[1]")
    assert info.value.status == 400 and info.value.field == "cloud[1]"
    with pytest.raises(UnsupportedMediaType):
        read_cloud_bytes(data, "c.xyz", "", "cloud[1]")


def test_point_limit_is_413():
    ctype, body = as_multipart(encode_request(CLOUDS, POSES, {}, "npy"))
    with pytest.raises(TooLarge) as info:
        decode_request(ctype, body, max_points=799)
    # the cloud that would take the request over the limit is named, and it is not decoded
    assert info.value.status == 413 and info.value.field == "cloud[1]"
    assert "declare 800 points" in info.value.message


def test_multipart_needs_one_file_per_cloud():
    kwargs = encode_request(CLOUDS, POSES, {}, "npy")
    kwargs["files"] = kwargs["files"][:-1]
    ctype, body = as_multipart(kwargs)
    with pytest.raises(InputError) as info:
        decode_request(ctype, body, max_points=10_000)
    assert info.value.field == "cloud" and "one file per cloud" in info.value.message
