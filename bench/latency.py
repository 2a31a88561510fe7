"""End-to-end latency of ``POST /grasps``: client → live ``multigrasp serve`` → client.

    .venv/bin/python bench/latency.py [--model models/default.pt] [--requests 20]
    .venv/bin/python bench/latency.py --config paper --requests 5 --clients 1   # paper-size timing

Starts ``multigrasp serve`` on 127.0.0.1 (a free port) with the container's runtime
environment (``OMP_WAIT_POLICY=PASSIVE``, high malloc thresholds: the Dockerfile's ``ENV``),
waits for ``/readyz``, then sends the standard scene (``service/multigrasp/examples/scene.npz``:
two simulated depth cameras over a cluttered table, 300 000 points, sent as the float32 the
file holds, as a depth camera gives them; k = 400, the table plane given, no retries) through :class:`multigrasp_client.GraspClient`, as a robot would:

* p50 / p95 over ``--requests`` sequential requests (after one cold request, reported apart:
  it shows whether start-up warm-up works);
* the per-stage split from the response's ``timings_ms`` (decode, preprocess, normals, GEN,
  filters, TF, score, serialise) plus the client's own share (encoding the upload; transport
  and parsing = the rest of the wall clock);
* the score stage's achieved GFLOP/s — the model's matmul FLOPs per crop (counted with
  ``torch.utils.flop_counter`` on the loaded model) × crops scored / score time — against a
  2048² matmul peak (bf16 and fp32, 2 threads, best of several) measured in this run, while
  the service is idle, so the ratio holds on a shared, noisy host;
* throughput with 1, 2 and 4 concurrent clients, and the service's peak RSS under that load.

Without a model file a quick model is trained on the committed fixture shard (labelled
``quick`` in the output: latency does not depend on how well a model was trained). With
``--config paper`` a paper-size network is built and trained for one step — timing only.

Prints a table and writes ``bench/results/latency.json`` (``latency-paper.json`` with
``--config paper``; ``--out``). The machine is shared: the load average is recorded before and
after, and the service's CPU time per request (which other load does not stretch) with it;
read ratios, not absolutes. On a CPU without AMX, bf16 matmul is emulated (far below fp32) and
the Scorer runs fp32: the JSON's ``note`` says so and the fp32 ratio is the meaningful one.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
from _machine import cpu_name, matmul_peak  # bench/ is on sys.path when run as a script
from multigrasp.cloud_io import load_scene
from multigrasp.net import free_port
from multigrasp.testing.scenes import two_camera_scene
from multigrasp_client import GraspClient
from tqdm import tqdm

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "latency.json"
SCENE = ROOT / "service" / "multigrasp" / "examples" / "scene.npz"
FIXTURE = ROOT / "tests" / "fixtures" / "shard-fixture.npz"
# what the Dockerfile sets for the running service
CONTAINER_ENV = {
    "OMP_WAIT_POLICY": "PASSIVE",
    "MALLOC_MMAP_THRESHOLD_": str(1 << 30),
    "MALLOC_TRIM_THRESHOLD_": str(1 << 30),
}
# the standard request (multigrasp.testing.scenes's table and workspace; no retries so that every
# request does the same work)
TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)
WORKSPACE = ((-0.35, -0.35, -0.05), (0.35, 0.35, 0.5))
# response timing keys → the stage names of the issue, in pipeline order
STAGES = [
    ("decode", "decode (multipart .npy → arrays, request validation)"),
    ("preprocess", "preprocess (merge, workspace, table, voxel, KD-tree)"),
    ("normals", "  normals (inside GEN)"),
    ("gen", "GEN (incl. normals)"),
    ("filters", "filters (collision, points between fingers, scene)"),
    ("encode", "TF (crops of feasible candidates)"),
    ("score", "score (EVAL, incl. micro-batch wait)"),
    ("serialise", "serialise (response → JSON bytes)"),
]


# ------------------------------------------------------------------------------ machine
def flops_per_crop(model_path: Path) -> tuple[float, dict]:
    """Matmul FLOPs of one crop through the loaded (fused, eval) model — every member of an
    ensemble, twice with mirror averaging (the Scorer runs the crop and its mirror) — and
    its description."""
    import torch
    from multigrasp.network import load_model
    from multigrasp.network.scorer import probe_crops
    from torch.utils.flop_counter import FlopCounterMode

    scorer = load_model(model_path)
    n = 4
    crops = torch.from_numpy(probe_crops(scorer.n_points, n, seed=3))
    with FlopCounterMode(display=False) as fc, torch.inference_mode():
        scorer.model(crops)
    return float(fc.get_total_flops()) / n * (2 if scorer.mirror_average else 1), scorer.describe()


# ------------------------------------------------------------------------------- service
class Service:
    """``multigrasp serve`` in a subprocess, with an RSS sampler on its process tree."""

    def __init__(self, model: Path, env: dict[str, str], log_path: Path):
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        exe = Path(sys.executable).parent / "multigrasp"
        cmd = [
            str(exe),
            "serve",
            "--host",
            "127.0.0.1",
            "--port",
            str(self.port),
            "--model",
            str(model),
            "--log-level",
            "warning",
        ]
        self.log = open(log_path, "wb")  # noqa: SIM115 — closed in stop()
        self.t_start = time.perf_counter()
        self.proc = subprocess.Popen(cmd, env=env, stdout=self.log, stderr=subprocess.STDOUT, cwd=ROOT)
        self.rss_peak = 0.0
        self._sampling = threading.Event()
        self._stop = threading.Event()
        self._sampler = threading.Thread(target=self._sample, daemon=True)
        self._sampler.start()

    def rss_mb(self) -> float:
        import psutil

        try:
            p = psutil.Process(self.proc.pid)
            procs = [p, *p.children(recursive=True)]
            return sum(q.memory_info().rss for q in procs) / 2**20
        except psutil.Error:
            return 0.0

    def cpu_s(self) -> float:
        """CPU seconds the service has used (all threads): per request, the load-robust figure."""
        import psutil

        t = psutil.Process(self.proc.pid).cpu_times()
        return t.user + t.system

    def hwm_mb(self) -> float:
        """VmHWM: the kernel's peak RSS of the server process since it started (warm-up included)."""
        try:
            for line in Path(f"/proc/{self.proc.pid}/status").read_text().splitlines():
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
        except OSError:
            pass
        return 0.0

    def _sample(self) -> None:
        while not self._stop.wait(0.05):
            if self._sampling.is_set():
                self.rss_peak = max(self.rss_peak, self.rss_mb())

    def measure_rss(self, on: bool) -> None:
        if on:
            self.rss_peak = 0.0
            self._sampling.set()
        else:
            self._sampling.clear()

    def wait_ready(self, timeout: float) -> float:
        import httpx

        deadline = time.perf_counter() + timeout
        while time.perf_counter() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(
                    f"multigrasp serve exited with {self.proc.returncode}; see {self.log.name}"
                )
            try:
                if httpx.get(self.url + "/readyz", timeout=2).status_code == 200:
                    return time.perf_counter() - self.t_start
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise TimeoutError(f"service not ready after {timeout} s; see {self.log.name}")

    def stop(self) -> None:
        self._stop.set()
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


