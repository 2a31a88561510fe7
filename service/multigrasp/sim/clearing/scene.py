"""The clearing scene of the paper's Sec. VI: a pile of small and medium objects, made by
dropping them into a box, shaking it and dumping it on the table, ringed by large objects
placed upright after the dump.

Why a scene is a *value* (object list + settled poses) and not a live world: every system
must see the same objects in the same initial configuration, in different processes. The
physics of making the pile runs once, in a private ``p.DIRECT`` client seeded by the trial;
:class:`ClearingScene` records the result (ids, scales, masses, colours, poses) and any world
can re-create it exactly (``spawn_scene``). The same seed gives the same scene: every random
choice comes from ``numpy.random.default_rng(seed)`` and the physics is deterministic
(``deterministicOverlappingPairs=1``, fixed step).

Scenes are cached as files and shared by every system and every resumed run, so a change to
:func:`make_scene` that gives a seed a different scene must bump :data:`GENERATOR`: a scene file
(and a clearing trial run on one) of another generator version is then made again, not reused.

Why the benchmark's tables are shipped as files (``scenes/``, listed with their digests in
``scenes/manifest.json``): settling a dumped pile is chaotic, so the last-bit differences of
another CPU's floating point grow into another table for the same seed, whatever the solver
settings. The 20 tables of ``bench/clear_table.py`` (seeds 0 and 1 × 10 trials) are therefore
made once (``bench/make_scenes.py``) and read back by every machine (:func:`shipped_scene`),
each checked against the digest the manifest records; any other seed is still made here.

Objects come from the catalogue's **test split** only (``object_split.json``): the networks
never saw them in training, as in the paper.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from multigrasp.atomic import write_json, write_text
from multigrasp.errors import InputError
from multigrasp.sim.objects import ObjectInstance, get_model, load_split, sample_instance, spawn
from multigrasp.sim.world import SimParams, add_plane, connect

# The workspace the cameras watch and the robot clears (metres, world frame, table at z = 0).
WORKSPACE = np.array([[-0.35, -0.35, -0.02], [0.35, 0.35, 0.6]])
PILE_SMALL_FRACTION = 0.35  # of the pile: small (2–6 cm); the rest medium (6–15 cm)
BOX_INNER = (0.22, 0.22, 0.16)  # the dumping box: inner size x, y, height
BOX_WALL = 0.01
UPRIGHT_TOL_DEG = 25.0  # a large object counts as upright if its long axis is this close to z
UPRIGHT_TRIES = 6  # large objects drawn (the first, then spares) before one is kept toppled

# The version of make_scene's output for a given seed (see the module docstring). 2: a large
# object that topples on every try stays in the scene, toppled (before, it was removed but
# still listed).
GENERATOR = 2


# The shipped benchmark tables and their manifest (file name -> seed, counts, split, digest).
SCENE_DIR = Path(__file__).parent / "scenes"
MANIFEST = "manifest.json"


class SceneFileError(InputError):
    """A shipped scene file does not match the digest its manifest records (edited or damaged)."""

    code = "scene_file_mismatch"


def scene_file_name(seed: int, n_large: int, n_pile: int, split: str = "test") -> str:
    """The file name of a scene, the same in a run's cache and in the shipped folder."""
    tag = "" if split == "test" else f"-{split}"
    return f"scene-{seed}-{n_large}L{n_pile}P{tag}.json"


def scene_generator(scene: dict) -> int:
    """The generator version of a scene's JSON: 1 for files from before versions were recorded."""
    return int(scene.get("generator", 1))


def scene_digest(scene: dict) -> str:
    """:meth:`ClearingScene.digest` of a scene's JSON (as a trial record stores it). The
    generator version is left out: two versions that make the same table agree."""
    content = {k: v for k, v in scene.items() if k != "generator"}
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()[:12]


@dataclass(frozen=True)
class SceneObject:
    """One object of a scene: which model, at what size and mass, and its role."""

    object_id: str
    role: str  # "pile" | "large"
    size_class: str  # small | medium | large
    scale: float
    mass: float
    color: tuple[float, float, float, float]

    def instance(self) -> ObjectInstance:
        return ObjectInstance(get_model(self.object_id), self.scale, self.mass)


