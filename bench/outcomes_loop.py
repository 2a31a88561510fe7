"""Benchmark: does fine-tuning on reported outcomes make clearing better?
The loop end to end in simulation, every grasp and every outcome through the live service.

    .venv/bin/python bench/outcomes_loop.py [--train-trials 20] [--train-seed 100]
        [--test-trials 10] [--seeds 0,1] [--model models/default.pt] [--epochs 10]
        [--workers 1] [--work DIR] [--out bench/results/outcomes_loop.json]
    # smoke: 2 collection trials + 1 test trial of a 3-object scene, 1 epoch (minutes, not hours)
    .venv/bin/python bench/outcomes_loop.py --smoke --out /tmp/outcomes_loop.json

1. **Collect**: a ``multigrasp serve`` of ``--model`` with outcome storage on (SQLite in
   ``WORK/stores/train``) runs ``--train-trials`` clearing trials on scenes of *training*-split
   objects, the runner reporting each executed grasp (``report_outcomes``, the SDK's
   ``report_outcome``: the benchmark exercises ``POST /grasps/{id}/outcomes``).
2. **Fine-tune**: ``multigrasp outcomes export`` of that store, then
   ``multigrasp train --init MODEL --data …`` (the CLI verbs, called in-process).
3. **Test**: the standard clearing trials (test-split objects, ``--seeds`` × ``--test-trials``)
   with the base and with the fine-tuned model, the same seeds and so the same scenes, each
   service reporting into its own store.
4. **Report**: success and removal rates with Wilson 95 % intervals (the clearing report's
   :func:`~multigrasp.sim.clearing.report.summarise`), the Brier score of the probabilities as
   served against the outcomes of the held-out trials (each store's ``GET /outcomes/summary``),
   and a verdict per rate: *helped* / *hurt* when the intervals do not overlap, else *within
   noise*. Prints a table and writes ``--out`` with the CPU, the seeds and the settings.

Why training-split scenes for collection: the test trials must be on objects neither the base
network nor the fine-tuning saw, as in the paper's Table II. So the collection run draws its
scenes from the training split (``ClearConfig(split="train")``) and the test runs from the test
split; every trial's objects are checked against its split afterwards.

``--work DIR`` keeps runs, stores and the fine-tuned model (default: a new temporary folder,
kept and printed). A rerun on the same folder resumes finished trials and reuses a fine-tuned
model made from the same export; trials interrupted half-way leave their outcomes in the store,
which ``store_consistent`` (store outcomes = executed grasps of the finished trials) flags.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

from _machine import cpu_name  # bench/ is on sys.path when run as a script
from multigrasp import cli
from multigrasp.outcomes.examples import example_files
from multigrasp.outcomes.service import file_sha256
from multigrasp.outcomes.settings import OutcomeSettings
from multigrasp.sim.clearing import report
from multigrasp.sim.clearing.executor import SIM_FAILURE
from multigrasp.sim.clearing.runner import ClearConfig, run_seeds
from multigrasp.sim.clearing.servers import LocalServer
from multigrasp.sim.objects import load_split

RESULTS = Path(__file__).parent / "results" / "outcomes_loop.json"
SYSTEM = "5type"  # the default model with all its types: the system the loop improves


def store_env(data_dir: Path) -> dict[str, str]:
    """A service that stores what it serves and accepts outcome reports, in its own SQLite file."""
    return {"MULTIGRASP_OUTCOMES": "true", "MULTIGRASP_DATA_DIR": str(data_dir)}


def store_url(data_dir: Path) -> str:
    """The SQLite URL that service uses (the settings' own default under ``data_dir``)."""
    return OutcomeSettings(outcomes=True, outcomes_url=None, data_dir=data_dir).url


def check_split(results: list[dict], split: str) -> None:
    """Every object of every trial's scene is in ``split`` (else the experiment is void)."""
    ids = set(load_split()[split])
    bad = sorted(
        {o["object_id"] for r in results for o in r["scene"]["objects"] if o["object_id"] not in ids}
    )
    if bad:
        raise SystemExit(
            f"bench/outcomes_loop.py: objects outside the {split} split in the trials: {bad[:5]}"
        )


def clear(name: str, model: Path, work: Path, cfg: ClearConfig, seeds: list[int]) -> tuple[list[dict], dict]:
    """Clearing trials of ``cfg`` with a fresh service of ``model`` reporting into
    ``work/stores/name``; the trials and that store's ``GET /outcomes/summary``."""
    from multigrasp_client import GraspClient

    server = LocalServer(
        model, work / "logs" / f"serve-{name}.log", extra_env=store_env(work / "stores" / name)
    )
    try:
        server.wait_ready()
        cfg.urls = {SYSTEM: server.url}
        print(
            f"\n== {name}: {len(seeds)} seed(s) × {cfg.trials} trial(s), {model} ({server.url})",
            file=sys.stderr,
        )
        results = run_seeds(cfg, seeds)
        with GraspClient(server.url) as client:
            outcomes = client.outcome_summary()
    finally:
        server.stop()
    meta = {
        "trials": cfg.trials * len(seeds),
        "seed": seeds[0],
        "seeds": seeds,
        "n_large": cfg.n_large,
        "n_pile": cfg.n_pile,
        "systems": [SYSTEM],
        "k": cfg.k,
        "fingerprint": cfg.fingerprint(),
    }
    report.write(cfg.out, results, meta)  # report.md / attempts.jsonl per phase, to look into
    return results, outcomes


def reported(results: list[dict]) -> int:
    """Executed grasps the runner reported (all but simulator failures)."""
    return sum(a["cause"] != SIM_FAILURE for r in results for a in r["attempt_log"])


def finetune(model: Path, work: Path, epochs: int, seed: int) -> tuple[Path, dict, dict]:
    """``multigrasp outcomes export`` of the collection store, then ``multigrasp train --init``;
    the fine-tuned file, the export's meta and the fine-tune record (``<out>.json``)."""
    data, tuned = work / "examples", work / "finetuned.pt"
    # train --data reads every example file of the folder: drop a previous run's export
    for stale in example_files(data):
        stale.unlink()
    if cli.main(["outcomes", "export", "--url", store_url(work / "stores" / "train"), "--out", str(data)]):
        raise SystemExit("bench/outcomes_loop.py: outcomes export failed (see above)")
    export = json.loads((data / "examples.json").read_text())
    record_path = tuned.with_suffix(".json")
    if tuned.is_file() and record_path.is_file():
        record = json.loads(record_path.read_text())
        ft, opts = record.get("finetune", {}), record.get("finetune", {}).get("options", {})
        same = (
            ft.get("files") == [export["file"]],
            opts.get("epochs") == epochs,
            opts.get("seed") == seed,
            record.get("finetuned_from", {}).get("sha256") == file_sha256(model),
        )
        if all(same):
            print(
                f"reusing {tuned}: fine-tuned from {model} on the same export ({export['file']})",
                file=sys.stderr,
            )
            return tuned, export, record
    argv = [
        "train",
        "--init",
        str(model),
        "--data",
        str(data),
        "--out",
        str(tuned),
        "--epochs",
        str(epochs),
        "--seed",
        str(seed),
    ]
    if cli.main(argv):
        raise SystemExit("bench/outcomes_loop.py: fine-tuning failed (see above)")
    return tuned, export, json.loads(record_path.read_text())


def verdict(base_ci: list[float] | None, tuned_ci: list[float] | None) -> str:
    """Non-overlapping 95 % intervals: ``helped`` / ``hurt``; overlapping: ``within noise``."""
    if base_ci is None or tuned_ci is None:
        return "no data"
    if tuned_ci[0] > base_ci[1]:
        return "helped"
    if tuned_ci[1] < base_ci[0]:
        return "hurt"
    return "within noise"


def overall(verdicts: list[str]) -> str:
    """One word for the rates together: helped / hurt only if no rate says the opposite."""
    got = set(verdicts)
    if "helped" in got and "hurt" in got:
        return "mixed"
    return "helped" if "helped" in got else "hurt" if "hurt" in got else "within noise"


def row(results: list[dict], outcomes: dict, model: Path) -> dict:
    """One model's test figures: the clearing summary's rates and the store's calibration."""
    s = report.summarise(results)[SYSTEM]
    keys = (
        "trials",
        "success_rate",
        "success_ci",
        "successes",
        "attempts",
        "removal_rate",
        "removal_ci",
        "removed",
        "initial_objects",
        "attempts_per_trial",
        "types_executed",
        "types_succeeded",
        "failures_by_cause",
        "stop_reasons",
        "mean_service_latency_ms",
        "model",
    )
    a = outcomes["all"]
    return {k: s[k] for k in keys} | {
        "model_file": str(model),
        "brier": a["brier"],
        "mean_predicted": a["mean_predicted"],
        "outcomes_reported": a["executed"],
        "outcomes_succeeded": a["succeeded"],
        "store_consistent": a["executed"] == reported(results),
        "brier_by_type": {t: b["brier"] for t, b in outcomes["types"].items()},
        "outcome_summary": outcomes,
    }


def _ci(ci: list[float] | None) -> str:
    return f"[{ci[0]:.2f}, {ci[1]:.2f}]" if ci else "[—]"


def _num(v: float | None) -> str:
    return "—" if v is None else f"{v:.3f}"


def print_table(out: dict) -> None:
    print(
        "\n| model | trials | success rate [95 % CI] | removal rate [95 % CI] | Brier (served vs outcome) | "
        "outcomes |"
    )
    print("|---|---|---|---|---|---|")
    for name in ("base", "finetuned"):
        r = out[name]
        print(
            f"| {name} | {r['trials']} | {r['success_rate']:.3f} ({r['successes']}/{r['attempts']}) "
            f"{_ci(r['success_ci'])} | {r['removal_rate']:.3f} ({r['removed']}/{r['initial_objects']}) "
            f"{_ci(r['removal_ci'])} | {_num(r['brier'])} | {r['outcomes_reported']} |"
        )
    v = out["verdict"]
    print(
        f"\nfine-tuning on {out['collection']['outcomes_reported']} outcomes of {out['collection']['trials']} "
        f"training-split trial(s): success {v['success']}, removal {v['removal']} → {v['overall']}; "
        f"Brier {_num(out['base']['brier'])} → {_num(out['finetuned']['brier'])}"
    )
    if (
        not all(out[n]["store_consistent"] for n in ("base", "finetuned"))
        or not out["collection"]["store_consistent"]
    ):
        print(
            "warning: a store holds more or fewer outcomes than the finished trials executed "
            "(an interrupted trial reported some before it was rerun?)",
            file=sys.stderr,
        )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--train-trials", type=int, default=20, help="collection trials on training-split objects"
    )
    ap.add_argument("--train-seed", type=int, default=100, help="seed of the collection trials' scenes")
    ap.add_argument("--test-trials", type=int, default=10, help="test trials per seed and model")
    ap.add_argument(
        "--seeds", default="0,1", help="comma-separated seeds of the test trials (same for both models)"
    )
    ap.add_argument("--model", default="models/default.pt", help="the base model")
    ap.add_argument("--epochs", type=int, default=10, help="fine-tuning epochs (train --init's default)")
    ap.add_argument("--finetune-seed", type=int, default=0)
    ap.add_argument("--k", type=int, default=400, help="candidates in the first generation round")
    ap.add_argument("--workers", type=int, default=1, help="trials in parallel processes")
    ap.add_argument(
        "--work", help="folder for runs, stores and the fine-tuned model (default: a new temp folder)"
    )
    ap.add_argument(
        "--smoke",
        action="store_true",
        help="2 collection + 1 test trial (first seed), 1 large + 2 pile objects, ≤ 15 attempts, 1 epoch",
    )
    ap.add_argument("--out", default=str(RESULTS))
    args = ap.parse_args()
    seeds = [int(v) for v in args.seeds.split(",") if v.strip()]
    model = Path(args.model)
    if not model.is_file():
        print(f"bench/outcomes_loop.py: --model {model} does not exist", file=sys.stderr)
        return 2
    scene = {"n_large": 3, "n_pile": 10, "max_attempts": 60}
    if args.smoke:
        args.train_trials, args.test_trials, args.epochs, seeds = 2, 1, 1, seeds[:1]
        scene = {"n_large": 1, "n_pile": 2, "max_attempts": 15}
    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="outcomes-loop-"))
    work.mkdir(parents=True, exist_ok=True)
    print(f"work folder: {work}", file=sys.stderr)
    t0 = time.perf_counter()

    def config(out: str, trials: int, seed: int, split: str = "test") -> ClearConfig:
        return ClearConfig(
            urls={},
            out=str(work / out),
            systems=[SYSTEM],
            trials=trials,
            seed=seed,
            k=args.k,
            workers=args.workers,
            report_outcomes=True,
            split=split,
            **scene,
        )

    # 1. collect outcomes on training-split objects
    collect_cfg = config("train", args.train_trials, args.train_seed, split="train")
    collected, collect_outcomes = clear("train", model, work, collect_cfg, [args.train_seed])
    check_split(collected, "train")
    t_collect = time.perf_counter()
    # 2. export and fine-tune
    tuned, export, record = finetune(model, work, args.epochs, args.finetune_seed)
    t_tune = time.perf_counter()
    # 3. the standard trials on test-split objects, base and fine-tuned, same seeds
    runs = {}
    for name, path in (("base", model), ("finetuned", tuned)):
        cfg = config(f"test-{name}", args.test_trials, seeds[0])
        results, outcomes = clear(name, path, work, cfg, seeds)
        check_split(results, "test")
        runs[name] = row(results, outcomes, path)
    wall = time.perf_counter() - t0

    verdicts = {
        m: verdict(runs["base"][f"{m}_ci"], runs["finetuned"][f"{m}_ci"]) for m in ("success", "removal")
    }
    c = report.summarise(collected)[SYSTEM]
    ft = record["finetune"]
    out = {
        "note": (
            "outcomes of clearing trials on training-split objects, reported through the SDK "
            "to a live service, exported and fine-tuned on; then the standard clearing trials on test-split "
            "objects with the base and the fine-tuned model (same seeds, same scenes). Rates with Wilson 95 % "
            "intervals (removal pooled over trials); verdict per rate: helped / hurt when the intervals do "
            "not overlap, else within noise. Brier: the served probability of each executed grasp's type "
            "against its outcome, from each model's own outcome store (GET /outcomes/summary)."
            + (" SMOKE RUN: not a figure." if args.smoke else "")
        ),
        "smoke": args.smoke,
        "verdict": verdicts | {"overall": overall(list(verdicts.values()))},
        "base": runs["base"],
        "finetuned": runs["finetuned"],
        "brier": {"base": runs["base"]["brier"], "finetuned": runs["finetuned"]["brier"]},
        "collection": {
            "trials": len(collected),
            "seed": args.train_seed,
            "split": "train",
            "success_rate": c["success_rate"],
            "success_ci": c["success_ci"],
            "removal_rate": c["removal_rate"],
            "removal_ci": c["removal_ci"],
            "attempts": c["attempts"],
            "outcomes_reported": collect_outcomes["all"]["executed"],
            "store_consistent": collect_outcomes["all"]["executed"] == reported(collected),
            "brier": collect_outcomes["all"]["brier"],
            "export": {k: export.get(k) for k in ("file", "examples", "requests", "per_type", "skipped")},
        },
        "finetune": {
            "init": str(model),
            "out": str(tuned),
            "epochs": args.epochs,
            "seed": args.finetune_seed,
            "options": ft.get("options"),
            "train_examples": ft.get("train_examples"),
            "holdout_examples": ft.get("holdout_examples"),
            "holdout": ft.get(
                "holdout"
            ),  # base vs tuned on held-out *collection* requests (train --init's own)
        },
        "test": {
            "split": "test",
            "seeds": seeds,
            "trials_per_seed": args.test_trials,
            "trials": args.test_trials * len(seeds),
            "system": SYSTEM,
            "k": args.k,
            **scene,
        },
        "wall_s": round(wall, 1),
        "phases_s": {
            "collect": round(t_collect - t0, 1),
            "finetune": round(t_tune - t_collect, 1),
            "test": round(wall - (t_tune - t0), 1),
        },
        "workers": args.workers,
        "work": str(work),
        "machine": {
            "cpu": cpu_name(),
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "python": platform.python_version(),
            "loadavg": list(os.getloadavg()),
        },
    }
    print_table(out)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"\nwrote {args.out} ({wall:.0f} s; runs, stores and the fine-tuned model in {work})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
