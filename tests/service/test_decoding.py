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
            b'{"clouds": [{"points": [[1, 2]]}]}',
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


# ------------------------------------------------------------------ sizes checked from headers
def _png(arr: np.ndarray) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return buf.getvalue()


def _png_claiming(width: int, height: int, bits: int = 16, colour: int = 0) -> bytes:
    """A PNG signature + a valid IHDR declaring this size, and nothing else."""
    import struct
    import zlib

    body = b"IHDR" + struct.pack(">IIBBBBB", width, height, bits, colour, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + struct.pack(">I", 13) + body + struct.pack(">I", zlib.crc32(body))


def _depth_json(images: list[bytes]) -> tuple[str, bytes]:
    intr = {"fx": 500.0, "fy": 500.0, "cx": 32.0, "cy": 24.0}
    clouds = [{"depth": {"data": base64.b64encode(d).decode()}, "intrinsics": intr} for d in images]
    return "application/json", json.dumps({"clouds": clouds}).encode()


def test_a_png_bomb_is_413_with_its_real_size_before_decoding():
    with pytest.raises(TooLarge) as info:
        decode_request(*_depth_json([_png_claiming(60000, 60000)]), max_points=2_000_000)
    assert "3600000000 points" in info.value.message and "9223372036854775808" not in info.value.message
    assert info.value.field == "clouds[0].depth"
    from multigrasp import depth

    with pytest.raises(depth.TooManyPixels, match="60000×60000"):  # the decoder's own check, alone
        depth.read_depth_bytes(_png_claiming(60000, 60000), "depth", max_pixels=2_000_000)


def test_images_that_fit_alone_but_not_together_are_refused_before_any_is_decoded():
    png = _png(np.zeros((48, 64), np.uint16))
    with pytest.raises(TooLarge) as info:
        decode_request(*_depth_json([png, _png_claiming(64, 48), png]), max_points=2 * 64 * 48)
    assert info.value.field == "clouds[2].depth" and "declare 9216 points" in info.value.message


def test_cloud_count_is_checked_before_decoding():
    # 9 undecodable images: the count is refused first, so no image is read
    with pytest.raises(TooLarge) as info:
        decode_request(*_depth_json([b"not a png"] * 9), max_points=10**6, max_clouds=8)
    assert info.value.field == "clouds" and "8" in info.value.message


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (_png_claiming(64, 48)[:20], "no IHDR"),
        (_png_claiming(64, 48)[:-1] + b"\x00", "CRC"),
        (_png_claiming(64, 48), "cannot be decoded"),
    ],
    ids=["truncated-ihdr", "bad-crc", "ihdr-only"],
)
def test_unreadable_pngs_say_why_without_a_python_repr(data, words):
    with pytest.raises(DecodeError) as info:
        decode_request(*_depth_json([data]), max_points=10**6)
    assert (
        words in info.value.message and "0x" not in info.value.message and "BytesIO" not in info.value.message
    )


def test_an_8_bit_png_is_refused_from_its_header():
    with pytest.raises(InputError) as info:
        decode_request(*_depth_json([_png_claiming(64, 48, bits=8, colour=2)]), max_points=10**6)
    assert "8-bit RGB" in info.value.message and info.value.field == "clouds[0].depth"


def test_pointcloud2_declaring_more_points_than_its_budget_is_413_before_reading():
    layout = {
        "height": 100_000,
        "width": 100_000,
        "point_step": 12,
        "fields": [{"name": a, "offset": 4 * j, "datatype": 7} for j, a in enumerate("xyz")],
        "data": "AAAA",
    }
    body = json.dumps({"clouds": [{"pointcloud2": layout}]}).encode()
    with pytest.raises(TooLarge) as info:
        decode_request("application/json", body, max_points=10**6)
    assert info.value.field == "clouds[0].pointcloud2"


@pytest.mark.parametrize(
    ("name", "data", "error"),
    [
        ("huge.npy", b"\x93NUMPY\x01\x00" + b"", DecodeError),
        (
            "ply.ply",
            (
                b"ply\nformat binary_little_endian 1.0\nelement vertex 999999999\nproperty float x\n"
                b"property float y\nproperty float z\nend_header\n"
            ),
            TooLarge,
        ),
        (
            "pcd.pcd",
            (
                b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 999999999\n"
                b"HEIGHT 1\nPOINTS 999999999\nDATA binary\n"
            ),
            TooLarge,
        ),
    ],
    ids=["npy-truncated-header", "ply-count", "pcd-count"],
)
def test_cloud_files_declaring_too_much_are_refused_from_the_header(name, data, error):
    with pytest.raises(error):
        read_cloud_bytes(data, name, "", "cloud[0]", True, 1000)


def test_npy_declaring_more_than_its_bytes_is_400_and_more_than_the_budget_413():
    buf = io.BytesIO()
    np.save(buf, np.zeros((10, 3), np.float32))
    data = buf.getvalue()
    with pytest.raises(TooLarge):
        read_cloud_bytes(data, "c.npy", "", "cloud[0]", True, 9)
    with pytest.raises(DecodeError, match="truncated or padded"):
        read_cloud_bytes(data[:-12], "c.npy", "", "cloud[0]", True, 1000)


def test_binary_compressed_pcd_may_not_inflate_past_the_budget():
    # 10 points of 100 000 float channels: a tiny LZF stream would inflate to 4 MB
    head = (
        b"VERSION 0.7\nFIELDS x y z f\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 65535\nWIDTH 10\nHEIGHT 1\n"
        b"POINTS 10\nDATA binary_compressed\n"
    )
    raw = 10 * 4 * (3 + 65535)
    body = np.array([4, raw], "<u4").tobytes() + b"\x00\x00\x00\x00"
    with pytest.raises(InputError) as info:
        cloud_io.read_pcd_with_viewpoint(head + body, "cloud", max_points=100, max_bytes=10**6)
    assert info.value.code == "too_large" and "inflates" in info.value.message


def test_json_and_msgpack_containers_are_bounded_by_the_point_limit():
    from multigrasp.service.decoding import EXTRA_CONTAINERS

    n = 100 + EXTRA_CONTAINERS + 1
    with pytest.raises(TooLarge):
        decode_request("application/json", b"[" + b"[]," * n + b"[]]", max_points=100)
    with pytest.raises(TooLarge):
        decode_request("application/msgpack", msgpack.packb([[]] * n), max_points=100)


def test_deep_msgpack_says_nested_too_deeply():
    with pytest.raises(DecodeError) as info:
        decode_request("application/msgpack", b"\x91" * 3000, max_points=100)
    assert "nested too deeply" in info.value.message


def test_strict_layout_types_are_422_on_the_field():
    pts = np.zeros((4, 3), "<f4")
    layout = {
        "height": 1,
        "width": 4,
        "point_step": 12,
        "is_bigendian": "false",
        "fields": [{"name": a, "offset": 4 * j, "datatype": 7} for j, a in enumerate("xyz")],
        "data": base64.b64encode(pts.tobytes()).decode(),
    }
    body = json.dumps({"clouds": [{"pointcloud2": layout}]}).encode()
    with pytest.raises(InputError) as info:
        decode_request("application/json", body, max_points=100)
    assert info.value.field == "clouds[0].pointcloud2.is_bigendian" and info.value.status == 422