@dataclass
class ClearingScene:
    """Objects and their settled poses (positions m×3, quaternions m×4 xyzw)."""

    seed: int
    objects: list[SceneObject]
    positions: np.ndarray
    quaternions: np.ndarray
    notes: dict = field(default_factory=dict)
    generator: int = GENERATOR  # the make_scene version that made it

    def __len__(self) -> int:
        return len(self.objects)

    def to_json(self) -> dict:
        return {
            "seed": self.seed,
            "objects": [asdict(o) for o in self.objects],
            "positions": np.asarray(self.positions).tolist(),
            "quaternions": np.asarray(self.quaternions).tolist(),
            "notes": self.notes,
            "generator": self.generator,
        }

    def digest(self) -> str:
        """A short hash of the scene's objects and poses: equal digests, the same scene
        (``scene_digest`` in the trial records, to check that runs compared trial by trial
        started from the same table)."""
        return scene_digest(self.to_json())

    @classmethod
    def from_json(cls, data: dict) -> ClearingScene:
        objs = [SceneObject(**{**o, "color": tuple(o["color"])}) for o in data["objects"]]
        return cls(
            int(data["seed"]),
            objs,
            np.array(data["positions"], float),
            np.array(data["quaternions"], float),
            dict(data.get("notes", {})),
            scene_generator(data),
        )

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        write_text(path, json.dumps(self.to_json(), indent=1))
        return path


def split_objects(split: str) -> list[str]:
    """The object ids of ``split``: ``test`` for the benchmark's trials (objects the networks
    never saw), ``train`` for collecting outcomes to fine-tune on (the outcomes loop)."""
    lists = load_split()
    if split not in ("train", "test"):
        raise InputError(f"unknown split {split!r}; choose train or test", field="split")
    return list(lists[split])


def choose_objects(
    rng: np.random.Generator, n_large: int, n_pile: int, pool: list[str] | None = None, split: str = "test"
) -> list[SceneObject]:
    """Distinct objects of ``split``: ``n_pile`` small/medium ones for the pile and ``n_large``
    large ones (sizes and masses from :func:`multigrasp.sim.objects.sample_instance`)."""
    allowed = split_objects(split)
    pool = list(allowed if pool is None else pool)
    outside = [o for o in pool if o not in set(allowed)]
    if outside:
        raise InputError(
            f"objects {outside[:5]} are not in the {split} split; the clearing benchmark's trials use "
            "objects the networks never saw, its outcome collection objects they trained on",
            field="objects",
        )
    if n_large + n_pile > len(pool) or n_large < 0 or n_pile < 0:
        raise InputError(
            f"{n_large} large + {n_pile} pile objects asked from {len(pool)} {split} objects", field="objects"
        )
    ids = [str(i) for i in rng.choice(pool, n_large + n_pile, replace=False)]
    out = []
    for k, oid in enumerate(ids):
        if k < n_large:
            role, size = "large", "large"
        else:
            role, size = "pile", ("small" if rng.random() < PILE_SMALL_FRACTION else "medium")
        inst = sample_instance(oid, rng, size)
        color = tuple(float(c) for c in rng.uniform(0.15, 0.95, 3)) + (1.0,)
        out.append(SceneObject(oid, role, size, float(inst.scale), float(inst.mass), color))
    return out


