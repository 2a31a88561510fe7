"""``models/README.md``: the model card, rendered from the model files' own cards.

Why generated: the figures in the README must be the ones stored in the shipped files
(their ``metrics``), not numbers copied by hand that drift when a model is retrained.

    python -m multigrasp.train.modelcard models/default.pt models/2type.pt ... --out models/README.md \
        [--notes notes.md] [--bench bench/results/score.json]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from ..network import read_model_file
from .evaluate import markdown_table

GOAL_ACC, GOAL_AUC = 0.83, 0.85
# An AUC from fewer examples of a class than this is too noisy to judge (the power types' 18–22
# failures among ~220 test labels: standard error ≈ 0.045): reported, but not judged against the goal.
MIN_CLASS = 30


def _f(v) -> str:
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.3f}"


def model_section(path: Path) -> tuple[str, dict]:
    _, card = read_model_file(path)
    size_kb = path.stat().st_size / 1024
    tr = card.get("training", {})
    lines = [
        f"### `{path.name}` — {', '.join(card['type_names'])}",
        "",
        (
            f"- architecture: `{card['config']['name']}` {card['arch'].upper()}, {card['params']:,} parameters, "
            f"input {card['n_points']} points, crop box {card['crop_box']}"
        ),
        (
            f"- file: {size_kb:.0f} KiB, weights stored {card['weight_dtype']}; format v{card['format_version']}, "
            f"multigrasp {card['version']}, created {card.get('created')}"
        ),
        (
            f"- gripper `{card['gripper_name']}` (spec hash `{card['gripper_hash']}`); training data hash "
            f"`{card['dataset_hash']}`"
        ),
        (
            f"- training: {card.get('trained_epochs')} epochs (best epoch {card.get('best_epoch')}, stopped by "
            f"{card.get('stop_reason')}), {card.get('steps')} Adam steps, lr {tr.get('lr')}, batch {tr.get('batch_size')}, "
            f"jitter {tr.get('jitter_m')} m, seed {tr.get('seed')}, device {tr.get('device')}"
        )
        if card["arch"] != "ensemble"
        else (
            f"- training (each member, `multigrasp train`, then `multigrasp ensemble`): up to "
            f"{card.get('trained_epochs')} epochs with early stop, lr {tr.get('lr')}, batch {tr.get('batch_size')}, "
            f"jitter {tr.get('jitter_m')} m, mirror {tr.get('mirror')}, device {tr.get('device')}"
        ),
    ]
    if card["arch"] == "ensemble":
        members = card.get("ensemble_of", [])
        lines.append(
            f"- ensemble of {card.get('members')} COMBINED networks (probabilities averaged), trained alike with seeds "
            + ", ".join(str(m.get("seed")) for m in members)
            + "; each member alone on its test split: "
            + "; ".join(
                f"seed {m.get('seed')}: avg acc {_f(v.get('avg_acc'))}, avg AUC {_f(v.get('avg_auc'))} ({kind})"
                for m in members
                for kind, v in m.get("metrics", {}).items()
            )
        )
    if card.get("inference", {}).get("mirror_average"):
        lines.append(
            "- inference: each crop scored as it is and y-mirrored, probabilities averaged "
            "(the hand is symmetric about its x–z plane); the members' own figures above include it"
        )
    split = card.get("split") or {}
    if split:
        lines.append(
            f"- split: {split.get('kind')} — {split.get('n_train')} train / {split.get('n_val')} validation / "
            f"{split.get('n_test')} test candidates ({split.get('source')}"
            + (f"; test objects: {', '.join(split['test_objects'])}" if split.get("test_objects") else "")
            + ")"
        )
    for kind, m in card.get("metrics", {}).items():
        lines += [
            "",
            f"Test metrics, {kind} split:",
            "",
            markdown_table([(path.stem, m)], list(m["types"])),
            "",
        ]
        minority = {t: round(min(v["pos_rate"], 1 - v["pos_rate"]) * v["n"]) for t, v in m["types"].items()}
        measured = {t: v["auc"] for t, v in m["types"].items() if minority[t] >= MIN_CLASS}
        unmeasured = [t for t in m["types"] if t not in measured]
        aucs = list(measured.values())
        ok_acc = m["avg_acc"] >= GOAL_ACC
        ok_auc = bool(aucs) and all(a is not None and not math.isnan(a) and a >= GOAL_AUC for a in aucs)
        lines.append(
            f"Goal (object split): avg accuracy ≥ {GOAL_ACC} — {'met' if ok_acc else 'NOT met'} "
            f"({_f(m['avg_acc'])}); every type's AUC ≥ {GOAL_AUC} — {'met' if ok_auc else 'NOT met'} "
            f"(min {_f(min((a for a in aucs if a is not None), default=float('nan')))} over the types with "
            f"≥ {MIN_CLASS} test labels of each class"
            + (
                f"; not measurable here: {', '.join(f'{t} ({minority[t]} of its rarer class)' for t in unmeasured)}"
                if unmeasured
                else ""
            )
            + ")."
        )
    return "\n".join(lines), card


def render(models: list[Path], notes: str = "", bench: Path | None = None) -> str:
    parts = [
        "# Shipped models (model card)",
        "",
        "Generated by `python -m multigrasp.train.modelcard` from the cards stored inside the model files;",
        "`models/<name>.json` holds the same figures. Every file is refused on load by a service whose gripper",
        "spec hash, grasp-type names or input size differ from the card's.",
        "",
    ]
    if notes:
        parts += [notes.strip(), ""]
    parts += ["## Models", ""]
    for p in models:
        section, _ = model_section(p)
        parts += [section, ""]
    if bench and bench.is_file():
        b = json.loads(bench.read_text())
        parts += [
            "## Score-stage speed (`bench/score.py`)",
            "",
            (
                f"Machine: {b['machine']['cpu']}, {b['machine']['threads']} threads, AMX {b['machine']['amx']}; "
                f"fp32 matmul peak measured in the same run {b['peak_fp32_gflops']:.0f} GFLOP/s "
                f"(after: {b['peak_fp32_gflops_after']:.0f}; one thread {b.get('peak_fp32_gflops_1thread', 0):.0f}), "
                f"bf16 {b['peak_bf16_gflops']:.1f} GFLOP/s; load average {b['machine'].get('load_avg', ['?'])[0]} "
                "(other jobs shared the 2 cores: CPU ms is the load-robust figure)."
            ),
            "",
            "| config | dtype | params | input pts | crops | median wall ms | CPU ms | GFLOP | GFLOP/CPU-s | of 1-core peak |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in b["rows"]:
            parts.append(
                f"| {r['config']} | {r['dtype']} | {r['params']:,} | {r['n_points']} | {r['k']} | "
                f"{r['median_ms']:.0f} | {r.get('cpu_ms', float('nan')):.0f} | {r['gflop']:.2f} | "
                f"{r.get('gflops_per_cpu_s', float('nan')):.1f} | "
                f"{r.get('gflops_per_cpu_s', float('nan')) / b.get('peak_fp32_gflops_1thread', float('nan')):.0%} |"
            )
        parts.append("")
    return "\n".join(parts)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="+", type=Path)
    ap.add_argument("--out", type=Path, default=Path("models/README.md"))
    ap.add_argument("--notes", type=Path, help="markdown inserted before the per-model sections")
    ap.add_argument("--bench", type=Path, default=Path("bench/results/score.json"))
    args = ap.parse_args(argv)
    notes = args.notes.read_text() if args.notes else ""
    args.out.write_text(render(args.models, notes, args.bench))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
