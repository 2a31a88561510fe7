"""Dataset generation: shard tasks fanned out to local processes (default) or a Ray cluster.

Why shards as the unit of work: each shard is a pure function of (seed, shard index,
settings) — its own ``numpy`` generator ``default_rng([seed, index])`` — so shards can be
made in any order, by any worker, and a resume only has to list which files exist. On
another CPU the objects, clouds and candidates come out bit-identical but about 1 % of the
labels do not (measured 2026-12-17: 2 of 177 simulated attempts of data/shards shard 0): the
physics of marginal grasps is chaotic, and last-bit differences (presumably from the math
library's CPU-dispatched routines; not traced) are enough to flip them, as are 310 solver
iterations instead of 300
(bench/results/sim_convergence.json "chaos_floor"). The
driver is the only writer (workers return the npz bytes), and writes are atomic, so an
interrupted run leaves whole shards or nothing; a worker that crashes loses only the shard
it was making, which is resubmitted (up to ``max_retries``).
"""

from __future__ import annotations

import hashlib
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass, field
from multiprocessing import get_context
from pathlib import Path

import numpy as np

import multigrasp
from multigrasp.errors import InputError
from multigrasp.shards import ShardError, list_shards, load_shard, pack, shard_name, write_atomic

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
    gripper: str = "robotiq_3f"
    k: int = 100
    max_kept: int = 8
    max_retries: int = 3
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


def code_version() -> str:
    """Package version + a hash of the simulator's source (labels depend on it)."""
    h = hashlib.sha256()
    here = Path(__file__).parent
    for name in CODE_FILES:
        h.update((here / name).read_bytes())
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here, capture_output=True,
                                text=True, timeout=5, check=False).stdout.strip()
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
    settings = LabelSettings(k=cfg.k, max_kept=cfg.max_kept)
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
        "gripper": world.spec.name, "gripper_hash": world.spec.hash, "type_names": world.spec.type_names,
        "sim": world.params.as_dict(), "label": settings.as_dict(), "seed": cfg.seed, "shard": index,
        "objects": cfg.objects, "max_points": cfg.max_points, "code_version": version,
        "config": cfg.identity(), "out": cfg.out,
        "samples_tried": n_samples, "attempts": n_attempts, "seconds": time.perf_counter() - t0, "timings": times,
        "candidate_rule": "kept if >=1 type is collision-free before execution; collided types labelled 0 "
                          "without simulation (cand_collided)",
    }
    data = pack(samples, meta, world.spec.n_types, cfg.max_points, rng)
    return index, data, {"candidates": n_cand, "attempts": n_attempts, "samples": len(samples),
                         "samples_tried": n_samples, "seconds": meta["seconds"], "timings": times}


CRASH_ENV = "MULTIGRASP_DATAGEN_CRASH_ONCE"  # "INDEX:MARKER[:after=J|PATH]": fault injection (_crash_hook)
HOLD_ENV = "MULTIGRASP_DATAGEN_HOLD"  # "INDEX:MARKER": keep shard INDEX mid-shard in the pool that crashes


