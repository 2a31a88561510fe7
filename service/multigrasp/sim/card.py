"""The dataset card: figures over a shard directory (``data/dataset.json``) and the Markdown
page that presents them (``data/README.md``), written by ``multigrasp datagen --card``.

Why apart from :mod:`multigrasp.sim.datagen`: the card only reads finished shards (through
:mod:`multigrasp.shards`) and renders text; it shares nothing with making them but the
settings it reports.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from multigrasp.atomic import write_json, write_text
from multigrasp.errors import InputError
from multigrasp.gripper import DEFAULT_GRIPPER
from multigrasp.shards import list_shards, load_shard, off_support_samples

# the object's highest observed point above the support, as the clearing report bins it (m)
TOP_HEIGHT_BINS = {
    "< 1.5 cm": (-np.inf, 0.015),
    "1.5–3 cm": (0.015, 0.03),
    "3–6 cm": (0.03, 0.06),
    "> 6 cm": (0.06, np.inf),
}


def sample_tops(points: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """(S,) each sample's highest stored point above the support plane z = 0 (NaN: no points).
    Why: how high an object stands decides whether the fingertips reach under its top without
    touching the table, so the card reports positive rates by it."""
    out = np.full(len(offsets) - 1, np.nan)
    for s in range(len(out)):
        if offsets[s + 1] > offsets[s]:
            out[s] = float(points[offsets[s] : offsets[s + 1], 2].max())
    return out


def dataset_card(shard_dir: str | Path) -> dict:
    """Figures over every shard in ``shard_dir`` (each validated; a bad one is an error
    naming the file)."""
    from multigrasp.sim.objects import SIZE_CLASSES, get_model, load_split  # the [sim] extra's data

    paths = list(list_shards(Path(shard_dir)).values())
    if not paths:
        raise InputError(f"no shards (shard-*.npz) in {shard_dir}", field="shards")

    labels, collided, oids, n_samples, attempts, metas = [], [], [], 0, 0, []
    off_samples, off_cands, off_shards, sizes, tops = 0, [], 0, [], []
    extents: dict[str, float] = {}
    for path in paths:
        d = load_shard(path)
        ext = np.array(
            [extents.setdefault(str(o), float(get_model(str(o)).extent.max())) for o in d["object_id"]]
        )
        sizes.append((ext * d["object_scale"])[d["cand_sample"]])
        tops.append(sample_tops(d["points"], d["point_offsets"])[d["cand_sample"]])
        off = off_support_samples(d["points"], d["point_offsets"])
        off_samples += int(off.sum())
        off_cands.append(off[d["cand_sample"]])
        off_shards += int(off.any())
        labels.append(d["labels"])
        collided.append(d["cand_collided"] if "cand_collided" in d else np.zeros(d["labels"].shape, bool))
        oids.extend(d["object_id"][d["cand_sample"]].tolist())
        n_samples += len(d["object_id"])
        attempts += int(d["meta_dict"].get("attempts", 0))
        metas.append(d["meta_dict"])
    L, C = np.concatenate(labels), np.concatenate(collided)
    names = metas[0]["type_names"]
    off_c = np.concatenate(off_cands)
    # the figures below are over the usable candidates: an object that fell through the plane
    # (older shards hold such samples: docs/decisions.md, "Dataset card") was not grasped
    # off a support, and training drops it (multigrasp.train.dataset.off_support_samples)
    L, C = L[~off_c], C[~off_c]
    size = np.concatenate(sizes)[~off_c]
    top = np.concatenate(tops)[~off_c]
    oids = [o for o, bad in zip(oids, off_c) if not bad]
    split = load_split()
    test = set(split["test"])
    objs = set(oids)
    valid = L >= 0
    pos = {
        n: float(((L[:, i] == 1) & valid[:, i]).sum() / max(1, valid[:, i].sum()))
        for i, n in enumerate(names)
    }
    simulated = ~C
    pos_sim = {
        n: float(((L[:, i] == 1) & simulated[:, i]).sum() / max(1, simulated[:, i].sum()))
        for i, n in enumerate(names)
    }
    rows_ok = valid.all(1)
    disagree = float((L[rows_ok].min(1) != L[rows_ok].max(1)).mean()) if rows_ok.any() else 0.0
    strict = rows_ok & ~C.any(1)

    def rates(rows: np.ndarray) -> dict[str, float | None]:
        ok = valid & rows[:, None]
        return {
            n: (float((L[ok[:, i], i] == 1).mean()) if ok[:, i].any() else None) for i, n in enumerate(names)
        }

    by_size = {}
    for cls, (lo, hi) in SIZE_CLASSES.items():
        rows = (size > lo - 1e-6) & (size <= hi + 1e-6)
        by_size[cls] = {"candidates": int(rows.sum()), "positive_rate": rates(rows)}
    by_top = {}
    for name, (lo, hi) in TOP_HEIGHT_BINS.items():
        rows = (top >= lo) & (top < hi)
        by_top[name] = {"candidates": int(rows.sum()), "positive_rate": rates(rows)}
    return {
        "shards": len(paths),
        "samples": n_samples,
        "candidates": len(L),
        "usable_attempts": int((~C).sum()),
        "off_support_samples": off_samples,
        "off_support_candidates": int(off_c.sum()),
        "shards_with_off_support_samples": off_shards,
        "attempts": attempts,
        "simulator_failures": int((L == -1).sum()),
        "collided_before_execution": {n: int(C[:, i].sum()) for i, n in enumerate(names)},
        "train_objects": len(objs - test),
        "test_objects": len(objs & test),
        "train_candidates": int(sum(o not in test for o in oids)),
        "test_candidates": int(sum(o in test for o in oids)),
        "positive_rate": pos,
        "positive_rate_simulated": pos_sim,
        # the paper's rates are over candidates at which no type collides: the same subset here
        "positive_rate_strict": rates(strict),
        "by_object_size": by_size,
        "by_top_height": by_top,
        "type_disagreement": disagree,
        "strict_candidates": int(strict.sum()),
        "type_disagreement_strict": float((L[strict].min(1) != L[strict].max(1)).mean())
        if strict.any()
        else None,
        "paper_positive_rate": dict(zip(names, [0.79, 0.43, 0.81, 0.73, 0.58])) if len(names) == 5 else None,
        "gripper_hash": metas[0]["gripper_hash"],
        "seed": metas[0]["seed"],
        "sim": metas[0]["sim"],
        "code_versions": sorted({m["code_version"] for m in metas}),
        "config": metas[0].get("config", {}),
        "shard_bytes": int(sum(p.stat().st_size for p in paths)),
    }


def write_card(
    shard_dir: str | Path,
    json_path: str | Path,
    readme_path: str | Path | None = None,
    strength_path: str | Path | None = None,
) -> dict:
    """:func:`dataset_card` of ``shard_dir`` to ``json_path`` and, given ``readme_path``, as
    Markdown there (both written atomically); returns the card. ``strength_path``: the
    results of ``bench/hand_strength.py``, shown when measured on this dataset's hand."""
    card = dataset_card(shard_dir)
    previous = Path(shard_dir).parent / "previous-dataset.json"  # the figures of the dataset it replaced
    if previous.is_file():
        card["previous_dataset"] = json.loads(previous.read_text())
    write_json(json_path, card, indent=2)
    if readme_path:
        strength = None
        if strength_path is not None and Path(strength_path).is_file():
            strength = json.loads(Path(strength_path).read_text())
        write_text(readme_path, _readme(card, shard_dir, strength))
    return card


