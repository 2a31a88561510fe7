"""Benchmark: the table visible to EVAL. Two compact networks trained alike on the same shards —
one on today's table-free crops, one whose crops hold the support plane's points as the service
crops them for such a model (``NetConfig.table_in_crop``; for training the points are
synthesized from the plane and each sample's cameras: ``multigrasp.train.table_synth``) — then
compared on the object split's test candidates.

    nice -n 10 .venv/bin/python bench/table_in_crop.py [--data data/shards] [--shards 80]
        [--epochs 12] [--seeds 0] [--agreement-scenes 6]

Reports per grasp type accuracy and ROC-AUC both ways, and the rows the table matters for:
candidates on objects whose top is below 3 cm (``multigrasp.sim.card``'s height bins), and
fingertip (candidate, type) pairs whose closing sweep passes within 1 cm of the table (the
sweep's lowest hull vertex, ``GripperSpec.closing_hull``, at the stored frame). Differences come
with a paired bootstrap interval over the test clouds. The data is a fixed list: the first
``--shards`` files of ``--data`` (a datagen job may still be appending), linked into the run
folder and recorded with their content hash. Models and crops go under ``--work`` (git-ignored
``runs/``), never ``models/``.

It also checks that the synthesized points are what the service would crop: PyBullet renders of
boxes on the table (the simulator's cameras and noise), assembled as the service does
(``SceneCloud.table_points``) beside ``synthesize_table`` on the same cloud and cameras — point
density near the candidates and the share of either set's points with no counterpart within
4.5 mm in the other (the shadow's shape).

Prints tables and writes ``bench/results/table_in_crop.json`` (CPU model recorded).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

ROOT = Path(__file__).resolve().parent.parent
OUT = Path(__file__).parent / "results" / "table_in_crop.json"
VARIANTS = {"table_free": False, "table_in_crop": True}
FINGERTIP = ("wide_precision", "basic_precision", "pincher")
LOW_TOP_M = 0.03
NEAR_TABLE_M = 0.01
BOOTSTRAP = 1000


def fixed_shards(data: Path, n: int, work: Path) -> tuple[Path, list[Path]]:
    """(a folder holding links to the first ``n`` shards of ``data``, those shards)."""
    from multigrasp.shards import list_shards

    shards = list(list_shards(data).values())[:n]
    if len(shards) < n:
        sys.exit(f"{data} holds {len(shards)} shards, fewer than --shards {n}")
    folder = work / f"shards-{n}"
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.npz"):
        old.unlink()
    for p in shards:
        (folder / p.name).symlink_to(p.resolve())
    return folder, shards


def train_one(variant: str, seed: int, folder: str, work: str, epochs: int, gripper: str) -> dict:
    """Train one variant in this (child) process; returns its card's summary and wall time."""
    from multigrasp.network.io import read_model_file
    from multigrasp.train.dataset import data_hash, shard_paths
    from multigrasp.train.table_synth import VERSION
    from multigrasp.train.trainer import TrainOptions, train

    t0 = time.perf_counter()
    out = Path(work) / f"{variant}-s{seed}.pt"
    synth = VERSION if VARIANTS[variant] else None
    if out.is_file():  # a finished model of exactly this run (data, epochs, crops) is not trained again
        card = read_model_file(out)[1]
        same = card["dataset_hash"] == data_hash(shard_paths(folder)) and card["trained_epochs"] == epochs
        if same and card["config"]["table_in_crop"] is VARIANTS[variant] and card.get("table_synth") == synth:
            return {
                "model": str(out),
                "minutes": None,
                "reused": True,
                **{k: card[k] for k in ("best_epoch", "history")},
            }
    opts = TrainOptions(
        config="compact",
        split="object",
        seed=seed,
        data=folder,
        out=str(out),
        epochs=epochs,
        patience=epochs + 1,  # same epochs for both: no early stop
        threads=1,
        resume=False,
        progress=False,
        gripper=gripper,
        table_in_crop=VARIANTS[variant],
        cache_dir=str(Path(work) / "cache"),
        extra={"table_synth": synth},  # which synthesized table points the crops held
    )
    card = train(opts)
    return {
        "model": opts.out,
        "minutes": (time.perf_counter() - t0) / 60,
        "best_epoch": card["best_epoch"],
        "history": card["history"],
    }