# ------------------------------------------------------------------------------- requests
def standard_request(k: int, seed: int) -> dict:
    return {"num_candidates": k, "table": TABLE_PLANE, "workspace": WORKSPACE, "max_retries": 0, "seed": seed}


def one_request(client, clouds, poses, options) -> tuple[float, dict, float]:
    """(client wall ms, response body, client-side upload encoding ms)."""
    from multigrasp_client.client import build_options, encode_request

    t = time.perf_counter()
    encode_request(clouds, poses, build_options(**options), client.encoding)  # the client's own encode cost
    enc_ms = (time.perf_counter() - t) * 1e3
    t = time.perf_counter()
    result = client.detect(clouds, poses, **options)
    wall = (time.perf_counter() - t) * 1e3
    return wall, result.raw, enc_ms


def throughput(url: str, clouds, poses, options, clients: int, per_client: int) -> dict:
    """Requests per second with ``clients`` concurrent blocking clients (one thread each)."""
    from multigrasp_client import GraspClient

    walls: list[float] = []
    errors: list[str] = []
    barrier = threading.Barrier(clients + 1)

    def worker() -> None:
        with GraspClient(url, timeout=600) as c:
            barrier.wait()
            for _ in range(per_client):
                t = time.perf_counter()
                try:
                    c.detect(clouds, poses, **options)
                except Exception as exc:  # noqa: BLE001 — counted and reported
                    errors.append(repr(exc))
                    continue
                walls.append((time.perf_counter() - t) * 1e3)

    threads = [threading.Thread(target=worker, daemon=True) for _ in range(clients)]
    for th in threads:
        th.start()
    barrier.wait()
    t0 = time.perf_counter()
    for th in threads:
        th.join()
    elapsed = time.perf_counter() - t0
    return {
        "clients": clients,
        "requests": len(walls),
        "errors": len(errors),
        "error_examples": errors[:3],
        "seconds": elapsed,
        "rps": len(walls) / elapsed,
        "latency_p50_ms": float(np.percentile(walls, 50)) if walls else None,
    }


