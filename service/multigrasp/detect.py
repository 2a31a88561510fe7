"""Request → ranked grasps: the paper's pipeline (Sec. III) as two functions.

``propose`` runs stages 1–5 (assembly, GEN, filters, TF) and needs no network;
``detect`` adds EVAL through a ``scorer`` callable — crops (k×N×3 float32) → k×n
probabilities — so this module never imports torch. Ranking
(:mod:`multigrasp.ranking`) returns distinct poses by default — the best feasible type of
each, no two the same grasp — or, with ``ranking="per_type"``, the paper's max entries of S
over feasible (candidate, type) pairs. When nothing is feasible, or nothing scores above
``min_probability``, it regenerates up to ``max_retries`` more times, doubling k, as the
paper's real-robot run does (one loop: ``_rounds``).

A scoring budget (``max_scored``) bounds EVAL's work: when more candidates are feasible than
it allows, a seeded farthest-point spread of them over the scene is scored (one pose's rows
together), so the ranked list still draws on every part of the scene while the network's cost
stays fixed as k grows.

Two options beyond the paper, both off unless asked for: ``segments`` (object-aware
candidates: a filter after the paper's, :mod:`multigrasp.segments`) and ``history``
(recent failures lower the scores of repeats, after EVAL and before ranking:
:mod:`multigrasp.history`).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from multigrasp import budget as budget_mod
from multigrasp import cloud as cloud_mod
from multigrasp import history as history_mod
from multigrasp import placement as placement_mod
from multigrasp import ranking as ranking_mod
from multigrasp import segments as segments_mod
from multigrasp.encode import DEFAULT_POINTS, crop, crop_points
from multigrasp.errors import InputError
from multigrasp.filters import Feasibility, as_obstacles, feasibility
from multigrasp.gen import Candidates, generate
from multigrasp.gripper import GripperSpec, load_gripper

Scorer = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class DetectOptions:
    """Everything a caller can ask for. ``grasp_types``: names allowed (None = all);
    ``target_box`` (2×3) / ``target_mask`` (one bool array per input cloud) restrict
    sampling to one object; ``table``: None, "auto" or (a, b, c, d). ``segments``: reject
    pairs whose closing volume holds two objects (None = off); ``history``: recent failures
    that down-weight the same grasp (None = none). ``ranking``: "distinct" (best type per
    pose, then ``suppression`` between poses) or "per_type" (every feasible pair, the paper's
    list); ``approach``: a cone the approach must lie in (None = any); ``tool_frame``: the
    robot's TCP in the palm frame (None = the gripper spec's, else the palm frame itself):
    :mod:`multigrasp.ranking`. ``max_scored``: at most this many crops scored per round, a
    seeded spread of the feasible candidates when more are feasible (0 or None: all)."""

    num_candidates: int = 400
    grasp_types: Sequence[str] | None = None
    target_box: np.ndarray | None = None
    target_mask: Sequence[np.ndarray] | None = None
    top_k: int = 10
    min_probability: float = 0.0
    max_retries: int = 2
    seed: int = 0
    workspace: np.ndarray | None = None
    table: object = "auto"
    obstacles: object = None
    voxel_size: float = 0.003
    n_points: int = DEFAULT_POINTS
    segments: segments_mod.SegmentOptions | None = None
    history: history_mod.History | None = None
    ranking: str = "distinct"
    suppression: ranking_mod.Suppression = field(default_factory=ranking_mod.Suppression)
    approach: ranking_mod.ApproachCone | None = None
    tool_frame: object = None
    placement: placement_mod.PlacementOptions | None = field(default_factory=placement_mod.PlacementOptions)
    table_in_crop: bool = False
    auto_workspace: bool = True  # no workspace given: grasp only over the table's extent (cloud.assemble)
    max_scored: int | None = budget_mod.DEFAULT_MAX_SCORED

    def validated(self, spec: GripperSpec) -> DetectOptions:
        if not isinstance(self.num_candidates, (int, np.integer)) or not 2 <= self.num_candidates <= 20000:
            raise InputError("must be an integer between 2 and 20000", "num_candidates")
        if not isinstance(self.top_k, (int, np.integer)) or self.top_k < 1:
            raise InputError("must be an integer ≥ 1", "top_k")
        if not 0.0 <= float(self.min_probability) <= 1.0:
            raise InputError("must be between 0 and 1", "min_probability")
        if not isinstance(self.max_retries, (int, np.integer)) or not 0 <= self.max_retries <= 5:
            raise InputError("must be an integer between 0 and 5", "max_retries")
        if not isinstance(self.n_points, (int, np.integer)) or not 1 <= self.n_points <= 65536:
            raise InputError("must be an integer between 1 and 65536", "n_points")
        _check_budget(self.max_scored)
        if self.grasp_types is not None:
            unknown = [t for t in self.grasp_types if t not in spec.type_names]
            if unknown or len(self.grasp_types) == 0:
                what = f"unknown grasp types {unknown}" if unknown else "no grasp types"
                raise InputError(
                    f"{what}; this gripper's types are {', '.join(spec.type_names)}", "grasp_types"
                )
        as_obstacles(self.obstacles)  # raises InputError naming the obstacle
        if self.segments is not None:
            if not isinstance(self.segments, segments_mod.SegmentOptions):
                raise InputError("give a multigrasp.segments.SegmentOptions (or None: off)", "segments")
            self.segments.validated()
        if self.history is not None:
            if not isinstance(self.history, history_mod.History):
                raise InputError("give a multigrasp.history.History (or None)", "history")
            self.history.validated(spec.n_types)
        if self.placement is not None:
            if not isinstance(self.placement, placement_mod.PlacementOptions):
                raise InputError("give a multigrasp.placement.PlacementOptions (or None: off)", "placement")
            self.placement.validated()
        if not isinstance(self.table_in_crop, (bool, np.bool_)):
            raise InputError("must be true or false", "table_in_crop")
        return self._validated_ranking()

    def _validated_ranking(self) -> DetectOptions:
        """The ranking options checked, and the tool frame as a 4×4 matrix."""
        if self.ranking not in ranking_mod.RANKINGS:
            raise InputError(f"must be one of {', '.join(ranking_mod.RANKINGS)}", "ranking")
        if not isinstance(self.suppression, ranking_mod.Suppression):
            raise InputError("give a multigrasp.ranking.Suppression", "suppression")
        self.suppression.validated()
        if self.approach is not None:
            if not isinstance(self.approach, ranking_mod.ApproachCone):
                raise InputError("give a multigrasp.ranking.ApproachCone (or None: any)", "approach")
            self.approach.validated()
        if self.tool_frame is None:
            return self
        return replace(self, tool_frame=ranking_mod.as_tool_frame(self.tool_frame))

    def type_mask(self, spec: GripperSpec) -> np.ndarray:
        if self.grasp_types is None:
            return np.ones(spec.n_types, bool)
        return np.array([t in self.grasp_types for t in spec.type_names])


@dataclass(frozen=True)
class Grasp:
    """One ranked grasp: candidate point, rotation (columns x closing, y, z approach),
    grasp type, its probability and all n probabilities, and the poses to execute.
    ``feasible`` (n bool): the types that passed the filters at this pose and are allowed;
    ``tool_pose`` / ``tool_pregrasp_pose``: where the robot's TCP goes (``palm_pose @ tool
    frame``; the palm poses themselves when the TCP is the palm frame). ``position`` is the
    sampled point on the object; the palm sits ``palm_offset + backoff`` behind it along the
    approach (``backoff`` > 0 where the finger placement moved the hand back to clear the
    table or an obstacle over the whole close: :mod:`multigrasp.placement`)."""

    position: np.ndarray
    rotation: np.ndarray
    type_index: int
    type_name: str
    probability: float
    probabilities: np.ndarray
    palm_pose: np.ndarray
    pregrasp_pose: np.ndarray
    candidate_index: int
    feasible: np.ndarray | None = None
    tool_pose: np.ndarray | None = None
    tool_pregrasp_pose: np.ndarray | None = None
    backoff: float = 0.0  # the palm sits this much behind the type's nominal offset (placement)

    @property
    def scores(self) -> np.ndarray:
        """All n probabilities (alias of ``probabilities``)."""
        return self.probabilities


@dataclass
class Proposal:
    scene: cloud_mod.SceneCloud
    candidates: Candidates
    feasibility: Feasibility
    mask: np.ndarray  # k×n: feasible and of an allowed type
    crops: np.ndarray  # f×N×3 for the candidates in ``crop_index``
    crop_index: np.ndarray  # candidates that have a feasible type and a non-empty crop
    timings: dict[str, float] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)
    rounds: int = 1
    segment_labels: np.ndarray | None = None  # per scene point, with ``segments`` on (−1: noise)
    # with placement on: ``candidates`` are its rows (row j < k = sampled candidate j)
    placement: placement_mod.Placement | None = None


@dataclass
class DetectionResult:
    grasps: list[Grasp]
    proposal: Proposal
    timings: dict[str, float] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)

    @property
    def rounds(self) -> int:
        """Proposal rounds run (1 + retries)."""
        return self.proposal.rounds

    @property
    def num_candidates(self) -> int:
        """k of the last round (doubled on each retry)."""
        return len(self.proposal.candidates)


def _check_budget(max_scored: object) -> None:
    """``max_scored`` is None or an integer ≥ 0 (a bool is not a count)."""
    if max_scored is None:
        return
    if (
        isinstance(max_scored, (bool, np.bool_))
        or not isinstance(max_scored, (int, np.integer))
        or max_scored < 0
    ):
        raise InputError("must be an integer ≥ 0 (0 or null: score every feasible candidate)", "max_scored")


def _feasible_sampled(mask: np.ndarray, placed: placement_mod.Placement | None) -> int:
    """How many sampled candidates still have a feasible type (rows of one candidate count once)."""
    rows = mask.any(axis=1)
    if placed is None:
        return int(rows.sum())
    return len(np.unique(placed.source[rows]))


def _apply_approach_cone(
    feas: Feasibility,
    cands: Candidates,
    cone: ranking_mod.ApproachCone | None,
    placed: placement_mod.Placement | None = None,
) -> dict:
    """Drop the candidates whose approach lies outside ``cone`` from ``feas.mask``, before the
    segment filter, TF and EVAL, so they cost no crop and no score; the counts that say so."""
    if cone is None:
        return {}
    feas.mask = feas.mask & cone.contains(cands.rotations)[:, None]
    return {
        "after_approach_cone": int(feas.mask.sum()),
        "feasible_candidates": _feasible_sampled(feas.mask, placed),
    }


def _propose_once(
    scene,
    options: DetectOptions,
    spec: GripperSpec,
    k: int,
    seed: int,
    type_mask,
    labels: np.ndarray | None = None,
) -> Proposal:
    t0 = time.perf_counter()
    gen_t: dict = {}
    sampled = generate(scene, k, seed=seed, target_box=options.target_box, timings=gen_t)
    t1 = time.perf_counter()
    placed, cands = None, sampled
    if options.placement is not None:  # the palm depth per (candidate, type): the rows below
        placed = placement_mod.place(sampled, spec, scene.table_plane, options.obstacles, options.placement)
        cands = placed.candidates
    feas = feasibility(scene, cands, spec, obstacles=options.obstacles, placement=placed)
    cone_counts = _apply_approach_cone(feas, cands, options.approach, placed)
    seg_counts: dict[str, int] = {}
    ts = time.perf_counter()
    if labels is not None:  # object-aware: one more filter, on the pairs still feasible
        rows = np.flatnonzero(feas.mask.any(axis=1))
        multi = segments_mod.multi_object(scene.points, labels, cands, spec, rows)
        feas.mask = feas.mask & ~multi
        seg_counts["after_segments"] = int(feas.mask.sum())
        seg_counts["feasible_candidates"] = _feasible_sampled(feas.mask, placed)
    t2 = time.perf_counter()
    mask = feas.mask & type_mask[None]
    feasible_rows = np.flatnonzero(mask.any(axis=1))
    # TF only where EVAL will look: the candidates with a feasible type, within the scoring budget
    wanted = budget_mod.within_budget(feasible_rows, cands, placed, options.max_scored, seed)
    crops, valid = crop(
        crop_points(scene, options.table_in_crop), cands.subset(wanted), n_points=options.n_points, seed=seed
    )
    t3 = time.perf_counter()
    crop_index = wanted[valid]
    mask[wanted[~valid]] = False
    counts = {**feas.counts, **cone_counts, **seg_counts}
    counts["after_types"] = int(mask.sum())
    counts["cropped_candidates"] = len(crop_index)
    counts["not_scored_budget"] = len(feasible_rows) - len(wanted)
    timings = {
        "gen_ms": (t1 - t0) * 1e3,  # includes normals_ms
        "normals_ms": gen_t.get("normals_ms", 0.0),
        **feas.timings,
        **(placed.timings if placed is not None else {}),
        "filters_ms": (t2 - t1) * 1e3,  # includes placement_ms
        "tf_ms": (t3 - t2) * 1e3,
    }
    if labels is not None:
        timings["segment_filter_ms"] = (t2 - ts) * 1e3
    return Proposal(
        scene,
        cands,
        feas,
        mask,
        crops[valid],
        crop_index,
        timings,
        counts,
        segment_labels=labels,
        placement=placed,
    )


@dataclass
class _Assembled:
    """An assembled (and, with ``segments`` on, segmented) scene, ready for proposal rounds."""

    cloud: cloud_mod.SceneCloud
    labels: np.ndarray | None
    counts: dict[str, int]
    timings: dict[str, float]
    started: float


def _assemble(clouds, camera_poses, options: DetectOptions) -> _Assembled:
    t0 = time.perf_counter()
    scene = cloud_mod.assemble(
        clouds,
        camera_poses,
        workspace=options.workspace,
        table=options.table,
        voxel_size=options.voxel_size,
        masks=options.target_mask,
        seed=options.seed,
        auto_workspace=bool(options.auto_workspace),
    )
    t1 = time.perf_counter()
    timings = {"assembly_ms": (t1 - t0) * 1e3, **scene.timings}
    labels, counts = None, dict(scene.counts)
    if options.segments is not None:  # once per scene: every round filters against the same objects
        labels = segments_mod.segment(scene.points, options.segments)
        counts |= {
            "segments": len(np.unique(labels[labels >= 0])),
            "segment_noise_points": int((labels < 0).sum()),
        }
        timings["segments_ms"] = (time.perf_counter() - t1) * 1e3
    return _Assembled(scene, labels, counts, timings, t0)


def _rounds(sc: _Assembled, options: DetectOptions, spec: GripperSpec) -> Iterator[Proposal]:
    """The paper's retry protocol, written once: round r (0 … ``max_retries``) samples
    k·2^r candidates with seed + r. The caller stops pulling when a round gives it what it
    needs (``propose``: a feasible candidate; ``detect``: a grasp above ``min_probability``).
    Each yielded proposal's stage timings are summed over the rounds so far."""
    if len(sc.cloud.points) == 0:
        return
    type_mask = options.type_mask(spec)
    spent: dict[str, float] = {}
    for r in range(options.max_retries + 1):
        prop = _propose_once(
            sc.cloud, options, spec, int(options.num_candidates) << r, options.seed + r, type_mask, sc.labels
        )
        prop.rounds = r + 1
        spent = {k: spent.get(k, 0.0) + v for k, v in prop.timings.items()}
        prop.timings = dict(spent)
        yield prop


