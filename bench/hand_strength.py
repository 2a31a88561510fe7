"""The heaviest test cylinder each grasp type holds in the simulator.

Why: the hand's force is the same in every mode (the Robotiq manual: 15–60 N per finger,
one force setting), so what a type can lift follows from where its fingers touch, not from
a per-mode torque. This records what the simulator says, for the dataset card — it is not
tuned to an expectation. Setup: an upright cylinder (radius 3.2 cm, 16 cm tall) standing on
the table, a side grasp at its mid-height (approach horizontal, closing across it), the
production trial (``SimParams.fast()``), masses rising until the grasp is lost.

    python bench/hand_strength.py
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np
from _machine import cpu_name  # bench/ is on sys.path when run as a script

MASSES = (0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0)
SIDE = np.stack([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]], axis=1)  # approach +x, close along y


def main() -> dict:
    from multigrasp.gripper import load_gripper
    from multigrasp.sim.grasp import HELD, GraspWorld
    from multigrasp.sim.objects import make_instance, spawn
    from multigrasp.sim.world import SimParams, settle
    from tqdm import tqdm

    spec = load_gripper()
    t0 = time.perf_counter()
    out: dict[str, dict] = {}
    bar = tqdm(total=spec.n_types * len(MASSES), desc="hand_strength", unit="attempt", file=sys.stderr)
    for t, name in enumerate(spec.type_names):
        held, dropped, trace = None, None, {}
        for mass in MASSES:
            world = GraspWorld(spec, SimParams.fast(), render=False)
            try:
                inst = make_instance("cylinder", 0.16, mass)
                body = spawn(world.p, inst, (0.0, 0.0, 0.0805))
                world.set_object(body)
                settle(world.p, body)
                world.snapshot()
                c = np.array([-inst.extent[0] / 2, 0.0, 0.08])
                r = world.attempt(c, SIDE, t)
            finally:
                world.close()
            bar.update(1)
            trace[str(mass)] = r.reason
            if r.label == HELD:
                held = mass
            else:
                dropped = mass
                bar.update(len(MASSES) - MASSES.index(mass) - 1)
                break
        out[name] = {"heaviest_held_kg": held, "first_dropped_kg": dropped, "outcomes": trace}
    bar.close()
    result = {
        "gripper_hash": spec.hash,
        "setup": "upright cylinder r 3.2 cm × 16 cm, side grasp at mid-height, trial fast",
        "types": out,
        "seconds": time.perf_counter() - t0,
        "cpu": cpu_name(),
    }
    path = Path(__file__).parent / "results" / "hand_strength.json"
    path.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{'type':16} {'held (kg)':>10} {'dropped (kg)':>13}")
    for name, v in out.items():
        print(f"{name:16} {v['heaviest_held_kg']!s:>10} {v['first_dropped_kg']!s:>13}")
    return result


if __name__ == "__main__":
    main()