def row_features(shards: list[Path], ds, spec) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per dataset row: (the cloud's top height above the table, m; the lowest point of each
    type's closing sweep above the table, rows × types, m; the candidate's position and
    rotation). Rows are rebuilt from the shards in
    the dataset's order (labelled candidates of resting samples) and checked against its labels."""
    from multigrasp.shards import SUPPORT_PLANE, load_shard, off_support_samples
    from multigrasp.sim.card import sample_tops

    n = np.asarray(SUPPORT_PLANE[:3])
    tops, clear, labels, frames = [], [], [], []
    for p in shards:
        d = load_shard(p)
        lab = d["labels"].copy()
        lab[d["cand_collided"].astype(bool)] = -1
        pts, off = d["points"].astype(np.float64), d["point_offsets"]
        keep = (lab >= 0).any(1) & ~off_support_samples(pts, off)[d["cand_sample"]]
        top = sample_tops(pts, off)  # the dataset card's height
        pos, rot = d["cand_positions"][keep].astype(np.float64), d["cand_rotations"][keep].astype(np.float64)
        rn = rot.transpose(0, 2, 1) @ n
        clear.append(
            np.stack([pos @ n + (rn @ spec.closing_hull(t).T).min(1) for t in range(spec.n_types)], axis=1)
        )
        frames.append((pos, rot))
        tops.append(top[d["cand_sample"][keep]])
        labels.append(lab[keep])
    if not np.array_equal(np.concatenate(labels), ds.labels):
        sys.exit("the rebuilt rows do not match the dataset's: the crop code keeps other candidates")
    pos = np.concatenate([f[0] for f in frames])
    rot = np.concatenate([f[1] for f in frames])
    return np.concatenate(tops), np.concatenate(clear), pos, rot


