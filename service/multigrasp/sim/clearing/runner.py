"""Clearing trials: capture → ``POST /grasps`` (through ``multigrasp_client``) → reachable? →
execute → repeat until the protocol stops; many trials in parallel processes.

Why through HTTP and the client: the benchmark is meant to measure the system a robot would
use, so every grasp comes from a running ``multigrasp serve`` exactly as a robot asks for it.
Why processes: PyBullet and the GIL make threads useless for the physics; each worker has
its own world and its own HTTP client. Every trial is a pure function of (seed, trial index,
system, service), and its result is written as soon as it ends (``trials/*.json``), so an
interrupted run resumes where it stopped. A resume keeps a trial only if its settings, its
model and its scene generator (:data:`~multigrasp.sim.clearing.scene.GENERATOR`) are today's;
every record carries its ``scene_digest``, so two runs can be checked to have started each
trial from the same table before they are compared trial by trial.

Systems (the paper's Table II): ``5type`` (all five types), ``2type`` (basic power + basic
precision), ``1type`` (pincher). Each is served by its own model; the request also names the
system's types (``grasp_types``), so a system served by a model that scores more types is
*masked* to its own — the report says which happened.

Beyond the paper, on the same trials, scenes and 5-type model: ``5type+history``
keeps the trial's failed attempts (each as the service returned it: palm pose and type, world
frame) and sends them with every request (``failed_grasps``), so the service down-weights a
grasp that just failed (:mod:`multigrasp.history`); ``5type+segments`` asks for object-aware
candidates (``segments``, :mod:`multigrasp.segments`).

Several seeds (:func:`run_seeds`): each seed is its own resumable run under ``OUT/seed{S}``,
and their trials are pooled (two seeds × 10 trials = 20 trials per system).
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from collections import Counter
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

import numpy as np
from multigrasp_client import GraspClient, GraspServiceError, InvalidRequest
from tqdm import tqdm

from multigrasp.atomic import write_json
from multigrasp.errors import InputError
from multigrasp.gripper import DEFAULT_GRIPPER, GripperSpec, load_gripper
from multigrasp.history import MAX_FAILURES
from multigrasp.sim.clearing import report
from multigrasp.sim.clearing.protocol import Rules, TrialProtocol, choose_reachable
from multigrasp.sim.pool import TaskPool

# The simulator's modules (PyBullet: the [sim] extra) are imported where a trial runs, so the
# CLI's argument parsing and the result readers start without loading PyBullet.

SYSTEMS: dict[str, list[str] | None] = {
    "5type": None,  # every type of the gripper
    "2type": ["basic_power", "basic_precision"],
    "1type": ["pincher"],
    "5type+history": None,  # 5type + the trial's failures sent with each request
    "5type+segments": None,  # 5type + object-aware candidates
}
# what each system asks of the service beyond its types
FEATURES: dict[str, frozenset[str]] = {
    "5type+history": frozenset({"history"}),
    "5type+segments": frozenset({"segments"}),
}


MAX_RETRIES = 3  # a trial whose worker process dies (OOM killer, segfault) is run again this often


def base_system(system: str) -> str:
    """The paper system whose model serves ``system`` (``5type+history`` → ``5type``)."""
    return system.split("+", 1)[0]


@dataclass
class ClearConfig:
    """One benchmark run. ``urls``: system → service URL."""

    urls: dict[str, str]
    out: str
    systems: list[str] = field(default_factory=lambda: ["5type", "2type", "1type"])
    trials: int = 10
    seed: int = 0
    n_large: int = 3
    n_pile: int = 10
    k: int = 400
    top_n: int = 25
    rounds: int = 3
    max_attempts: int = 60
    workers: int = 1
    gripper: str = DEFAULT_GRIPPER
    timeout_s: float = 120.0
    api_key: str | None = None
    report_outcomes: bool = False  # report each executed grasp's outcome through the SDK
    split: str = "test"  # the objects' split: "train" only to collect outcomes to fine-tune on

    def validate(self) -> None:
        for s in self.systems:
            if s not in SYSTEMS:
                raise InputError(f"unknown system {s!r}; choose from {', '.join(SYSTEMS)}", field="systems")
            if s not in self.urls:
                raise InputError(
                    f"no service URL for system {s!r}: pass --url URL or --url {s}=URL", field="url"
                )
        if self.trials < 1:
            raise InputError("--trials must be ≥ 1", field="trials")
        if self.n_large < 0 or self.n_pile < 0 or self.n_large + self.n_pile < 1:
            raise InputError("a scene needs at least one object", field="objects")
        if self.split not in ("train", "test"):
            raise InputError(f"unknown split {self.split!r}; choose train or test", field="split")

    def fingerprint(self) -> str:
        """What a trial's result depends on (not the URL, the worker count or the trial count)."""
        keep = {
            k: v
            for k, v in asdict(self).items()
            if k
            not in ("urls", "out", "workers", "trials", "systems", "timeout_s", "api_key", "report_outcomes")
            and not (
                k == "split" and v == "test"
            )  # the default leaves earlier runs' fingerprints as they were
        }
        return hashlib.sha256(json.dumps(keep, sort_keys=True).encode()).hexdigest()[:12]


