"""The Robotiq 3-Finger gripper in PyBullet, generated from the gripper spec.

Why generated: the collision filters, the network's crop and the simulator must agree on one
geometry, so the URDF is written from :class:`multigrasp.gripper.GripperSpec` (palm box,
finger bases, scissor axes, link lengths/thickness/width, open pose, torques, friction) and
never edited by hand. A different spec file gives a different simulated hand.

Structure (all frames follow ``multigrasp.gripper``): the base link is the palm with its
link *and* inertial origin at the centre of the palm face (PyBullet reports a base's pose
at its inertial frame, so an offset there would shift every grasp), the box behind the face
(z ≤ 0). Each finger is ``scissor`` (revolute at the finger's pivot below the palm face,
about an axis parallel to the closing direction: a tilt; the thumb's is locked at 0) → a
base link up to the knuckle → ``j1`` proximal → ``j2`` middle → ``j3`` distal, each
revolute about the link's −y so that a positive angle turns the finger inward, exactly as
``GripperSpec.finger_link_poses`` defines; joint limits are the spec's. The base floats
freely and is driven by a fixed constraint (no arm).

The close is under-actuated like the real hand (one motor per finger): each finger's
proximal joint turns until the finger meets resistance, then the middle and distal joints
curl (see :class:`UnderactuatedClose`). Whether the proximal or only the distal link meets
the object — which the palm offset decides — makes the grip encompassing or fingertip.

The fingers collide with each other (PyBullet's self-collision, every link against the links
of the other fingers; a finger's own links and the palm, which overlap at their joints by
construction, are left out): in pinch, B and C press against each other and A against them,
as the real fingers do, instead of passing through.
"""

from __future__ import annotations

import hashlib
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pybullet

from multigrasp import atomic
from multigrasp.gripper import GripperSpec, GripperSpecError

LINK_NAMES = ("scissor", "proximal", "middle", "distal")
PALM_MASS = 1.2  # kg; the real hand is 2.3 kg but the base is constraint-driven anyway
LINK_MASS = (0.02, 0.08, 0.05, 0.04)


def _required(spec: GripperSpec, key: str) -> float:
    if key not in spec.actuation:
        raise GripperSpecError(
            f"gripper spec {spec.source}: [actuation] lacks {key!r} (needed by the simulator)"
        )
    return spec.actuation[key]


def _box(half: np.ndarray, xyz: np.ndarray) -> str:
    size = " ".join(f"{2 * h:.6f}" for h in half)
    org = " ".join(f"{v:.6f}" for v in xyz)
    return f'<origin xyz="{org}" rpy="0 0 0"/><geometry><box size="{size}"/></geometry>'


def _inertial(mass: float, half: np.ndarray) -> str:
    # Solid-box inertia about the link origin's axes (parallel axis ignored: light links).
    x, y, z = 2 * np.asarray(half)
    ixx, iyy, izz = mass / 12 * (y * y + z * z), mass / 12 * (x * x + z * z), mass / 12 * (x * x + y * y)
    return (
        f'<inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{mass}"/>'
        f'<inertia ixx="{ixx:.3e}" iyy="{iyy:.3e}" izz="{izz:.3e}" ixy="0" ixz="0" iyz="0"/></inertial>'
    )


