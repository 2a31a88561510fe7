"""The outcome store against a real SQLite file and a real PostgreSQL server (tests/helpers/postgres.py):
migrations from empty and from the previous revision, report semantics, the calibration
summary against figures computed here independently, retention, and export to examples
the trainer reads."""

from __future__ import annotations

import datetime as dt
import math
import uuid
from pathlib import Path

import numpy as np
import pytest
import sqlalchemy as sa
from helpers.postgres import PostgresServer
from multigrasp.outcomes import schema as S
from multigrasp.outcomes.examples import export_examples
from multigrasp.outcomes.stats import summarise
from multigrasp.outcomes.store import (
    HEAD,
    Conflict,
    GraspNotServed,
    NotFound,
    OutcomeStore,
    ServedGrasp,
    ServedRecord,
    utcnow,
)
from multigrasp.train.dataset import load_examples

TYPES = ["wide_power", "wide_precision", "basic_power", "basic_precision", "pincher"]
N_POINTS = 16


@pytest.fixture(scope="module")
def pg():
    server = PostgresServer()
    yield server
    server.close()


@pytest.fixture(params=["sqlite", "postgresql"])
def url(request, tmp_path):
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'outcomes.sqlite3'}"
    return request.getfixturevalue("pg").create_database()


@pytest.fixture
def store(url):
    s = OutcomeStore(url)
    s.migrate()
    yield s
    s.close()


def served(
    rng: np.random.Generator,
    n_grasps: int = 3,
    created: dt.datetime | None = None,
    probs: list[float] | None = None,
) -> ServedRecord:
    grasps = []
    for i in range(n_grasps):
        t = int(rng.integers(len(TYPES)))
        p = float(probs[i]) if probs is not None else float(rng.uniform())
        crop = rng.normal(0, 0.03, (N_POINTS, 3)).astype(np.float16)
        grasps.append(
            ServedGrasp(
                i,
                TYPES[t],
                t,
                p,
                {n: (p if n == TYPES[t] else 0.1) for n in TYPES},
                {"pose": {"position": [0, 0, 0]}},
                crop.tobytes(),
                N_POINTS,
            )
        )
    return ServedRecord(
        uuid.uuid4().hex,
        created or utcnow(),
        None,
        "test-model",
        "0.1.0",
        "ab" * 32,
        "robotiq_3f",
        "927b3d286d129a08",
        TYPES,
        {"top_k": n_grasps},
        grasps,
    )


def test_migrations_from_empty_match_the_schema(url):
    store = OutcomeStore(url)
    try:
        assert store.revision() is None
        assert store.migrate() == HEAD
        inspector = sa.inspect(store.engine)
        for table in S.metadata.sorted_tables:
            have = {c["name"] for c in inspector.get_columns(table.name)}
            assert have == {c.name for c in table.columns}, table.name
            for index in table.indexes:
                assert index.name in {i["name"] for i in inspector.get_indexes(table.name)}
        assert store.migrate() == HEAD  # idempotent: every worker runs it at start
    finally:
        store.close()


def test_migration_from_the_previous_revision_keeps_the_data(url):
    store = OutcomeStore(url)
    try:
        assert store.migrate("0001") == "0001"
        now = utcnow()
        rid = uuid.uuid4().hex
        with store.engine.begin() as conn:  # rows as a service on the 0001 schema wrote them
            conn.execute(
                sa.text(
                    "INSERT INTO served_requests (id, created_at, model_name, model_version, model_hash,"
                    " gripper_name, gripper_hash, type_names, options, n_grasps)"
                    " VALUES (:id, :t, 'm', '1', 'h', 'g', 'gh', :types, '{}', 1)"
                ),
                {"id": rid, "t": now, "types": '["wide_power", "pincher"]'},
            )
            conn.execute(
                sa.text(
                    "INSERT INTO served_grasps (request_id, grasp_id, type, type_index, probability,"
                    " probabilities, pose, crop, crop_points)"
                    " VALUES (:id, 0, 'pincher', 1, 0.75, '{}', '{}', NULL, 16)"
                ),
                {"id": rid},
            )
            conn.execute(
                sa.text(
                    "INSERT INTO outcomes (request_id, grasp_id, success, cause, note, reported_at)"
                    " VALUES (:id, 0, :ok, 'slipped', NULL, :t)"
                ),
                {"id": rid, "ok": False, "t": now},
            )
        assert store.migrate() == HEAD
        assert store.counts() == {"served_requests": 1, "served_grasps": 1, "outcomes": 1, "served_clouds": 0}
        listed = store.list_outcomes()
        assert [(o["request_id"], o["type"], o["success"], o["cause"]) for o in listed] == [
            (rid, "pincher", False, "slipped")
        ]
        summary = summarise(store.calibration_rows(), store.cause_counts())
        assert summary["types"]["pincher"]["brier"] == pytest.approx(0.75**2)
        # the new revision's parts work on the migrated database
        rec = served(np.random.default_rng(0))
        rec.clouds, rec.cloud_points, rec.trace_id = b"npz-bytes", 3, "robot-7"
        store.record([rec])
        assert store.counts()["served_clouds"] == 1
        assert store.downgrade("0001") == "0001" and store.migrate() == HEAD  # and back
        assert store.counts()["outcomes"] == 1
    finally:
        store.close()