def trial_seed(seed: int, trial: int) -> int:
    """The scene seed of trial ``trial``: shared by every system (same objects, same start)."""
    return int(np.random.default_rng([seed, trial]).integers(1 << 31))


def _request_seed(seed: int, trial: int, iteration: int, rnd: int) -> int:
    return int(np.random.default_rng([seed, trial, iteration, rnd, 7]).integers(1 << 32))


def model_id(card: dict) -> str:
    """Identity of the model a service runs (its card minus the file path): a resumed run
    keeps only trials made with the same model."""
    body = {k: v for k, v in card.items() if k != "scorer"}
    return hashlib.sha256(json.dumps(body, sort_keys=True, default=str).encode()).hexdigest()[:12]


def service_models(cfg: ClearConfig) -> dict[str, str]:
    """system → :func:`model_id` of the service it is pointed at."""
    out = {}
    for system in cfg.systems:
        with GraspClient(cfg.urls[system], api_key=cfg.api_key, timeout=cfg.timeout_s) as client:
            out[system] = model_id(client.model_card())
    return out


def _types_served(card: dict) -> list[str]:
    for key in ("scorer", "model"):
        names = card.get(key, {}).get("type_names")
        if names:
            return list(names)
    return list(card.get("gripper", {}).get("types", []))


@dataclass
class Plan:
    """What one planning step found: the grasp to execute (or None) and why the ones before
    it were passed over (``rejected``: reason → count), with the service's timings."""

    grasp: object | None = None
    rejected: Counter = field(default_factory=Counter)
    client_rounds: int = 0
    service_rounds: list[int] = field(default_factory=list)
    service_counts: dict = field(default_factory=dict)
    latency_ms: list[float] = field(default_factory=list)
    server_ms: list[float] = field(default_factory=list)
    result: object | None = None  # the service's response the grasp came from (for its outcome report)

    def log(self) -> dict:
        return {
            "client_rounds": self.client_rounds,
            "service_rounds": self.service_rounds,
            "rejected": dict(self.rejected),
            "service_counts": self.service_counts,
        }