def _task(index: int, cfg: DatagenConfig, version: str, track: str | None = None):
    """One shard in a worker process. ``track`` (local runner): a folder where the worker
    records which shard it is making (file ``INDEX`` holding its pid), so that after a
    pool breaks the driver can tell which shard's worker died (``_crashed_shards``)."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    if track:
        (Path(track) / str(index)).write_text(str(os.getpid()))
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
    for tmp in out.glob(".shard-*.tmp"):
        tmp.unlink()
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
        if (meta.get("gripper_hash") != spec_hash or not _same_config(meta.get("config"), cfg)
                or meta.get("sim") != sim_params(cfg).as_dict()):
            raise InputError(f"shard {path} was made with other settings ({meta.get('config')}, trial "
                             f"{meta.get('sim')}, gripper {meta.get('gripper_hash')}) than this run "
                             f"({cfg.identity()}, trial {sim_params(cfg).as_dict()}, gripper {spec_hash}): "
                             "resume with the same settings (--trial: fast for data/shards, fast-150 for the older dataset of "
                             "data/fast-150) or use another --out directory", field="out")
        have.add(i)
    return [i for i in range(cfg.shards) if i not in have]


def run(cfg: DatagenConfig, workers: int = 1, ray_address: str | None = None, progress: bool = True,
        log=print) -> dict:
    """Make every missing shard of ``cfg``; returns totals for this run."""
    cfg.validate()
    todo = pending(cfg, log)
    version = code_version()
    totals = {"shards": 0, "candidates": 0, "attempts": 0, "seconds": 0.0, "failed_shards": []}
    if not todo:
        log(f"all {cfg.shards} shards present in {cfg.out}")
        return totals
    from tqdm import tqdm

    bar = tqdm(total=len(todo), desc="datagen", unit="shard", disable=not progress, file=sys.stderr,
               dynamic_ncols=True, mininterval=1.0)
    t0 = time.perf_counter()

    def done(index: int, data: bytes, stats: dict) -> None:
        write_atomic(Path(cfg.out) / shard_name(index), data)
        totals["shards"] += 1
        totals["candidates"] += stats["candidates"]
        totals["attempts"] += stats["attempts"]
        el = time.perf_counter() - t0
        bar.set_postfix(cand=totals["candidates"], att=totals["attempts"], att_s=f"{totals['attempts'] / el:.2f}")
        bar.update(1)

    try:
        if ray_address:
            _run_ray(cfg, todo, version, ray_address, workers, done, totals, log)
        elif workers <= 0:
            for i in todo:
                done(*make_shard(i, cfg, version))
        else:
            _run_local(cfg, todo, version, workers, done, totals, log)
    finally:
        bar.close()
    totals["seconds"] = time.perf_counter() - t0
    return totals


def _run_local(cfg, todo, version, workers, done, totals, log) -> None:
    """Shards on a local process pool; a pool that breaks (a worker died: OOM killer,
    segfault) is replaced by a fresh one until the queue is empty."""
    retries = {i: 0 for i in todo}
    queue = list(todo)
    while queue:
        with tempfile.TemporaryDirectory(prefix="multigrasp-datagen-") as track:
            pool = ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn"))
            try:
                _drain(pool, track, queue, retries, cfg, version, workers, done, totals, log)
            except BaseException:  # Ctrl-C / SIGTERM (see commands/datagen.py): stop now
                _stop_pool(pool)
                raise
            pool.shutdown(wait=True)


def _drain(pool, track, queue, retries, cfg, version, workers, done, totals, log) -> None:
    """Feed ``queue`` to ``pool`` (2 shards per worker in flight) until it is empty or the
    pool breaks; a failed shard goes back on the queue (``_retry``). A ``BrokenProcessPool``
    can surface from ``submit`` (a worker died after the last ``wait``), from ``wait`` or from
    a future's result: wherever it does, this pool is done (``_recover``)."""
    futures: dict = {}
    procs: dict = {}  # pid -> Process: the pool forgets them on shutdown, _recover needs exit codes
    try:
        while queue or futures:
            while queue and len(futures) < 2 * workers:
                fut = pool.submit(_task, queue[0], cfg, version, track)
                futures[fut] = queue.pop(0)  # popped only once submitted: a failed submit loses nothing
                procs.update(getattr(pool, "_processes", None) or {})
            finished, _ = wait(futures, return_when=FIRST_COMPLETED)
            for fut in finished:
                exc = fut.exception()
                if isinstance(exc, BrokenProcessPool):
                    raise exc  # fut stays in `futures`: _recover handles it with the rest
                i = futures.pop(fut)
                try:
                    if exc is not None:
                        raise exc
                    done(*fut.result())
                except Exception as err:  # noqa: BLE001 — whatever killed one shard, retry it
                    _retry(i, retries, queue, cfg, totals, log, repr(err))
    except BrokenProcessPool:
        procs.update(getattr(pool, "_processes", None) or {})
        _recover(pool, track, futures, procs, queue, retries, cfg, done, totals, log)