def _readme(card: dict, shard_dir, strength: dict | None = None) -> str:
    def pct(v: float | None) -> str:
        return "–" if v is None else f"{v:.1%}"

    strict = card.get("positive_rate_strict", {})
    rows = "\n".join(
        f"| {n} | {card['positive_rate'][n]:.1%} | {pct(strict.get(n))} | {card['positive_rate_simulated'][n]:.1%} | "
        f"{card['collided_before_execution'][n]} | {(card['paper_positive_rate'] or {}).get(n, float('nan')):.0%} |"
        for n in card["positive_rate"]
    )
    size_rows = "\n".join(
        f"| {cls} | {v['candidates']} | "
        + " | ".join(pct(v["positive_rate"][n]) for n in card["positive_rate"])
        + " |"
        for cls, v in card.get("by_object_size", {}).items()
    )
    size_head = " | ".join(card["positive_rate"])
    top_rows = "\n".join(
        f"| {name} | {v['candidates']} | "
        + " | ".join(pct(v["positive_rate"][n]) for n in card["positive_rate"])
        + " |"
        for name, v in card.get("by_top_height", {}).items()
    )
    return f"""# multigrasp grasp dataset (simulated labels)

Generated by `multigrasp datagen` (`multigrasp.sim`); this card by `multigrasp datagen --card`
from the shards in `{shard_dir}` — do not edit it by hand.

| figure | value |
|---|---|
| shards | {card["shards"]} |
| samples (object pose + view pair, with ≥ 1 kept candidate) | {card["samples"]} |
| candidates (usable: object resting on the support) | {card["candidates"]} |
| left out: samples / candidates whose object had fallen through the plane (see below) | {card["off_support_samples"]} / {card["off_support_candidates"]} |
| simulated grasp attempts (all / on usable candidates) | {card["attempts"]} / {card["usable_attempts"]} |
| simulator failures (label −1) | {card["simulator_failures"]} |
| training objects / test objects | {card["train_objects"]} / {card["test_objects"]} |
| candidates on training / test objects | {card["train_candidates"]} / {card["test_candidates"]} |
| type disagreement (candidates whose n labels are not all equal) | {card["type_disagreement"]:.1%} |
| candidates passing the paper's strict rule (no type collides) | {card["strict_candidates"]} |

| type | positive rate (all usable candidates) | over the paper's subset (no type collides) | among simulated attempts | collided before execution (labelled 0) | paper (its subset) |
|---|---|---|---|---|---|
{rows}

Positive rate by object size (largest extent: small 2–6 cm, medium 6–15 cm, large 15–30 cm),
over all usable candidates:

| size | candidates | {size_head} |
|---|---|{"---|" * len(card["positive_rate"])}
{size_rows}

Positive rate by how high the object stands (its highest observed point above the support):

| top height | candidates | {size_head} |
|---|---|{"---|" * len(card["positive_rate"])}
{top_rows}
{_strength_note(card, strength)}{_previous_note(card)}
## How it was made
Each sample: one object from the `pybullet_data` catalogue (`multigrasp.sim.objects`: the
procedurally generated `random_urdfs` plus named household-like models and primitives),
rescaled to small (2–6 cm) / medium (6–15 cm) / large (15–30 cm), mass = convex-part volume ×
a log-uniform density of 150–1200 kg/m³, dropped on a plane (half the time starting upright{_flat_note(card)})
and left to settle. Two 640×480 depth views 54° apart in azimuth (EGL renderer), with axial,
lateral and dropout noise, merged by `multigrasp.cloud.assemble` with the table plane
removed (3 mm voxels); `multigrasp.gen.generate` proposes 100 candidates{_placement_note(card)}; up to 8 are kept
where at least one type's open hand is collision-free on its approach (the others are
labelled 0 and flagged in `cand_collided`); each collision-free type is executed in PyBullet
(under-actuated close, support plane removed, hold): 1 held, 0 dropped, −1 simulator failure.
Physics: dt {card["sim"]["dt"]:.5f} s, {card["sim"]["solver_iterations"]} solver iterations{_trial_note(card)}.
Object split: `service/multigrasp/sim/object_split.json` (fixed, by object id).

{_defect_note(card)}Shard format: ARCHITECTURE.md "Dataset shards" (+ `cand_collided`). Seed {card["seed"]},
gripper spec hash {card["gripper_hash"]}, code {", ".join(card["code_versions"])}.
Shards take {card["shard_bytes"] / 1e6:.1f} MB. Reproduce/extend (resumes; shard i is a pure function
of the seed, the settings and i, whichever worker makes it; on another CPU ~1 % of the labels,
marginal grasps, can come out differently — `multigrasp.sim.datagen`'s docstring):

    {_command(card, shard_dir)}
"""