def _finish(
    sc: _Assembled, prop: Proposal | None, options: DetectOptions, spec: GripperSpec, eval_ms: float = 0.0
) -> Proposal:
    """The last round's proposal with the scene's timings and counts (an empty one, with
    the counts that explain it, when assembly left no points)."""
    if prop is None:
        empty = Candidates(np.zeros((0, 3)), np.zeros((0, 3, 3)), np.zeros(0, np.int64))
        feas = feasibility(sc.cloud, empty, spec)
        prop = Proposal(
            sc.cloud,
            empty,
            feas,
            feas.mask,
            np.zeros((0, options.n_points, 3), np.float32),
            np.zeros(0, np.int64),
            {},
            dict(feas.counts),
            0,
        )
    prop.timings = {**sc.timings, **prop.timings}
    if sc.labels is not None:  # the segmentation exists only for the filter: counted in the filters' stage
        prop.timings["filters_ms"] = prop.timings.get("filters_ms", 0.0) + sc.timings["segments_ms"]
        prop.segment_labels = sc.labels
    # everything since assembly began but EVAL: the proposal side of every round run
    prop.timings["proposal_ms"] = (time.perf_counter() - sc.started) * 1e3 - eval_ms
    prop.counts = {**sc.counts, **prop.counts, "rounds": prop.rounds}
    return prop


