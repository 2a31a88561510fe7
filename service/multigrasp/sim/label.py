"""Labelling one sample: an object at rest, two rendered views, GEN, and n attempts per kept
candidate (paper Sec. IV-B).

A *sample* is one object instance (id, size, mass) in one resting pose seen by one view
pair. Steps: drop the object on the plane and let it settle; render the two depth views
(54° apart) with sensor noise; assemble the cloud with the known table plane removed
(``multigrasp.cloud.assemble``, exactly as the service does at run time); propose k
candidates with ``multigrasp.gen.generate`` and place each type's palm along the approach as the
service does (``multigrasp.placement``: backed off where the closing hand would meet the table);
keep those where at least one grasp type's open hand is free of the object and the plane on
its whole approach (checked on the PyBullet geometry); attempt every collision-free type; a type that collides before execution is
labelled 0 without simulation and marked in ``collided``.

Why not the paper's rule (keep a candidate only if *no* type collides): near the table the
power types' open fingers (93.6 mm past the candidate at their 1.9 cm palm offset) collide on
most candidates of small and medium objects — the paper reports the same — so the strict rule
would throw away most fingertip grasps with them. The strict subset is recoverable from the
shards: rows where ``cand_collided`` is all False (the card reports rates over both).

Every random choice comes from one ``numpy.random.Generator`` seeded by the caller, and the
physics restarts from a saved state for each attempt, so a sample is a pure function of
(object id, seed, settings).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pybullet
from scipy.spatial.transform import Rotation

from multigrasp.cloud import assemble
from multigrasp.gen import Candidates, generate
from multigrasp.gripper import GripperSpec
from multigrasp.placement import place
from multigrasp.sim import camera
from multigrasp.sim.grasp import SIM_FAILURE, GraspWorld
from multigrasp.sim.objects import ObjectInstance, sample_instance, spawn

TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)  # a tuple: cloud.assemble compares `table != "auto"`


@dataclass
class LabelSettings:
    """How many candidates per sample and how the views are rendered."""

    k: int = 100  # GEN candidates per sample (k/2 points × 2 orientations); most collide
    max_kept: int = 8  # candidates labelled per sample (more poses beat more grasps per pose)
    placement: bool = True  # the service's finger placement: the palm depth per (candidate, type)
    flat_fraction: float = 0.0  # share of objects dropped lying flat (place_object)
    voxel_size: float = 0.003
    intrinsics: camera.Intrinsics = field(default_factory=camera.Intrinsics)
    noise: camera.Noise = field(default_factory=camera.Noise)

    def as_dict(self) -> dict:
        return {
            "k": self.k,
            "max_kept": self.max_kept,
            "placement": self.placement,
            "flat_fraction": self.flat_fraction,
            "voxel_size": self.voxel_size,
            "intrinsics": vars(self.intrinsics),
            "noise": vars(self.noise),
        }


@dataclass
class Sample:
    object_id: str
    scale: float
    mass: float
    points: np.ndarray  # P×3 world (table removed, voxelised)
    point_view: np.ndarray  # P uint8
    camera_poses: np.ndarray  # 2×4×4
    cand_positions: np.ndarray  # K×3
    cand_rotations: np.ndarray  # K×3×3
    labels: np.ndarray  # K×n int8
    timings: dict[str, float]  # CPU seconds of this process per stage (the machine is shared)
    generated: int = 0
    collided: np.ndarray | None = None  # K×n bool: type collides before execution (label 0, not simulated)


def choose_object(rng: np.random.Generator, pool: list[str], named_fraction: float = 0.4) -> str:
    """An object id from ``pool``: the named household-like models are a few dozen of a
    thousand ids, so they are drawn ``named_fraction`` of the time, not 3 %."""
    named = [i for i in pool if not i.startswith("random_")]
    blobs = [i for i in pool if i.startswith("random_")]
    if named and (not blobs or rng.random() < named_fraction):
        return str(named[rng.integers(len(named))])
    return str(blobs[rng.integers(len(blobs))])


_AXIS_TO_Z = {
    0: Rotation.from_euler("y", 90, degrees=True),
    1: Rotation.from_euler("x", 90, degrees=True),
    2: Rotation.identity(),
}


def place_object(
    world: GraspWorld,
    inst: ObjectInstance,
    rng: np.random.Generator,
    upright_fraction: float = 0.5,
    flat_fraction: float = 0.0,
) -> int:
    """Drop ``inst`` onto the plane near the origin and let it settle; its velocities are
    zeroed so the snapshot is at rest. ``upright_fraction`` of the time it starts upright
    (longest axis vertical, random yaw) — it may still topple — ``flat_fraction`` of the time
    lying flat (shortest axis vertical, random yaw: the low objects whose grasps must not
    touch the table), otherwise in a uniformly random orientation."""
    p = world.p
    r = rng.random()
    if r < upright_fraction + flat_fraction:
        pick = np.argmax if r < upright_fraction else np.argmin
        to_z = _AXIS_TO_Z[int(pick(inst.model.extent))]
        quat = (Rotation.from_euler("z", rng.uniform(0, 2 * np.pi)) * to_z).as_quat()
    else:
        quat = Rotation.random(random_state=rng).as_quat()
    xy = rng.uniform(-0.02, 0.02, 2)
    body = spawn(
        p,
        inst,
        (xy[0], xy[1], float(np.linalg.norm(inst.extent)) / 2 + 0.005),
        quat,
        color=list(rng.uniform(0.2, 0.9, 3)) + [1.0],
    )
    world.set_object(body)
    from multigrasp.sim.world import settle

    settle(p, body, max_s=1.5, dt=world.params.dt)
    p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0])
    world.snapshot()
    return body


def render_views(world: GraspWorld, target: np.ndarray, rng: np.random.Generator, settings: LabelSettings):
    """Two noisy depth views of ``target``: camera-frame clouds and camera→world poses."""
    poses = camera.view_pair(target, rng)
    clouds = []
    for pose in poses:
        depth, _ = camera.render_depth(world.p, pose, settings.intrinsics)
        depth = camera.add_noise(depth, rng, settings.noise)
        clouds.append(camera.depth_to_points(depth, np.eye(4), settings.intrinsics))
    return clouds, poses


def _candidates(
    scene, spec: GripperSpec, settings: LabelSettings, seed: int
) -> tuple[Candidates, np.ndarray]:
    """The frames to label and the types each may carry (rows × n bool). With ``placement``
    on, these are the service's placed rows (:func:`multigrasp.placement.place` against the
    known table): a row's frame is moved back by its back-off, so the stored frame, the
    simulated palm and the training crop are those the service scores; a (candidate, type)
    that no depth places is not offered (labelled 0 as collided). Off: GEN's frames, all types."""
    cands = generate(scene, settings.k, seed=seed)
    if not settings.placement:
        return cands, np.ones((len(cands), spec.n_types), bool)
    placed = place(cands, spec, scene.table_plane)
    return placed.candidates, placed.types


