"""Benchmark of train/serve skew in the network's input crops: how dense is a candidate's crop
when it comes from a training shard, and when the service makes it from the same views?

    nice -n 19 .venv/bin/python bench/crop_density.py [--seed 0] [--objects 10] [--k 100]

Why: datagen stores each sample's cloud subsampled to a fixed point count (``--max-points``,
2500 in ``data/shards``), the service keeps the whole 3 mm-voxelised cloud, so the same
grasp's crop can hold fewer points in training than at serving time. The encoder resamples
every crop to the model's ``n_points`` (256 for the shipped models), so the question is
whether the network ever *sees* the difference.

Per seeded object (``--objects`` per size class small / medium / large, drawn as datagen draws
them: ``multigrasp.sim.label``'s object choice, placement, two noisy rendered views) this
builds both clouds from the same views:

* ``serving``: ``multigrasp.cloud.assemble(views, table=plane, voxel_size=0.003)`` — what
  ``label_sample`` computes, and what the service computes from the same views (its default
  voxel size; the known plane stands in for its RANSAC table, which finds the same plane);
* ``training``: that cloud stored the way datagen stores it (``multigrasp.shards.pack`` with
  ``max_points``: a seeded subsample without replacement, int16-quantised) and read back with
  ``shard_points`` — exactly what ``multigrasp.train.dataset`` crops.

GEN (``multigrasp.gen.generate``) runs on the serving cloud; every candidate is cropped from
both clouds. Per size class it reports the raw points in the crop box (before resampling),
the crop points' mean nearest-neighbour spacing, the fraction of crops with fewer raw points
than ``n_points``, the same spacing over the distinct points of the resampled network input,
and how much the shipped model's probabilities move between the two crops (beside two
floors: the move from another resampling seed alone, and from the same points in another
order alone). Also counts, over the committed ``data/shards``, how many training clouds
were subsampled at all.

Prints a table and writes ``bench/results/crop_density.json`` (CPU model and seed recorded).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

ROOT = Path(__file__).resolve().parent.parent
OUT = Path(__file__).parent / "results" / "crop_density.json"
CLASSES = ("small", "medium", "large")


def stored_cloud(
    points: np.ndarray, views: np.ndarray, poses: np.ndarray, max_points: int, rng: np.random.Generator
) -> np.ndarray:
    """``points`` as a training shard holds them: through datagen's own ``pack`` (seeded
    subsample to ``max_points``, compact int16 layout) and back through ``shard_points``."""
    from multigrasp.shards import pack, shard_points
    from multigrasp.sim.label import Sample

    n = 5
    sample = Sample(
        "x",
        1.0,
        0.1,
        points,
        views,
        poses,
        np.zeros((0, 3)),
        np.zeros((0, 3, 3)),
        np.zeros((0, n), np.int8),
        {},
        collided=np.zeros((0, n), bool),
    )
    data = pack([sample], {"sim": {}}, n, max_points, rng)
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        return shard_points(z).astype(np.float64)


def crop_stats(cloud: np.ndarray, cands, n_points: int, seed: int) -> dict:
    """Per candidate: raw points in the crop box, their mean NN spacing (m; NaN under 2
    points), the network input (resampled crops) and its distinct points and their spacing."""
    from multigrasp.encode import CROP_BOX, crop, local_points
    from scipy.spatial import cKDTree

    local = local_points(cloud, cands.positions, cands.rotations, CROP_BOX)
    counts = np.diff(local.starts)
    spacing = np.full(len(counts), np.nan)
    for i in np.nonzero(counts >= 2)[0]:
        xyz = local.xyz[local.starts[i] : local.starts[i + 1]]
        spacing[i] = cKDTree(xyz).query(xyz, k=2)[0][:, 1].mean()
    crops, valid = crop(cloud, cands, n_points=n_points, seed=seed)
    uniq = np.zeros(len(counts), np.int64)
    in_spacing = np.full(len(counts), np.nan)
    for i in np.nonzero(valid)[0]:
        u = np.unique(crops[i], axis=0)
        uniq[i] = len(u)
        if len(u) >= 2:
            in_spacing[i] = cKDTree(u).query(u, k=2)[0][:, 1].mean()
    return {
        "counts": counts,
        "spacing": spacing,
        "crops": crops,
        "valid": valid,
        "unique": uniq,
        "input_spacing": in_spacing,
    }


def scene(world, cls: str, rng: np.random.Generator, pool: list[str]):
    """One datagen-style sample's views: object drawn and placed, two noisy views rendered.
    None when the object did not come to rest on the plane (datagen skips those too)."""
    from multigrasp.sim.label import LabelSettings, choose_object, place_object, render_views
    from multigrasp.sim.objects import sample_instance

    oid = choose_object(rng, pool)
    inst = sample_instance(oid, rng, size_class=cls)
    body = place_object(world, inst, rng)
    target = np.array(world.p.getBasePositionAndOrientation(body)[0])
    clouds, poses = render_views(world, target, rng, LabelSettings())
    if not world.resting_on_plane() or sum(len(c) for c in clouds) == 0:
        return None
    return oid, float(inst.extent.max()), clouds, poses


def pct(x) -> dict:
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    if not len(x):
        return {"median": None, "p10": None, "p90": None, "n": 0}
    p10, med, p90 = np.percentile(x, [10, 50, 90])
    return {"median": float(med), "p10": float(p10), "p90": float(p90), "n": len(x)}


def scene_bootstrap(x: np.ndarray, scene: np.ndarray, seed: int, reps: int = 2000) -> dict:
    """Mean of per-crop ``x`` with a 95 % interval from resampling whole scenes (a scene's
    crops overlap, so they are not independent)."""
    ids = np.unique(scene)
    per = [x[scene == s] for s in ids]
    rng = np.random.default_rng(seed)
    means = [
        np.concatenate([per[j] for j in rng.integers(len(per), size=len(per))]).mean() for _ in range(reps)
    ]
    lo, hi = np.percentile(means, [2.5, 97.5])
    return {"mean": float(x.mean()), "ci95": [float(lo), float(hi)], "scenes": len(ids)}


def committed_dataset(shards: Path, max_points: int) -> dict | None:
    """How many stored training clouds hit the cap (were subsampled), over every shard."""
    paths = sorted(shards.glob("shard-*.npz"))
    if not paths:
        return None
    sizes = []
    for p in paths:
        with np.load(p, allow_pickle=False) as z:
            sizes.append(np.diff(z["point_offsets"]))
    s = np.concatenate(sizes)
    return {
        "shards": len(paths),
        "samples": len(s),
        "max_points": max_points,
        "subsampled_fraction": float((s >= max_points).mean()),
        "stored_points": pct(s),
    }


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--objects", type=int, default=10, help="objects per size class")
    ap.add_argument("--k", type=int, default=100, help="GEN candidates per scene (datagen's k)")
    ap.add_argument("--max-points", type=int, default=None, help="default: data/shards' card")
    ap.add_argument("--model", default=str(ROOT / "models" / "default.pt"))
    ap.add_argument("--shards", default=str(ROOT / "data" / "shards"))
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args(argv)

    from multigrasp.cloud import assemble, voxel_downsample
    from multigrasp.encode import crop
    from multigrasp.gen import generate
    from multigrasp.gripper import load_gripper
    from multigrasp.network.io import load_model
    from multigrasp.network.model import CONFIGS
    from multigrasp.sim.datagen import DatagenConfig, object_pool, sim_params
    from multigrasp.sim.grasp import GraspWorld
    from multigrasp.sim.label import TABLE_PLANE, LabelSettings
    from tqdm import tqdm

    card_path = Path(args.shards).parent / "dataset.json"
    max_points = args.max_points or (
        json.loads(card_path.read_text())["config"]["max_points"] if card_path.is_file() else 2500
    )
    cfg = DatagenConfig(out="", seed=args.seed, max_points=max_points)
    voxel = LabelSettings().voxel_size
    scorer = load_model(args.model, threads=1, bf16=False)
    n_points = scorer.n_points
    paper_points = CONFIGS["paper"].n_points  # the paper's network input, for comparison
    world = GraspWorld(load_gripper(cfg.gripper), sim_params(cfg))
    pool = object_pool("all")
    t0 = time.perf_counter()
    per: dict[str, dict[str, list]] = {c: {} for c in CLASSES}
    skipped: dict[str, dict[str, int]] = {c: {} for c in CLASSES}

    def skip(c: str, why: str) -> None:
        skipped[c][why] = skipped[c].get(why, 0) + 1

    try:
        jobs = [(c, i) for c in CLASSES for i in range(args.objects)]
        for ci, i in tqdm(jobs, desc="scenes", unit="scene", file=sys.stderr, dynamic_ncols=True):
            rng = np.random.default_rng([args.seed, CLASSES.index(ci), i])
            got = scene(world, ci, rng, pool)
            if got is None:
                skip(ci, "not_at_rest_on_plane")
                continue
            oid, extent, clouds, poses = got
            serve = assemble(clouds, poses, table=TABLE_PLANE, voxel_size=voxel)
            if len(serve.points) < 20:
                skip(ci, "under_20_points")
                continue
            auto = assemble(clouds, poses, table="auto", voxel_size=voxel)  # the service's default table
            train = stored_cloud(
                serve.points, serve.camera_index.astype(np.uint8), np.array(poses), max_points, rng
            )
            cands = generate(serve, args.k, seed=int(rng.integers(1 << 31)))
            if len(cands) == 0:
                skip(ci, "no_candidates")
                continue
            seed = int(rng.integers(1 << 31))
            s, t = crop_stats(serve.points, cands, n_points, seed), crop_stats(train, cands, n_points, seed)
            both = s["valid"] & t["valid"]
            # two floors: another resampling phase, and the same points in another order (the
            # stored cloud is the serving cloud reordered even where nothing was dropped)
            floor_crops, _ = crop(serve.points, cands, n_points=n_points, seed=seed + 1)
            perm = np.random.default_rng([args.seed, CLASSES.index(ci), i, 1]).permutation(len(serve.points))
            order_crops, _ = crop(serve.points[perm], cands, n_points=n_points, seed=seed)
            ps, pt, pf, po = (
                scorer.score(x[both]) for x in (s["crops"], t["crops"], floor_crops, order_crops)
            )
            d = per[ci]
            for key, val in (
                ("object", [oid]),
                ("extent", [extent]),
                ("cloud_serving", [len(serve.points)]),
                ("cloud_training", [len(train)]),
                ("cloud_auto", [len(auto.points)]),
                ("revoxel", [len(voxel_downsample(train, voxel)[0]) / len(train)]),
                ("revoxel_serving", [len(voxel_downsample(serve.points, voxel)[0]) / len(serve.points)]),
                ("raw_serving", s["counts"]),
                ("raw_training", t["counts"]),
                ("spacing_serving", s["spacing"]),
                ("spacing_training", t["spacing"]),
                ("unique_serving", s["unique"][both]),
                ("unique_training", t["unique"][both]),
                ("input_spacing_serving", s["input_spacing"][both]),
                ("input_spacing_training", t["input_spacing"][both]),
                ("ratio", t["counts"][s["counts"] > 0] / s["counts"][s["counts"] > 0]),
                ("scene", np.full(int(both.sum()), i)),
                ("dp_skew", np.abs(pt - ps).mean(1)),
                ("dp_floor", np.abs(pf - ps).mean(1)),
                ("dp_order", np.abs(po - ps).mean(1)),
                ("top_changed_skew", (pt.argmax(1) != ps.argmax(1)).astype(float)),
                ("top_changed_floor", (pf.argmax(1) != ps.argmax(1)).astype(float)),
            ):
                d.setdefault(key, []).extend(np.asarray(val).tolist())
    finally:
        world.close()
    seconds = time.perf_counter() - t0

    classes = {}
    for c in CLASSES:
        d = per[c]
        if not d:
            classes[c] = {"scenes": 0, "skipped": skipped[c]}
            continue
        a = {k: np.asarray(v) for k, v in d.items() if k != "object"}
        classes[c] = {
            "scenes": len(d["object"]),
            "skipped": skipped[c],
            "objects": d["object"],
            "max_extent_m": pct(a["extent"]),
            "crops": len(a["raw_serving"]),
            "cloud_points": {w: pct(a[f"cloud_{w}"]) for w in ("serving", "training")},
            "clouds_subsampled_fraction": float((a["cloud_serving"] > max_points).mean()),
            "cloud_points_auto_table_over_known_plane": pct(a["cloud_auto"] / a["cloud_serving"]),
            # a second 3 mm pass is not a no-op (its grid starts at another corner): the floor
            "revoxelised_3mm_kept_fraction": {
                "training": pct(a["revoxel"]),
                "serving": pct(a["revoxel_serving"]),
            },
            "raw_crop_points": {w: pct(a[f"raw_{w}"]) for w in ("serving", "training")},
            "raw_ratio_training_over_serving": pct(a["ratio"]),
            "nn_spacing_mm": {w: pct(1e3 * a[f"spacing_{w}"]) for w in ("serving", "training")},
            "below_n_points_fraction": {
                w: float((a[f"raw_{w}"] < n_points).mean()) for w in ("serving", "training")
            },
            f"below_paper_{paper_points}_fraction": {
                w: float((a[f"raw_{w}"] < paper_points).mean()) for w in ("serving", "training")
            },
            "empty_fraction": {w: float((a[f"raw_{w}"] == 0).mean()) for w in ("serving", "training")},
            "input_unique_points": {w: pct(a[f"unique_{w}"]) for w in ("serving", "training")},
            "input_nn_spacing_mm": {w: pct(1e3 * a[f"input_spacing_{w}"]) for w in ("serving", "training")},
            "score_mean_abs_diff": {
                "training_vs_serving": float(a["dp_skew"].mean()),
                "floor_resample_seed": float(a["dp_floor"].mean()),
                "floor_point_order": float(a["dp_order"].mean()),
            },
            "score_excess_over_floor": {
                "resample_seed": scene_bootstrap(a["dp_skew"] - a["dp_floor"], a["scene"], args.seed),
                "point_order": scene_bootstrap(a["dp_skew"] - a["dp_order"], a["scene"], args.seed),
            },
            "top_type_changed_fraction": {
                "training_vs_serving": float(a["top_changed_skew"].mean()),
                "floor_resample_seed": float(a["top_changed_floor"].mean()),
            },
        }
    result = {
        "benchmark": "crop_density",
        "cpu": cpu_name(),
        "seed": args.seed,
        "objects_per_class": args.objects,
        "k": args.k,
        "max_points": max_points,
        "voxel_size": voxel,
        "n_points": n_points,
        "model": os.path.relpath(args.model, ROOT),
        "seconds": round(seconds, 1),
        "classes": classes,
        "committed_dataset": committed_dataset(Path(args.shards), max_points),
    }
    print_table(result)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return result


def print_table(r: dict) -> None:
    def m(x, f="{:.0f}"):
        return "—" if x["median"] is None else (f"{f} [{f}–{f}]").format(x["median"], x["p10"], x["p90"])

    print(
        f"\ncrop density, training (max {r['max_points']} points/cloud) vs serving ({r['voxel_size'] * 1e3:.0f} mm "
        f"voxels); n_points {r['n_points']}; seed {r['seed']}; {r['cpu']}"
    )
    print("median [p10–p90]; S = serving, T = training")
    hdr = (
        f"{'class':7} {'scenes':>6} {'crops':>5} {'cloud pts S':>18} {'cloud pts T':>18} {'crop pts S':>16} "
        f"{'crop pts T':>16} {'NN mm S':>16} {'NN mm T':>16} {'<N S':>5} {'<N T':>5} {'in NN S':>5} "
        f"{'in NN T':>5} {'|dp| skew':>9} {'floor seed':>10} {'floor order':>11}"
    )
    print(hdr)
    for c, x in r["classes"].items():
        if not x.get("scenes"):
            print(f"{c:7} {0:>6}")
            continue
        print(
            f"{c:7} {x['scenes']:>6} {x['crops']:>5} {m(x['cloud_points']['serving']):>18} "
            f"{m(x['cloud_points']['training']):>18} {m(x['raw_crop_points']['serving']):>16} "
            f"{m(x['raw_crop_points']['training']):>16} {m(x['nn_spacing_mm']['serving'], '{:.1f}'):>16} "
            f"{m(x['nn_spacing_mm']['training'], '{:.1f}'):>16} {x['below_n_points_fraction']['serving']:>5.2f} "
            f"{x['below_n_points_fraction']['training']:>5.2f} {x['input_nn_spacing_mm']['serving']['median']:>5.1f} "
            f"{x['input_nn_spacing_mm']['training']['median']:>5.1f} "
            f"{x['score_mean_abs_diff']['training_vs_serving']:>9.3f} "
            f"{x['score_mean_abs_diff']['floor_resample_seed']:>10.3f} "
            f"{x['score_mean_abs_diff']['floor_point_order']:>11.3f}"
        )
    cd = r.get("committed_dataset")
    if cd:
        print(
            f"committed dataset: {cd['samples']} clouds in {cd['shards']} shards, "
            f"{cd['subsampled_fraction']:.1%} stored at the {cd['max_points']}-point cap"
        )


if __name__ == "__main__":
    main()
