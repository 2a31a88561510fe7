"""The clearing cell in PyBullet: table, many objects, the simulated 3-Finger hand; checking
whether a returned grasp is reachable and executing it (grasp, lift, carry to the bin, open).

Built on ``multigrasp.sim``'s pieces — :class:`~multigrasp.sim.hand.Hand` (the hand from the
gripper spec), :class:`~multigrasp.sim.hand.UnderactuatedClose` (the Robotiq's
under-actuated close), ``world.connect``/``add_plane`` (the labelling physics settings) and
``objects.spawn`` — because ``GraspWorld`` holds exactly one object and ends at "the object is
still between the fingers once the plane is gone"; the clearing protocol needs a pile, a
lift *and* a carry, and to know which of many objects came along.

Reachability (free-floating hand, no arm, so no motion planner): the grasp is reachable when
the open hand of its type, at the pre-grasp and on the straight approach to the palm pose,
touches neither the table nor any object (PyBullet ``getClosestPoints`` against the true
scene: what a motion planner with a perfect scene model would check), and the approach
does not come from below the table.

Success, as the paper defines it: at least one object leaves the table in the hand and is
still in it when the hand is above the bin and the fingers open. Objects in the hand there
are removed from the scene (they are in the bin).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from multigrasp.gripper import GripperSpec
from multigrasp.sim.clearing import cameras
from multigrasp.sim.clearing.scene import WORKSPACE, ClearingScene, settle_all, spawn_scene
from multigrasp.sim.grasp import COLLISION_TOL, PARK
from multigrasp.sim.hand import Hand, UnderactuatedClose
from multigrasp.sim.world import SimParams, add_plane, connect

BIN_POSITION = np.array([0.0, 0.62, 0.40])  # palm position above the bin (outside the workspace)

SUCCESS = "success"
# failure causes
MISSED = "missed"  # the fingers closed without touching any object
NOT_LIFTED = "not_lifted"  # touched something, but nothing left the table with the hand
DROPPED = "dropped_in_transit"  # something was lifted but fell before the bin
SIM_FAILURE = "sim_failure"  # NaN state, hand torn off its constraint, …


@dataclass
class ExecParams:
    """Phases of one execution (seconds, metres). Physics settings are ``SimParams``'."""

    approach_s: float = 0.4
    close_max_s: float = 1.5
    close_settle_s: float = 0.25
    lift_m: float = 0.25
    lift_s: float = 0.8
    carry_s: float = 1.0
    hold_s: float = 0.25
    lifted_clearance: float = 0.02  # an object is off the table when its lowest point is this high
    path_samples: int = 6  # poses checked on the straight approach
    max_up: float = 0.0  # approach·z above this = from below the table
    settle_s: float = 1.5  # let the scene come to rest after an attempt


@dataclass
class ExecResult:
    outcome: str  # success | failure
    cause: str  # success | missed | not_lifted | dropped_in_transit | sim_failure
    held: list[int]  # scene object indices removed (in the bin)
    lifted: list[int]  # object indices off the table after the lift
    touched: list[int]  # object indices the hand touched while closing
    steps: int
    seconds: float
    put_back: list[int] = field(default_factory=list)