def propose(
    clouds, camera_poses, options: DetectOptions | None = None, spec: GripperSpec | None = None
) -> Proposal:
    """Stages 1–5 with the retry protocol (up to ``max_retries`` more rounds, doubling k,
    while nothing is feasible). Timings in ms; counts explain an empty result."""
    spec = spec or load_gripper()
    options = (options or DetectOptions()).validated(spec)
    sc = _assemble(clouds, camera_poses, options)
    prop = None
    for prop in _rounds(sc, options, spec):
        if len(prop.crop_index):
            break
    return _finish(sc, prop, options, spec)


def _per_pose(prop: Proposal, scores: np.ndarray, feasible: np.ndarray) -> Callable[[int], tuple]:
    """row → (n probabilities, n feasible) of the row's *pose*: the finger placement may split
    one sampled point and frame into rows (one per back-off), each scoring its own types, so a
    distinct grasp collects its pose's types from all of them (its own row's first)."""
    ci = prop.crop_index
    cands = prop.candidates
    keys = np.c_[cands.point_index[ci], cands.rotations[ci].reshape(len(ci), 9)]
    _, group = np.unique(keys, axis=0, return_inverse=True)
    group = group.reshape(-1)

    def of(row: int) -> tuple[np.ndarray, np.ndarray]:
        probs, feas = scores[row].copy(), feasible[row].copy()
        for other in np.flatnonzero(group == group[row]):
            take = feasible[other] & ~feas
            probs[take], feas[take] = scores[other][take], True
        return probs, feas

    return of