def hand_urdf(spec: GripperSpec) -> str:
    """URDF text of the simulated hand, derived from ``spec`` alone."""
    mu = _required(spec, "friction")
    half_palm = spec.palm_size / 2
    parts = [f'<?xml version="1.0"?>\n<robot name="{spec.name}">']
    contact = (
        f'<contact><lateral_friction value="{mu}"/><spinning_friction value="0.003"/>'
        f'<rolling_friction value="0.0001"/><restitution value="0"/></contact>'
    )
    parts.append(
        f'<link name="palm">{contact}{_inertial(PALM_MASS, half_palm)}'
        f"<collision>{_box(half_palm, np.array([0, 0, -half_palm[2]]))}</collision>"
        f"<visual>{_box(half_palm, np.array([0, 0, -half_palm[2]]))}</visual></link>"
    )
    th, w = spec.link_thickness / 2, spec.link_width / 2
    for finger in spec.fingers:
        u0 = np.array([finger.outward[0], finger.outward[1], 0.0])
        yaw = float(np.arctan2(u0[1], u0[0]))  # scissor link frame: x = outward, z = approach
        n = finger.name
        # The tilt is about the palm's x axis; in the yawed frame that is ±x. Its sign makes a
        # positive joint angle tilt the finger away from the centre plane (GripperSpec.tilt).
        ax = -np.sign(finger.base[1]) * np.cos(yaw)
        lo_s, hi_s = spec.scissor_limits if finger.scissor_sign else (0.0, 0.0)
        pivot = spec.pivot(finger)
        parts.append(f'<link name="{n}_scissor">{_inertial(LINK_MASS[0], np.full(3, 0.005))}</link>')
        parts.append(
            f'<joint name="{n}_scissor" type="revolute"><parent link="palm"/><child link="{n}_scissor"/>'
            f'<origin xyz="{pivot[0]:.6f} {pivot[1]:.6f} {pivot[2]:.6f}" rpy="0 0 {yaw:.6f}"/>'
            f'<axis xyz="{ax if ax else 1.0:.1f} 0 0"/><limit lower="{lo_s}" upper="{hi_s}" effort="50" velocity="3"/></joint>'
        )
        parent, offset = f"{n}_scissor", spec.base_link
        for k, length in enumerate(spec.link_lengths):
            link = f"{n}_{LINK_NAMES[k + 1]}"
            half = np.array([th, w, length / 2])
            parts.append(
                f'<link name="{link}">{contact}{_inertial(LINK_MASS[k + 1], half)}'
                f"<collision>{_box(half, np.array([0, 0, length / 2]))}</collision>"
                f"<visual>{_box(half, np.array([0, 0, length / 2]))}</visual></link>"
            )
            lo, hi = spec.joint_limits[k]
            parts.append(
                f'<joint name="{n}_j{k + 1}" type="revolute"><parent link="{parent}"/><child link="{link}"/>'
                f'<origin xyz="0 0 {offset:.6f}" rpy="0 0 0"/><axis xyz="0 -1 0"/>'
                f'<limit lower="{lo}" upper="{hi}" effort="20" velocity="4"/>'
                f'<dynamics damping="0.0" friction="0.0"/></joint>'
            )
            parent, offset = link, length
    parts.append("</robot>\n")
    return "\n".join(parts)


def urdf_path(spec: GripperSpec) -> Path:
    """Write the URDF once per spec content (keyed by hash) and return its path."""
    text = hand_urdf(spec)
    digest = hashlib.sha256(text.encode()).hexdigest()[:12]
    path = Path(tempfile.gettempdir()) / f"multigrasp-hand-{spec.name}-{digest}.urdf"
    if not path.exists():  # every datagen worker may get here at once
        atomic.write_text(path, text)
    return path