class _Record:
    def as_json(self) -> dict:
        """The record as the trial files hold it: its fields in order, as they are."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class PlanningRecord(_Record):
    """A planning step that found no reachable grasp (an item of ``planning_log``)."""

    iteration: int
    client_rounds: int
    service_rounds: list[int]
    rejected: dict[str, int]  # reason -> count
    service_counts: dict
    points_sent: int


@dataclass
class AttemptRecord(_Record):
    """One executed grasp (an item of ``attempt_log``, a line of ``attempts.jsonl``): the
    grasp the service returned, the object it was aimed at, and what the executor saw."""

    system: str
    trial: int
    attempt: int  # its number within the trial
    iteration: int  # the planning step it came from
    object: int | None  # index of the scene object it was aimed at
    object_id: str | None
    object_role: str | None
    object_size: str | None
    type: str
    type_index: int
    probability: float
    rank: int  # the grasp's id in the service's response
    position: list[float]  # palm pose, world frame
    quaternion: list[float]
    contact_point: list[float]
    approach: list[float]
    outcome: str  # success | failure
    cause: str  # the executor's cause (success, missed, not_lifted, dropped_in_transit, sim_failure)
    held: list[int]  # scene object indices removed
    held_ids: list[str]
    multi_object: bool = field(init=False)  # more than one object removed
    lifted: list[int]
    touched: list[int]
    put_back: list[int]
    client_rounds: int  # candidate rounds this step asked the service for (Plan)
    service_rounds: list[int]
    rejected: dict[str, int]  # why the grasps before it were passed over: reason -> count
    failures_sent: int  # earlier failures sent with the request (5type+history)
    history_failures: int | None  # the service's counts, None where the feature was off
    history_downweighted: int | None
    segments: int | None
    sim_seconds: float

    def __post_init__(self) -> None:
        self.multi_object = len(self.held) > 1


@dataclass
class TrialRecord(_Record):
    """One trial's result (``trials/SYSTEM-trialNN.json``); the counts are worked out from
    the logs."""

    system: str
    trial: int
    seed: int
    scene_seed: int
    fingerprint: str  # ClearConfig.fingerprint
    model: str | None
    model_id: str
    model_types: list[str]  # the types the service's model scores
    masked: bool  # the model scores more types than the system's
    initial_objects: int
    removed: int
    removal_rate: float = field(init=False)
    attempts: int = field(init=False)
    successes: int = field(init=False)
    failures: int = field(init=False)
    stop_reason: str
    planning_failures: int = field(init=False)
    put_backs: int
    types_executed: dict[str, int] = field(init=False)
    multi_object_picks: int = field(init=False)
    failures_by_cause: dict[str, int] = field(init=False)
    latency_ms: list[float]  # per service request, as the client measured it
    server_ms: list[float]  # per service request, the service's own total
    scene: dict  # ClearingScene.to_json
    scene_digest: str = field(init=False)  # ClearingScene.digest: equal in two runs = the same table
    attempt_log: list[AttemptRecord]
    planning_log: list[PlanningRecord]
    seconds: float

    def __post_init__(self) -> None:
        from multigrasp.sim.clearing.scene import scene_digest  # PyBullet

        self.scene_digest = scene_digest(self.scene)
        log = self.attempt_log
        self.removal_rate = self.removed / self.initial_objects
        self.attempts = len(log)
        self.successes = sum(a.outcome == "success" for a in log)
        self.failures = self.attempts - self.successes
        self.planning_failures = len(self.planning_log)
        self.types_executed = dict(Counter(a.type for a in log))
        self.multi_object_picks = sum(a.multi_object for a in log)
        self.failures_by_cause = dict(Counter(a.cause for a in log if a.outcome != "success"))

    def as_json(self) -> dict:
        return {
            **super().as_json(),
            "attempt_log": [a.as_json() for a in self.attempt_log],
            "planning_log": [p.as_json() for p in self.planning_log],
        }


def plan_grasp(
    client, world, cap, types: list[str] | None, rules, seeds: list[int], extra: dict | None = None
) -> Plan:
    """Ask the service for grasps and take the best reachable one of its top ``rules.top_n``;
    if none is, ask again with twice the candidates (``rules.candidate_rounds``). When the
    service returns nothing it has already regenerated itself (``max_retries=2``), so the
    step ends there. ``extra``: the system's further request options (``failed_grasps``,
    ``segments``)."""
    from multigrasp.sim.clearing import cameras  # PyBullet

    plan = Plan()
    if cap.n_points < 20:
        plan.rejected["no_points"] += 1
        return plan
    for rnd, k in enumerate(rules.candidate_rounds()):
        t0 = time.perf_counter()
        try:
            res = client.detect(
                cap.clouds,
                cap.poses,
                table=cameras.TABLE_PLANE,
                workspace=world.workspace,
                num_candidates=k,
                top_k=rules.top_n,
                grasp_types=types,
                max_retries=2,
                seed=seeds[rnd],
                **(extra or {}),
            )
        except InvalidRequest as exc:  # e.g. too few points left: the scene's fault, not the run's
            plan.rejected[f"service_4xx:{exc.code}"] += 1
            return plan
        plan.latency_ms.append((time.perf_counter() - t0) * 1e3)
        plan.server_ms.append(float(res.timings_ms.get("total", np.nan)))
        plan.client_rounds = rnd + 1
        plan.service_rounds.append(res.rounds)
        plan.service_counts = res.counts
        g, why = choose_reachable(
            res.grasps, lambda g: world.reachable(g.matrix, g.pregrasp_matrix, g.type_index), rules.top_n
        )
        plan.rejected.update(why)
        if g is not None:
            plan.grasp, plan.result = g, res
            return plan
        if not res.grasps:  # nothing feasible even after the service's own regenerations
            plan.rejected["nothing_feasible"] += 1
            return plan
    return plan


@dataclass
class _Trial:
    """What one trial has done so far (the logs :class:`TrialRecord` is made of)."""

    system: str
    trial: int
    proto: TrialProtocol
    attempts: list[AttemptRecord] = field(default_factory=list)
    planning: list[PlanningRecord] = field(default_factory=list)
    latencies: list[float] = field(default_factory=list)
    server_ms: list[float] = field(default_factory=list)
    put_backs: int = 0
    iteration: int = 0
    failed: list = field(default_factory=list)  # failed grasps, as the service returned them (world frame)


def run_trial(cfg: ClearConfig, system: str, trial: int) -> dict:
    """One trial of ``system`` on scene ``trial``; returns its result (``TrialRecord.as_json``)
    and writes its PNG."""
    from multigrasp.sim.clearing import cameras  # PyBullet
    from multigrasp.sim.clearing.executor import ClearingWorld

    t_start = time.perf_counter()
    spec = load_gripper(cfg.gripper)
    rules = Rules(top_n=cfg.top_n, rounds=cfg.rounds, k=cfg.k, max_attempts=cfg.max_attempts)
    out = Path(cfg.out)
    scene = _scene(out, trial_seed(cfg.seed, trial), cfg.n_large, cfg.n_pile, cfg.split)
    world = ClearingWorld(spec, scene)
    try:
        rgb0 = cameras.render_rgb(world.p, cameras.overview_pose())
        state = _Trial(system, trial, TrialProtocol(rules))
        with GraspClient(cfg.urls[system], api_key=cfg.api_key, timeout=cfg.timeout_s) as client:
            card = client.model_card()
            served, masked = _check_served(card, system, spec, cfg.urls[system])
            while (reason := state.proto.stop_reason(len(world.remaining()))) is None:
                _step(cfg, client, world, scene, rules, state)
        result = TrialRecord(
            system=system,
            trial=trial,
            seed=cfg.seed,
            scene_seed=scene.seed,
            fingerprint=cfg.fingerprint(),
            model=card.get("name"),
            model_id=model_id(card),
            model_types=served,
            masked=masked,
            initial_objects=len(scene),
            removed=len(scene) - len(world.remaining()),
            stop_reason=reason,
            put_backs=state.put_backs,
            latency_ms=state.latencies,
            server_ms=state.server_ms,
            scene=scene.to_json(),
            attempt_log=state.attempts,
            planning_log=state.planning,
            seconds=time.perf_counter() - t_start,
        ).as_json()
        (out / "trials").mkdir(parents=True, exist_ok=True)
        report.trial_png(
            out / "trials" / f"{system}-trial{trial:02d}.png", rgb0, cameras.overview_pose(), result, spec
        )
        return result
    finally:
        world.close()


def _check_served(card: dict, system: str, spec: GripperSpec, url: str) -> tuple[list[str], bool]:
    """The types the service's model scores, and whether the system's types are a mask of them
    (an :class:`InputError` when the model lacks one of them)."""
    served = _types_served(card)
    wanted = SYSTEMS[system] or list(spec.type_names)
    if not set(wanted) <= set(served):
        raise InputError(
            f"system {system} needs a model scoring {wanted}; the service at {url} scores {served}",
            field="url",
        )
    return served, set(served) != set(wanted)


def _step(cfg: ClearConfig, client: GraspClient, world, scene, rules: Rules, state: _Trial) -> None:
    """One planning step of the trial and, if it found a reachable grasp, its execution."""
    import pybullet

    from multigrasp.sim.clearing.executor import SIM_FAILURE, ExecResult

    features = FEATURES.get(state.system, frozenset())
    it = state.iteration
    state.iteration += 1
    cap = world.capture(np.random.default_rng([cfg.seed, state.trial, it, 3]))
    sent = state.failed[-MAX_FAILURES:] if "history" in features else []
    extra = {"failed_grasps": sent or None, "segments": True if "segments" in features else None}
    seeds = [_request_seed(cfg.seed, state.trial, it, r) for r in range(rules.rounds)]
    plan = plan_grasp(client, world, cap, SYSTEMS[state.system], rules, seeds, extra)
    state.latencies += plan.latency_ms
    state.server_ms += plan.server_ms
    chosen = plan.grasp
    if chosen is None:
        state.proto.record_no_reachable()
        state.planning.append(PlanningRecord(iteration=it, **plan.log(), points_sent=cap.n_points))
        return
    target = world.target_object(chosen.contact_point, cap)
    try:
        done = world.execute(chosen.matrix, chosen.pregrasp_matrix, chosen.type_index)
    except pybullet.error as exc:  # a PyBullet error inside one attempt: a simulator failure
        done = ExecResult("failure", SIM_FAILURE, [], [], [], 0, 0.0)
        print(f"trial {state.trial} {state.system}: execution raised {exc!r}", file=sys.stderr)
    state.put_backs += len(done.put_back)
    state.proto.record_attempt(target, chosen.type, done.cause)
    if done.cause != SIM_FAILURE:  # a simulator failure is no outcome
        if done.outcome != "success":
            state.failed.append(chosen)
        if cfg.report_outcomes:
            report_outcome(client, plan.result, chosen, done.outcome == "success", done.cause)
    state.attempts.append(_attempt_record(state, it, scene, target, chosen, done, plan, len(sent)))


def _attempt_record(
    state: _Trial, it: int, scene, target, chosen, done, plan: Plan, sent: int
) -> AttemptRecord:
    """The attempt log's line for one executed grasp."""
    obj = scene.objects[target] if target is not None else None
    return AttemptRecord(
        system=state.system,
        trial=state.trial,
        attempt=len(state.attempts),
        iteration=it,
        object=target,
        object_id=obj.object_id if obj else None,
        object_role=obj.role if obj else None,
        object_size=obj.size_class if obj else None,
        type=chosen.type,
        type_index=chosen.type_index,
        probability=chosen.probability,
        rank=int(chosen.id),
        position=chosen.position.tolist(),
        quaternion=chosen.quaternion.tolist(),
        contact_point=chosen.contact_point.tolist(),
        approach=chosen.approach.tolist(),
        outcome=done.outcome,
        cause=done.cause,
        held=done.held,
        held_ids=[scene.objects[i].object_id for i in done.held],
        lifted=done.lifted,
        touched=done.touched,
        put_back=done.put_back,
        **{k: v for k, v in plan.log().items() if k != "service_counts"},
        failures_sent=sent,
        history_failures=plan.service_counts.get("history_failures"),
        history_downweighted=plan.service_counts.get("history_downweighted"),
        segments=plan.service_counts.get("segments"),
        sim_seconds=round(done.seconds, 3),
    )