def _recover(pool, track, futures, procs, queue, retries, cfg, done, totals, log) -> None:
    """After a pool broke: let it fail every pending future and reap its workers, write the
    shards that had finished anyway, and put every other in-flight shard back on the queue —
    charged against its retry budget only if its own worker died (``_crashed_shards``)."""
    pool.shutdown(wait=True)
    lost = {}
    for fut, i in futures.items():
        exc = fut.exception()
        if exc is None:
            try:
                done(*fut.result())  # finished before the crash: keep it
            except Exception as err:  # noqa: BLE001
                _retry(i, retries, queue, cfg, totals, log, repr(err))
        elif isinstance(exc, BrokenProcessPool):
            lost[i] = fut
        else:
            _retry(i, retries, queue, cfg, totals, log, repr(exc))
    crashed = _crashed_shards(set(lost), procs, track)
    for i in sorted(lost):
        if i in crashed:
            _retry(i, retries, queue, cfg, totals, log, f"its worker process died ({crashed[i]})")
        else:
            _retry(i, retries, queue, cfg, totals, log, "worker pool broke (another shard's worker died)",
                   count=False)


def _crashed_shards(lost: set[int], procs: dict, track: str) -> dict[int, str]:
    """Which of the ``lost`` shards' workers died, from the worker records in ``track`` and
    the exit codes: when one worker dies the pool SIGTERMs the others, so a worker that ended
    any other way (os._exit, SIGKILL from the OOM killer, SIGSEGV) is the one that crashed.
    When that cannot be told (none such, or it had not recorded a shard yet) every lost shard
    that had started is charged — or every lost shard if none had: a shard that kills its
    worker each time must still run out of retries."""
    for proc in procs.values():
        proc.join(timeout=10)
    code = {pid: proc.exitcode for pid, proc in procs.items()}
    started = {}
    for i in lost:
        try:
            started[i] = int((Path(track) / str(i)).read_text())
        except (OSError, ValueError):
            continue
    died = {i: f"exit code {code[pid]}" for i, pid in started.items()
            if code.get(pid) is not None and code[pid] != -signal.SIGTERM}
    if died:
        return died
    why = "a worker died; which one cannot be told, so every shard that had started is charged"
    return {i: why for i in (started or lost)}


def _stop_pool(pool: ProcessPoolExecutor) -> None:
    """Stop the workers at once instead of letting the pool's ``__exit__`` wait for every
    submitted shard (minutes each): the shards they were making are lost, which is safe —
    writes are atomic and only the driver writes — and the next run makes them again."""
    procs = list((getattr(pool, "_processes", None) or {}).values())  # no public terminate()
    for proc in procs:
        proc.terminate()
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        proc.join(timeout=10)


def _retry(i, retries, queue, cfg, totals, log, why, count=True) -> None:
    if count:
        retries[i] += 1
    if retries[i] > cfg.max_retries:
        log(f"shard {i}: giving up after {cfg.max_retries} retries ({why})")
        totals["failed_shards"].append(i)
    else:
        log(f"shard {i}: {why}; retrying ({retries[i]}/{cfg.max_retries})")
        queue.append(i)


def _run_ray(cfg, todo, version, address, workers, done, totals, log) -> None:
    try:
        import ray
    except ImportError as exc:
        raise InputError("--ray needs the cluster extra: pip install '.[cluster]'", field="ray") from exc
    if not ray.is_initialized():
        ray.init(address=None if address == "local" else address, include_dashboard=False,
                 log_to_driver=False, **({"num_cpus": max(1, workers)} if address == "local" else {}))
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