# ---------------------------------------------------------------------------------- model
def resolve_model(args, tmp: Path) -> tuple[Path, str]:
    """(model path, label). Quick models are trained here and labelled as such."""
    if args.config == "paper" and args.model is None:
        from multigrasp.train.quick import train_quick

        path = tmp / "paper-timing.pt"
        print(
            "building a paper-size network (1 training step on the fixture shard; timing only) …", flush=True
        )
        train_quick(FIXTURE, path, seed=0, steps=1, config="paper", cache_dir=tmp / "cache")
        return path, "paper-size network, 1 training step (timing only, not a trained model)"
    model = Path(args.model or "models/default.pt")
    if not model.is_absolute():
        model = ROOT / model
    if model.is_file():
        return model, model.name
    from multigrasp.train.quick import train_quick

    path = tmp / "quick-compact.pt"
    print(f"{model} does not exist: training a quick compact model on {FIXTURE.name} …", flush=True)
    train_quick(FIXTURE, path, seed=0, config="compact", cache_dir=tmp / "cache")
    return path, f"quick compact model (train_quick on {FIXTURE.name}; {model.name} was absent)"


def pct(values, q) -> float:
    return float(np.percentile(values, q)) if len(values) else float("nan")


# ----------------------------------------------------------------------------------- main
def parse_args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", help="model file (default models/default.pt; a quick model if absent)")
    ap.add_argument(
        "--config",
        choices=["compact", "paper"],
        default="compact",
        help="paper: build a paper-size network for timing (when --model is not given)",
    )
    ap.add_argument("--requests", type=int, default=20, help="sequential timed requests (after one cold one)")
    ap.add_argument("--k", type=int, default=400)
    ap.add_argument(
        "--scene",
        choices=["example", "analytic"],
        default="example",
        help="example: examples/scene.npz (the standard scene); analytic: multigrasp.testing.scenes's full 2 × 640×480 "
        "ray-cast table (more feasible candidates reach the network)",
    )
    ap.add_argument("--clients", default="1,2,4", help="client counts for the throughput runs ('' = none)")
    ap.add_argument("--per-client", type=int, default=6, help="requests per client in a throughput run")
    ap.add_argument(
        "--torch-threads", type=int, default=0, help="MULTIGRASP_TORCH_THREADS (0 = torch default)"
    )
    ap.add_argument("--bare-env", action="store_true", help="run the service without the container's env")
    ap.add_argument("--env", action="append", default=[], metavar="VAR=VALUE", help="extra service env")
    ap.add_argument("--no-peak", action="store_true", help="skip the matmul peaks (quick A/B runs)")
    ap.add_argument("--no-bf16-peak", action="store_true", help="skip the bf16 peak (minutes without AMX)")
    ap.add_argument(
        "--out", default=None, help=f"result file (default {RESULTS.relative_to(ROOT)}; '-' = none)"
    )
    return ap.parse_args()