# the executor's failure causes → the outcome API's
OUTCOME_CAUSES = {"missed": "missed", "not_lifted": "slipped", "dropped_in_transit": "dropped"}


def report_outcome(client, result, grasp, success: bool, cause: str) -> None:
    """``POST /grasps/{id}/outcomes`` for one executed grasp; a failed report is logged, not fatal
    (the service must run with MULTIGRASP_OUTCOMES=true)."""
    try:
        client.report_outcome(
            result, grasp, success=success, cause=None if success else OUTCOME_CAUSES.get(cause, "other")
        )
    except (GraspServiceError, ValueError) as exc:
        print(f"outcome report failed: {exc}", file=sys.stderr)


def _scene(out: Path, seed: int, n_large: int, n_pile: int, split: str = "test"):
    """The trial's scene, made once and shared by every system (``OUT/scenes/*.json``). A
    shipped benchmark table (``scene.shipped_scene``, the same on every CPU) comes first. A
    file another version of ``make_scene`` wrote is made again: a resumed run must not mix
    tables made by two versions of the code."""
    from multigrasp.sim.clearing.scene import (  # PyBullet
        GENERATOR,
        ClearingScene,
        make_scene,
        scene_file_name,
        shipped_scene,
    )

    shipped = shipped_scene(seed, n_large, n_pile, split)
    if shipped is not None:
        return shipped
    path = out / "scenes" / scene_file_name(seed, n_large, n_pile, split)
    if path.exists():
        cached = ClearingScene.from_json(json.loads(path.read_text()))
        if cached.generator == GENERATOR:
            return cached
    scene = make_scene(seed, n_large, n_pile, split=split)
    write_json(path, scene.to_json(), indent=None)
    return scene


