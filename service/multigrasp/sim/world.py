"""A PyBullet world for labelling: physics settings, the support plane, one client per worker.

Why the settings are a dataclass recorded in every shard: labels only mean something for
the solver settings that produced them, so the settings travel with the data
(``docs/decisions.md``, Simulation settings).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pybullet
import pybullet_data
from pybullet_utils import bullet_client

PLANE_FRICTION = 1.0
OBJECT_FRICTION = 0.5  # Bullet multiplies: hand 1.0 × object 0.5 = μ 0.5

# Settings added after shards already existed. Each defaults to None (off), and while it is off
# it is left out of the recorded settings, so the older shards still match on resume. A new
# setting added later goes here, with a None default, for the same reason.
LATE_OPTIONS: tuple[str, ...] = ("close_static_rad",)


@dataclass(frozen=True)
class SimParams:
    """Physics and trial-phase settings. ``converged()`` is the slow reference; ``fast()`` the
    production trial whose labels are tested to agree with it (tests/sim/test_sim_agreement.py);
    ``fast_150()`` the older trial of ``data/fast-150`` (no longer committed).

    Why 300 solver iterations, and why the fast trial keeps the stepped approach and the
    fingers' free travel but cuts the decided ends of the close and the hold:
    ``docs/decisions.md`` (Simulation settings; bench/results/sim_convergence.json).

    The field defaults are the older trial's (``fast_150()``): shards record ``as_dict()``."""

    dt: float = 1 / 240
    solver_iterations: int = 150
    approach: bool = False  # step the free-space approach from the pre-grasp (else teleport)
    approach_s: float = 0.4
    close_max_s: float = 1.5  # close phase ends earlier once every finger has stopped…
    close_until_settled: bool = True  # …unless False: the slow reference always closes close_max_s
    close_settle_s: float = 0.4  # keep squeezing after the fingers stopped
    # …or end once the grip is quasi-static (None: never; grasp.py)
    close_static_rad: float | None = None
    hold_s: float = 0.6  # after the support plane is removed
    drop_m: float = 0.03  # object COM fall (since plane removal) that counts as dropped
    early_exit: bool = True  # stop the hold once the object has dropped…
    held_after_s: float | None = 0.3  # …or, after this long, once it rests in the hand (None: never)
    still_speed: float = 0.005  # m/s: "at rest"
    skip_free_space: bool = True  # jump the fingers to just before their first contact

    @classmethod
    def converged(cls, solver_iterations: int = 300) -> SimParams:
        """The slow reference: stepped approach and finger travel, full-length close, 1 s hold."""
        return cls(
            solver_iterations=solver_iterations,
            approach=True,
            close_max_s=1.5,
            close_until_settled=False,
            close_settle_s=0.4,
            close_static_rad=None,
            hold_s=1.0,
            early_exit=False,
            held_after_s=None,
            skip_free_space=False,
        )

    @classmethod
    def fast(cls) -> SimParams:
        """The production trial (datagen's default)."""
        return cls(
            solver_iterations=300,
            approach=True,
            skip_free_space=False,
            close_settle_s=0.2,
            close_static_rad=0.01,
            held_after_s=0.2,
        )

    @classmethod
    def fast_150(cls) -> SimParams:
        """The trial the older dataset (``data/fast-150``) was made with: 150 iterations, teleported approach, kinematic finger
        travel. Kept so that dataset can be regenerated and its labels re-measured; not
        converged (see the class docstring)."""
        return cls()

    def as_dict(self) -> dict:
        """The settings as recorded in shard metadata and compared on resume; the
        ``LATE_OPTIONS`` that are off (None) are left out, so older shards still match."""
        d = asdict(self)
        for name in LATE_OPTIONS:
            if d[name] is None:
                del d[name]
        return d


def connect(params: SimParams, render: bool = True) -> bullet_client.BulletClient:
    """A headless (``p.DIRECT``) client with the labelling solver settings. ``render`` loads
    the EGL renderer now: bodies created before the plugin loads are invisible to it."""
    p = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    if render:
        from multigrasp.sim.camera import enable_egl

        enable_egl(p)
    p.setAdditionalSearchPath(pybullet_data.getDataPath())
    p.setGravity(0, 0, -9.81)
    p.setPhysicsEngineParameter(
        fixedTimeStep=params.dt,
        numSolverIterations=params.solver_iterations,
        deterministicOverlappingPairs=1,
        numSubSteps=0,
    )
    return p


def add_plane(p) -> int:
    """The support plane (table top at z = 0)."""
    shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[1.0, 1.0, 0.05])
    visual = p.createVisualShape(p.GEOM_BOX, halfExtents=[1.0, 1.0, 0.05], rgbaColor=[0.6, 0.6, 0.6, 1])
    body = p.createMultiBody(0, shape, visual, basePosition=[0, 0, -0.05])
    p.changeDynamics(body, -1, lateralFriction=PLANE_FRICTION, restitution=0.0)
    return body


def set_body_collisions(p, a: int, b: int, enabled: bool) -> None:
    """Enable/disable every link pair between bodies ``a`` and ``b`` (removing the plane
    without removing a body keeps ``saveState``/``restoreState`` valid)."""
    for la in range(-1, p.getNumJoints(a)):
        for lb in range(-1, p.getNumJoints(b)):
            p.setCollisionFilterPair(a, b, la, lb, int(enabled))


def settle(p, body: int, max_s: float = 2.0, dt: float = 1 / 240, tol: float = 2e-3) -> bool:
    """Step until ``body`` is at rest (linear and angular speed below ``tol``). Returns
    whether it settled within ``max_s``."""
    for i in range(int(max_s / dt)):
        p.stepSimulation()
        if i % 10 == 9:
            lin, ang = p.getBaseVelocity(body)
            if np.linalg.norm(lin) < tol and np.linalg.norm(ang) < 10 * tol:
                return True
    return False


TRIALS = {"fast": SimParams.fast, "fast-150": SimParams.fast_150}  # datagen --trial


__all__ = ["TRIALS", "SimParams", "add_plane", "connect", "set_body_collisions", "settle"]
