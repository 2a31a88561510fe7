"""Dataset generation: shard tasks fanned out to local processes (default, on
:class:`multigrasp.sim.pool.TaskPool`) or a Ray cluster. The dataset card over the shards is
:mod:`multigrasp.sim.card`.

Why shards as the unit of work: each shard is a pure function of (seed, shard index,
settings) — its own ``numpy`` generator ``default_rng([seed, index])`` — so shards can be
made in any order, by any worker, and a resume only has to list which files exist. On
another CPU the objects, clouds and candidates come out bit-identical but a few labels do not
(``docs/decisions.md``, "Labels across CPUs"): the physics of marginal grasps is chaotic, and
last-bit differences are enough to flip them, as are a few more solver iterations
(``bench/results/sim_convergence.json`` "chaos_floor"). The
driver is the only writer (workers return the npz bytes), and writes are atomic, so an
interrupted run leaves whole shards or nothing; a worker that crashes loses only the shard
it was making, which is resubmitted (up to ``max_retries``).
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

import multigrasp
from multigrasp.atomic import sweep
from multigrasp.errors import InputError
from multigrasp.gripper import DEFAULT_GRIPPER
from multigrasp.shards import ShardError, list_shards, load_shard, pack, shard_name, write_atomic
from multigrasp.sim.pool import TaskPool, current_track

CODE_FILES = ("hand.py", "grasp.py", "label.py", "objects.py", "camera.py", "world.py")


@dataclass
class DatagenConfig:
    out: str
    seed: int = 0
    shards: int = 100
    candidates_per_shard: int = 64  # a shard closes once it holds this many candidates…
    max_samples_per_shard: int = 60  # …or after this many samples
    max_points: int = 3000  # stored cloud points per sample (seeded subsample)
    objects: str = "all"  # all | train | test
    gripper: str = DEFAULT_GRIPPER
    k: int = 100
    max_kept: int = 8
    max_retries: int = 3
    placement: bool = True  # finger placement along the approach, as the service proposes
    flat_fraction: float = 0.25  # objects dropped lying flat: the low ones placement makes graspable
    sim: dict = field(default_factory=dict)  # SimParams overrides

    def identity(self) -> dict:
        """The settings a shard's content depends on (a resume must use the same)."""
        d = asdict(self)
        for key in ("out", "shards", "max_retries"):
            d.pop(key)
        return d

    def validate(self) -> None:
        if self.shards < 1:
            raise InputError("--shards must be ≥ 1", field="shards")
        if self.objects not in ("all", "train", "test"):
            raise InputError("--objects must be all, train or test", field="objects")
        if self.candidates_per_shard < 1 or self.max_samples_per_shard < 1:
            raise InputError("candidates/samples per shard must be ≥ 1", field="candidates_per_shard")
        if not 0.0 <= self.flat_fraction <= 0.5:
            raise InputError("--flat-fraction must be between 0 and 0.5", field="flat_fraction")


def code_version() -> str:
    """Package version + a hash of the simulator's source (labels depend on it)."""
    h = hashlib.sha256()
    here = Path(__file__).parent
    for name in CODE_FILES:
        h.update((here / name).read_bytes())
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=5,
            check=False,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        commit = ""
    return f"{multigrasp.__version__}+sim{h.hexdigest()[:10]}" + (f".git{commit}" if commit else "")


def object_pool(which: str) -> list[str]:
    from multigrasp.sim.objects import catalogue_ids, load_split

    if which == "all":
        return catalogue_ids()
    return load_split()[which]


# ---- the worker side ------------------------------------------------------------------
def sim_params(cfg: DatagenConfig):
    """The trial settings a shard is made with: ``SimParams.fast()`` plus ``cfg.sim``."""
    from multigrasp.sim.world import SimParams

    return SimParams(**{**asdict(SimParams.fast()), **cfg.sim})