def rank(prop: Proposal, scores: np.ndarray, spec: GripperSpec, options: DetectOptions) -> list[Grasp]:
    """At most ``top_k`` grasps, best first, each ≥ ``min_probability``: with ``ranking``
    "distinct" (the default) the best type of each pose, no two poses the same grasp under
    ``suppression``; with "per_type" the max entries of S over feasible (candidate, type) pairs,
    the paper's list (:mod:`multigrasp.ranking`)."""
    f = len(prop.crop_index)
    scores = np.asarray(scores, dtype=np.float64)
    if scores.shape != (f, spec.n_types):
        raise ValueError(f"scorer returned shape {scores.shape}, expected {(f, spec.n_types)}")
    feasible = prop.mask[prop.crop_index]
    s = np.where(feasible, scores, -np.inf)
    s = np.where(s >= options.min_probability, s, -np.inf)
    ci = prop.crop_index
    pairs = ranking_mod.select(
        s,
        prop.candidates.sampled_points[ci],  # a placement's rows of one sampled point: one pose
        prop.candidates.rotations[ci],
        int(options.top_k),
        options.ranking,
        options.suppression,
    )
    tool = options.tool_frame if options.tool_frame is not None else getattr(spec, "tool_frame", None)
    per_pose = _per_pose(prop, scores, feasible) if options.ranking == "distinct" else None
    grasps = []
    for row, t in pairs:
        probs, feas = (scores[row], feasible[row]) if per_pose is None else per_pose(row)
        c, r = prop.candidates.positions[ci[row]], prop.candidates.rotations[ci[row]]
        # the frame carries the placement: its nominal palm pose is the placed one
        palm, pre = spec.palm_pose(c, r, t), spec.pregrasp_pose(c, r, t)
        back = 0.0 if prop.candidates.backoff is None else float(prop.candidates.backoff[ci[row]])
        grasps.append(
            Grasp(
                position=c + r[:, 2] * back,  # the sampled point, on the object
                rotation=r.copy(),
                type_index=t,
                type_name=spec.type_names[t],
                probability=float(scores[row, t]),
                probabilities=probs.copy(),
                palm_pose=palm,
                pregrasp_pose=pre,
                candidate_index=int(ci[row]),
                feasible=feas.copy(),
                tool_pose=palm if tool is None else palm @ tool,
                tool_pregrasp_pose=pre if tool is None else pre @ tool,
                backoff=back,
            )
        )
    return grasps


