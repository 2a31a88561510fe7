"""The serving image and the serving install: sizes, largest packages, cold start, import time.

    .venv/bin/python bench/image.py                       # build + run the image (tests/deploy/test_image.py)
    .venv/bin/python bench/image.py --venvs OLD NEW       # also compare two serving venvs

The image part runs the image test (``pytest -m image tests/deploy/test_image.py``: it builds the
image from this tree with ``scripts/build-image.sh``, runs it twice from cold and removes it)
and reads the figures it records: image size, build time, cold start to ``/readyz`` and the
largest packages in the image. ``--venvs`` compares two virtual environments holding a
serving install (e.g. ``pip install .`` of two commits): size on disk, package count, and the
import time of ``multigrasp serve`` (``python -X importtime``, best of 5, the two interleaved
so that load from other jobs falls on both alike) and of the modules the service loads.

Prints a table and writes ``bench/results/image.json`` with the CPU and the load average.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import cpu_name

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "bench" / "results" / "image.json"
SERVING_MODULES = (
    "multigrasp.commands.serve, multigrasp.service.app, multigrasp.detect, "
    "multigrasp.network.scorer, multigrasp.cloud"
)


def _du_mb(path: Path) -> float:
    out = subprocess.run(["du", "-sm", str(path)], capture_output=True, text=True, check=True).stdout
    return float(out.split()[0])


def _import_ms(python: Path) -> float:
    r = subprocess.run(
        [str(python), "-X", "importtime", "-c", "import multigrasp.commands.serve"],
        capture_output=True,
        text=True,
        check=True,
        cwd=tempfile.gettempdir(),
    )
    last = [line for line in r.stderr.splitlines() if line.rstrip().endswith("multigrasp.commands.serve")][-1]
    return int(last.split("|")[1]) / 1000.0


def _serving_import_s(python: Path) -> float:
    t0 = time.perf_counter()
    subprocess.run([str(python), "-c", f"import {SERVING_MODULES}"], check=True, cwd=tempfile.gettempdir())
    return time.perf_counter() - t0


def compare_venvs(venvs: list[Path], repeats: int = 5) -> dict:
    out = {str(v): {"size_mb": _du_mb(v)} for v in venvs}
    for v in venvs:
        listing = subprocess.run(
            [str(v / "bin" / "python"), "-m", "pip", "list", "--format", "json"],
            capture_output=True,
            text=True,
            check=False,
        ).stdout
        out[str(v)]["packages"] = len(json.loads(listing)) if listing else None
        site = next((v / "lib").glob("python3*/site-packages"))
        sizes = sorted(((_du_mb(p), p.name) for p in site.iterdir() if p.is_dir()), reverse=True)[:8]
        out[str(v)]["largest_mb"] = {name: mb for mb, name in sizes}
    timings: dict[str, dict[str, list[float]]] = {str(v): {"serve_ms": [], "serving_s": []} for v in venvs}
    for _ in range(repeats):  # interleaved: the same background load falls on each
        for v in venvs:
            timings[str(v)]["serve_ms"].append(_import_ms(v / "bin" / "python"))
            timings[str(v)]["serving_s"].append(_serving_import_s(v / "bin" / "python"))
    for v in venvs:
        out[str(v)]["import_serve_ms_best"] = round(min(timings[str(v)]["serve_ms"]), 1)
        out[str(v)]["import_serving_modules_s_best"] = round(min(timings[str(v)]["serving_s"]), 2)
    return out


def run_image_test() -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "image.json"
        r = subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-m", "image", "tests/deploy/test_image.py"],
            cwd=ROOT,
            env={**os.environ, "MULTIGRASP_IMAGE_REPORT": str(report)},
            check=False,
        )
        if r.returncode != 0 or not report.exists():
            raise SystemExit(f"the image test failed ({r.returncode}); no figures")
        return json.loads(report.read_text())


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--venvs", nargs=2, type=Path, metavar=("OLD", "NEW"), help="two serving venvs to compare"
    )
    parser.add_argument("--no-image", action="store_true", help="only --venvs")
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args()
    result: dict = {
        "machine": {"cpu": cpu_name(), "cores": os.cpu_count(), "load_avg_before": os.getloadavg()}
    }
    if not args.no_image:
        result["image"] = run_image_test()
    if args.venvs:
        result["venvs"] = compare_venvs(args.venvs)
    result["machine"]["load_avg_after"] = os.getloadavg()
    result["date"] = time.strftime("%Y-%m-%d")
    print(
        f"machine: {result['machine']['cpu']}, {os.cpu_count()} cores, load average "
        f"{result['machine']['load_avg_before'][0]:.1f} → {result['machine']['load_avg_after'][0]:.1f}"
    )
    if "image" in result:
        img = result["image"]
        print("| image | size | build | cold start to /readyz |\n|---|---|---|---|")
        print(
            f"| {img.get('image_size')} | {img.get('build_s')} s | "
            f"{', '.join(f'{s} s' for s in img.get('cold_start_to_ready_s', []))} |"
        )
    if "venvs" in result:
        print("| venv | MB | packages | import `multigrasp serve` | serving modules |\n|---|---|---|---|---|")
        for name, v in result["venvs"].items():
            print(
                f"| {name} | {v['size_mb']:.0f} | {v['packages']} | {v['import_serve_ms_best']} ms | "
                f"{v['import_serving_modules_s_best']} s |"
            )
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