def _flat_note(card: dict) -> str:
    share = card.get("config", {}).get("flat_fraction", 0.0)
    return f", {share:.0%} of the time lying flat" if share else ""


def _placement_note(card: dict) -> str:
    if not card.get("config", {}).get("placement", False):
        return " at the paper's fixed palm offsets"
    return (
        ", each type's palm placed along the approach as the service places it (`multigrasp.placement`: "
        "backed off where the closing hand would meet the table; the stored frames are the placed ones)"
    )


def _previous_note(card: dict) -> str:
    """The figures of the dataset this one replaced (another hand), kept for comparison."""
    prev = card.get("previous_dataset")
    if not prev:
        return ""
    small_now = card.get("by_object_size", {}).get("small", {})
    now = (small_now.get("positive_rate") or {}).get("pincher")
    names = list(card["positive_rate"])

    def rates(d: dict) -> str:
        return " / ".join(f"{d[n]:.1%}" if d.get(n) is not None else "–" for n in names)

    return f"""
Against the dataset it replaced ({prev["what"]}; gripper spec hash `{prev["gripper_hash"]}`,
{prev["shards"]} shards, {prev["candidates"]} candidates, {prev["attempts"]} attempts):

| figure | before | now |
|---|---|---|
| pincher positive rate on small objects (≤ 6 cm) | {prev["small_object_pincher"]["positive_rate"]:.1%} ({prev["small_object_pincher"]["candidates"]} candidates) | {"–" if now is None else f"{now:.1%}"} ({small_now.get("candidates", 0)} candidates) |
| positive rates, all usable candidates ({", ".join(names)}) | {rates(prev["positive_rate"])} | {rates(card["positive_rate"])} |
| positive rates over the paper's subset | {rates(prev["positive_rate_strict"])} | {rates(card.get("positive_rate_strict", {}))} |
{_previous_rows(card, prev)}"""