@dataclass
class Hand:
    """A spawned hand: body id, joint indices per finger, the base constraint and the spec."""

    p: object  # a pybullet client module/connection (bullet_client.BulletClient)
    spec: GripperSpec
    body: int
    scissor: list[int]  # joint index per finger
    joints: list[list[int]]  # per finger: [j1, j2, j3] joint indices (== link indices)
    finger_of_link: dict[int, int]  # link index -> finger index (-1: palm)
    stage_of_link: dict[int, int]  # link index -> 0 proximal, 1 middle, 2 distal
    constraint: int = -1
    mode: str = "basic"
    palm_pose: np.ndarray = field(default_factory=lambda: np.eye(4))

    @classmethod
    def spawn(cls, p, spec: GripperSpec, pose: np.ndarray | None = None) -> Hand:
        pose = np.eye(4) if pose is None else pose
        pos, quat = _pose_to_pq(pose)
        flags = p.URDF_USE_SELF_COLLISION | p.URDF_USE_SELF_COLLISION_EXCLUDE_ALL_PARENTS
        body = p.loadURDF(str(urdf_path(spec)), pos, quat, useFixedBase=False, flags=flags)
        names = {p.getJointInfo(body, j)[1].decode(): j for j in range(p.getNumJoints(body))}
        scissor, joints, finger_of_link, stage_of_link = [], [], {-1: -1}, {}
        for f, finger in enumerate(spec.fingers):
            scissor.append(names[f"{finger.name}_scissor"])
            finger_of_link[names[f"{finger.name}_scissor"]] = f
            js = [names[f"{finger.name}_j{k + 1}"] for k in range(len(spec.link_lengths))]
            joints.append(js)
            for k, j in enumerate(js):
                finger_of_link[j], stage_of_link[j] = f, k
        hand = cls(p, spec, body, scissor, joints, finger_of_link, stage_of_link, palm_pose=pose.copy())
        all_j = list(range(p.getNumJoints(body)))
        p.setJointMotorControlArray(body, all_j, p.VELOCITY_CONTROL, forces=[0.0] * len(all_j))
        hand.constraint = p.createConstraint(
            body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], pos, [0, 0, 0, 1], quat
        )
        p.changeConstraint(hand.constraint, pos, quat, maxForce=1000)
        hand.open("basic")
        return hand

    # ---- pose ---------------------------------------------------------------------------
    def teleport(self, palm_pose: np.ndarray) -> None:
        """Put the palm frame at ``palm_pose`` (4×4) at once (no free-space stepping)."""
        pos, quat = _pose_to_pq(palm_pose)
        self.p.resetBasePositionAndOrientation(self.body, pos, quat)
        self.p.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0])
        self.p.changeConstraint(self.constraint, pos, quat, maxForce=1000)
        self.palm_pose = palm_pose.copy()

    def drive_to(self, palm_pose: np.ndarray, max_force: float = 1000.0) -> None:
        """Move the constraint target; the base follows over the next steps."""
        pos, quat = _pose_to_pq(palm_pose)
        self.p.changeConstraint(self.constraint, pos, quat, maxForce=max_force)
        self.palm_pose = palm_pose.copy()

    def base_pose(self) -> np.ndarray:
        pos, quat = self.p.getBasePositionAndOrientation(self.body)
        from scipy.spatial.transform import Rotation

        out = np.eye(4)
        out[:3, :3] = Rotation.from_quat(quat).as_matrix()
        out[:3, 3] = pos
        return out

    # ---- fingers ------------------------------------------------------------------------
    def scissor_angles(self, mode: str) -> list[float]:
        if mode not in self.spec.modes:
            raise GripperSpecError(
                f"unknown mode {mode!r}; the spec {self.spec.source} has {list(self.spec.modes)}"
            )
        return [self.spec.modes[mode] * f.scissor_sign for f in self.spec.fingers]

    def open(self, mode: str) -> None:
        """Reset the fingers to the spec's open pose in ``mode`` (kinematic, zero velocity)."""
        p, b = self.p, self.body
        self.mode = mode
        for f, ang in enumerate(self.scissor_angles(mode)):
            p.resetJointState(b, self.scissor[f], ang, 0.0)
            for j, q in zip(self.joints[f], self.spec.open_joints):
                p.resetJointState(b, j, float(q), 0.0)
        self.hold_scissor()
        for f in range(len(self.joints)):
            p.setJointMotorControlArray(
                b,
                self.joints[f],
                p.POSITION_CONTROL,
                targetPositions=[float(q) for q in self.spec.open_joints],
                forces=[5.0] * len(self.joints[f]),
            )

    def hold_scissor(self) -> None:
        self.p.setJointMotorControlArray(
            self.body,
            self.scissor,
            self.p.POSITION_CONTROL,
            targetPositions=self.scissor_angles(self.mode),
            forces=[50.0] * len(self.scissor),
        )