def result_path(args: argparse.Namespace) -> Path | None:
    if args.out == "-":
        return None
    if args.out:
        return Path(args.out)
    return RESULTS if args.config == "compact" else RESULTS.with_name("latency-paper.json")


def matmul_peaks(args: argparse.Namespace) -> dict[str, float]:
    if args.no_peak:
        return {}
    import torch  # heavy: only for the peaks

    print("measuring the 2048² matmul peaks (2 threads, best of several) …", flush=True)
    peaks = {"fp32": matmul_peak(torch.float32)}
    if not args.no_bf16_peak:
        peaks["bf16"] = matmul_peak(torch.bfloat16, repeats=4, budget_s=25.0)
    return peaks


def service_env(args: argparse.Namespace) -> dict[str, str]:
    env = dict(os.environ)
    if not args.bare_env:
        env.update(CONTAINER_ENV)
    if args.torch_threads:
        env["MULTIGRASP_TORCH_THREADS"] = str(args.torch_threads)
    env.update(kv.split("=", 1) for kv in args.env)
    env["MULTIGRASP_REQUEST_TIMEOUT_S"] = "3600"  # paper-size requests are slow; measure, don't 504
    env.setdefault("MULTIGRASP_LOG_JSON", "true")
    return env


def bench_scene(name: str) -> tuple[list[np.ndarray], list, str]:
    """The clouds (float32, as the file and a camera give them), poses and a description."""
    if name == "analytic":
        clouds, poses = two_camera_scene()
        label = "multigrasp.testing.scenes analytic ray-cast, 2 × 640×480"
    else:
        clouds, poses = load_scene(SCENE)
        label = str(SCENE.relative_to(ROOT))
    return [np.asarray(c, dtype=np.float32) for c in clouds], poses, label


def run_service(model: Path, env: dict, tmp: Path, clouds, poses, options, args) -> dict:
    """Start the service, time the cold request, the sequential ones and the throughput runs."""
    svc = Service(model, env, tmp / "serve.log")
    out: dict = {}
    try:
        out["ready_s"] = svc.wait_ready(timeout=1800)
        with GraspClient(svc.url, timeout=3600) as client:
            t = time.perf_counter()
            _, out["cold_body"], _ = one_request(client, clouds, poses, options)
            out["cold_ms"] = (time.perf_counter() - t) * 1e3
            walls, encs, bodies = [], [], []
            cpu0 = svc.cpu_s()
            for _ in tqdm(range(args.requests), desc="requests", unit="req"):
                wall, body, enc = one_request(client, clouds, poses, options)
                walls.append(wall)
                encs.append(enc)
                bodies.append(body)
            out["cpu_per_request_ms"] = (svc.cpu_s() - cpu0) / args.requests * 1e3
        out.update(walls=walls, encs=encs, bodies=bodies)
        runs = []
        counts = [int(c) for c in args.clients.split(",") if c.strip()]
        for n in counts:
            if n == max(counts):
                svc.measure_rss(True)
            runs.append(throughput(svc.url, clouds, poses, options, n, args.per_client))
            print(f"  {n} client(s): {runs[-1]['rps']:.2f} req/s", flush=True)
        svc.measure_rss(False)
        out["runs"], out["hwm"] = runs, svc.hwm_mb()
        # with no concurrent clients (--clients '') nothing sampled RSS under load: the
        # kernel's high-water mark over the sequential requests is the peak then
        out["rss_load"] = svc.rss_peak if counts else out["hwm"]
        out["rss_idle"] = svc.rss_mb()
    finally:
        svc.stop()
        out["log_tail"] = (tmp / "serve.log").read_text(errors="replace")[-2000:]
    return out