def table_share(crops: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
    """(rows,) the share of each crop's points on the table: below 5 mm in the world (the
    object's stored points all lie above the 8 mm table threshold)."""
    world_z = pos[:, None, 2] + np.einsum("kj,knj->kn", rot[:, 2, :], crops.astype(np.float64))
    return (world_z < 0.005).mean(axis=1)


def paired_interval(p_a, p_b, y, groups, rng) -> dict:
    """Accuracy and AUC of b minus a, with a 95 % bootstrap interval over ``groups`` (clouds)."""
    from multigrasp.train.evaluate import type_metrics

    def diff(idx):
        a, b = type_metrics(p_a[idx], y[idx]), type_metrics(p_b[idx], y[idx])
        return b["acc"] - a["acc"], b["auc"] - a["auc"]

    ok = y >= 0
    if ok.sum() < 2:
        return {"n": int(ok.sum())}
    uniq = np.unique(groups[ok])
    members = {g: np.nonzero(ok & (groups == g))[0] for g in uniq}
    point = diff(np.nonzero(ok)[0])
    draws = []
    for _ in range(BOOTSTRAP):
        pick = rng.choice(uniq, len(uniq), replace=True)
        draws.append(diff(np.concatenate([members[g] for g in pick])))
    draws = np.array(draws)
    ci = lambda j: [float(np.nanpercentile(draws[:, j], 2.5)), float(np.nanpercentile(draws[:, j], 97.5))]
    return {
        "n": int(ok.sum()),
        "acc_diff": point[0],
        "acc_ci95": ci(0),
        "auc_diff": point[1],
        "auc_ci95": ci(1),
    }


def compare(probs: dict, ds, test: np.ndarray, tops, clear, rng) -> dict:
    """Per-type metrics of each variant and the paired differences on the whole test set, the
    low-top subset and the near-table fingertip pairs."""
    from multigrasp.train.evaluate import metrics_table

    names = ds.type_names
    y = ds.labels[test]
    groups = ds.sample[test]
    subsets = {"all": np.ones(len(test), bool), "top_below_3cm": tops[test] < LOW_TOP_M}
    out = {}
    for name, rows in subsets.items():
        out[name] = {
            "n": int(rows.sum()),
            **{v: metrics_table(probs[v][rows], y[rows], names) for v in probs},
            "difference": {
                t: paired_interval(
                    probs["table_free"][rows, i],
                    probs["table_in_crop"][rows, i],
                    y[rows, i],
                    groups[rows],
                    rng,
                )
                for i, t in enumerate(names)
            },
        }
    near = {}
    for t in FINGERTIP:
        i = names.index(t)
        rows = clear[test, i] < NEAR_TABLE_M
        near[t] = {
            "n": int((rows & (y[:, i] >= 0)).sum()),
            **{v: metrics_table(probs[v][rows][:, [i]], y[rows][:, [i]], [t])["types"][t] for v in probs},
            "difference": paired_interval(
                probs["table_free"][rows, i], probs["table_in_crop"][rows, i], y[rows, i], groups[rows], rng
            ),
            # held rate against the mean predicted probability, for the tightest pairs (sweep < 5 mm)
            "within_5mm": _calibration(probs, y[:, i], rows & (clear[test, i] < 0.005), i),
        }
    out["fingertip_sweep_within_1cm"] = near
    return out


def _calibration(probs: dict, y: np.ndarray, rows: np.ndarray, i: int) -> dict:
    """n, the held rate and each variant's mean predicted probability over ``rows``."""
    ok = rows & (y >= 0)
    out = {"n": int(ok.sum()), "held_rate": float(y[ok].mean()) if ok.any() else float("nan")}
    return out | {
        f"mean_p_{v}": float(p[ok, i].mean()) if ok.any() else float("nan") for v, p in probs.items()
    }


def agreement(scenes: int, seed: int) -> dict:
    """Synthesized table points against the service's own on PyBullet renders (module docstring)."""
    sys.path.insert(0, str(ROOT / "tests"))
    from helpers.scenes import sim_box
    from multigrasp.cloud import assemble
    from multigrasp.sim import camera
    from multigrasp.sim.world import SimParams, add_plane, connect
    from multigrasp.train.table_synth import synthesize_table
    from scipy.spatial import cKDTree

    p = connect(SimParams(), render=True)
    rows = []
    try:
        add_plane(p)
        boxes = [
            ((0.03, 0.02, 0.0125), (0.0, 0.0)),
            ((0.02, 0.02, 0.06), (0.1, 0.1)),
            ((0.05, 0.01, 0.005), (-0.05, 0.12)),
        ]
        for half, (x, y) in boxes:
            sim_box(p, np.array(half), np.array([x, y, half[2]]))
        rng = np.random.default_rng(seed)
        for s in range(scenes):
            poses = camera.view_pair(np.array([0.03, 0.05, 0.02]), rng)
            clouds = []
            for pose in poses:
                depth, _ = camera.render_depth(p, pose)
                clouds.append(camera.depth_to_points(camera.add_noise(depth, rng), np.eye(4)))
            scene = assemble(clouds, poses, table=(0.0, 0.0, 1.0, 0.0), voxel_size=0.003)
            centres = scene.points[rng.choice(len(scene.points), 8, replace=False)]
            t0 = time.perf_counter()
            synth = synthesize_table(scene.points, np.array(poses), centres, seed=s)
            ms = (time.perf_counter() - t0) * 1e3
            serve, made = (
                q[np.linalg.norm(q[:, None, :] - centres[None], axis=2).min(1) < 0.15]
                for q in (scene.table_points, synth)
            )
            rows.append(
                {
                    "density_ratio": len(made) / len(serve),
                    "serve_unmatched": float((cKDTree(made[:, :2]).query(serve[:, :2])[0] > 0.0045).mean()),
                    "synth_unmatched": float((cKDTree(serve[:, :2]).query(made[:, :2])[0] > 0.0045).mean()),
                    "z_std_mm": [float(serve[:, 2].std() * 1e3), float(made[:, 2].std() * 1e3)],
                    "synth_ms": ms,
                }
            )
    finally:
        p.disconnect()
    return {"scenes": rows, **{k: float(np.median([r[k] for r in rows])) for k in rows[0] if k != "z_std_mm"}}


def print_tables(res: dict) -> None:
    for seed, cmp in res["seeds"].items():
        print(f"\n{'seed ' + seed if seed.isdigit() else 'the seeds’ models averaged'}")
        names = res["type_names"]
        for subset in ("all", "top_below_3cm"):
            c = cmp[subset]
            print(f"  {subset} (n = {c['n']}): acc / AUC, table-free → table-in-crop  [Δacc 95 % CI]")
            for t in names:
                a, b, d = c["table_free"]["types"][t], c["table_in_crop"]["types"][t], c["difference"][t]
                ci = d.get("acc_ci95", [np.nan, np.nan])
                print(
                    f"    {t:16s} n={a['n']:4d}  {a['acc']:.3f}/{a['auc']:.3f} → {b['acc']:.3f}/{b['auc']:.3f}"
                    f"   [{ci[0]:+.3f}, {ci[1]:+.3f}]"
                )
        print("  fingertip pairs whose closing sweep passes within 1 cm of the table")
        for t, c in cmp["fingertip_sweep_within_1cm"].items():
            a, b = c["table_free"], c["table_in_crop"]
            ci = c["difference"].get("acc_ci95", [np.nan, np.nan])
            w = c["within_5mm"]
            print(
                f"    {t:16s} n={c['n']:4d}  {a['acc']:.3f}/{a['auc']:.3f} → {b['acc']:.3f}/{b['auc']:.3f}"
                f"   [{ci[0]:+.3f}, {ci[1]:+.3f}]   sweep < 5 mm: n={w['n']} held {w['held_rate']:.2f}, "
                f"mean p {w['mean_p_table_free']:.2f} → {w['mean_p_table_in_crop']:.2f}"
            )
    ag = res.get("agreement")
    if ag:
        print(
            f"\nsynthesized vs service table points ({len(ag['scenes'])} renders): density ratio "
            f"{ag['density_ratio']:.3f}, service points unmatched {ag['serve_unmatched']:.3%}, "
            f"synthesized unmatched {ag['synth_unmatched']:.3%}, {ag['synth_ms']:.0f} ms a sample (medians)"
        )
    for v, x in res["table_share_of_crop_points"].items():
        print(f"table share of crop points, {v}: {x['all']:.3f} (tops below 3 cm: {x['top_below_3cm']:.3f})")


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", default=str(ROOT / "data" / "shards"))
    ap.add_argument("--shards", type=int, default=80, help="the first N shards of --data")
    ap.add_argument("--epochs", type=int, default=12)
    ap.add_argument(
        "--seeds", default="0", help="comma-separated training seeds (one model per variant each)"
    )
    ap.add_argument(
        "--agreement-scenes", type=int, default=6, help="PyBullet renders for the check (0: skip)"
    )
    ap.add_argument("--work", default=str(ROOT / "runs" / "table_in_crop"))
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args(argv)

    from multigrasp.gripper import load_gripper
    from multigrasp.network.io import load_model
    from multigrasp.train.dataset import data_hash, load_dataset, make_split

    work = Path(args.work)
    folder, shards = fixed_shards(Path(args.data), args.shards, work)
    meta = json.loads(str(np.load(shards[0])["meta"]))
    gripper = meta.get("gripper", "robotiq_3f")
    spec = load_gripper(gripper)
    seeds = [int(s) for s in args.seeds.split(",")]
    t0 = time.perf_counter()
    jobs = [(v, s) for s in seeds for v in VARIANTS]
    with ProcessPoolExecutor(max_workers=2) as pool:  # both variants side by side: the same machine load
        futures = {
            job: pool.submit(train_one, job[0], job[1], str(folder), str(work), args.epochs, gripper)
            for job in jobs
        }
        runs = {f"{v}-s{s}": f.result() for (v, s), f in futures.items()}
    train_minutes = (time.perf_counter() - t0) / 60
    datasets = {
        v: load_dataset(folder, 256, cache_dir=work / "cache", progress=False, table_in_crop=flag)
        for v, flag in VARIANTS.items()
    }
    ds = datasets["table_free"]
    assert np.array_equal(ds.labels, datasets["table_in_crop"].labels)  # the same rows both ways
    tops, clear, pos, rot = row_features(shards, ds, spec)
    res = {
        "benchmark": "table_in_crop",
        "cpu": cpu_name(),
        "data": {
            "dir": os.path.relpath(args.data, ROOT),
            "shards": len(shards),
            "first": shards[0].name,
            "last": shards[-1].name,
        },
        "data_hash": ds.hash,
        "gripper": gripper,
        "config": "compact",
        "split": "object",
        "epochs": args.epochs,
        "seeds": {},
        "type_names": ds.type_names,
        "training": {k: {kk: vv for kk, vv in r.items() if kk != "history"} for k, r in runs.items()},
        "training_minutes_wall": train_minutes,
    }
    assert ds.hash == data_hash(shards)
    pooled = []
    for s in seeds:
        split = make_split(ds, "object", s)
        probs = {}
        for v in VARIANTS:
            scorer = load_model(runs[f"{v}-s{s}"]["model"], bf16=False)
            crops = datasets[v].crops[split.test].astype(np.float32)
            probs[v] = np.concatenate([scorer.score(crops[i : i + 512]) for i in range(0, len(crops), 512)])
        res["seeds"][str(s)] = compare(probs, ds, split.test, tops, clear, np.random.default_rng(s))
        res["seeds"][str(s)]["test_objects"] = len(split.test_objects)
        pooled.append((split.test, probs))
    if len(seeds) > 1:  # the object split's test set does not depend on the seed: average the seeds' models
        test = pooled[0][0]
        if all(np.array_equal(t, test) for t, _ in pooled):
            mean = {v: np.mean([p[v] for _, p in pooled], axis=0) for v in VARIANTS}
            res["seeds"]["mean_of_seeds"] = compare(mean, ds, test, tops, clear, np.random.default_rng(0))
    share = {v: table_share(datasets[v].crops, pos, rot) for v in VARIANTS}
    low = tops < LOW_TOP_M
    res["table_share_of_crop_points"] = {
        v: {"all": float(x.mean()), "top_below_3cm": float(x[low].mean())} for v, x in share.items()
    }
    if args.agreement_scenes:
        res["agreement"] = agreement(args.agreement_scenes, seeds[0])
    res["seconds"] = time.perf_counter() - t0
    print_tables(res)
    from multigrasp.train.evaluate import write_json

    write_json(args.out, res)
    print(f"\nwrote {args.out}")
    return res


if __name__ == "__main__":
    main()