class UnderactuatedClose:
    """Per-finger state machine reproducing the Robotiq's mechanical under-actuation.

    Why a state machine: the real finger has one motor and a linkage that transfers motion
    to the next phalanx when the previous one is blocked. In simulation: stage 0 drives j1
    (j2 held straight, j3 following the linkage, ``GripperSpec.distal_angle``); a contact on
    the proximal/middle link or a j1 stall (blocked, or at the end of its travel) moves to
    stage 1 (j2 curls, j1 keeps pushing, j3 still follows the linkage); a contact on the
    middle/distal link or j2 blocked short of its limit moves to stage 2 (j3 curls). A j2 at
    its limit with nothing touched is not blocked: a free close ends with the finger curled at
    j2 and the distal joint at its outer limit, in front of the palm, as the real hand's free
    close does. A contact on the distal link only (fingertip grip, palm far from the object)
    locks j2/j3 and keeps pushing j1. Motors keep their torque through the hold, like the real
    hand's worm gear. In a mode whose fingers close onto each other (pinch), ``joint_1`` stops
    at the spec's stroke limit, where the pads meet, and reaching it is not a reason to curl.
    Torques are the same in every mode: the real hand's force setting is (15–60 N per finger).

    A stall is measured over the steps since the finger last changed stage: a joint held still
    in the stage before (j2 in stage 0) is not stalled the moment it starts to move.
    """

    # A joint has stalled when it moved less than STALL_RAD over the last STALL_STEPS steps
    # (a window, not an instantaneous speed: joints in contact-rich grips jitter at
    # ±0.1 rad/s while going nowhere).
    STALL_RAD = 0.005
    STALL_STEPS = 12

    def __init__(self, hand: Hand, torque_scale: float = 1.0):
        self.hand = hand
        spec = hand.spec
        base = np.array(
            [
                _required(spec, "proximal_torque"),
                _required(spec, "middle_torque"),
                _required(spec, "distal_torque"),
            ]
        )
        factor = torque_scale
        self.stroke = spec.stroke_limit(hand.mode)
        self.stroke_limited = self.stroke < spec.joint_limits[0][1] - 1e-9
        # the pads meet before the linkage's own end of travel: no curl at the stroke (pinch)
        self.pads_meet = self.stroke < (spec.coupled_stop() or spec.joint_limits[0][1]) - 1e-9
        self.j2_max = float(spec.joint_limits[1][1])
        self.coupling = spec.distal_coupling or 1.0
        self.torques = []
        for finger in spec.fingers:
            t = base * factor * (_required(spec, "thumb_torque_factor") if finger.scissor_sign == 0 else 1.0)
            self.torques.append(t)
        self.speed = _required(spec, "close_speed")
        n = len(spec.fingers)
        self.stage = [0] * n
        self.tip_locked = [False] * n
        self.locked_at: list[tuple[float, float] | None] = [None] * n
        self.history: list[list[np.ndarray]] = [[] for _ in range(n)]
        self.stalled = np.zeros((n, 3), bool)
        self.settled_steps = 0
        self._last: dict[int, tuple] = {}
        self._cid = hand.p._client
        self._all = [j for js in hand.joints for j in js]

    def _send(self, joint: int, mode: int, target: float, force: float, velocity: float = 0.0) -> None:
        """Set a joint motor, skipping the call when the command is unchanged: PyBullet keeps
        a motor's command across steps, and the calls were ~20 % of a trial's CPU time.
        ``velocity``: a position target's own speed (a moving target is tracked without lag)."""
        cmd = (mode, target, force, velocity)
        if self._last.get(joint) == cmd:
            return
        self._last[joint] = cmd
        if mode == pybullet.VELOCITY_CONTROL:
            pybullet.setJointMotorControl2(
                self.hand.body, joint, mode, targetVelocity=target, force=force, physicsClientId=self._cid
            )
        else:
            pybullet.setJointMotorControl2(
                self.hand.body,
                joint,
                mode,
                targetPosition=target,
                targetVelocity=velocity,
                force=force,
                physicsClientId=self._cid,
            )

    def _next_stage(self, f: int, st: int, q: np.ndarray, t: set[int], at_stroke: bool, met: bool) -> int:
        """Finger ``f``'s stage after this step's contacts ``t`` and stalls (one stage a step:
        a stall is measured from the stage's first step). ``met``: the finger presses on
        another finger, which in pinch is where its stroke ends."""
        nxt = st
        if st == 0:
            blocked = self.stalled[f, 0] and not (self.pads_meet and (at_stroke or met))
            nxt = 1 if t & {0, 1} or blocked else 0
        elif st == 1:
            blocked = self.stalled[f, 1] and q[1] < self.j2_max - 0.01
            nxt = 2 if t & {1, 2} or blocked else 1
        if nxt != st:
            self.history[f].clear()
            self.stalled[f] = False
        return nxt

    def _meeting(self) -> set[int]:
        """Fingers pressing on another finger (the hand's contacts with itself)."""
        h = self.hand
        return {
            h.finger_of_link.get(link, -1)
            for c in pybullet.getContactPoints(bodyA=h.body, bodyB=h.body, physicsClientId=self._cid)
            if c[8] < 5e-4
            for link in (c[3], c[4])
        }

    def step(self, touching: dict[int, set[int]]) -> bool:
        """Apply motor commands for one physics step. ``touching[f]`` = stages of finger f's
        links that touch anything. Returns True once every finger has stopped moving."""
        h = self.hand
        vel, pos = pybullet.VELOCITY_CONTROL, pybullet.POSITION_CONTROL
        states = pybullet.getJointStates(h.body, self._all, physicsClientId=self._cid)
        moving = False
        meeting = self._meeting() if self.pads_meet else set()
        for f, js in enumerate(h.joints):
            q = np.array([s[0] for s in states[3 * f : 3 * f + 3]])
            dq = np.array([s[1] for s in states[3 * f : 3 * f + 3]])
            hist = self.history[f]
            hist.append(q)
            if len(hist) > self.STALL_STEPS:
                hist.pop(0)
                self.stalled[f] = np.abs(q - hist[0]) < self.STALL_RAD
            t = touching.get(f, set())
            st = self.stage[f]
            if st == 0 and not self.tip_locked[f] and t == {2}:
                self.tip_locked[f] = True
                self.locked_at[f] = (float(q[1]), float(q[2]))
            at_stroke = self.stroke_limited and q[0] >= self.stroke - 1e-3
            if not self.tip_locked[f]:
                st = self.stage[f] = self._next_stage(f, st, q, t, at_stroke, f in meeting)
            torq = self.torques[f]
            # j1 pushes inward at its torque limit, up to the mode's stroke.
            if at_stroke:
                self._send(js[0], pos, self.stroke, torq[0])
            else:
                self._send(js[0], vel, self.speed, torq[0])
            if self.tip_locked[f]:
                q2, q3 = self.locked_at[f]
                self._send(js[1], pos, q2, torq[1])
                self._send(js[2], pos, q3, torq[2])
            else:
                if st >= 1:
                    self._send(js[1], vel, self.speed, torq[1])
                else:
                    self._send(js[1], pos, float(h.spec.open_joints[1]), torq[1])
                if st >= 2:
                    self._send(js[2], vel, self.speed, torq[2])
                else:
                    follow = -self.coupling * dq[0] - (dq[1] if st >= 1 else 0.0)
                    self._send(js[2], pos, h.spec.distal_angle(q[0], q[1]), torq[2], float(follow))
            active = (
                [0]
                + ([1] if st >= 1 and not self.tip_locked[f] else [])
                + ([2] if st >= 2 and not self.tip_locked[f] else [])
            )
            if not all(self.stalled[f, a] for a in active):
                moving = True
        self.settled_steps = 0 if moving else self.settled_steps + 1
        return not moving


def _pose_to_pq(pose: np.ndarray) -> tuple[list[float], list[float]]:
    from scipy.spatial.transform import Rotation

    return list(map(float, pose[:3, 3])), list(map(float, Rotation.from_matrix(pose[:3, :3]).as_quat()))


__all__ = ["Hand", "UnderactuatedClose", "hand_urdf", "urdf_path"]