def _previous_rows(card: dict, prev: dict) -> str:
    """The comparison rows only some previous datasets have figures for: how often every type
    collides (a hand change), and the candidates by their object's starting top height."""
    rows = []
    if "every_type_collides" in prev:
        before, now = prev["every_type_collides"]["before"], prev["every_type_collides"]["now"]
        rows.append(
            f"| candidates at which every type collides (`bench/hand_reach.py`) | {before:.1%} | {now:.1%} |"
        )
    for bin_name, n in (prev.get("by_top_height_candidates") or {}).items():
        now_n = card.get("by_top_height", {}).get(bin_name, {}).get("candidates", 0)
        rows.append(f"| candidates whose object's top is {bin_name} above the table | {n} | {now_n} |")
    return "".join(row + "\n" for row in rows)


def _strength_note(card: dict, res: dict | None) -> str:
    """The heaviest test cylinder each type holds (bench/hand_strength.py's ``res``), if
    measured on this dataset's hand."""
    if res is None or res.get("gripper_hash") != card["gripper_hash"]:
        return ""
    rows = "\n".join(
        f"| {t} | {v['heaviest_held_kg']} | {v['first_dropped_kg'] or 'none dropped'} |"
        for t, v in res["types"].items()
    )
    return f"""
Heaviest test cylinder held ({res["setup"]}; `bench/hand_strength.py`, whatever the simulator says):

| type | heaviest held (kg) | lightest dropped (kg) |
|---|---|---|
{rows}
"""


def _trial_note(card: dict) -> str:
    from multigrasp.sim.world import TRIALS  # PyBullet

    names = [name for name, make in TRIALS.items() if make().as_dict() == card.get("sim")]
    note = f", trial `{names[0]}` (`multigrasp.sim.world.TRIALS`)" if names else ""
    if card.get("sim", {}).get("solver_iterations", 0) < 300:
        note += (
            ". **These labels are not converged:** measured on fixed trial sets, this trial agrees "
            "with the 300-iteration converged one on only ~90 % of attempts "
            "(bench/results/sim_convergence.json); a dataset made with the default trial supersedes this one"
        )
    return note


def _defect_note(card: dict) -> str:
    if not card["off_support_samples"]:
        return ""
    return f"""**Known defect in the older shards.** In shards made before the fix in
`GraspWorld.set_object`, every other object fell through the support plane while settling (PyBullet reused a removed body's id together with the plane
collision pairs the previous attempt had disabled) and was rendered and "grasped" in free fall
~9 m below the table. {card["shards_with_off_support_samples"]} shards hold such samples; they are
counted above but left out of every other figure, and training drops them
(`multigrasp.train.dataset.off_support_samples`: cloud median below the plane). Shards made
since hold none. Regenerating those shards (delete them and rerun the command below) would give clean ones.

"""


def _command(card: dict, shard_dir) -> str:
    c = card.get("config", {})
    from multigrasp.sim.world import TRIALS  # PyBullet

    flags = [f"--seed {card['seed']}"]
    trial = [name for name, make in TRIALS.items() if make().as_dict() == card.get("sim")]
    if trial and trial[0] != "fast":
        flags.append(f"--trial {trial[0]}")
    for key, default in (
        ("candidates_per_shard", 64),
        ("max_samples_per_shard", 60),
        ("max_points", 3000),
        ("objects", "all"),
        ("gripper", DEFAULT_GRIPPER),
    ):
        if key in c and c[key] != default:
            flags.append(f"--{key.replace('_', '-')} {c[key]}")
    return f"multigrasp datagen --out {shard_dir} --workers N --shards M {' '.join(flags)}"


__all__ = ["dataset_card", "write_card"]
