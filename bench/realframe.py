"""Real camera frames at camera rate: today's code and this tree side by side, over HTTP.

    .venv/bin/python bench/realframe.py [--requests 5] [--k 400] [--base /work/base]

Frames: :func:`multigrasp.testing.scenes.render_frame` — a 1280×720 and a 640×480 depth frame
of a cluttered table with a robot's mounting plate beside it and the floor below, with a stereo
sensor's noise, holes, flying pixels and shadows. Each frame is sent three ways, as a robot
would: a 16-bit depth PNG with its intrinsics, an organised cloud (H×W×3 float32 ``.npy``, NaN
holes) and an unorganised one (the valid points, N×3 float32 ``.npy``); default options (table
``auto``, no workspace), k = ``--k``, no retries, ``--requests`` seeds each.

Two services run at once, on free ports: ``multigrasp serve`` from ``--base`` (today's code,
with its own shipped model) and from this tree, and every request goes to both back to back,
so a busy neighbour slows both alike; ratios are base / new. A third series, ``new_all``, sends
the same request to this tree with ``max_scored: 0`` (every feasible candidate scored, no
scoring budget), so the budget's saving and its cost in quality are read off the same run.

Per (frame, encoding, service): p50 of the server's stages (``timings_ms``: decode,
preprocess and its steps, gen, filters, encode, score, serialise; ``server_total`` = decode +
total + serialise), of the client's wall time and of the service's CPU time per request (all
its threads: the figure a busy neighbour does not stretch); feasible/k (candidates with a feasible type over k;
``counts.feasible_candidates`` where the service reports it, else ``cropped_candidates``);
distinct poses in the top 10 under the service's own rule (:func:`multigrasp.ranking.suppress`
with the default :class:`~multigrasp.ranking.Suppression`: a grasp repeats an earlier one when
their contact points lie within 2 cm *and* their whole hand frames within 20°, so the 90° turn
about the approach at one point is a different grasp) and, beside it, distinct contact points
(≥ 2 cm apart whatever the frame); the best probability and the mean probability of the top
10; top-10 grasps off the table (contact point outside the table's rectangle); and, for a
request whose top 10 holds fewer than 10 distinct poses, its counts (what ran short). Prints a
table, writes ``bench/results/realframe.json``.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp.net import free_port
from multigrasp.ranking import Suppression, suppress
from multigrasp.testing.scenes import HD, VGA, render_frame

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "realframe.json"
STAGES = ("decode", "preprocess", "gen", "filters", "encode", "score", "serialise")
# the preprocessing's own steps (cloud.assemble's timings), where the service reports them
STEPS = ("merge_crop", "table", "voxel", "kdtree", "table_extent")
ALL = {"max_scored": 0}  # this tree's options for scoring every feasible candidate (no budget)
# the counts that say why a top 10 holds fewer than 10 distinct poses
SHORT_COUNTS = ("feasible_candidates", "cropped_candidates", "scored", "not_scored_budget", "returned")
ENV = {
    "OMP_WAIT_POLICY": "PASSIVE",
    "MALLOC_MMAP_THRESHOLD_": str(1 << 30),
    "MALLOC_TRIM_THRESHOLD_": str(1 << 30),
}


class Server:
    """``multigrasp serve`` of one source tree (its own ``service/`` and ``models/default.pt``)."""

    def __init__(self, tree: Path, log: Path):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        env = {**os.environ, **ENV, "PYTHONPATH": str(tree / "service"), "MULTIGRASP_UI": "false"}
        cmd = [sys.executable, "-c", "import sys; from multigrasp.cli import main; sys.exit(main())"]
        cmd += [
            "serve",
            "--host",
            "127.0.0.1",
            "--port",
            str(self.port),
            "--model",
            str(tree / "models" / "default.pt"),
        ]
        self.log = open(log, "wb")  # noqa: SIM115 — closed in stop()
        self.proc = subprocess.Popen(cmd, env=env, cwd=tree, stdout=self.log, stderr=subprocess.STDOUT)

    def wait_ready(self, timeout: float = 600.0) -> None:
        import httpx

        deadline = time.perf_counter() + timeout
        while time.perf_counter() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"service exited ({self.proc.returncode}); see {self.log.name}")
            try:
                if httpx.get(self.url + "/readyz", timeout=2).status_code == 200:
                    return
            except httpx.HTTPError:
                pass
            time.sleep(0.5)
        raise TimeoutError(f"not ready after {timeout} s; see {self.log.name}")

    def cpu_ms(self) -> float:
        """CPU time the service has used, all threads (ms)."""
        import psutil

        t = psutil.Process(self.proc.pid).cpu_times()
        return (t.user + t.system) * 1e3

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


def _npy(arr: np.ndarray) -> bytes:
    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(arr, np.float32), allow_pickle=False)
    return buf.getvalue()


def bodies(frame) -> dict[str, tuple[dict, str, bytes, str]]:
    """encoding → (the cloud entry without data, file part name, file bytes, file name)."""
    pose = frame.pose.tolist()
    return {
        "depth_png": (
            {"camera_pose": pose, "intrinsics": frame.camera.intrinsics()},
            "depth",
            frame.png(),
            "d.png",
        ),
        "organised": ({"camera_pose": pose}, "cloud", _npy(frame.organised()), "c.npy"),
        "unorganised": ({"camera_pose": pose}, "cloud", _npy(frame.points()), "c.npy"),
    }


def send(
    client, url: str, entry: dict, part: str, data: bytes, name: str, options: dict
) -> tuple[dict, float]:
    request = json.dumps({"clouds": [entry], **options})
    files = [
        ("request", ("request.json", request, "application/json")),
        (part, (name, data, "application/octet-stream")),
    ]
    t = time.perf_counter()
    r = client.post(url + "/grasps", files=files)
    wall = (time.perf_counter() - t) * 1e3
    if r.status_code != 200:
        raise RuntimeError(f"{url}: {r.status_code} {r.text[:400]}")
    return r.json(), wall


def distinct_poses(grasps: list[dict], rule: Suppression | None = None) -> int:
    """Grasps left when the list, in its order, is suppressed under ``rule`` (default: the
    service's 2 cm / 20° of the whole hand frame): the service's one definition of "the same
    grasp" (:func:`multigrasp.ranking.suppress`)."""
    if not grasps:
        return 0
    points = np.array([g["contact_point"] for g in grasps], np.float64)
    frames = np.array([np.c_[g["closing"], g["axis"], g["approach"]] for g in grasps], np.float64)
    return len(suppress(points, frames, np.arange(len(grasps)), rule or Suppression(), len(grasps)))


def distinct_points(grasps: list[dict], radius: float = 0.02) -> int:
    """Distinct contact points (≥ ``radius`` apart, whatever the hand frame): the same
    suppression with every frame counted as the same."""
    return distinct_poses(grasps, Suppression(radius, 180.0))


def off_table(grasps: list[dict], table_xy) -> int:
    (x0, y0), (x1, y1) = table_xy
    return sum(not (x0 <= g["contact_point"][0] <= x1 and y0 <= g["contact_point"][1] <= y1) for g in grasps)


def summarise(rows: list[tuple[dict, float, float]], k: int, table_xy) -> dict:
    """p50 of each stage (and of the server's CPU time per request: what a busy neighbour does
    not stretch), feasible/k, distinct and off-table grasps in the top 10 (means over requests)."""
    cpu = rows
    rows = [(r, w) for r, w, _ in rows]
    med = lambda xs: float(statistics.median(xs))
    out = {s: med([r["timings_ms"].get(s, 0.0) for r, _ in rows]) for s in STAGES + STEPS}
    out["total"] = med([r["timings_ms"]["total"] for r, _ in rows])
    out["server_total"] = med(
        [
            r["timings_ms"]["total"] + r["timings_ms"].get("decode", 0) + r["timings_ms"].get("serialise", 0)
            for r, _ in rows
        ]
    )
    out["client_wall"] = med([w for _, w in rows])
    out["server_cpu"] = med([c for _, _, c in cpu]) if cpu else 0.0
    out["scored_crops"] = med([r["counts"].get("scored", 0) for r, _ in rows])
    feas = [r["counts"].get("feasible_candidates", r["counts"].get("cropped_candidates", 0)) for r, _ in rows]
    out["feasible_per_k"] = float(np.mean(feas)) / k
    top = [r["grasps"][:10] for r, _ in rows]
    out["distinct_in_top10"] = float(np.mean([distinct_poses(g) for g in top]))
    out["distinct_points_in_top10"] = float(np.mean([distinct_points(g) for g in top]))
    out["best_probability"] = float(np.mean([max((x["probability"] for x in g), default=0.0) for g in top]))
    out["mean_top10_probability"] = float(np.mean([np.mean([x["probability"] for x in g]) for g in top if g]))
    out["short_of_10"] = [  # what ran short where the top 10 is not 10 distinct poses
        {key: r["counts"].get(key) for key in SHORT_COUNTS}
        for r, _ in rows
        if distinct_poses(r["grasps"][:10]) < 10
    ]
    out["off_table_in_top10"] = float(np.mean([off_table(g, table_xy) for g in top]))
    out["top10_returned"] = float(np.mean([len(g) for g in top]))
    out["table_found"] = float(np.mean([r.get("checks", {}).get("table") == "found" for r, _ in rows]))
    return out


def run(args) -> dict:
    import httpx

    logs = Path(args.logs)
    logs.mkdir(parents=True, exist_ok=True)
    servers = {"base": Server(Path(args.base), logs / "base.log"), "new": Server(ROOT, logs / "new.log")}
    try:
        for s in servers.values():
            s.wait_ready()
        frames = {f"{c.width}x{c.height}": render_frame(c, seed=args.frame_seed) for c in (HD, VGA)}
        # series → (service, options beyond the shared ones): today's code, this tree, this tree scoring all
        series = {
            "base": (servers["base"], {}),
            "new": (servers["new"], {}),
            "new_all": (servers["new"], ALL),
        }
        results: dict = {}
        with httpx.Client(timeout=120) as client:
            for fname, frame in frames.items():
                for enc, (entry, part, data, name) in bodies(frame).items():
                    got: dict[str, list] = {s: [] for s in series}
                    for seed in range(-1, args.requests):  # seed -1: one warm-up request per pair, not kept
                        options = {
                            "num_candidates": args.k,
                            "max_retries": 0,
                            "seed": max(seed, 0),
                            "top_k": 10,
                        }
                        for sname, (s, extra) in series.items():
                            c0 = s.cpu_ms()
                            body, wall = send(client, s.url, entry, part, data, name, options | extra)
                            if seed >= 0:
                                got[sname].append((body, wall, s.cpu_ms() - c0))
                    res = {s: summarise(rows, args.k, frame.table_xy) for s, rows in got.items()}
                    res["ratio_base_over_new"] = {
                        key: res["base"][key] / res["new"][key]
                        for key in ("server_total", "preprocess", "decode", "client_wall", "server_cpu")
                        if res["new"][key] > 0
                    }
                    res["ratio_new_all_over_new"] = {
                        key: res["new_all"][key] / res["new"][key]
                        for key in ("server_total", "score", "server_cpu")
                        if res["new"][key] > 0
                    }
                    res["ratio_new_over_base_feasible"] = res["new"]["feasible_per_k"] / max(
                        res["base"]["feasible_per_k"], 1e-9
                    )
                    res["bytes"] = len(data)
                    results.setdefault(fname, {})[enc] = res
                    print_row(fname, enc, res)
        return {"frames": {f: frame_info(fr) for f, fr in frames.items()}, "results": results}
    finally:
        for s in servers.values():
            s.stop()


def frame_info(frame) -> dict:
    valid = int((frame.depth_mm > 0).sum())
    return {
        "pixels": int(frame.depth_mm.size),
        "valid": valid,
        "objects": len(frame.objects),
        "beside": len(frame.beside),
    }


def print_row(fname: str, enc: str, res: dict) -> None:
    """One block per (frame, encoding): a line per series, then base / new."""
    print(f"{fname} {enc}", flush=True)
    for name in ("base", "new", "new_all"):
        r = res[name]
        print(
            f"  {name:8s} total {r['server_total']:6.1f} ms  preprocess {r['preprocess']:6.1f}  "
            f"decode {r['decode']:5.1f}  score {r['score']:5.1f} ({r['scored_crops']:3.0f} crops)  "
            f"cpu {r['server_cpu']:6.1f}  feasible/k {r['feasible_per_k']:.3f}  "
            f"distinct poses/10 {r['distinct_in_top10']:4.1f}  points/10 {r['distinct_points_in_top10']:4.1f}  "
            f"best p {r['best_probability']:.3f}  mean top10 p {r['mean_top10_probability']:.3f}  "
            f"off-table {r['off_table_in_top10']:.1f}",
            flush=True,
        )
    ratio = res["ratio_base_over_new"]
    print(
        f"  base/new total ×{ratio.get('server_total', 0):.2f}  preprocess ×{ratio.get('preprocess', 0):.2f}  "
        f"cpu ×{ratio.get('server_cpu', 0):.2f}",
        flush=True,
    )


def background_jobs() -> list[str]:
    """Other heavy jobs on the machine during the run (a data-generation job shares the cores)."""
    import psutil

    found = []
    for proc in psutil.process_iter(["cmdline"]):
        cmd = " ".join(proc.info.get("cmdline") or [])
        if " datagen " in f" {cmd} " and "realframe" not in cmd:
            found.append(cmd[:200])
    return found


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--requests", type=int, default=5, help="seeds per (frame, encoding, service)")
    ap.add_argument("--k", type=int, default=400)
    ap.add_argument("--frame-seed", type=int, default=0)
    ap.add_argument("--base", default="/work/base", help="today's source tree (its service/ and models/)")
    ap.add_argument("--logs", default="/tmp/realframe-logs")
    ap.add_argument("--out", default=str(RESULTS))
    ap.add_argument("--note", default="", help="what else ran on the machine, for the JSON")
    args = ap.parse_args()
    load0 = os.getloadavg()
    jobs = background_jobs()
    t0 = time.perf_counter()
    out = run(args)
    out |= {
        "cpu": cpu_name(),
        "cores": os.cpu_count(),
        "loadavg_before_after": [load0[0], os.getloadavg()[0]],
        "k": args.k,
        "requests": args.requests,
        "options": "table auto, no workspace, max_retries 0, top_k 10, each tree's models/default.pt; "
        "new_all: this tree with max_scored 0",
        "background_jobs": jobs,
        "note": args.note,
        "wall_s": time.perf_counter() - t0,
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"wrote {args.out} ({out['wall_s']:.0f} s, {out['cpu']})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