def _trial_path(cfg: ClearConfig, system: str, trial: int) -> Path:
    return Path(cfg.out) / "trials" / f"{system}-trial{trial:02d}.json"


def _task(key: tuple[str, int], cfg: ClearConfig) -> dict:
    """Trial ``key`` = (system, trial), written as soon as it ends (a resume keeps it)."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    system, trial = key
    result = run_trial(cfg, system, trial)
    write_json(_trial_path(cfg, system, trial), result, indent=None)
    return result


def load_done(cfg: ClearConfig, models: dict[str, str] | None = None) -> dict[tuple[str, int], dict]:
    """Trials already finished with this configuration, on scenes of today's generator (the
    shipped table where there is one) and, given ``models`` (system → model id), with the same
    model (the resume)."""
    from multigrasp.sim.clearing.scene import GENERATOR, scene_generator, shipped_digest  # PyBullet

    done = {}
    for system in cfg.systems:
        for trial in range(cfg.trials):
            path = _trial_path(cfg, system, trial)
            if path.exists():
                try:
                    data = json.loads(path.read_text())
                except ValueError:
                    continue
                same_model = models is None or data.get("model_id") == models.get(system)
                same_scenes = scene_generator(data.get("scene", {})) == GENERATOR
                table = shipped_digest(trial_seed(cfg.seed, trial), cfg.n_large, cfg.n_pile, cfg.split)
                same_scenes &= table is None or data.get("scene_digest") == table
                if data.get("fingerprint") == cfg.fingerprint() and same_model and same_scenes:
                    done[(system, trial)] = data
    return done


def run_seeds(
    cfg: ClearConfig, seeds: list[int] | None = None, progress: bool = True, log=print
) -> list[dict]:
    """:func:`run` for each seed in ``seeds`` (default ``[cfg.seed]``), pooled. One seed runs in
    ``cfg.out`` itself; several each run in ``cfg.out/seed{S}`` (each resumable on its own)."""
    seeds = [cfg.seed] if not seeds else [int(s) for s in seeds]
    if len(set(seeds)) != len(seeds):
        raise InputError(f"seeds {seeds} repeat a seed: the same trials would count twice", field="seeds")
    if len(seeds) == 1:
        return run(replace(cfg, seed=seeds[0]), progress, log)
    out = []
    for s in seeds:
        out += run(replace(cfg, seed=s, out=str(Path(cfg.out) / f"seed{s}")), progress, log)
    return out


def run_meta(cfg: ClearConfig, seeds: list[int]) -> dict:
    """The settings of a :func:`run_seeds` run, for :func:`report.write`'s ``meta``."""
    return {
        "trials": cfg.trials * len(seeds),
        "seed": cfg.seed,
        "seeds": seeds,
        "n_large": cfg.n_large,
        "n_pile": cfg.n_pile,
        "systems": cfg.systems,
        "k": cfg.k,
        "fingerprint": cfg.fingerprint(),
    }