def server_figures(bodies: list[dict], flops: float) -> dict:
    """Medians over the sequential requests' own timings and counts."""
    timings = [b["timings_ms"] for b in bodies]
    all_keys = sorted({k for t in timings for k in t})
    crops = [b["counts"].get("cropped_candidates", 0) for b in bodies]
    score_ms = [t["score"] for t in timings]
    gflops = [flops * c / (s / 1e3) / 1e9 for c, s in zip(crops, score_ms) if s > 0]
    proposal = [t.get("proposal", t["preprocess"] + t["gen"] + t["filters"] + t["encode"]) for t in timings]
    return {
        "stages_ms": {key: float(np.median([t.get(key, 0.0) for t in timings])) for key, _ in STAGES},
        "server_timings_ms": {k: float(np.median([t.get(k, 0.0) for t in timings])) for k in all_keys},
        "server_total_ms": float(
            np.median([t["total"] + t.get("decode", 0) + t.get("serialise", 0) for t in timings])
        ),
        "proposal_ms": float(np.median(proposal)),
        "score_ms": float(np.median(score_ms)),
        "score_gflops": float(np.median(gflops)) if gflops else 0.0,
        "crops_scored": int(np.median(crops)),
    }


def measure(args: argparse.Namespace, tmp: Path, load_before) -> dict:
    """Everything the result file holds."""
    model, label = resolve_model(args, tmp)
    flops, desc = flops_per_crop(model)
    peaks = matmul_peaks(args)
    env = service_env(args)
    clouds, poses, scene_name = bench_scene(args.scene)
    run = run_service(model, env, tmp, clouds, poses, standard_request(args.k, seed=0), args)
    walls, runs = run["walls"], run["runs"]
    fig = server_figures(run["bodies"], flops)
    p50 = pct(walls, 50)
    score_gflops = fig["score_gflops"]
    result = {
        "model": label,
        "model_path": str(model.relative_to(ROOT)) if model.is_relative_to(ROOT) else model.name,
        "model_config": desc.get("config"),
        "model_params": desc.get("params"),
        "model_bf16": desc.get("bf16"),
        "n_points": desc.get("n_points"),
        "p50_ms": p50,
        "p95_ms": pct(walls, 95),
        "min_ms": float(np.min(walls)),
        "service_cpu_ms_per_request": run["cpu_per_request_ms"],
        "cold_first_request_ms": run["cold_ms"],
        "cold_first_request_timings_ms": run["cold_body"]["timings_ms"],
        "ready_s": run["ready_s"],
        "proposal_ms": fig["proposal_ms"],
        "score_ms": fig["score_ms"],
        "score_gflops": score_gflops,
        "peak_bf16_gflops": peaks.get("bf16"),
        "peak_fp32_gflops": peaks.get("fp32"),
        "score_fraction_of_bf16_peak": score_gflops / peaks["bf16"] if "bf16" in peaks else None,
        "score_fraction_of_fp32_peak": score_gflops / peaks["fp32"] if "fp32" in peaks else None,
        "gflop_per_crop": flops / 1e9,
        "crops_scored": fig["crops_scored"],
        "stages_ms": fig["stages_ms"],
        "server_timings_ms": fig["server_timings_ms"],
        "client_encode_ms": float(np.median(run["encs"])),
        "client_transport_other_ms": p50 - fig["server_total_ms"] - float(np.median(run["encs"])),
        "throughput_rps": {str(r["clients"]): r["rps"] for r in runs},
        "throughput_runs": runs,
        "rss_mb": run["rss_load"],
        "rss_idle_after_mb": run["rss_idle"],
        "rss_hwm_mb": run["hwm"],
        "counts": run["bodies"][-1]["counts"],
        "grasps_returned": len(run["bodies"][-1]["grasps"]),
        "requests": args.requests,
        "k": args.k,
        "scene": f"{scene_name} ({sum(len(c) for c in clouds)} points, {len(clouds)} views), "
        "table plane given, workspace, max_retries 0",
        "service_env": {
            k: env[k]
            for k in sorted(env)
            if k.startswith(("MULTIGRASP_", "OMP_", "MALLOC_", "NUMBA_")) and "KEY" not in k
        },
        "machine": {
            "cpu": cpu_name(),
            "cores": os.cpu_count(),
            "load_avg_before": load_before,
            "load_avg_after": os.getloadavg(),
            "torch_threads_service": desc.get("threads"),
        },
        "goals": {
            "p50_ms": 250 if args.config == "compact" else 3000,
            "proposal_ms": 80,
            "score_fraction_of_bf16_peak": 0.40,
            "rss_mb": 1536,
        },
    }
    if "bf16" in peaks and peaks["bf16"] < peaks["fp32"]:
        result["note"] = (
            f"bf16 matmul is emulated on this CPU ({peaks['bf16']:.2f} vs fp32 {peaks['fp32']:.0f} GFLOP/s: "
            "no AMX): the Scorer runs fp32 here, so score_fraction_of_fp32_peak is the meaningful ratio"
        )
    if any(r["errors"] for r in runs):
        result["service_log_tail"] = run["log_tail"]
    return result


