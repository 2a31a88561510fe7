"""The cheap production trial gives the same labels as the slow, converged one.

A fixed, seeded set of trials (objects, resting poses, GEN candidates kept by the collision
rule, every collision-free type) is labelled twice: with ``SimParams.fast()`` (teleported
approach, skipped free-space finger travel, close ending once the fingers stop, shorter
hold, early exit once the object falls) and with ``SimParams.converged()`` (stepped
approach, full-length close, 1 s hold, no shortcuts; both at dt 1/240 and 150 solver
iterations). They must agree on ≥ 97 % of attempts, and the fast one must take fewer than
about half the physics steps. (Speed is measured by bench/datagen.py, not here.)
"""

from __future__ import annotations

import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.agreement import fixed_trials, label_trials
from multigrasp.sim.world import SimParams


@pytest.mark.slow
def test_fast_trials_agree_with_converged_trials():
    spec = load_gripper()
    trials = fixed_trials(spec, seed=7, n_candidates=30)
    fast, fast_cost = label_trials(spec, trials, SimParams.fast())
    slow, slow_cost = label_trials(spec, trials, SimParams.converged())
    assert len(fast) >= 60
    agreement = float((fast == slow).mean())
    assert agreement >= 0.97, (agreement, fast, slow)
    assert 0.1 < (slow == 1).mean() < 0.9  # a set that tests something: both outcomes occur
    # about half the steps (the skipped ones are the cheap free-space ones: bench/datagen.py
    # measures CPU time); 0.47–0.52 measured on two seeded sets
    assert fast_cost["steps_per_attempt"] < 0.55 * slow_cost["steps_per_attempt"]