def detect(
    clouds,
    camera_poses,
    options: DetectOptions | None = None,
    spec: GripperSpec | None = None,
    scorer: Scorer | None = None,
) -> DetectionResult:
    """``propose`` + EVAL (``scorer``) + ranking, in the same retry protocol: a round runs
    again with doubled k when nothing is feasible or every feasible candidate scores below
    ``min_probability``."""
    if scorer is None:
        raise ValueError("detect needs a scorer: crops (k×N×3 float32) → k×n probabilities")
    spec = spec or load_gripper()
    options = (options or DetectOptions()).validated(spec)
    sc = _assemble(clouds, camera_poses, options)
    eval_ms = 0.0
    grasps: list[Grasp] = []
    history_counts: dict[str, int] = {}
    prop = None
    for prop in _rounds(sc, options, spec):
        if not len(prop.crop_index):
            continue
        t = time.perf_counter()
        scores = scorer(prop.crops)
        eval_ms += (time.perf_counter() - t) * 1e3
        if options.history is not None:  # after EVAL, before ranking
            ci = prop.crop_index
            scores, lowered = history_mod.apply(
                np.asarray(scores, np.float64).reshape(len(ci), spec.n_types),
                prop.candidates.positions[ci],
                prop.candidates.rotations[ci],
                options.history,
                prop.mask[ci],
            )
            history_counts = {"history_failures": len(options.history), "history_downweighted": lowered}
        grasps = rank(prop, scores, spec, options)
        if grasps:
            break
    prop = _finish(sc, prop, options, spec, eval_ms)
    timings = {**prop.timings, "eval_ms": eval_ms, "total_ms": (time.perf_counter() - sc.started) * 1e3}
    counts = {**prop.counts, **history_counts, "scored": len(prop.crop_index), "returned": len(grasps)}
    return DetectionResult(grasps, prop, timings, counts)


