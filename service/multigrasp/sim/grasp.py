"""One grasp attempt in PyBullet, as the paper labels it (Sec. IV-B).

Protocol per (candidate, type): the object rests on the support plane (state restored from
a snapshot, so every attempt starts from bit-identical physics); the hand, open in the
type's mode, is at the pre-grasp and moves in along the approach to the palm pose
c − a·d (the older trial placed it there directly: though the path is collision-free, that
changed labels — see Cost); the fingers close under-actuated; the support plane is
removed; after a hold the label is 1 if the object is still between the fingers.

Labels: 1 held, 0 dropped, −1 the *simulator* failed (NaN state, an object flung away,
the hand's base torn off its constraint, the object deep inside the hand at the start).
−1 is recorded, never folded into 0, so training can drop those attempts.

Cost: ``SimParams.fast()`` (dt 1/240, 300 solver iterations, the stepped approach and
the fingers' stepped free travel — the same trajectory as the converged trial — but a close
that ends once the grip is quasi-static, and a hold that ends once the object has fallen
``drop_m`` or rests in the hand) is compared against ``SimParams.converged()`` in
tests/sim/test_sim_agreement.py and bench/sim_convergence.py. The older ``fast_150()`` trial
(teleported approach, kinematic finger travel ``skip_free_space``) changes the trajectory
and with it 5–8 % of the labels.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass

import numpy as np
import pybullet

from multigrasp.gripper import GripperSpec
from multigrasp.sim.hand import Hand, UnderactuatedClose
from multigrasp.sim.world import SimParams, add_plane, connect, set_body_collisions

PARK = np.eye(4)
PARK[:3, 3] = [20.0, 20.0, 20.0]  # where the hand waits, out of every camera's view
COLLISION_TOL = 5e-4  # penetration (m) below which a touch is not a collision
HELD, DROPPED, SIM_FAILURE = 1, 0, -1


@dataclass
class AttemptResult:
    label: int
    steps: int
    seconds: float
    reason: str  # held | dropped | slipped | sim_failure:<why>


class GraspWorld:
    """A client with plane, hand and (later) one object; ``snapshot()`` freezes the object's
    resting state, ``attempt()`` restores it before every trial."""

    def __init__(self, spec: GripperSpec, params: SimParams | None = None, render: bool = True):
        self.spec = spec
        self.params = params or SimParams.fast()
        self.p = connect(self.params, render=render)
        self.plane = add_plane(self.p)
        self.hand = Hand.spawn(self.p, spec, PARK)
        self.obj: int | None = None
        self.state: int | None = None
        self._cid = self.p._client  # raw pybullet calls in the per-step loop (no wrapper overhead)

    def close(self) -> None:
        from multigrasp.sim.camera import forget_client

        forget_client(self.p)
        with contextlib.suppress(pybullet.error):
            self.p.disconnect()

    # ---- scene ------------------------------------------------------------------------
    def set_object(self, body: int) -> None:
        """Make ``body`` the object of the next attempts (removing the previous one).

        Why collisions with the plane are re-enabled here: every attempt ends with the
        support removed (plane–object pairs disabled), and PyBullet reuses a removed body's
        id for the next body, filter pairs included — so without this, every other object
        fell through the plane while settling and was "grasped" in free fall ~9 m below it
        (45 % of the samples in the first 66 shards; ``multigrasp.train.dataset`` drops
        those). The hand is parked for the same reason: the last attempt left it where the
        next object is dropped to settle."""
        if self.obj is not None and self.obj != body:
            self.p.removeBody(self.obj)
        self.obj = body
        self.state = None
        set_body_collisions(self.p, self.plane, body, True)
        self.hand.teleport(PARK)

    def resting_on_plane(self, tol: float = 0.005) -> bool:
        """Is the object on the support plane (above it, and its surface within ``tol``)?
        Closest points, not the AABB: a turned mesh's box reaches below its lowest point."""
        above = self.p.getBasePositionAndOrientation(self.obj)[0][2] > 0.0
        return above and bool(self.p.getClosestPoints(self.obj, self.plane, distance=tol))

    def snapshot(self) -> None:
        """Save the current (resting) state; every attempt restores it."""
        self.hand.teleport(PARK)
        self.hand.open("basic")
        self.state = self.p.saveState()

    def restore(self) -> None:
        self.p.restoreState(self.state)
        set_body_collisions(self.p, self.plane, self.obj, True)
        set_body_collisions(self.p, self.plane, self.hand.body, True)

    # ---- checks -----------------------------------------------------------------------
    def _collides(self, others: list[int]) -> bool:
        p, b = self.p, self.hand.body
        for other in others:
            for c in p.getClosestPoints(b, other, distance=0.0):
                if c[8] < -COLLISION_TOL:
                    return True
        return False

    def pregrasp_collision(
        self, position: np.ndarray, rotation: np.ndarray, type_index: int, path_samples: int = 4
    ) -> bool:
        """Does the open hand of this type collide with the object or the plane anywhere on
        the straight approach from the pre-grasp to the palm pose? (no physics steps)"""
        mode = self.spec.grasp_types[type_index].mode
        self.hand.open(mode)
        palm = self.spec.palm_pose(position, rotation, type_index)
        pre = self.spec.pregrasp_pose(position, rotation, type_index)
        try:
            for s in np.linspace(1.0, 0.0, path_samples + 1):
                pose = palm.copy()
                pose[:3, 3] = s * palm[:3, 3] + (1 - s) * pre[:3, 3]
                self.hand.teleport(pose)
                self.p.performCollisionDetection()
                if self._collides([self.obj, self.plane]):
                    return True
            return False
        finally:
            self.hand.teleport(PARK)

    # ---- the attempt ------------------------------------------------------------------
    def _touching(self) -> tuple[dict[int, set[int]], set[int]]:
        """Finger → stages of its links touching anything; and the set of hand parts
        (−1 palm, finger index) touching the object."""
        h = self.hand
        touching: dict[int, set[int]] = {}
        on_object: set[int] = set()
        for c in pybullet.getContactPoints(bodyA=h.body, physicsClientId=self._cid):
            link, other = c[3], c[2]
            if other == h.body:
                continue
            f = h.finger_of_link.get(link, -1)
            if link in h.stage_of_link:
                touching.setdefault(f, set()).add(h.stage_of_link[link])
            if other == self.obj:
                on_object.add(f)
        return touching, on_object

    def _failed(self, target: np.ndarray) -> str | None:
        pos, _ = self.p.getBasePositionAndOrientation(self.obj)
        lin, _ = self.p.getBaseVelocity(self.obj)
        if not np.all(np.isfinite(pos)) or not np.all(np.isfinite(lin)):
            return "nan"
        if lin[2] > 3.0 or np.linalg.norm(lin[:2]) > 3.0 or lin[2] < -15.0:  # free fall is not a failure
            return "object_flung"
        base = self.p.getBasePositionAndOrientation(self.hand.body)[0]
        if np.linalg.norm(np.asarray(base) - target[:3, 3]) > 0.02:
            return "hand_off_constraint"
        return None

    def skip_free_space(self, step: float = 0.02, margin: float = 0.004) -> bool:
        """Advance every finger kinematically along its free-space stage-0 path (j1 turning,
        j2 straight, j3 following the linkage, ``GripperSpec.distal_angle``) to just before the
        first finger would touch anything, with the motor's joint velocities.

        Used only by the older ``SimParams.fast_150()`` trial. It was meant to be exact
        (until the first contact only the fingers move, on a fixed path), but measured it is
        neither exact nor cheap: it flipped ~4 % of labels against stepping the travel, and
        its collision queries cost more CPU than the steps they save
        (bench/sim_convergence.py). Returns False when no finger would touch anything before
        j1 reaches its limit (the hand closes on air; the fingers are then left just
        before the limit and the dynamic close curls them, as it would)."""
        h, p = self.hand, self.p
        q_open = self.spec.open_joints
        speed = self.spec.actuation["close_speed"]
        coupling = self.spec.distal_coupling or 1.0
        lo, hi = float(q_open[0]), self.spec.stroke_limit(self.hand.mode)
        finger_links = [j for js in h.joints for j in js]
        others = [self.obj, self.plane]

        def set_all(q1: float, vel: bool) -> None:
            for js in h.joints:
                p.resetJointState(h.body, js[0], q1, speed if vel else 0.0)
                p.resetJointState(h.body, js[1], float(q_open[1]), 0.0)
                q3 = self.spec.distal_angle(q1, float(q_open[1]))
                p.resetJointState(h.body, js[2], float(q3), -coupling * speed if vel else 0.0)

        def touches() -> bool:
            for other in others:
                for link in finger_links:
                    if p.getClosestPoints(h.body, other, distance=margin, linkIndexA=link):
                        return True
            return False

        q1 = lo
        while q1 + step <= hi:
            set_all(q1 + step, False)
            if touches():
                set_all(q1, True)
                return True
            q1 += step
        set_all(q1, True)  # closes on air: let the dynamic close finish the curl
        return False

    def attempt(self, position: np.ndarray, rotation: np.ndarray, type_index: int) -> AttemptResult:
        """Execute grasp type ``type_index`` at candidate (position, rotation): approach,
        close, take the support away, hold (each stage a method below)."""
        t0 = time.perf_counter()
        self.restore()
        palm = self.spec.palm_pose(position, rotation, type_index)
        self.hand.open(self.spec.grasp_types[type_index].mode)
        steps = self._approach(position, rotation, type_index, palm)

        def result(label: int, reason: str) -> AttemptResult:
            return AttemptResult(label, steps, time.perf_counter() - t0, reason)

        self.p.performCollisionDetection()
        for c in self.p.getContactPoints(bodyA=self.hand.body, bodyB=self.obj):
            if c[8] < -0.01:
                return result(SIM_FAILURE, "sim_failure:start_penetration")
        if self.params.skip_free_space:
            self.skip_free_space()
        closer = UnderactuatedClose(self.hand)
        steps += self._close(closer)
        why = self._failed(palm)
        if why:
            return result(SIM_FAILURE, f"sim_failure:{why}")
        # No early exit when the object is untouched here: fingers pressed on the plane
        # snap shut once it is removed and can still catch the falling object (measured:
        # 5 of 81 trials), so only the fall itself ends a trial early.
        label, reason, held_steps = self._hold(closer, palm)
        steps += held_steps
        return result(label, reason)

    def _approach(self, position: np.ndarray, rotation: np.ndarray, type_index: int, palm: np.ndarray) -> int:
        """Drive the open hand from the pre-grasp to the palm pose (or teleport it there);
        returns the simulation steps taken."""
        prm, p, hand = self.params, self.p, self.hand
        if not prm.approach:
            hand.teleport(palm)
            return 0
        steps = 0
        pre = self.spec.pregrasp_pose(position, rotation, type_index)
        hand.teleport(pre)
        n = max(1, int(prm.approach_s / prm.dt))
        for s in range(1, n + 1):
            target = palm.copy()
            a = s / n
            target[:3, 3] = (1 - a) * pre[:3, 3] + a * palm[:3, 3]
            hand.drive_to(target)
            p.stepSimulation()
            steps += 1
        for _ in range(int(0.05 / prm.dt)):  # let the base catch up with the target
            p.stepSimulation()
            steps += 1
        return steps

    def _close(self, closer: UnderactuatedClose) -> int:
        """Close the fingers until they stall (and settle) or the grip is quasi-static;
        returns the simulation steps taken.

        Quasi-static end of the close (fast path only): every finger joint moved less than
        close_static_rad over the last 24 steps and the object is at rest, 3 checks in a row.
        Such a grip no longer changes, though the stall detector may not call every finger
        stopped (a jittering contact), so squeezing on would only cost steps."""
        prm, hand = self.params, self.hand
        settle_left = int(prm.close_settle_s / prm.dt)
        static = prm.close_until_settled and prm.close_static_rad is not None
        finger_joints = [j for js in hand.joints for j in js]
        q_hist: list[np.ndarray] = []
        static_checks = 0
        steps = 0
        for k in range(1, int(prm.close_max_s / prm.dt) + 1):
            touching, _ = self._touching()
            done = closer.step(touching)
            pybullet.stepSimulation(physicsClientId=self._cid)
            steps += 1
            if done and prm.close_until_settled:
                settle_left -= 1
                if settle_left <= 0:
                    break
            if static and k % 4 == 0:
                js = pybullet.getJointStates(hand.body, finger_joints, physicsClientId=self._cid)
                q_hist.append(np.array([s[0] for s in js]))
                if len(q_hist) > 6:
                    q_hist.pop(0)
                    speed = np.linalg.norm(self.p.getBaseVelocity(self.obj)[0])
                    quiet = (
                        np.abs(q_hist[-1] - q_hist[0]).max() < prm.close_static_rad
                        and speed < prm.still_speed
                    )
                    static_checks = static_checks + 1 if quiet else 0
                    if static_checks >= 3:
                        break
        return steps

    def _hold(self, closer: UnderactuatedClose, palm: np.ndarray) -> tuple[int, str, int]:
        """Remove the support plane and keep squeezing for ``hold_s``: (label, reason, steps)."""
        prm, p, hand = self.params, self.p, self.hand
        set_body_collisions(p, self.plane, self.obj, False)
        set_body_collisions(p, self.plane, hand.body, False)
        z0 = p.getBasePositionAndOrientation(self.obj)[0][2]
        still = 0
        steps = 0
        for i in range(int(prm.hold_s / prm.dt)):
            touching, _ = self._touching()
            closer.step(touching)
            pybullet.stepSimulation(physicsClientId=self._cid)
            steps += 1
            if prm.early_exit and i % 4 == 3:
                z = p.getBasePositionAndOrientation(self.obj)[0][2]
                if z0 - z > prm.drop_m:
                    return DROPPED, "dropped", steps
                if prm.held_after_s is not None:
                    # at rest in the hand for 3 checks in a row after held_after_s: held
                    speed = np.linalg.norm(p.getBaseVelocity(self.obj)[0])
                    still = still + 1 if speed < prm.still_speed and z0 - z < 0.005 else 0
                    if (i + 1) * prm.dt >= prm.held_after_s and still >= 3:
                        _, on_object = self._touching()
                        if len(on_object) >= 2 and not self._failed(palm):
                            return HELD, "held", steps
        why = self._failed(palm)
        if why:
            return SIM_FAILURE, f"sim_failure:{why}", steps
        z = p.getBasePositionAndOrientation(self.obj)[0][2]
        _, on_object = self._touching()
        if z0 - z > prm.drop_m:
            return DROPPED, "dropped", steps
        if len(on_object) < 2:
            return DROPPED, "slipped", steps
        return HELD, "held", steps


__all__ = ["DROPPED", "HELD", "PARK", "SIM_FAILURE", "AttemptResult", "GraspWorld"]
