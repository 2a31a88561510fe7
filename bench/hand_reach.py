"""How often the open hand of each grasp type collides before execution, per object size.

Why: "every type collides" is what ends clearing trials with "no reachable grasp", and a
candidate is only labelled by simulation for the types that do not collide. This counts,
over a fixed seeded set of objects, resting poses, rendered views and GEN candidates (the
datagen pipeline, no physics), the fraction of candidates at which each type's open hand
collides with the object or the table on its approach, the fraction at which every type
collides and the fraction at which none does (the paper's candidate rule). Run it on two
versions of the hand with the same seeds to compare them.

    python bench/hand_reach.py --samples 40 --seed 0
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script


def main(argv: list[str] | None = None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--k", type=int, default=100)
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "hand_reach.json"))
    args = ap.parse_args(argv)

    from multigrasp.cloud import assemble
    from multigrasp.gen import generate
    from multigrasp.gripper import load_gripper
    from multigrasp.sim.grasp import GraspWorld
    from multigrasp.sim.label import TABLE_PLANE, LabelSettings, choose_object, place_object, render_views
    from multigrasp.sim.objects import SIZE_CLASSES, catalogue_ids, sample_instance
    from multigrasp.sim.world import SimParams
    from tqdm import tqdm

    spec = load_gripper()
    world = GraspWorld(spec, SimParams.fast())
    pool = catalogue_ids()
    n = spec.n_types
    rows: dict[str, list[np.ndarray]] = {c: [] for c in SIZE_CLASSES}
    t0 = time.perf_counter()
    try:
        for s in tqdm(range(args.samples), desc="hand_reach", unit="sample", file=sys.stderr):
            rng = np.random.default_rng([args.seed, s])
            size = list(SIZE_CLASSES)[s % len(SIZE_CLASSES)]
            inst = sample_instance(choose_object(rng, pool), rng, size_class=size)
            body = place_object(world, inst, rng)
            pos = np.array(world.p.getBasePositionAndOrientation(body)[0])
            clouds, poses = render_views(world, pos, rng, LabelSettings())
            if sum(len(c) for c in clouds) == 0:
                continue
            scene = assemble(clouds, poses, table=TABLE_PLANE, voxel_size=0.003)
            if len(scene.points) < 20:
                continue
            cands = generate(scene, args.k, seed=int(rng.integers(1 << 31)))
            for c, R in zip(cands.positions, cands.rotations):
                rows[size].append(np.array([world.pregrasp_collision(c, R, t) for t in range(n)]))
    finally:
        world.close()

    def summary(hits: list[np.ndarray]) -> dict:
        if not hits:
            return {"candidates": 0}
        h = np.array(hits)
        return {
            "candidates": len(h),
            "all_types_collide": float(h.all(1).mean()),
            "no_type_collides": float((~h).all(1).mean()),
            "collides": {name: float(h[:, i].mean()) for i, name in enumerate(spec.type_names)},
        }

    result = {
        "gripper_hash": spec.hash,
        "samples": args.samples,
        "seed": args.seed,
        "k": args.k,
        "overall": summary([r for v in rows.values() for r in v]),
        "by_size": {c: summary(v) for c, v in rows.items()},
        "seconds": time.perf_counter() - t0,
        "cpu": cpu_name(),
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(
        f"{'size':8} {'cands':>6} {'all collide':>12} {'none':>6}  "
        + " ".join(f"{t[:12]:>12}" for t in spec.type_names)
    )
    for name, sm in [("all", result["overall"])] + list(result["by_size"].items()):
        if sm["candidates"]:
            print(
                f"{name:8} {sm['candidates']:6d} {sm['all_types_collide']:12.3f} {sm['no_type_collides']:6.3f}  "
                + " ".join(f"{sm['collides'][t]:12.3f}" for t in spec.type_names)
            )
    return result


if __name__ == "__main__":
    main()