# ---- the dumping box ----------------------------------------------------------------------
def _make_box(p, center) -> tuple[int, int]:
    """An open-topped box (floor + 4 walls), dynamic and driven by a fixed constraint like the
    hand, so that moving it pushes the objects inside with real contact forces."""
    ix, iy, h = BOX_INNER
    t = BOX_WALL
    halves = [
        (ix / 2 + t, iy / 2 + t, t / 2),
        (t / 2, iy / 2 + t, h / 2),
        (t / 2, iy / 2 + t, h / 2),
        (ix / 2, t / 2, h / 2),
        (ix / 2, t / 2, h / 2),
    ]
    offsets = [
        (0, 0, -t / 2),
        (-(ix / 2 + t / 2), 0, h / 2),
        (ix / 2 + t / 2, 0, h / 2),
        (0, -(iy / 2 + t / 2), h / 2),
        (0, iy / 2 + t / 2, h / 2),
    ]
    col = p.createCollisionShapeArray([p.GEOM_BOX] * 5, halfExtents=halves, collisionFramePositions=offsets)
    body = p.createMultiBody(3.0, col, -1, basePosition=list(center))
    p.changeDynamics(body, -1, lateralFriction=0.4, restitution=0.0)
    cid = p.createConstraint(body, -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0], list(center))
    p.changeConstraint(cid, list(center), [0, 0, 0, 1], maxForce=2000)
    return body, cid


def _drive(p, cid, start, end, q0, q1, seconds: float, dt: float) -> None:
    n = max(1, int(seconds / dt))
    r0, r1 = Rotation.from_quat(q0), Rotation.from_quat(q1)
    for s in range(1, n + 1):
        a = s / n
        pos = (1 - a) * np.asarray(start) + a * np.asarray(end)
        quat = (r0 * Rotation.from_rotvec(a * (r0.inv() * r1).as_rotvec())).as_quat()
        p.changeConstraint(cid, pos.tolist(), quat.tolist(), maxForce=2000)
        p.stepSimulation()


def settle_all(p, bodies: list[int], max_s: float = 3.0, dt: float = 1 / 240, tol: float = 3e-3) -> bool:
    """Step until every body is at rest (all linear speeds < ``tol`` m/s)."""
    for i in range(int(max_s / dt)):
        p.stepSimulation()
        if i % 10 == 9 and all(
            np.linalg.norm(p.getBaseVelocity(b)[0]) < tol
            and np.linalg.norm(p.getBaseVelocity(b)[1]) < 10 * tol
            for b in bodies
        ):
            return True
    return False


def _upright_quat(inst: ObjectInstance, yaw: float) -> np.ndarray:
    axis = int(np.argmax(inst.model.extent))
    to_z = {
        0: Rotation.from_euler("y", 90, degrees=True),
        1: Rotation.from_euler("x", 90, degrees=True),
        2: Rotation.identity(),
    }[axis]
    return (Rotation.from_euler("z", yaw) * to_z).as_quat()


def _is_upright(p, body: int, inst: ObjectInstance) -> bool:
    axis = int(np.argmax(inst.model.extent))
    r = Rotation.from_quat(p.getBasePositionAndOrientation(body)[1]).as_matrix()
    return abs(r[2, axis]) > np.cos(np.deg2rad(UPRIGHT_TOL_DEG))


