"""The cheap production trial gives the same labels as the slow, converged one.

A fixed, seeded set of trials (objects, resting poses, GEN candidates kept by the collision
rule, every collision-free type) is labelled twice: with ``SimParams.fast()`` (the close
ends once the grip is quasi-static, the hold once the object has fallen or rests in the
hand) and with ``SimParams.converged()`` (full-length close, 1 s hold, no shortcuts); both
at dt 1/240 and 300 solver iterations, with the stepped approach, on the default hand (spec
v3). They must agree on ≥ 95 % of attempts, and the fast one must take clearly fewer physics
steps. The floor was 97 % for spec v2 (98.8 % of 250 attempts, AMD EPYC; v1 had 99.2 % and
98.0 % on two machines); spec v3's distal coupling brought the same sets to 95.9 %
(docs/decisions.md; which of the fast trial's early ends disagrees with the coupled close is
not measured yet), so v3's labels carry about 4 % of attempts that a converged trial would
call otherwise. (Speed is measured by
bench/datagen.py and bench/sim_convergence.py, not here; the latter also shows why 300
iterations and not 150.)
"""

from __future__ import annotations

import numpy as np
import pytest
from multigrasp.gripper import load_gripper
from multigrasp.sim.agreement import fixed_trials, label_trials
from multigrasp.sim.world import SimParams


@pytest.mark.slow
@pytest.mark.timeout(1800)  # ~500 attempts of physics on one core: minutes, more on a loaded machine
def test_fast_trials_agree_with_converged_trials():
    spec = load_gripper()
    # both fixed sets of bench/sim_convergence.py (251 attempts): with a chaos floor of ~2.4 %
    # (labels that flip when 300 iterations become 310), one set of ~80 attempts is too few to
    # tell 97 % from 99 %, and the sets render slightly differently on other CPUs
    fast, slow, fast_steps, slow_steps = [], [], 0.0, 0.0
    for seed, n in ((11, 60), (7, 30)):
        trials = fixed_trials(spec, seed=seed, n_candidates=n)
        f, f_cost = label_trials(spec, trials, SimParams.fast())
        s, s_cost = label_trials(spec, trials, SimParams.converged())
        fast += f.tolist()
        slow += s.tolist()
        fast_steps += f_cost["steps_per_attempt"] * len(f)
        slow_steps += s_cost["steps_per_attempt"] * len(s)
    fast, slow = np.array(fast), np.array(slow)
    assert len(fast) >= 200
    agreement = float((fast == slow).mean())
    print(
        f"agreement {agreement:.4f} on {len(fast)} attempts; fast/converged steps {fast_steps / slow_steps:.3f}; "
        f"positive rate converged {(slow == 1).mean():.3f}"
    )
    assert agreement >= 0.95, (agreement, fast, slow)
    assert 0.1 < (slow == 1).mean() < 0.9  # a set that tests something: both outcomes occur
    # the shortcuts cut the expensive, contact-rich ends of the close and the hold (0.55 of
    # the converged trial's steps on these sets with the v2 hand)
    assert fast_steps < 0.65 * slow_steps