def test_report_semantics(store):
    rng = np.random.default_rng(1)
    rec = served(rng, 3)
    store.record([rec])
    first = store.report(rec.id, [{"grasp_id": 1, "success": False, "cause": "dropped", "note": None}])
    assert (first.recorded, first.repeated) == (1, 0) and first.outcomes[0]["new"]
    again = store.report(rec.id, [{"grasp_id": 1, "success": False, "cause": "dropped", "note": None}])
    assert (again.recorded, again.repeated) == (0, 1) and not again.outcomes[0]["new"]
    with pytest.raises(Conflict) as err:
        store.report(rec.id, [{"grasp_id": 1, "success": False, "cause": "missed", "note": None}])
    assert err.value.index == 0
    with pytest.raises(GraspNotServed) as err:
        store.report(rec.id, [{"grasp_id": 0, "success": True}, {"grasp_id": 3, "success": True}])
    assert (err.value.index, err.value.grasp_id) == (1, 3)
    with pytest.raises(NotFound):
        store.report(uuid.uuid4().hex, [{"grasp_id": 0, "success": True}])
    # all or nothing: the valid first entry of a report whose second entry conflicts is not stored
    with pytest.raises(Conflict):
        store.report(rec.id, [{"grasp_id": 2, "success": True}, {"grasp_id": 1, "success": True}])
    assert store.counts()["outcomes"] == 1
    assert store.served(rec.id)["grasps"][2]["outcome"] is None


