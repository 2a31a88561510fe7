"""Whether a flood of outcome reports to unknown request ids slows the rest of the service:
the code of a baseline checkout beside this one, in one run.

    .venv/bin/python bench/outcomes_starvation.py [--base /work/base] [--flood 30] [--probes 15]

For each code a fresh ``multigrasp serve`` (the shipped model, outcome storage on, SQLite in a
temporary data directory) answers one ``POST /grasps``, whose outcome is reported once. Then
the probes run one after another — a report of that outcome again (a lookup, 200), ``GET
/outcomes/summary``, ``GET /model`` and ``POST /grasps`` — first on a quiet service, then
while ``--flood`` clients each post reports to random unknown ids as fast as the service
answers them (each a 404). Reported per code and probe: median and worst latency, quiet and
flooded, the factor between the medians, and the flood's 404s per second. Prints a table,
writes ``bench/results/outcomes_starvation.json`` with the CPU.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import threading
import time
import uuid
from pathlib import Path

import httpx
import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.sim.clearing.servers import LocalServer

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "outcomes_starvation.json"
SCENE = ROOT / "service" / "multigrasp" / "examples" / "scene.npz"


def grasp_request() -> dict:
    """The example scene as a JSON ``POST /grasps`` body (small k: the probe, not the load)."""
    with np.load(SCENE) as z:
        n = len([k for k in z.files if k.startswith("points_")])
        clouds = [
            {"points": z[f"points_{i}"][::4].tolist(), "camera_pose": z[f"camera_pose_{i}"].tolist()}
            for i in range(n)
        ]
    return {"clouds": clouds, "num_candidates": 100, "top_k": 3, "seed": 0}


def probes(url: str, body: dict) -> dict:
    """One served request with one reported outcome; the probe callables against it."""
    http = httpx.Client(base_url=url, timeout=120)
    served = http.post("/grasps", json=body).json()
    oid = served["outcome_id"]
    report = {"grasp_id": 0, "success": True}
    assert http.post(f"/grasps/{oid}/outcomes", json=report).status_code == 200
    return {
        "report (known id)": lambda: http.post(f"/grasps/{oid}/outcomes", json=report),
        "GET /outcomes/summary": lambda: http.get("/outcomes/summary"),
        "GET /model": lambda: http.get("/model"),
        "POST /grasps": lambda: http.post("/grasps", json=body),
    }


def timed(calls: dict, n: int) -> dict[str, list[float]]:
    out: dict[str, list[float]] = {k: [] for k in calls}
    for _ in range(n):
        for name, call in calls.items():
            t0 = time.perf_counter()
            r = call()
            out[name].append((time.perf_counter() - t0) * 1e3)
            assert r.status_code == 200, (name, r.status_code, r.text[:200])
    return out


def flood(url: str, clients: int, stop: threading.Event, counts: list[int]) -> list[threading.Thread]:
    def one(i: int) -> None:
        with httpx.Client(base_url=url, timeout=120) as http:
            while not stop.is_set():
                r = http.post(f"/grasps/{uuid.uuid4().hex}/outcomes", json={"grasp_id": 0, "success": True})
                counts[i] += r.status_code == 404

    threads = [threading.Thread(target=one, args=(i,), daemon=True) for i in range(clients)]
    for t in threads:
        t.start()
    return threads


def run_code(name: str, base: Path | None, model: Path, args: argparse.Namespace, body: dict) -> dict:
    work = Path(tempfile.mkdtemp(prefix=f"starvation-{name}-"))
    env = {"MULTIGRASP_OUTCOMES": "true", "MULTIGRASP_DATA_DIR": str(work / "data")}
    if base is not None:
        env["PYTHONPATH"] = str(base / "service")
    srv = LocalServer(model, work / "server.log", extra_env=env, cwd=base or ROOT)
    try:
        srv.wait_ready(timeout=900)
        calls = probes(srv.url, body)
        quiet = timed(calls, args.probes)
        stop, counts = threading.Event(), [0] * args.flood
        threads = flood(srv.url, args.flood, stop, counts)
        time.sleep(2.0)  # the flood under way
        t0, c0 = time.perf_counter(), sum(counts)
        flooded = timed(calls, args.probes)
        rate = (sum(counts) - c0) / (time.perf_counter() - t0)
        stop.set()
        for t in threads:
            t.join(130)
    finally:
        srv.stop()
    rows = {}
    for probe in calls:
        q, f = np.median(quiet[probe]), np.median(flooded[probe])
        rows[probe] = {
            "quiet_p50_ms": round(float(q), 1),
            "quiet_max_ms": round(float(np.max(quiet[probe])), 1),
            "flood_p50_ms": round(float(f), 1),
            "flood_max_ms": round(float(np.max(flooded[probe])), 1),
            "factor_p50": round(float(f / q), 2),
        }
    return {"probes": rows, "flood_404_per_s": round(rate, 1)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--base", default="/work/base", help="checkout of the code to compare against ('' = none)"
    )
    ap.add_argument("--model", default=str(ROOT / "models" / "default.pt"))
    ap.add_argument("--flood", type=int, default=30, help="clients posting reports to unknown ids")
    ap.add_argument("--probes", type=int, default=15, help="rounds of the probes, quiet and flooded")
    args = ap.parse_args()
    body = grasp_request()
    codes = {"this": None}
    if args.base:
        codes = {"base": Path(args.base), **codes}
    results = {name: run_code(name, base, Path(args.model), args, body) for name, base in codes.items()}
    print(f"{args.flood} clients reporting to unknown ids; {args.probes} probe rounds; {cpu_name()}")
    print(
        f"{'code':6s} {'probe':24s} {'quiet p50':>10s} {'flood p50':>10s} {'flood max':>10s} {'factor':>7s}"
    )
    for name, res in results.items():
        for probe, row in res["probes"].items():
            print(
                f"{name:6s} {probe:24s} {row['quiet_p50_ms']:10.1f} {row['flood_p50_ms']:10.1f} "
                f"{row['flood_max_ms']:10.1f} {row['factor_p50']:7.2f}"
            )
        print(f"{name:6s} flood: {res['flood_404_per_s']} 404/s")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    out = {"cpu": cpu_name(), "flood_clients": args.flood, "probe_rounds": args.probes, "codes": results}
    out["base"] = args.base or None
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    print(f"wrote {RESULTS.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