def print_table(result: dict) -> None:
    m, g = result["machine"], result["goals"]
    p50, flops = result["p50_ms"], result["gflop_per_crop"] * 1e9
    print(
        f"\nmodel: {result['model']}  ({result['model_config']}, {result['model_params']:,} params, "
        f"{result['n_points']} pts/crop, bf16 {result['model_bf16']})"
    )
    print(
        f"machine: {m['cpu']}, {m['cores']} cores, load average "
        f"{m['load_avg_before'][0]:.1f} → {m['load_avg_after'][0]:.1f} (shared host: read ratios)"
    )
    print(f"ready after {result['ready_s']:.1f} s; first request {result['cold_first_request_ms']:.0f} ms\n")
    print("| stage | median ms |\n|---|---|")
    for key, name in STAGES:
        print(f"| {name} | {result['stages_ms'][key]:.1f} |")
    print(f"| client: encode upload (.npy multipart) | {result['client_encode_ms']:.1f} |")
    print(f"| client: transport, HTTP, parse (rest of wall) | {result['client_transport_other_ms']:.1f} |")
    print(f"| **end to end p50 / p95** | **{p50:.0f} / {result['p95_ms']:.0f}** |")
    print(
        "| service CPU per request (all threads; not stretched by other load) | "
        f"{result['service_cpu_ms_per_request']:.0f} |\n"
    )
    rows = [
        ("p50 end to end", f"{p50:.0f} ms", f"≤ {g['p50_ms']} ms"),
        ("proposal (preprocess → TF)", f"{result['proposal_ms']:.0f} ms", "≤ 80 ms"),
        (
            "score",
            (
                f"{result['score_ms']:.0f} ms for {result['crops_scored']} crops, "
                f"{result['score_gflops']:.1f} GFLOP/s ({flops / 1e6:.0f} MFLOP/crop)"
            ),
            "",
        ),
    ]
    if result["peak_fp32_gflops"] is not None:
        parts = [
            f"{result['score_fraction_of_fp32_peak']:.0%} of fp32 {result['peak_fp32_gflops']:.0f} GFLOP/s"
        ]
        if result["peak_bf16_gflops"] is not None:
            parts.insert(
                0,
                f"{result['score_fraction_of_bf16_peak']:.0%} of bf16 {result['peak_bf16_gflops']:.2f} GFLOP/s",
            )
        rows.append(("score / 2048² matmul peak", ", ".join(parts), "≥ 40 % of bf16"))
    for r in result["throughput_runs"]:
        rows.append(
            (
                f"throughput, {r['clients']} client(s)",
                (f"{r['rps']:.2f} req/s (p50 {r['latency_p50_ms']:.0f} ms, {r['errors']} errors)"),
                "",
            )
        )
    rows.append(
        (
            "peak RSS under load",
            f"{result['rss_mb']:.0f} MB (VmHWM {result['rss_hwm_mb']:.0f} MB)",
            "≤ 1536 MB",
        )
    )
    print("| figure | measured | goal |\n|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")


def main() -> int:
    args = parse_args()
    out_path = result_path(args)
    load_before = os.getloadavg()
    tmp = Path(tempfile.mkdtemp(prefix="multigrasp-latency-"))
    try:
        result = measure(args, tmp, load_before)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print_table(result)
    if out_path is not None:
        out_path.parent.mkdir(parents=True, exist_ok=True)
        out_path.write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {out_path.relative_to(ROOT) if out_path.is_relative_to(ROOT) else out_path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