class ClearingWorld:
    """A PyBullet client holding the plane, the hand (parked) and a scene's objects."""

    def __init__(
        self,
        spec: GripperSpec,
        scene: ClearingScene,
        params: SimParams | None = None,
        exec_params: ExecParams | None = None,
        render: bool = True,
        workspace: np.ndarray = WORKSPACE,
    ):
        self.spec = spec
        # 150 iterations: what bench/results/clear_table* was made with (switch at its next rerun)
        self.params = params or SimParams.fast()
        self.xp = exec_params or ExecParams()
        self.workspace = np.asarray(workspace, float)
        self.p = connect(self.params, render=render)
        self.plane = add_plane(self.p)
        self.hand = Hand.spawn(self.p, spec, PARK)
        self.scene = scene
        self.bodies = spawn_scene(self.p, scene)  # index = scene object index
        for b in self.bodies:
            # Bullet's island sleeping: an object at rest for 2 s stops being integrated until
            # something touches it. The mesh objects carry up to ~80 convex parts each, and a
            # resting 13-object pile costs ~12 ms per step at 150 solver iterations awake vs
            # ~1 ms asleep; objects the hand (or a falling object) touches wake up and move
            # with the full physics, so grasps see the same solver as the labelling.
            self.p.changeDynamics(b, -1, activationState=self.p.ACTIVATION_STATE_ENABLE_SLEEPING)
        self.alive = [True] * len(self.bodies)
        settle_all(self.p, self.bodies, 0.5, self.params.dt)
        self._last_inside = {i: np.array(self.position(i)) for i in range(len(self.bodies))}

    def close(self) -> None:
        if self.p.isConnected():
            self.p.disconnect()

    # ---- state ------------------------------------------------------------------------
    def remaining(self) -> list[int]:
        return [i for i, a in enumerate(self.alive) if a]

    def position(self, i: int) -> np.ndarray:
        return np.array(self.p.getBasePositionAndOrientation(self.bodies[i])[0])

    def object_of_body(self, body: int) -> int | None:
        try:
            i = self.bodies.index(int(body))
        except ValueError:
            return None
        return i if self.alive[i] else None

    def capture(self, rng: np.random.Generator) -> cameras.Capture:
        return cameras.capture(self.p, rng, self.workspace)

    def target_object(self, point: np.ndarray, cap: cameras.Capture) -> int | None:
        """The object a grasp aims at: the one whose observed point lies nearest to the
        grasp's candidate point (the cameras' segmentation says which body a point is on)."""
        if len(cap.world_points) == 0:
            return None
        d = np.linalg.norm(cap.world_points - np.asarray(point), axis=1)
        for j in np.argsort(d)[:20]:
            i = self.object_of_body(int(cap.world_bodies[j]))
            if i is not None:
                return i
        return None

    # ---- reachability -------------------------------------------------------------------
    def _others(self) -> list[int]:
        return [self.plane] + [b for b, a in zip(self.bodies, self.alive) if a]

    def _collides(self) -> bool:
        p, b = self.p, self.hand.body
        for other in self._others():
            for c in p.getClosestPoints(b, other, distance=0.0):
                if c[8] < -COLLISION_TOL:
                    return True
        return False

    def reachable(self, palm: np.ndarray, pregrasp: np.ndarray, type_index: int) -> tuple[bool, str]:
        """(ok, why): the approach is not from below the table, and the open hand of this
        type is collision-free at the pre-grasp, on the straight path and at the palm pose."""
        approach = palm[:3, 2]
        if float(approach @ np.array(cameras.TABLE_PLANE[:3])) > self.xp.max_up:
            return False, "from_below"
        hand = self.hand
        hand.open(self.spec.grasp_types[type_index].mode)
        try:
            for s in np.linspace(0.0, 1.0, self.xp.path_samples + 1):
                pose = palm.copy()
                pose[:3, 3] = (1 - s) * pregrasp[:3, 3] + s * palm[:3, 3]
                hand.teleport(pose)
                self.p.performCollisionDetection()
                if self._collides():
                    return False, "pregrasp_collision" if s == 0.0 else "approach_collision"
            return True, "ok"
        finally:
            hand.teleport(PARK)

    # ---- execution ----------------------------------------------------------------------
    def _touching(self) -> tuple[dict[int, set[int]], set[int]]:
        """Finger → stages of its links touching anything; object indices touching the hand."""
        h = self.hand
        touching: dict[int, set[int]] = {}
        objs: set[int] = set()
        for c in self.p.getContactPoints(bodyA=h.body):
            link, other = c[3], c[2]
            if other == h.body:
                continue
            if link in h.stage_of_link:
                touching.setdefault(h.finger_of_link[link], set()).add(h.stage_of_link[link])
            i = self.object_of_body(other)
            if i is not None:
                objs.add(i)
        return touching, objs

    def _off_table(self, i: int) -> bool:
        return self.p.getAABB(self.bodies[i])[0][2] > self.xp.lifted_clearance

    def _broken(self, target: np.ndarray) -> bool:
        base = np.asarray(self.p.getBasePositionAndOrientation(self.hand.body)[0])
        if not np.all(np.isfinite(base)) or np.linalg.norm(base - target[:3, 3]) > 0.03:
            return True
        for i in self.remaining():
            pos = self.position(i)
            if not np.all(np.isfinite(pos)):
                return True
        return False

    def _move(self, closer: UnderactuatedClose, start: np.ndarray, end: np.ndarray, seconds: float) -> int:
        n = max(1, int(seconds / self.params.dt))
        for s in range(1, n + 1):
            a = s / n
            a = a * a * (3 - 2 * a)  # smooth start and stop: no jerk that flings the object
            target = end.copy()
            target[:3, 3] = (1 - a) * start[:3, 3] + a * end[:3, 3]
            self.hand.drive_to(target)
            touching, _ = self._touching()
            closer.step(touching)
            self.p.stepSimulation()
        return n

    def execute(self, palm: np.ndarray, pregrasp: np.ndarray, type_index: int) -> ExecResult:
        """Grasp with type ``type_index`` (its mode; the palm pose already carries its palm
        offset), lift, carry to the bin, and open there."""
        t0 = time.perf_counter()
        p, hand, xp, dt = self.p, self.hand, self.xp, self.params.dt
        steps = 0
        hand.open(self.spec.grasp_types[type_index].mode)
        if self.params.approach:  # step the straight approach from the pre-grasp
            hand.teleport(pregrasp)
            n = max(1, int(xp.approach_s / dt))
            for s in range(1, n + 1):
                target = palm.copy()
                target[:3, 3] = (1 - s / n) * pregrasp[:3, 3] + (s / n) * palm[:3, 3]
                hand.drive_to(target)
                p.stepSimulation()
            for _ in range(int(0.05 / dt)):
                p.stepSimulation()
            steps += n + int(0.05 / dt)
        else:
            # the labelling's fast setting: the approach was checked collision-free against the
            # true scene (``reachable``), so stepping the open hand through free space changes
            # nothing and the hand is placed at the palm pose directly
            hand.teleport(palm)
        closer = UnderactuatedClose(hand)
        settle_left = int(xp.close_settle_s / dt)
        touched: set[int] = set()  # every object the hand touched while closing
        for _ in range(int(xp.close_max_s / dt)):
            touching, objs = self._touching()
            touched |= objs
            done = closer.step(touching)
            p.stepSimulation()
            steps += 1
            if done:
                settle_left -= 1
                if settle_left <= 0:
                    break

        def finish(cause: str, held: list[int], lifted: list[int]) -> ExecResult:
            for i in held:  # in the bin
                p.removeBody(self.bodies[i])
                self.alive[i] = False
            hand.teleport(PARK)
            hand.open("basic")
            nonlocal steps
            steps += self._after_attempt()
            put_back = self.restore_workspace()
            return ExecResult(
                SUCCESS if cause == SUCCESS else "failure",
                cause,
                sorted(held),
                sorted(lifted),
                sorted(touched),
                steps,
                time.perf_counter() - t0,
                put_back,
            )

        if self._broken(palm):
            return finish(SIM_FAILURE, [], [])
        lift = palm.copy()
        lift[2, 3] += xp.lift_m
        steps += self._move(closer, palm, lift, xp.lift_s)
        if self._broken(lift):
            return finish(SIM_FAILURE, [], [])
        _, in_hand = self._touching()
        lifted = [i for i in in_hand if self._off_table(i)]
        if not lifted:
            return finish(NOT_LIFTED if touched else MISSED, [], [])
        carry = lift.copy()
        carry[:3, 3] = BIN_POSITION
        steps += self._move(closer, lift, carry, xp.carry_s)
        for _ in range(int(xp.hold_s / dt)):
            touching, _ = self._touching()
            closer.step(touching)
            p.stepSimulation()
            steps += 1
        if self._broken(carry):
            return finish(SIM_FAILURE, [], lifted)
        _, in_hand = self._touching()
        held = [i for i in in_hand if self._off_table(i)]
        return finish(SUCCESS if held else DROPPED, held, lifted)

    # ---- after an attempt ---------------------------------------------------------------
    def _after_attempt(self) -> int:
        bodies = [self.bodies[i] for i in self.remaining()]
        settle_all(self.p, bodies, self.xp.settle_s, self.params.dt)
        return int(self.xp.settle_s / self.params.dt)

    def _inside(self, pos: np.ndarray) -> bool:
        lo, hi = self.workspace
        return bool(np.all(pos[:2] >= lo[:2] + 0.02) and np.all(pos[:2] <= hi[:2] - 0.02) and pos[2] > -0.05)

    def restore_workspace(self) -> list[int]:
        """Objects knocked out of the workspace go back near where they left it: on the line
        from where they were last seen inside toward the centre, at the first spot where they
        touch nothing, dropped from just above the table (the paper's reset rule)."""
        moved = []
        p = self.p
        for i in self.remaining():
            pos = self.position(i)
            if self._inside(pos):
                self._last_inside[i] = pos
                continue
            b = self.bodies[i]
            exit_xy = self._last_inside[i][:2]
            half = float(np.linalg.norm(np.asarray(p.getAABB(b)[1]) - p.getAABB(b)[0])) / 2
            quat = p.getBasePositionAndOrientation(b)[1]
            for shrink in np.linspace(1.0, 0.0, 11):
                xy = exit_xy * shrink
                lim = self.workspace[1][:2] - 0.05
                xy = np.clip(xy, -lim, lim)
                target = [float(xy[0]), float(xy[1]), half + 0.005]
                p.resetBasePositionAndOrientation(b, target, quat)
                p.resetBaseVelocity(b, [0, 0, 0], [0, 0, 0])
                p.performCollisionDetection()
                clear = all(not p.getClosestPoints(b, o, distance=0.0) for o in self._others() if o != b)
                if clear:
                    break
            moved.append(i)
        if moved:
            settle_all(p, [self.bodies[i] for i in self.remaining()], 1.5, self.params.dt)
            for i in self.remaining():
                pos = self.position(i)
                if self._inside(pos):
                    self._last_inside[i] = pos
        return moved


__all__ = [
    "BIN_POSITION",
    "DROPPED",
    "MISSED",
    "NOT_LIFTED",
    "SIM_FAILURE",
    "SUCCESS",
    "ClearingWorld",
    "ExecParams",
    "ExecResult",
]