def make_scene(
    seed: int,
    n_large: int = 3,
    n_pile: int = 10,
    pool: list[str] | None = None,
    params: SimParams | None = None,
    split: str = "test",
) -> ClearingScene:
    """Make the paper's scene with seed ``seed`` (see the module docstring). Large objects
    that topple when placed are swapped for another test object (the paper places them so
    that they stay upright); the number of swaps is recorded in ``notes``."""
    rng = np.random.default_rng([seed, 6])
    # 150 iterations: what bench/results/clear_table* was made with (switch at its next rerun)
    params = params or SimParams.fast()
    objects = choose_objects(rng, n_large, n_pile, pool, split)
    p = connect(params, render=False)
    try:
        add_plane(p)
        dt = params.dt
        bodies: list[int] = []
        pile = [o for o in objects if o.role == "pile"]
        large = [o for o in objects if o.role == "large"]
        # 1. drop the pile objects into the box, one above the other
        floor_z = 0.30
        box, cid = _make_box(p, (0.0, 0.0, floor_z))
        z = floor_z + 0.04
        for o in pile:
            inst = o.instance()
            r = float(np.linalg.norm(inst.extent)) / 2
            xy = rng.uniform(-1, 1, 2) * np.maximum(np.array(BOX_INNER[:2]) / 2 - r, 0.0) * 0.8
            z += r
            quat = Rotation.random(random_state=rng).as_quat()
            bodies.append(spawn(p, inst, (xy[0], xy[1], z), quat, color=o.color))
            z += r + 0.01
        for _ in range(int(1.5 / dt)):
            p.stepSimulation()
        # 2. shake it
        phase = rng.uniform(0, 2 * np.pi, 2)
        n = int(1.2 / dt)
        for s in range(n):
            t = s * dt
            off = 0.025 * np.array(
                [np.sin(2 * np.pi * 3.0 * t + phase[0]), np.sin(2 * np.pi * 2.3 * t + phase[1]), 0]
            )
            p.changeConstraint(cid, (np.array([0, 0, floor_z]) + off).tolist(), [0, 0, 0, 1], maxForce=2000)
            p.stepSimulation()
        # 3. dump it onto the table: lower, tip over about a random horizontal axis, lift away
        yaw = rng.uniform(0, 2 * np.pi)
        tip = Rotation.from_euler("z", yaw) * Rotation.from_euler("x", np.deg2rad(150))
        low = np.array([0.0, 0.0, 0.12])
        _drive(p, cid, [0, 0, floor_z], low, [0, 0, 0, 1], [0, 0, 0, 1], 0.5, dt)
        _drive(p, cid, low, low + [0, 0, 0.06], [0, 0, 0, 1], tip.as_quat(), 1.2, dt)
        for _ in range(int(0.6 / dt)):
            p.stepSimulation()
        _drive(p, cid, low + [0, 0, 0.06], [0, 0, 1.5], tip.as_quat(), tip.as_quat(), 0.6, dt)
        p.removeConstraint(cid)
        p.removeBody(box)
        settle_all(p, bodies, 3.0, dt)
        # 4. recentre the pile on the table (a flat translation keeps it at rest)
        xy = np.array([p.getBasePositionAndOrientation(b)[0][:2] for b in bodies])
        centre = np.median(xy, axis=0) if len(xy) else np.zeros(2)
        for b in bodies:
            pos, quat = p.getBasePositionAndOrientation(b)
            new = np.array(pos) - [centre[0], centre[1], 0]
            # anything the dump threw far goes back to the pile's edge, as a person would put it
            r = np.linalg.norm(new[:2])
            if r > 0.2:
                new[:2] *= 0.16 / r
                new[2] += 0.03
            p.resetBasePositionAndOrientation(b, new.tolist(), quat)
        settle_all(p, bodies, 2.0, dt)
        pile_xy = (
            np.array([p.getBasePositionAndOrientation(b)[0][:2] for b in bodies])
            if bodies
            else np.zeros((0, 2))
        )
        pile_r = float(np.max(np.linalg.norm(pile_xy, axis=1)) if len(pile_xy) else 0.0)
        # 5. large objects upright around the pile, evenly spaced with some jitter
        swaps = 0
        used = {o.object_id for o in objects}
        spare = [i for i in (pool or split_objects(split)) if i not in used]
        theta0 = rng.uniform(0, 2 * np.pi)
        final_objects = list(pile)
        for j, o in enumerate(large):
            theta = theta0 + 2 * np.pi * j / max(1, len(large)) + rng.uniform(-0.3, 0.3)
            for attempt in range(UPRIGHT_TRIES):
                inst = o.instance()
                foot = float(np.sort(inst.extent)[1]) / 2  # half the second-largest extent
                rad = min(pile_r + foot + 0.04, 0.30 - foot)
                pos = (rad * np.cos(theta), rad * np.sin(theta), float(inst.extent.max()) / 2 + 0.003)
                b = spawn(p, inst, pos, _upright_quat(inst, rng.uniform(0, 2 * np.pi)), color=o.color)
                settle_all(p, [b], 1.5, dt)
                if _is_upright(p, b, inst) or attempt == UPRIGHT_TRIES - 1:
                    # the last try stays, toppled, rather than leave the scene an object short
                    # (it must not be removed first: PyBullet reuses a removed body's id)
                    bodies.append(b)
                    final_objects.append(o)
                    break
                p.removeBody(b)
                swaps += 1
                if not spare:
                    raise InputError("no test object stays upright as a large object", field="objects")
                oid = str(spare.pop(int(rng.integers(len(spare)))))
                new = sample_instance(oid, rng, "large")
                o = SceneObject(oid, "large", "large", float(new.scale), float(new.mass), o.color)
        settle_all(p, bodies, 2.0, dt)
        positions = np.array([p.getBasePositionAndOrientation(b)[0] for b in bodies]).reshape(-1, 3)
        quats = np.array([p.getBasePositionAndOrientation(b)[1] for b in bodies]).reshape(-1, 4)
    finally:
        p.disconnect()
    return ClearingScene(
        seed, final_objects, positions, quats, {"large_swaps": swaps, "pile_radius": pile_r}, GENERATOR
    )


