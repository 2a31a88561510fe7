"""A fleet on this machine: replicas behind HAProxy on one PostgreSQL, and a replica killed.

    .venv/bin/python bench/fleet.py

Runs ``tests/deploy/test_fleet.py`` (two ``multigrasp serve`` replicas, a real PostgreSQL,
the shipped HAProxy config, SDK robots reporting outcomes through the balancer while one
replica gets SIGKILL) and reads the counts it records: how the balancer spread detections and
reports, reports taken by a replica other than the one that served the grasp, outcomes
acknowledged / stored / lost / duplicated, the errors robots saw, HAProxy's retries and
redispatches, and whether ``/outcomes/summary`` agreed on every replica.

Prints a table and writes ``bench/results/fleet.json`` with the CPU and the load average; the
same figures go into ``bench/results/load.json`` under ``fleet`` (the service's load and
robustness figures in one file), leaving its other keys as they are.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from _machine import cpu_name

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results" / "fleet.json"
LOAD = ROOT / "bench" / "results" / "load.json"


def main() -> int:
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "fleet.json"
        r = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "tests/deploy/test_fleet.py"],
            cwd=ROOT,
            env={**os.environ, "MULTIGRASP_FLEET_REPORT": str(report)},
            check=False,
        )
        if r.returncode != 0 or not report.is_file():
            print("the fleet test failed: no figures written", file=sys.stderr)
            return 1
        figures = json.loads(report.read_text())
    out = {"cpu": cpu_name(), "load_average": [round(x, 2) for x in os.getloadavg()], **figures}
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    load = json.loads(LOAD.read_text()) if LOAD.is_file() else {}
    load["fleet"] = {"what": "bench/fleet.py: tests/deploy/test_fleet.py's counts", **out}
    LOAD.write_text(json.dumps(load, indent=1) + "\n")
    print(f"\n{'':50s}value")
    for part in ("spread", "kill"):
        for name, value in figures.get(part, {}).items():
            print(f"{part + ': ' + name:50s}{value}")
    print(f"\nwritten {RESULTS.relative_to(ROOT)} (CPU {out['cpu']})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