def trial_overrides(name: str) -> dict:
    """``cfg.sim`` for a named trial of ``multigrasp.sim.world.TRIALS``: the fields where it
    differs from ``SimParams.fast()`` (empty for ``fast``)."""
    from multigrasp.sim.world import TRIALS, SimParams

    if name not in TRIALS:
        raise InputError(f"unknown trial {name!r}; known: {', '.join(TRIALS)}", field="trial")
    base, want = asdict(SimParams.fast()), asdict(TRIALS[name]())
    return {k: v for k, v in want.items() if v != base[k]}


def _same_config(recorded: dict | None, cfg: DatagenConfig) -> bool:
    """The shard's recorded config matches ``cfg`` apart from ``sim``: the trial settings are
    compared in full (``meta['sim']``), since the overrides are relative to whatever
    ``SimParams.fast()`` was when the shard was made."""
    if recorded is None:
        return False
    recorded = {"placement": False, "flat_fraction": 0.0, **recorded}  # older shards lack these
    mine = cfg.identity()
    return {k: v for k, v in recorded.items() if k != "sim"} == {k: v for k, v in mine.items() if k != "sim"}


def _new_world(cfg: DatagenConfig):
    """A fresh world per shard: PyBullet's state (body ids, caches) after earlier shards
    would otherwise leak into this one, and shard i must not depend on which worker made
    it or what that worker made before."""
    from multigrasp.gripper import load_gripper
    from multigrasp.sim.grasp import GraspWorld

    return GraspWorld(load_gripper(cfg.gripper), sim_params(cfg))


def make_shard(index: int, cfg: DatagenConfig, version: str) -> tuple[int, bytes, dict]:
    """Generate shard ``index``: samples until it holds ``candidates_per_shard`` candidates
    (samples with none are not stored: their clouds teach nothing). Returns the npz bytes."""
    world = _new_world(cfg)
    try:
        return _fill_shard(index, cfg, version, world)
    finally:
        world.close()


def _fill_shard(index: int, cfg: DatagenConfig, version: str, world) -> tuple[int, bytes, dict]:
    from multigrasp.sim.label import LabelSettings, choose_object, label_sample

    rng = np.random.default_rng([cfg.seed, index])
    pool = object_pool(cfg.objects)
    settings = LabelSettings(
        k=cfg.k, max_kept=cfg.max_kept, placement=cfg.placement, flat_fraction=cfg.flat_fraction
    )
    samples, n_cand, n_attempts, n_samples = [], 0, 0, 0
    times = {"setup": 0.0, "render": 0.0, "gen": 0.0, "collision": 0.0, "physics": 0.0}
    t0 = time.perf_counter()
    while n_cand < cfg.candidates_per_shard and n_samples < cfg.max_samples_per_shard:
        sample = label_sample(world, choose_object(rng, pool), rng, settings)
        n_samples += 1
        for key in times:
            times[key] += sample.timings.get(key, 0.0)
        if len(sample.labels):
            samples.append(sample)
            n_cand += len(sample.labels)
            n_attempts += int((~sample.collided).sum())
    meta = {
        "gripper": world.spec.name,
        "gripper_hash": world.spec.hash,
        "type_names": world.spec.type_names,
        "sim": world.params.as_dict(),
        "label": settings.as_dict(),
        "seed": cfg.seed,
        "shard": index,
        "objects": cfg.objects,
        "max_points": cfg.max_points,
        "code_version": version,
        "config": cfg.identity(),
        "out": cfg.out,
        "samples_tried": n_samples,
        "attempts": n_attempts,
        "seconds": time.perf_counter() - t0,
        "timings": times,
        "candidate_rule": "kept if >=1 type is collision-free before execution; collided types labelled 0 "
        "without simulation (cand_collided)",
    }
    data = pack(samples, meta, world.spec.n_types, cfg.max_points, rng)
    return (
        index,
        data,
        {
            "candidates": n_cand,
            "attempts": n_attempts,
            "samples": len(samples),
            "samples_tried": n_samples,
            "seconds": meta["seconds"],
            "timings": times,
        },
    )