# ---- the dataset card -----------------------------------------------------------------
def dataset_card(shard_dir: str | Path) -> dict:
    """Figures over every shard in ``shard_dir`` (each validated; a bad one is an error
    naming the file)."""
    from multigrasp.sim.objects import load_split

    paths = list(list_shards(Path(shard_dir)).values())
    if not paths:
        raise InputError(f"no shards (shard-*.npz) in {shard_dir}", field="shards")
    from multigrasp.shards import off_support_samples
    from multigrasp.sim.objects import SIZE_CLASSES, get_model

    labels, collided, oids, n_samples, attempts, metas = [], [], [], 0, 0, []
    off_samples, off_cands, off_shards, sizes = 0, [], 0, []
    extents: dict[str, float] = {}
    for path in paths:
        d = load_shard(path)
        ext = np.array([extents.setdefault(str(o), float(get_model(str(o)).extent.max())) for o in d["object_id"]])
        sizes.append((ext * d["object_scale"])[d["cand_sample"]])
        off = off_support_samples(d["points"], d["point_offsets"])
        off_samples += int(off.sum())
        off_cands.append(off[d["cand_sample"]])
        off_shards += int(off.any())
        labels.append(d["labels"])
        collided.append(d["cand_collided"] if "cand_collided" in d else np.zeros(d["labels"].shape, bool))
        oids.extend(d["object_id"][d["cand_sample"]].tolist())
        n_samples += len(d["object_id"])
        attempts += int(d["meta_dict"].get("attempts", 0))
        metas.append(d["meta_dict"])
    L, C = np.concatenate(labels), np.concatenate(collided)
    names = metas[0]["type_names"]
    off_c = np.concatenate(off_cands)
    # the figures below are over the usable candidates: an object that fell through the plane
    # (a bug fixed on 2026-12-14; shards made before it hold such samples) was not grasped
    # off a support, and training drops it (multigrasp.train.dataset.off_support_samples)
    L, C = L[~off_c], C[~off_c]
    size = np.concatenate(sizes)[~off_c]
    oids = [o for o, bad in zip(oids, off_c) if not bad]
    split = load_split()
    test = set(split["test"])
    objs = set(oids)
    valid = L >= 0
    pos = {n: float(((L[:, i] == 1) & valid[:, i]).sum() / max(1, valid[:, i].sum())) for i, n in enumerate(names)}
    simulated = ~C
    pos_sim = {n: float(((L[:, i] == 1) & simulated[:, i]).sum() / max(1, simulated[:, i].sum())) for i, n in enumerate(names)}
    rows_ok = valid.all(1)
    disagree = float((L[rows_ok].min(1) != L[rows_ok].max(1)).mean()) if rows_ok.any() else 0.0
    strict = rows_ok & ~C.any(1)

    def rates(rows: np.ndarray) -> dict[str, float | None]:
        ok = valid & rows[:, None]
        return {n: (float((L[ok[:, i], i] == 1).mean()) if ok[:, i].any() else None) for i, n in enumerate(names)}

    by_size = {}
    for cls, (lo, hi) in SIZE_CLASSES.items():
        rows = (size > lo - 1e-6) & (size <= hi + 1e-6)
        by_size[cls] = {"candidates": int(rows.sum()), "positive_rate": rates(rows)}
    return {
        "shards": len(paths),
        "samples": n_samples,
        "candidates": len(L),
        "usable_attempts": int((~C).sum()),
        "off_support_samples": off_samples,
        "off_support_candidates": int(off_c.sum()),
        "shards_with_off_support_samples": off_shards,
        "attempts": attempts,
        "simulator_failures": int((L == -1).sum()),
        "collided_before_execution": {n: int(C[:, i].sum()) for i, n in enumerate(names)},
        "train_objects": len(objs - test),
        "test_objects": len(objs & test),
        "train_candidates": int(sum(o not in test for o in oids)),
        "test_candidates": int(sum(o in test for o in oids)),
        "positive_rate": pos,
        "positive_rate_simulated": pos_sim,
        # the paper's rates are over candidates at which no type collides: the same subset here
        "positive_rate_strict": rates(strict),
        "by_object_size": by_size,
        "type_disagreement": disagree,
        "strict_candidates": int(strict.sum()),
        "type_disagreement_strict": float((L[strict].min(1) != L[strict].max(1)).mean()) if strict.any() else None,
        "paper_positive_rate": dict(zip(names, [0.79, 0.43, 0.81, 0.73, 0.58])) if len(names) == 5 else None,
        "gripper_hash": metas[0]["gripper_hash"],
        "seed": metas[0]["seed"],
        "sim": metas[0]["sim"],
        "code_versions": sorted({m["code_version"] for m in metas}),
        "config": metas[0].get("config", {}),
        "shard_bytes": int(sum(p.stat().st_size for p in paths)),
    }


def write_card(shard_dir: str | Path, json_path: str | Path, readme_path: str | Path | None = None) -> dict:
    card = dataset_card(shard_dir)
    previous = Path(shard_dir).parent / "previous-dataset.json"  # the figures of the dataset it replaced
    if previous.is_file():
        card["previous_dataset"] = json.loads(previous.read_text())
    Path(json_path).write_text(json.dumps(card, indent=2) + "\n")
    if readme_path:
        Path(readme_path).write_text(_readme(card, shard_dir))
    return card