def warm_up_scene(side: int = 300, box_points: int = 20_000, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """The one synthetic warm-up scene: a ``side``² grid of a 40 cm table at z = 0 and a
    6 × 8 × 10 cm box's surface on it, seen by a camera 70 cm above looking down. Returns
    (points in the camera frame, the camera→world pose)."""
    rng = np.random.default_rng(seed)
    g = np.linspace(-0.2, 0.2, side)
    xx, yy = np.meshgrid(g, g)
    table = np.c_[xx.ravel(), yy.ravel(), np.zeros(xx.size)]
    half = np.array([0.03, 0.04, 0.05])
    u = rng.uniform(-1, 1, (box_points, 3)) * half
    face = rng.integers(0, 3, len(u))
    rows = np.arange(len(u))
    u[rows, face] = np.sign(u[rows, face]) * half[face]  # onto the box's faces
    box = u + [0, 0, 0.05]
    world = np.r_[table, box[box[:, 2] > 0.001]]
    cam = np.diag([1.0, -1.0, -1.0, 1.0])  # 180° about x: looking down
    cam[:3, 3] = [0.0, 0.0, 0.7]
    return (world - cam[:3, 3]) @ cam[:3, :3], cam


def warm_up(spec: GripperSpec | None = None) -> float:
    """Load (or compile) the compiled kernels and rasterise the gripper once, so the first
    real request is not the slow one. Call at service start-up; returns seconds taken."""
    t0 = time.perf_counter()
    cloud, pose = warm_up_scene(side=60, box_points=600)  # small: the kernels, not the heap
    for table in ("auto", (0.0, 0.0, 1.0, 0.0)):  # the RANSAC table fit and the fused known-plane pass
        propose([cloud], [pose], DetectOptions(num_candidates=8, table=table, max_retries=0), spec)
    # the table's points are a pixel grid: the organised path, in a depth camera's float32, with a
    # raised patch so that something survives the table and GEN reads the grid's normals
    grid = cloud[: 60 * 60].astype(np.float32).reshape(60, 60, 3)
    grid[20:32, 20:32, 2] -= 0.05
    propose([grid], [pose], DetectOptions(num_candidates=8, max_retries=0), spec)
    return time.perf_counter() - t0


__all__ = [
    "DetectOptions",
    "DetectionResult",
    "Grasp",
    "Proposal",
    "Scorer",
    "detect",
    "propose",
    "rank",
]
