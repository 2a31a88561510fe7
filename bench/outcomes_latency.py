"""What storing served requests costs ``POST /grasps``: ``bench/latency.py`` with outcome storage
off and on, alternated (off, on, off, on, …) so that drift in a shared machine's load hits
both alike.

    .venv/bin/python bench/outcomes_latency.py [--rounds 2] [--requests 20]

Each run is a fresh ``multigrasp serve`` on the standard scene (latency.py's defaults, no
throughput runs, no matmul peaks); "on" stores into a fresh SQLite file (WAL,
``synchronous=FULL``) in a temporary data directory, as a default install does. Reported per
setting: median of the runs' p50 / p95 end to end, the service's CPU time per request (not
stretched by other load), and — on — the request thread's own share (``timings_ms.store``:
queueing the record; the commit happens in the writer thread) and the bytes stored per
request. Prints a table, writes ``bench/results/outcomes_latency.json`` with the CPU and the
load average, and what else was running.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results" / "outcomes_latency.json"


def others_running() -> list[str]:
    """Other heavy processes on the machine (datagen, test runs, other benchmarks)."""
    out = subprocess.run(
        ["ps", "-eo", "pid,pcpu,args", "--sort=-pcpu"], capture_output=True, text=True, check=False
    ).stdout.splitlines()[1:]
    me = os.getpid()
    busy = []
    for line in out:
        pid, cpu, args = line.split(None, 2)
        if (
            int(pid) != me
            and float(cpu) >= 20
            and "outcomes_latency" not in args
            and "latency.py" not in args
        ):
            busy.append(f"{cpu}% {args[:120]}")
    return busy[:10]


def run_once(storage: bool, requests: int, work: Path, index: int) -> dict:
    out = work / f"run{index}-{'on' if storage else 'off'}.json"
    cmd = [
        sys.executable,
        str(ROOT / "bench" / "latency.py"),
        "--requests",
        str(requests),
        "--clients",
        "",
        "--no-peak",
        "--out",
        str(out),
    ]
    data = work / f"data{index}"
    if storage:
        cmd += ["--env", "MULTIGRASP_OUTCOMES=true", "--env", f"MULTIGRASP_DATA_DIR={data}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, check=False, timeout=1800)
    if proc.returncode != 0:
        raise RuntimeError(f"latency.py failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-3000:]}")
    result = json.loads(out.read_text())
    db = data / "outcomes.sqlite3"
    if storage:
        import sqlite3

        with sqlite3.connect(db) as conn:
            conn.execute("PRAGMA wal_checkpoint(TRUNCATE)")  # the WAL's pages into the file, then count
            result["stored_requests"] = conn.execute("SELECT count(*) FROM served_requests").fetchone()[0]
            result["stored_grasps"] = conn.execute("SELECT count(*) FROM served_grasps").fetchone()[0]
            pages, free, size = (
                conn.execute(f"PRAGMA {p}").fetchone()[0]
                for p in ("page_count", "freelist_count", "page_size")
            )
            result["stored_bytes"] = (pages - free) * size
    return result


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=2, help="off/on pairs")
    ap.add_argument("--requests", type=int, default=20, help="timed requests per run")
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()
    load_before = os.getloadavg()
    busy_before = others_running()
    runs: dict[str, list[dict]] = {"off": [], "on": []}
    with tempfile.TemporaryDirectory(prefix="multigrasp-outcomes-bench-") as tmp:
        for i in range(args.rounds):
            for storage in (False, True):
                key = "on" if storage else "off"
                r = run_once(storage, args.requests, Path(tmp), len(runs["off"]) + len(runs["on"]))
                runs[key].append(r)
                print(
                    f"  round {i + 1} storage {key}: p50 {r['p50_ms']:.1f} ms, CPU/request "
                    f"{r['service_cpu_ms_per_request']:.0f} ms",
                    flush=True,
                )

    def med(key: str, field: str) -> float:
        return float(np.median([r[field] for r in runs[key]]))

    store_ms = [r["server_timings_ms"].get("store", float("nan")) for r in runs["on"]]
    per_request = [r["stored_bytes"] / max(r["stored_requests"], 1) for r in runs["on"]]
    result = {
        "what": "POST /grasps end to end, outcome storage off vs on (SQLite WAL, default settings)",
        "scene": runs["off"][0]["scene"],
        "model": runs["off"][0]["model_path"],
        "requests_per_run": args.requests,
        "rounds": args.rounds,
        "off": {
            "p50_ms": med("off", "p50_ms"),
            "p95_ms": med("off", "p95_ms"),
            "service_cpu_ms_per_request": med("off", "service_cpu_ms_per_request"),
        },
        "on": {
            "p50_ms": med("on", "p50_ms"),
            "p95_ms": med("on", "p95_ms"),
            "service_cpu_ms_per_request": med("on", "service_cpu_ms_per_request"),
            "request_thread_store_ms_median": float(np.nanmedian(store_ms)),
            "stored_bytes_per_request": float(np.median(per_request)),
            "grasps_per_request": runs["on"][0]["stored_grasps"] / max(runs["on"][0]["stored_requests"], 1),
        },
        "runs": {
            k: [{f: r[f] for f in ("p50_ms", "p95_ms", "min_ms", "service_cpu_ms_per_request")} for r in v]
            for k, v in runs.items()
        },
        "machine": {
            "cpu": cpu_name(),
            "cores": os.cpu_count(),
            "load_avg_before": load_before,
            "load_avg_after": os.getloadavg(),
            "other_processes_before": busy_before,
            "other_processes_after": others_running(),
        },
    }
    result["delta_p50_ms"] = result["on"]["p50_ms"] - result["off"]["p50_ms"]
    result["delta_cpu_ms_per_request"] = (
        result["on"]["service_cpu_ms_per_request"] - result["off"]["service_cpu_ms_per_request"]
    )
    print(
        f"\nmachine: {result['machine']['cpu']}, {os.cpu_count()} cores, load average "
        f"{load_before[0]:.1f} → {result['machine']['load_avg_after'][0]:.1f}"
    )
    print("| outcome storage | p50 ms | p95 ms | service CPU ms / request |\n|---|---|---|---|")
    for key in ("off", "on"):
        b = result[key]
        print(f"| {key} | {b['p50_ms']:.1f} | {b['p95_ms']:.1f} | {b['service_cpu_ms_per_request']:.0f} |")
    print(
        f"\nrequest thread's store step (queue the record): "
        f"{result['on']['request_thread_store_ms_median']:.2f} ms "
        f"median; {result['on']['stored_bytes_per_request'] / 1024:.1f} KiB stored per request "
        f"({result['on']['grasps_per_request']:.0f} grasps)"
    )
    if args.out != "-":
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