def _readme(card: dict, shard_dir) -> str:
    def pct(v: float | None) -> str:
        return "–" if v is None else f"{v:.1%}"

    strict = card.get("positive_rate_strict", {})
    rows = "\n".join(
        f"| {n} | {card['positive_rate'][n]:.1%} | {pct(strict.get(n))} | {card['positive_rate_simulated'][n]:.1%} | "
        f"{card['collided_before_execution'][n]} | {(card['paper_positive_rate'] or {}).get(n, float('nan')):.0%} |"
        for n in card["positive_rate"]
    )
    size_rows = "\n".join(
        f"| {cls} | {v['candidates']} | " + " | ".join(pct(v["positive_rate"][n]) for n in card["positive_rate"]) + " |"
        for cls, v in card.get("by_object_size", {}).items()
    )
    size_head = " | ".join(card["positive_rate"])
    return f"""# multigrasp grasp dataset (simulated labels)

Generated by `multigrasp datagen` (`multigrasp.sim`); this card by `multigrasp datagen --card`
from the shards in `{shard_dir}` — do not edit it by hand.

| figure | value |
|---|---|
| shards | {card['shards']} |
| samples (object pose + view pair, with ≥ 1 kept candidate) | {card['samples']} |
| candidates (usable: object resting on the support) | {card['candidates']} |
| left out: samples / candidates whose object had fallen through the plane (see below) | {card['off_support_samples']} / {card['off_support_candidates']} |
| simulated grasp attempts (all / on usable candidates) | {card['attempts']} / {card['usable_attempts']} |
| simulator failures (label −1) | {card['simulator_failures']} |
| training objects / test objects | {card['train_objects']} / {card['test_objects']} |
| candidates on training / test objects | {card['train_candidates']} / {card['test_candidates']} |
| type disagreement (candidates whose n labels are not all equal) | {card['type_disagreement']:.1%} |
| candidates passing the paper's strict rule (no type collides) | {card['strict_candidates']} |

| type | positive rate (all usable candidates) | over the paper's subset (no type collides) | among simulated attempts | collided before execution (labelled 0) | paper (its subset) |
|---|---|---|---|---|---|
{rows}

Positive rate by object size (largest extent: small 2–6 cm, medium 6–15 cm, large 15–30 cm),
over all usable candidates:

| size | candidates | {size_head} |
|---|---|{"---|" * len(card["positive_rate"])}
{size_rows}
{_strength_note(card)}{_previous_note(card)}
## How it was made
Each sample: one object from the `pybullet_data` catalogue (`multigrasp.sim.objects`: the
procedurally generated `random_urdfs` plus named household-like models and primitives),
rescaled to small (2–6 cm) / medium (6–15 cm) / large (15–30 cm), mass = convex-part volume ×
a log-uniform density of 150–1200 kg/m³, dropped on a plane (half the time starting upright)
and left to settle. Two 640×480 depth views 54° apart in azimuth (EGL renderer), with axial,
lateral and dropout noise, merged by `multigrasp.cloud.assemble` with the table plane
removed (3 mm voxels); `multigrasp.gen.generate` proposes 100 candidates; up to 8 are kept
where at least one type's open hand is collision-free on its approach (the others are
labelled 0 and flagged in `cand_collided`); each collision-free type is executed in PyBullet
(under-actuated close, support plane removed, hold): 1 held, 0 dropped, −1 simulator failure.
Physics: dt {card['sim']['dt']:.5f} s, {card['sim']['solver_iterations']} solver iterations{_trial_note(card)}.
Object split: `service/multigrasp/sim/object_split.json` (fixed, by object id).

{_defect_note(card)}Shard format: ARCHITECTURE.md "Dataset shards" (+ `cand_collided`). Seed {card['seed']},
gripper spec hash {card['gripper_hash']}, code {', '.join(card['code_versions'])}.
Shards take {card['shard_bytes'] / 1e6:.1f} MB. Reproduce/extend (resumes; shard i is a pure function
of the seed, the settings and i, whichever worker makes it; on another CPU ~1 % of the labels,
marginal grasps, can come out differently — `multigrasp.sim.datagen`'s docstring):

    {_command(card, shard_dir)}
"""


