"""Wire formats of POST /grasps: body size, client encode and server decode time.

Why: the client SDK must use the fastest binary form it can build with numpy + httpx alone.
Scene: two 640×480 depth clouds (614,400 points, float32), as a real two-camera request.
Each encoding is built (the first of repeats + 1 runs dropped) the way a caller would (the SDK for npy/json, msgpack by hand) and
decoded by the service's own ``decode_request``. Median of repeated runs.

    .venv/bin/python bench/wire_formats.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import base64
import json
import statistics
import time
from pathlib import Path

import msgpack
import numpy as np
from multigrasp.service.decoding import decode_request
from multigrasp_client.client import encode_request

OUT = Path(__file__).parent / "results" / "wire_formats.json"


def scene(seed: int = 0) -> tuple[list[np.ndarray], list[np.ndarray]]:
    rng = np.random.default_rng(seed)
    clouds = []
    for _ in range(2):
        z = rng.uniform(0.4, 0.9, 640 * 480)
        u, v = rng.uniform(-0.5, 0.5, (2, 640 * 480))
        clouds.append(np.c_[u * z, v * z, z].astype(np.float32))
    return clouds, [np.eye(4), np.eye(4)]


def multipart_bytes(kwargs: dict) -> tuple[bytes, str]:
    import httpx

    req = httpx.Request("POST", "http://x/grasps", files=kwargs["files"])
    return req.read(), req.headers["content-type"]


def build(name: str, clouds, poses) -> tuple[bytes, str]:
    if name == "npy multipart (SDK)":
        return multipart_bytes(encode_request(clouds, poses, {}, "npy"))
    if name == "json nested lists (SDK)":
        kw = encode_request(clouds, poses, {}, "json")
        return kw["content"], "application/json"
    entries = [{"camera_pose": p.tolist()} for p in poses]
    if name == "json base64 float32":
        for e, c in zip(entries, clouds):
            e["points"] = {
                "data": base64.b64encode(c.astype("<f4").tobytes()).decode(),
                "shape": list(c.shape),
            }
        return json.dumps({"clouds": entries}).encode(), "application/json"
    if name == "msgpack raw float32":
        for e, c in zip(entries, clouds):
            e["points"] = {"data": c.astype("<f4").tobytes(), "shape": list(c.shape), "dtype": "float32"}
        return msgpack.packb({"clouds": entries}), "application/msgpack"
    raise KeyError(name)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--skip-json-lists", action="store_true", help="skip the slow nested-list JSON row")
    args = ap.parse_args()
    clouds, poses = scene()
    names = ["npy multipart (SDK)", "msgpack raw float32", "json base64 float32", "json nested lists (SDK)"]
    if args.skip_json_lists:
        names.pop()
    rows = {}
    for name in names:
        enc, dec = [], []
        for rep in range(args.repeats + 1):  # the first run warms caches and is dropped
            t0 = time.perf_counter()
            body, ctype = build(name, clouds, poses)
            t1 = time.perf_counter()
            _, arrays = decode_request(ctype, body, max_points=10**7)
            t2 = time.perf_counter()
            if rep:
                enc.append((t1 - t0) * 1e3)
                dec.append((t2 - t1) * 1e3)
        assert sum(len(a) for a in arrays) == 2 * 640 * 480
        rows[name] = {
            "body_mb": round(len(body) / 2**20, 2),
            "encode_ms": round(statistics.median(enc), 1),
            "decode_ms": round(statistics.median(dec), 1),
        }
    print(f"{'encoding':<26} {'body MB':>8} {'encode ms':>10} {'decode ms':>10}")
    for name, r in rows.items():
        print(f"{name:<26} {r['body_mb']:>8} {r['encode_ms']:>10} {r['decode_ms']:>10}")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(
        json.dumps({"points": 2 * 640 * 480, "repeats": args.repeats, "encodings": rows}, indent=2) + "\n"
    )
    print(f"-> {OUT}")


if __name__ == "__main__":
    main()
