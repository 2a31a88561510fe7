"""The object catalogue: models that ship inside ``pybullet_data``, rescaled to three size
classes, with masses from volume × density, and a fixed train/test split by object.

Why rescale and re-mass instead of loading the URDFs as they are: the shipped URDFs carry
arbitrary scales and placeholder masses/inertias (mass 0.1 kg, inertia 1 kg·m²), and the
grasp types only differ on objects whose size and weight span the hand's limits — small
(2–6 cm, where the non-thumb fingers straddle the object), medium (6–15 cm) and large
(15–30 cm, some heavier than a fingertip grip can hold). Every object is built here with
``createCollisionShape`` + ``createMultiBody`` from its mesh (or primitive), centred on its
bounding box so the base pose is the object's centre, with the visual shape made from the
*same* geometry as the collision shape, so the rendered cloud shows what the physics feels.

The split (``object_split.json`` beside this file) is data, fixed once with a seed
(``make_split``) and committed: about 15 % of the objects (the paper's object split) are
test objects. Training data may contain both (the training code splits by ``object_id``);
the clearing benchmark uses test objects only.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import pybullet_data
from scipy.spatial import ConvexHull, QhullError

from multigrasp.errors import InputError

DATA = Path(pybullet_data.getDataPath())
SPLIT_FILE = Path(__file__).with_name("object_split.json")
SIZE_CLASSES = {"small": (0.02, 0.06), "medium": (0.06, 0.15), "large": (0.15, 0.30)}
SIZE_WEIGHTS = {"small": 0.3, "medium": 0.45, "large": 0.25}
# Plausible household densities (kg/m³) for a solid of the object's (convex-part) volume;
# log-uniform between these, so some large objects exceed 1 kg.
DENSITY_RANGE = (150.0, 1200.0)

# Named objects: id -> (kind, file-or-half-extents). Meshes use the collision (V-HACD) file
# for both collision and visual shape.
NAMED: dict[str, tuple[str, object]] = {
    "duck": ("mesh", "duck_vhacd.obj"),
    "teddy": ("mesh", "teddy2_VHACD_CHs.obj"),
    "mug": ("mesh", "objects/mug_col.obj"),
    "lego": ("mesh", "lego/lego_vhacd.obj"),
    "toy_cylinder": ("mesh", "toys/cylinder.obj"),
    "toy_prism": ("mesh", "toys/prism.obj"),
    "jenga": ("box", (0.075, 0.025, 0.015)),
    "domino": ("box", (0.003175, 0.0127, 0.0254)),
    "cube": ("box", (0.5, 0.5, 0.5)),
    "block": ("box", (0.05, 0.009, 0.009)),
    "sphere": ("sphere", 0.5),
    "soccerball": ("sphere", 0.5),
    "cylinder": ("cylinder", (0.2, 1.0)),  # radius, length (primitive; tests use it)
    # Household-like primitives (cans, bottles, boxes): upright, hand-sized ones are what
    # power grasps need — the blobs above mostly settle low and wide.
    "can": ("cylinder", (0.33, 1.0)),
    "bottle": ("cylinder", (0.14, 1.0)),
    "jar": ("cylinder", (0.5, 0.8)),
    "box_tall": ("box", (0.15, 0.1, 0.5)),
    "box_cereal": ("box", (0.3, 0.08, 0.45)),
    "box_flat": ("box", (0.5, 0.35, 0.12)),
    "brick": ("box", (0.5, 0.25, 0.15)),
}


class UnknownObjectError(InputError):
    """An object id that is not in the catalogue; names the catalogue file."""


@dataclass(frozen=True)
class ObjectModel:
    """One catalogue entry at native scale: geometry and its bounding box / volume."""

    object_id: str
    kind: str  # mesh | box | sphere | cylinder
    source: str  # mesh path (relative to pybullet_data) or primitive description
    extent: np.ndarray  # (3,) native bounding-box size
    center: np.ndarray  # (3,) native bounding-box centre (mesh frame)
    volume: float  # native volume (sum of convex parts for meshes)

    def scale_for(self, max_extent: float) -> float:
        return float(max_extent / self.extent.max())


# pybullet_data's random_urdfs/168/168.obj has NaN vertices: not an object.
BROKEN = frozenset({"random_168"})


def catalogue_ids() -> list[str]:
    """Every object id: ``random_000`` … ``random_999`` (less :data:`BROKEN`) plus the named models."""
    return [f"random_{i:03d}" for i in range(1000) if f"random_{i:03d}" not in BROKEN] + list(NAMED)


def _mesh_file(object_id: str) -> str:
    if object_id.startswith("random_"):
        num = object_id.split("_", 1)[1]
        return f"random_urdfs/{num}/{num}.obj"
    return str(NAMED[object_id][1])


def _obj_parts(path: Path) -> list[np.ndarray]:
    """Vertex arrays of each ``o`` group of a Wavefront OBJ (PyBullet makes each a convex part)."""
    verts, parts, current = [], [], []
    for line in path.read_text().splitlines():
        if line.startswith("v "):
            verts.append([float(x) for x in line.split()[1:4]])
        elif line.startswith("o ") and current:
            parts.append(current)
            current = []
        elif line.startswith("f "):
            current.extend(int(tok.split("/")[0]) for tok in line.split()[1:])
    if current:
        parts.append(current)
    v = np.array(verts)
    out = []
    for idx in parts:
        idx = np.array(idx)
        idx = np.where(idx < 0, len(v) + idx, idx - 1)
        out.append(v[np.unique(idx)])
    return out or [v]


@lru_cache(maxsize=2048)
def get_model(object_id: str) -> ObjectModel:
    """The catalogue entry for ``object_id``; :class:`UnknownObjectError` if there is none."""
    if (
        object_id in BROKEN
        or object_id not in NAMED
        and not (object_id.startswith("random_") and object_id[7:].isdigit() and len(object_id) == 10)
    ):
        raise UnknownObjectError(
            f"unknown object id {object_id!r}; ids are random_000..random_999 or one of "
            f"{', '.join(NAMED)} (the split is listed in {SPLIT_FILE})",
            field="object_id",
        )
    kind = "mesh" if object_id.startswith("random_") else NAMED[object_id][0]
    if kind == "mesh":
        path = DATA / _mesh_file(object_id)
        if not path.exists():
            raise UnknownObjectError(f"object {object_id!r}: mesh file {path} is missing", field="object_id")
        parts = _obj_parts(path)
        allv = np.concatenate(parts)
        lo, hi = allv.min(0), allv.max(0)
        vol = 0.0
        for part in parts:
            if len(part) >= 4:
                try:
                    vol += ConvexHull(part).volume
                except QhullError:  # degenerate (flat) part: no volume
                    pass
        return ObjectModel(object_id, kind, _mesh_file(object_id), hi - lo, (hi + lo) / 2, vol)
    if kind == "box":
        half = np.array(NAMED[object_id][1], float)
        return ObjectModel(object_id, kind, "box", 2 * half, np.zeros(3), float(np.prod(2 * half)))
    if kind == "sphere":
        r = float(NAMED[object_id][1])
        return ObjectModel(object_id, kind, "sphere", np.full(3, 2 * r), np.zeros(3), 4 / 3 * np.pi * r**3)
    r, length = NAMED[object_id][1]
    return ObjectModel(
        object_id, kind, "cylinder", np.array([2 * r, 2 * r, length]), np.zeros(3), np.pi * r * r * length
    )


@dataclass(frozen=True)
class ObjectInstance:
    """A catalogue model at a chosen size and mass (what one sample uses)."""

    model: ObjectModel
    scale: float
    mass: float

    @property
    def object_id(self) -> str:
        return self.model.object_id

    @property
    def extent(self) -> np.ndarray:
        return self.model.extent * self.scale


def sample_instance(
    object_id: str, rng: np.random.Generator, size_class: str | None = None
) -> ObjectInstance:
    """Pick a size class (weighted), a max extent in it, and a density; mass = volume × density."""
    model = get_model(object_id)
    if size_class is None:
        names = list(SIZE_WEIGHTS)
        size_class = names[rng.choice(len(names), p=np.array(list(SIZE_WEIGHTS.values())))]
    lo, hi = SIZE_CLASSES[size_class]
    scale = model.scale_for(rng.uniform(lo, hi))
    density = float(np.exp(rng.uniform(*np.log(DENSITY_RANGE))))
    mass = max(model.volume * scale**3 * density, 0.005)
    return ObjectInstance(model, scale, float(mass))


def make_instance(object_id: str, max_extent: float, mass: float) -> ObjectInstance:
    model = get_model(object_id)
    return ObjectInstance(model, model.scale_for(max_extent), float(mass))


def spawn(p, inst: ObjectInstance, position=(0, 0, 0.2), orientation=(0, 0, 0, 1), color=None) -> int:
    """Create the object in client ``p``; its base frame is its bounding-box centre."""
    m, s = inst.model, inst.scale
    rgba = list(color) if color is not None else [0.8, 0.4, 0.2, 1.0]
    if m.kind == "mesh":
        path = str(DATA / m.source)
        frame = list(map(float, -m.center * s))
        col = p.createCollisionShape(
            p.GEOM_MESH, fileName=path, meshScale=[s] * 3, collisionFramePosition=frame
        )
        vis = p.createVisualShape(
            p.GEOM_MESH, fileName=path, meshScale=[s] * 3, visualFramePosition=frame, rgbaColor=rgba
        )
    elif m.kind == "box":
        half = list(map(float, m.extent * s / 2))
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba)
    elif m.kind == "sphere":
        r = float(m.extent[0] * s / 2)
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=r)
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=r, rgbaColor=rgba)
    else:
        r, length = float(m.extent[0] * s / 2), float(m.extent[2] * s)
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=r, height=length)
        vis = p.createVisualShape(p.GEOM_CYLINDER, radius=r, length=length, rgbaColor=rgba)
    body = p.createMultiBody(
        inst.mass, col, vis, basePosition=list(position), baseOrientation=list(orientation)
    )
    from multigrasp.sim.world import OBJECT_FRICTION

    p.changeDynamics(
        body,
        -1,
        lateralFriction=OBJECT_FRICTION,
        spinningFriction=0.003,
        rollingFriction=1e-4,
        restitution=0.0,
    )
    return body


# ---- the split -------------------------------------------------------------------------
def make_split(seed: int = 2021, test_fraction: float = 0.15) -> dict:
    """The fixed split (run once; the result is committed as ``object_split.json``)."""
    ids = catalogue_ids()
    rng = np.random.default_rng(seed)
    randoms = [i for i in ids if i.startswith("random_")]
    named = [i for i in ids if not i.startswith("random_")]
    test = set(rng.choice(randoms, round(test_fraction * len(randoms)), replace=False).tolist())
    test |= set(rng.choice(named, max(2, round(test_fraction * len(named))), replace=False).tolist())
    return {
        "description": "Fixed train/test split of the multigrasp.sim object catalogue by object id "
        f"(multigrasp.sim.objects.make_split(seed={seed}, test_fraction={test_fraction})). "
        "Test objects are never used to train when evaluating on the object split; the clearing "
        "benchmark uses test objects only.",
        "seed": seed,
        "train": sorted(set(ids) - test),
        "test": sorted(test),
    }


@lru_cache(maxsize=1)
def load_split() -> dict[str, list[str]]:
    """``{"train": [...], "test": [...]}`` from ``object_split.json`` (validated)."""
    try:
        data = json.loads(SPLIT_FILE.read_text())
        train, test = list(data["train"]), list(data["test"])
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(
            f"object split file {SPLIT_FILE} is missing or malformed: {exc}", field="object_split"
        ) from exc
    known = set(catalogue_ids())
    bad = [i for i in train + test if i not in known]
    if bad or set(train) & set(test):
        raise InputError(
            f"object split file {SPLIT_FILE}: unknown or duplicated ids {bad[:5]}", field="object_split"
        )
    return {"train": train, "test": test}


def split_of(object_id: str) -> str:
    get_model(object_id)
    return "test" if object_id in set(load_split()["test"]) else "train"


__all__ = [
    "SIZE_CLASSES",
    "ObjectInstance",
    "ObjectModel",
    "UnknownObjectError",
    "catalogue_ids",
    "get_model",
    "load_split",
    "make_instance",
    "make_split",
    "sample_instance",
    "spawn",
    "split_of",
]