def label_sample(
    world: GraspWorld, object_id: str, rng: np.random.Generator, settings: LabelSettings | None = None
) -> Sample:
    """One labelled sample of ``object_id`` (see the module docstring)."""
    settings = settings or LabelSettings()
    spec: GripperSpec = world.spec
    t = {"setup": 0.0, "render": 0.0, "gen": 0.0, "collision": 0.0, "physics": 0.0}
    t0 = time.process_time()
    inst = sample_instance(object_id, rng)
    body = place_object(world, inst, rng, flat_fraction=settings.flat_fraction)
    target = np.array(world.p.getBasePositionAndOrientation(body)[0])
    t1 = time.process_time()
    t["setup"] = t1 - t0
    clouds, poses = render_views(world, target, rng, settings)
    t2 = time.process_time()
    t["render"] = t2 - t1
    n = spec.n_types
    empty = Sample(
        object_id,
        inst.scale,
        inst.mass,
        np.zeros((0, 3)),
        np.zeros(0, np.uint8),
        np.array(poses),
        np.zeros((0, 3)),
        np.zeros((0, 3, 3)),
        np.zeros((0, n), np.int8),
        t,
    )
    if not world.resting_on_plane() or sum(len(c) for c in clouds) == 0:
        return empty  # an object that is not at rest on the support has no label to give
    scene = assemble(clouds, poses, table=TABLE_PLANE, voxel_size=settings.voxel_size)
    if len(scene.points) < 20:
        return empty
    cands, placed_types = _candidates(scene, spec, settings, int(rng.integers(1 << 31)))
    t3 = time.process_time()
    t["gen"] = t3 - t2
    keep, collided = [], []
    for i in rng.permutation(len(cands)):
        hit = [
            not placed_types[i, ti] or world.pregrasp_collision(cands.positions[i], cands.rotations[i], ti)
            for ti in range(n)
        ]
        if not all(hit):
            keep.append(i)
            collided.append(hit)
            if len(keep) >= settings.max_kept:
                break
    order = np.argsort(keep)
    keep = np.array(keep, dtype=int)[order]
    collided = np.array(collided, dtype=bool).reshape(-1, n)[order]
    t4 = time.process_time()
    t["collision"] = t4 - t3
    labels = np.zeros((len(keep), n), np.int8)
    for row, i in enumerate(keep):
        for ti in range(n):
            if collided[row, ti]:
                continue  # the hand cannot even be placed: a failure, no physics needed
            try:
                labels[row, ti] = world.attempt(cands.positions[i], cands.rotations[i], ti).label
            except pybullet.error:  # a PyBullet error inside one attempt is a simulator failure
                labels[row, ti] = SIM_FAILURE
    t["physics"] = time.process_time() - t4
    return Sample(
        object_id,
        inst.scale,
        inst.mass,
        scene.points,
        scene.camera_index.astype(np.uint8),
        np.array(poses),
        cands.positions[keep] if len(keep) else np.zeros((0, 3)),
        cands.rotations[keep] if len(keep) else np.zeros((0, 3, 3)),
        labels,
        t,
        generated=len(cands),
        collided=collided,
    )


__all__ = ["TABLE_PLANE", "LabelSettings", "Sample", "label_sample", "place_object", "render_views"]