def _wilson(k: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson's score interval, written out (the store uses scipy's)."""
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return centre - half, centre + half


def test_summary_matches_figures_computed_here(store):
    rng = np.random.default_rng(2)
    records = [served(rng, 4) for _ in range(40)]
    store.record(records)
    truth = []
    for rec in records:
        for g in rec.grasps[:2]:  # the robot executed two of the four
            ok = bool(rng.uniform() < g.probability)  # outcomes that follow the probabilities
            cause = None if ok else str(rng.choice(["missed", "slipped"]))
            store.report(rec.id, [{"grasp_id": g.grasp_id, "success": ok, "cause": cause}])
            truth.append((g.type, g.probability, ok, cause))
    s = summarise(store.calibration_rows(), store.cause_counts(), TYPES)
    assert s["all"]["executed"] == len(truth) == 80
    for t in {x[0] for x in truth}:
        mine = [x for x in truth if x[0] == t]
        p = np.array([x[1] for x in mine])
        y = np.array([x[2] for x in mine], float)
        block = s["types"][t]
        assert block["executed"] == len(mine) and block["succeeded"] == int(y.sum())
        assert block["mean_predicted"] == pytest.approx(p.mean())
        assert block["brier"] == pytest.approx(np.mean((p - y) ** 2))
        assert block["ci95"] == pytest.approx(_wilson(int(y.sum()), len(y)))
        bins = np.minimum((p * 10).astype(int), 9)
        for b, cell in enumerate(block["reliability"]):
            assert cell["n"] == int((bins == b).sum())
            if cell["n"]:
                assert cell["observed"] == pytest.approx(y[bins == b].mean())
                assert cell["mean_predicted"] == pytest.approx(p[bins == b].mean())
        fails = [x[3] for x in mine if not x[2]]
        assert block["failures_by_cause"] == {c: fails.count(c) for c in set(fails)}
    assert list(s["types"]) == [t for t in TYPES if t in s["types"]]  # the gripper's order
    # a time window: nothing reported in the future
    later = summarise(store.calibration_rows(since=utcnow() + dt.timedelta(hours=1)), [])
    assert later["all"]["executed"] == 0 and later["all"]["success_rate"] is None


def test_retention(store):
    rng = np.random.default_rng(3)
    now = utcnow()
    old = [served(rng, 2, now - dt.timedelta(days=40)) for _ in range(3)]
    stale = [served(rng, 2, now - dt.timedelta(hours=30)) for _ in range(4)]
    fresh = [served(rng, 2, now - dt.timedelta(minutes=10 - i)) for i in range(5)]
    store.record(old + stale + fresh)
    store.report(old[0].id, [{"grasp_id": 0, "success": True}])
    store.report(stale[0].id, [{"grasp_id": 1, "success": False}])
    removed = store.prune(days=30, unreported_hours=24, now=now)
    # 3 old (one with an outcome: too old all the same), 3 stale ones nobody reported on
    assert removed == {"days": 3, "unreported": 3, "rows": 0}
    assert store.counts() == {"served_requests": 6, "served_grasps": 12, "outcomes": 1, "served_clouds": 0}
    assert store.prune(rows=4, now=now)["rows"] == 2  # the oldest go first
    left = {r["request_id"] for r in store.list_outcomes()}
    assert left == set()  # stale[0] (the oldest left) went with its outcome
    with store.engine.connect() as conn:
        ids = set(conn.execute(sa.select(S.served_requests.c.id)).scalars())
    assert ids == {r.id for r in fresh[1:]}


def test_export_examples_label_only_the_executed_type(store, tmp_path):
    rng = np.random.default_rng(4)
    records = [served(rng, 3) for _ in range(6)]
    store.record(records)
    executed = {}
    for i, rec in enumerate(records):
        g = rec.grasps[i % 3]
        store.report(rec.id, [{"grasp_id": g.grasp_id, "success": i % 2 == 0}])
        executed[rec.id] = (g, i % 2 == 0)
    meta = export_examples(list(store.examples()), tmp_path / "ex", source=store.describe())
    assert meta["examples"] == 6 and meta["requests"] == 6 and meta["n_points"] == N_POINTS
    again = export_examples(list(store.examples()), tmp_path / "ex")
    assert again["file"] == meta["file"] and again["replaced"] == []  # same outcomes, same file
    ds = load_examples(tmp_path / "ex", N_POINTS)
    assert ds.type_names == TYPES and ds.labels.shape == (6, 5) and ds.crops.dtype == np.float16
    for row, rid in enumerate(ds.object_id):
        g, ok = executed[rid]
        want = np.full(5, -1)
        want[g.type_index] = int(ok)
        assert ds.labels[row].tolist() == want.tolist()
        assert ds.crops[row].tobytes() == g.crop  # the crop the network saw, bit for bit
    assert len(set(ds.sample.tolist())) == 6
    with pytest.raises(Exception, match="points"):
        load_examples(tmp_path / "ex", 256)


def test_a_second_export_into_one_folder_replaces_the_first_so_nothing_counts_twice(store, tmp_path):
    rng = np.random.default_rng(5)
    records = [served(rng, 2) for _ in range(5)]
    store.record(records)
    for rec in records[:3]:
        store.report(rec.id, [{"grasp_id": rec.grasps[0].grasp_id, "success": True}])
    first = export_examples(list(store.examples()), tmp_path / "ex")
    for rec in records[3:]:  # the robot reports two more; the user exports again into the same folder
        store.report(rec.id, [{"grasp_id": rec.grasps[1].grasp_id, "success": False}])
    second = export_examples(list(store.examples()), tmp_path / "ex")
    assert second["file"] != first["file"] and second["replaced"] == [Path(first["file"]).name]
    ds = load_examples(tmp_path / "ex", N_POINTS)
    assert len(ds.labels) == 5 and sorted(ds.object_id.tolist()) == sorted(r.id for r in records)