def _previous_note(card: dict) -> str:
    """The figures of the dataset this one replaced (another hand), kept for comparison."""
    prev = card.get("previous_dataset")
    if not prev:
        return ""
    small_now = card.get("by_object_size", {}).get("small", {})
    now = (small_now.get("positive_rate") or {}).get("pincher")
    names = list(card["positive_rate"])

    def rates(d: dict) -> str:
        return " / ".join(f"{d[n]:.1%}" if d.get(n) is not None else "–" for n in names)

    return f"""
Against the dataset it replaced ({prev['what']}; gripper spec hash `{prev['gripper_hash']}`,
{prev['shards']} shards, {prev['candidates']} candidates, {prev['attempts']} attempts):

| figure | before | now |
|---|---|---|
| pincher positive rate on small objects (≤ 6 cm) | {prev['small_object_pincher']['positive_rate']:.1%} ({prev['small_object_pincher']['candidates']} candidates) | {"–" if now is None else f"{now:.1%}"} ({small_now.get('candidates', 0)} candidates) |
| positive rates, all usable candidates ({", ".join(names)}) | {rates(prev['positive_rate'])} | {rates(card['positive_rate'])} |
| positive rates over the paper's subset | {rates(prev['positive_rate_strict'])} | {rates(card.get('positive_rate_strict', {}))} |
| candidates at which every type collides (`bench/hand_reach.py`) | {prev['every_type_collides']['v1']:.1%} | {prev['every_type_collides']['v2']:.1%} |
"""


def _strength_note(card: dict) -> str:
    """The heaviest test cylinder each type holds (bench/hand_strength.py), if measured on
    this dataset's hand."""
    path = Path(__file__).resolve().parents[3] / "bench" / "results" / "hand_strength.json"
    if not path.is_file():
        return ""
    res = json.loads(path.read_text())
    if res.get("gripper_hash") != card["gripper_hash"]:
        return ""
    rows = "\n".join(f"| {t} | {v['heaviest_held_kg']} | {v['first_dropped_kg'] or 'none dropped'} |" for t, v in res["types"].items())
    return f"""
Heaviest test cylinder held ({res['setup']}; `bench/hand_strength.py`, whatever the simulator says):

| type | heaviest held (kg) | lightest dropped (kg) |
|---|---|---|
{rows}
"""


def _trial_note(card: dict) -> str:
    from multigrasp.sim.world import TRIALS

    names = [name for name, make in TRIALS.items() if make().as_dict() == card.get("sim")]
    note = f", trial `{names[0]}` (`multigrasp.sim.world.TRIALS`)" if names else ""
    if card.get("sim", {}).get("solver_iterations", 0) < 300:
        note += (". **These labels are not converged:** measured on fixed trial sets, this trial agrees "
                 "with the 300-iteration converged one on only ~90 % of attempts "
                 "(bench/results/sim_convergence.json); a dataset made with the default trial supersedes this one")
    return note


def _defect_note(card: dict) -> str:
    if not card["off_support_samples"]:
        return ""
    return f"""**Known defect in the older shards.** Until 2026-12-14 every other object fell through the
support plane while settling (PyBullet reused a removed body's id together with the plane
collision pairs the previous attempt had disabled) and was rendered and "grasped" in free fall
~9 m below the table. {card['shards_with_off_support_samples']} shards hold such samples; they are
counted above but left out of every other figure, and training drops them
(`multigrasp.train.dataset.off_support_samples`: cloud median below the plane). Shards made
since hold none. Regenerating those shards (delete them and rerun the command below) would give clean ones.

"""


def _command(card: dict, shard_dir) -> str:
    c = card.get("config", {})
    from multigrasp.sim.world import TRIALS

    flags = [f"--seed {card['seed']}"]
    trial = [name for name, make in TRIALS.items() if make().as_dict() == card.get("sim")]
    if trial and trial[0] != "fast":
        flags.append(f"--trial {trial[0]}")
    for key, default in (("candidates_per_shard", 64), ("max_samples_per_shard", 60), ("max_points", 3000),
                         ("objects", "all"), ("gripper", "robotiq_3f")):
        if key in c and c[key] != default:
            flags.append(f"--{key.replace('_', '-')} {c[key]}")
    return f"multigrasp datagen --out {shard_dir} --workers N --shards M {' '.join(flags)}"


__all__ = ["DatagenConfig", "code_version", "dataset_card", "make_shard", "pending", "run", "trial_overrides",
           "write_card"]