CRASH_ENV = "MULTIGRASP_DATAGEN_CRASH_ONCE"  # "INDEX:MARKER[:after=J|PATH]": fault injection (_crash_hook)
HOLD_ENV = "MULTIGRASP_DATAGEN_HOLD"  # "INDEX:MARKER": keep shard INDEX mid-shard in the pool that crashes


def _task(index: int, cfg: DatagenConfig, version: str):
    """One shard in a worker process: a :class:`~multigrasp.sim.pool.TaskPool` worker (which
    has recorded in its pool's track folder which shard it is making) or a Ray task."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    track = current_track()
    _hold_hook(index, track)
    _crash_hook(index, track)
    return make_shard(index, cfg, version)


def _wait_until(cond, what: str, timeout: float = 300.0) -> None:
    deadline = time.monotonic() + timeout
    while not cond():
        if time.monotonic() > deadline:
            raise TimeoutError(f"fault injection: waited {timeout:.0f} s for {what}")
        time.sleep(0.01)


def _crash_hook(index: int, track: str | None) -> None:
    """Tests only (``CRASH_ENV`` = ``INDEX:MARKER[:after=WAIT]``): the first time shard INDEX
    starts (MARKER absent), write MARKER (naming this pool's ``track``) and kill this worker
    process — after shard WAIT has started in another worker of this pool (WAIT an integer)
    or after the file WAIT exists (e.g. a shard the driver writes), so a test can place the
    crash at a chosen point of the driver's loop."""
    spec = os.environ.get(CRASH_ENV)
    if not spec:
        return
    at, marker, *rest = spec.split(":", 2)
    if int(at) != index or Path(marker).exists():
        return
    after = rest[0].removeprefix("after=") if rest else ""
    if after.isdigit() and track:
        _wait_until((Path(track) / after).exists, f"shard {after} to start")
    elif after:
        _wait_until(Path(after).exists, after)
    Path(marker).write_text(track or "")
    os._exit(17)


def _hold_hook(index: int, track: str | None) -> None:
    """Tests only (``HOLD_ENV`` = ``INDEX:MARKER``): shard INDEX waits for the crash marker;
    once it names this pool (the pool is breaking) it waits for good — it is mid-shard when
    the pool dies, whatever the machine's load — and in a later pool it goes ahead."""
    spec = os.environ.get(HOLD_ENV)
    if not spec:
        return
    at, marker = spec.split(":", 1)
    if int(at) != index:
        return
    path = Path(marker)
    _wait_until(path.exists, marker)
    while path.read_text() == (track or ""):
        time.sleep(0.05)  # until the driver's pool terminates this worker


# ---- the driver side ------------------------------------------------------------------
def pending(cfg: DatagenConfig, log=print) -> list[int]:
    """Shard indices still to make. Existing shards are validated; a corrupt one (a copy cut
    short: our own writes are atomic) is renamed ``*.corrupt`` and made again; one from a
    different seed, settings or gripper is an error naming the file (don't mix datasets)."""
    from multigrasp.gripper import load_gripper

    out = Path(cfg.out)
    out.mkdir(parents=True, exist_ok=True)
    sweep(out, ".shard-*.tmp")  # what an interrupted driver's shard writes left
    spec_hash = load_gripper(cfg.gripper).hash
    have = set()
    for i, path in list_shards(out).items():
        if i >= cfg.shards:
            have.add(i)
            continue
        try:
            meta = load_shard(path)["meta_dict"]
        except ShardError as exc:
            log(f"warning: {exc}; regenerating it")
            path.rename(path.with_suffix(".npz.corrupt"))
            continue
        if (
            meta.get("gripper_hash") != spec_hash
            or not _same_config(meta.get("config"), cfg)
            or meta.get("sim") != sim_params(cfg).as_dict()
        ):
            raise InputError(
                f"shard {path} was made with other settings ({meta.get('config')}, trial "
                f"{meta.get('sim')}, gripper {meta.get('gripper_hash')}) than this run "
                f"({cfg.identity()}, trial {sim_params(cfg).as_dict()}, gripper {spec_hash}): "
                "resume with the same settings (--trial: fast for data/shards, fast-150 for the older dataset of "
                "data/fast-150) or use another --out directory",
                field="out",
            )
        have.add(i)
    return [i for i in range(cfg.shards) if i not in have]


def run(
    cfg: DatagenConfig, workers: int = 1, ray_address: str | None = None, progress: bool = True, log=print
) -> dict:
    """Make every missing shard of ``cfg``; returns totals for this run."""
    cfg.validate()
    todo = pending(cfg, log)
    version = code_version()
    totals = {"shards": 0, "candidates": 0, "attempts": 0, "seconds": 0.0, "failed_shards": []}
    if not todo:
        log(f"all {cfg.shards} shards present in {cfg.out}")
        return totals
    from tqdm import tqdm

    bar = tqdm(
        total=len(todo),
        desc="datagen",
        unit="shard",
        disable=not progress,
        file=sys.stderr,
        dynamic_ncols=True,
        mininterval=1.0,
    )
    t0 = time.perf_counter()

    def done(index: int, data: bytes, stats: dict) -> None:
        write_atomic(Path(cfg.out) / shard_name(index), data)
        totals["shards"] += 1
        totals["candidates"] += stats["candidates"]
        totals["attempts"] += stats["attempts"]
        el = time.perf_counter() - t0
        bar.set_postfix(
            cand=totals["candidates"], att=totals["attempts"], att_s=f"{totals['attempts'] / el:.2f}"
        )
        bar.update(1)

    try:
        if ray_address:
            _run_ray(cfg, todo, version, ray_address, workers, done, totals, log)
        elif workers <= 0:
            for i in todo:
                done(*make_shard(i, cfg, version))
        else:
            # a worker that crashes loses only the shard it was making, which is made again
            pool = TaskPool(
                _task,
                (cfg, version),
                workers=workers,
                on_result=lambda _, res: done(*res),
                max_retries=cfg.max_retries,
                noun="shard",
                log=log,
                prefix="multigrasp-datagen-",
            )
            totals["failed_shards"] += pool.run(todo)
    finally:
        bar.close()
    totals["seconds"] = time.perf_counter() - t0
    return totals


def _run_ray(cfg, todo, version, address, workers, done, totals, log) -> None:
    try:
        import ray
    except ImportError as exc:
        raise InputError("--ray needs the cluster extra: pip install '.[cluster]'", field="ray") from exc
    if not ray.is_initialized():
        ray.init(
            address=None if address == "local" else address,
            include_dashboard=False,
            log_to_driver=False,
            **({"num_cpus": max(1, workers)} if address == "local" else {}),
        )
    # max_retries: Ray reruns a task whose worker process died (the shard it was making).
    remote = ray.remote(num_cpus=1, max_retries=cfg.max_retries, retry_exceptions=True)(_task)
    in_flight = {}
    queue = list(todo)
    limit = max(1, workers) * 2 if workers > 0 else 2 * int(ray.cluster_resources().get("CPU", 1))
    while queue or in_flight:
        while queue and len(in_flight) < limit:
            i = queue.pop(0)
            in_flight[remote.remote(i, cfg, version)] = i
        ready, _ = ray.wait(list(in_flight), num_returns=1)
        for ref in ready:
            i = in_flight.pop(ref)
            try:
                done(*ray.get(ref))
            except Exception as exc:  # noqa: BLE001 — Ray already retried; record and go on
                log(f"shard {i}: failed on the cluster after retries ({exc!r})")
                totals["failed_shards"].append(i)


__all__ = ["DatagenConfig", "code_version", "make_shard", "pending", "run", "trial_overrides"]