def run(cfg: ClearConfig, progress: bool = True, log=print) -> list[dict]:
    """Every (system, trial) not already done, ``cfg.workers`` at a time; all results."""
    cfg.validate()
    Path(cfg.out).mkdir(parents=True, exist_ok=True)
    done = load_done(cfg, service_models(cfg))
    todo = [(s, t) for t in range(cfg.trials) for s in cfg.systems if (s, t) not in done]
    if done:
        log(f"resuming: {len(done)} trials already in {cfg.out}/trials, {len(todo)} to run")
    results = dict(done)
    bar = tqdm(
        total=len(todo),
        desc="clear-table",
        unit="trial",
        disable=not progress,
        file=sys.stderr,
        dynamic_ncols=True,
    )

    def finished(key: tuple[str, int], r: dict) -> None:
        results[key] = r
        bar.set_postfix(system=key[0], removed=f"{r['removed']}/{r['initial_objects']}")
        bar.update(1)

    try:
        if cfg.workers <= 1:
            for key in todo:
                finished(key, _task(key, cfg))
        else:
            # a crashed worker's trial runs again; a trial that raises stops the run (after
            # the trials in flight), as it does in one process
            pool = TaskPool(
                _task,
                (cfg,),
                workers=cfg.workers,
                on_result=finished,
                max_retries=MAX_RETRIES,
                noun="trial",
                label=lambda key: f"{key[0]} trial {key[1]}",
                retry_errors=False,
                log=log,
                prefix="multigrasp-clear-",
            )
            lost = pool.run(todo)
            if lost:
                raise RuntimeError(
                    f"{', '.join(f'{s} trial {t}' for s, t in lost)}: the worker process died "
                    f"{MAX_RETRIES + 1} times; the other trials are written, a rerun resumes"
                )
    finally:
        bar.close()
    return [results[(s, t)] for s in cfg.systems for t in range(cfg.trials)]


__all__ = [
    "FEATURES",
    "SYSTEMS",
    "ClearConfig",
    "base_system",
    "load_done",
    "run",
    "run_seeds",
    "run_trial",
    "trial_seed",
]
