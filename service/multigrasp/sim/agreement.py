"""Label agreement between trial settings on one fixed set of trials.

Why: the production trial (``SimParams.fast()``) is about twice as cheap as the slow,
converged one (``SimParams.converged()``: full-length close and hold, no early exits). Its labels are only worth having if they are the same labels, so this module builds
a fixed, seeded set of (object, resting pose, candidate, type) trials once and labels it
with any settings; tests/sim/test_sim_agreement.py and bench/datagen.py compare the two.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from multigrasp.gripper import GripperSpec
from multigrasp.sim.grasp import GraspWorld
from multigrasp.sim.label import TABLE_PLANE, LabelSettings, choose_object, place_object, render_views
from multigrasp.sim.objects import ObjectInstance, sample_instance, spawn
from multigrasp.sim.world import SimParams


@dataclass
class Trial:
    inst: ObjectInstance
    position: np.ndarray  # resting pose of the object
    orientation: np.ndarray
    positions: np.ndarray  # kept candidates K×3
    rotations: np.ndarray  # K×3×3
    free: np.ndarray  # K×n bool: type collision-free before execution (the ones simulated)


def fixed_trials(
    spec: GripperSpec, seed: int, n_candidates: int, max_per_sample: int = 3, pool: list[str] | None = None
) -> list[Trial]:
    """Seeded objects, resting poses and kept candidates (same pipeline as datagen)."""
    from multigrasp.cloud import assemble
    from multigrasp.gen import generate
    from multigrasp.sim.objects import catalogue_ids

    pool = pool or catalogue_ids()
    world = GraspWorld(spec, SimParams.converged())
    rng = np.random.default_rng(seed)
    trials, total = [], 0
    try:
        for _ in range(50 * n_candidates):
            if total >= n_candidates:
                break
            inst = sample_instance(choose_object(rng, pool), rng)
            body = place_object(world, inst, rng)
            pos, quat = world.p.getBasePositionAndOrientation(body)
            clouds, poses = render_views(world, np.array(pos), rng, LabelSettings())
            if sum(len(c) for c in clouds) == 0:
                continue
            scene = assemble(clouds, poses, table=TABLE_PLANE)
            if len(scene.points) < 20:
                continue
            cands = generate(scene, 60, seed=int(rng.integers(1 << 31)))
            keep, free = [], []
            for i in rng.permutation(len(cands)):
                hit = [
                    world.pregrasp_collision(cands.positions[i], cands.rotations[i], t)
                    for t in range(spec.n_types)
                ]
                if not all(hit):
                    keep.append(i)
                    free.append(~np.array(hit))
                    if len(keep) >= max_per_sample:
                        break
            if keep:
                trials.append(
                    Trial(
                        inst,
                        np.array(pos),
                        np.array(quat),
                        cands.positions[keep],
                        cands.rotations[keep],
                        np.array(free),
                    )
                )
                total += len(keep)
    finally:
        world.close()
    return trials


def label_trials(spec: GripperSpec, trials: list[Trial], params: SimParams) -> tuple[np.ndarray, dict]:
    """Labels (one per simulated attempt, in trial order) under ``params``, and cost figures."""
    world = GraspWorld(spec, params, render=False)
    labels, steps, seconds = [], 0, 0.0
    try:
        for tr in trials:
            body = spawn(world.p, tr.inst, tuple(tr.position), tuple(tr.orientation))
            world.set_object(body)
            world.snapshot()
            for c, R, free in zip(tr.positions, tr.rotations, tr.free):
                for t in np.flatnonzero(free):
                    t0 = time.process_time()  # CPU time: the machine is shared
                    r = world.attempt(c, R, int(t))
                    seconds += time.process_time() - t0
                    steps += r.steps
                    labels.append(r.label)
    finally:
        world.close()
    n = max(1, len(labels))
    return np.array(labels, np.int8), {
        "attempts": len(labels),
        "cpu_s_per_attempt": seconds / n,
        "steps_per_attempt": steps / n,
    }


__all__ = ["Trial", "fixed_trials", "label_trials"]