def _manifest(folder: Path) -> dict:
    path = folder / MANIFEST
    return json.loads(path.read_text()) if path.is_file() else {"scenes": {}}


def shipped_digest(
    seed: int, n_large: int, n_pile: int, split: str = "test", folder: Path = SCENE_DIR
) -> str | None:
    """The digest the manifest records for this scene, or None where none is shipped."""
    entry = _manifest(folder)["scenes"].get(scene_file_name(seed, n_large, n_pile, split))
    return None if entry is None else str(entry["digest"])


def shipped_scene(
    seed: int, n_large: int, n_pile: int, split: str = "test", folder: Path = SCENE_DIR
) -> ClearingScene | None:
    """The shipped table for this seed and counts, checked against its manifest digest; None
    where none is shipped, or where it was made by another version of :func:`make_scene`
    (the benchmark then makes its scenes itself, as for any other seed)."""
    name = scene_file_name(seed, n_large, n_pile, split)
    want = shipped_digest(seed, n_large, n_pile, split, folder)
    if want is None:
        return None
    path = folder / name
    try:
        scene = ClearingScene.from_json(json.loads(path.read_text()))
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise SceneFileError(
            f"shipped scene {path} is listed in {folder / MANIFEST} but cannot be read ({exc}); "
            "restore it from the repository or remake the set with bench/make_scenes.py",
            field="scene",
        ) from exc
    if scene.digest() != want or scene.seed != seed:
        raise SceneFileError(
            f"shipped scene {path} has digest {scene.digest()} (seed {scene.seed}) where "
            f"{folder / MANIFEST} records {want} (seed {seed}); restore it from the repository or "
            "remake the set with bench/make_scenes.py",
            field="scene",
        )
    return scene if scene.generator == GENERATOR else None


def write_shipped(scenes: list[tuple[ClearingScene, int, int, str]], folder: Path, made_on: str) -> Path:
    """Write ``scenes`` ((scene, n_large, n_pile, split) each) and their manifest to ``folder``:
    the set :func:`shipped_scene` reads. ``made_on``: the CPU that settled them."""
    entries = {}
    for scene, n_large, n_pile, split in scenes:
        name = scene_file_name(scene.seed, n_large, n_pile, split)
        write_json(folder / name, scene.to_json(), indent=None)
        entries[name] = {
            "seed": scene.seed,
            "n_large": n_large,
            "n_pile": n_pile,
            "split": split,
            "generator": scene.generator,
            "digest": scene.digest(),
        }
    manifest = {"made_on": made_on, "generator": GENERATOR, "scenes": dict(sorted(entries.items()))}
    write_json(folder / MANIFEST, manifest, indent=1)
    return folder / MANIFEST


def spawn_scene(p, scene: ClearingScene) -> list[int]:
    """Create the scene's objects in client ``p`` at their settled poses; body ids in order."""
    return [
        spawn(p, o.instance(), tuple(pos), tuple(q), color=o.color)
        for o, pos, q in zip(scene.objects, scene.positions, scene.quaternions)
    ]


__all__ = [
    "SCENE_DIR",
    "WORKSPACE",
    "ClearingScene",
    "SceneFileError",
    "SceneObject",
    "choose_objects",
    "make_scene",
    "scene_file_name",
    "settle_all",
    "shipped_digest",
    "shipped_scene",
    "spawn_scene",
    "write_shipped",
]
