"""The outcome store: served requests, their grasps and reported outcomes in SQLite or PostgreSQL.

Why SQLAlchemy Core and not hand-written SQL: one code path for the embedded SQLite file and
a fleet's PostgreSQL, with the schema under Alembic migrations shipped in this package
(``migrations/``, applied by :meth:`OutcomeStore.migrate` at service start).

SQLite: WAL journal (readers never wait for the writer; several service workers share one
file), ``synchronous=FULL`` (a committed outcome survives a power cut, not only ``kill -9``),
a busy timeout, and every transaction ``BEGIN IMMEDIATE`` so that two workers' read-then-write
transactions queue for the write lock instead of failing with "database is locked".
PostgreSQL: psycopg 3, pre-pinged pooled connections, connect and statement timeouts, so a
database that is down answers in seconds with :class:`StoreUnavailable` (the service turns that
into 503 + Retry-After), never a hang.
"""

from __future__ import annotations

import datetime as dt
import fcntl
import json
import logging
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sqlalchemy as sa
from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from sqlalchemy import event
from sqlalchemy.engine import Connection, Engine, make_url

from multigrasp.outcomes import schema as S

log = logging.getLogger("multigrasp.outcomes")

MIGRATIONS = Path(__file__).resolve().parent / "migrations"
HEAD = "0002"
CAUSES = ("missed", "slipped", "dropped", "collision", "other")
BINS = 10


class StoreUnavailable(RuntimeError):
    """The database cannot be reached (or stayed locked past the timeout); retry later."""


class NotFound(LookupError):
    """No served request with this id (never served, or deleted by retention)."""


class GraspNotServed(ValueError):
    """An outcome names a grasp id the request did not return; ``index`` is the entry."""

    def __init__(self, index: int, grasp_id: int, returned: int):
        super().__init__(
            f"grasp {grasp_id} was not returned by this request (it returned grasps 0–{returned - 1})"
            if returned
            else f"grasp {grasp_id}: this request returned no grasps"
        )
        self.index, self.grasp_id = index, grasp_id


class Conflict(ValueError):
    """A different outcome was already reported for this grasp; ``index`` is the entry."""

    def __init__(self, index: int, grasp_id: int, existing: dict):
        super().__init__(
            f"grasp {grasp_id} already has a different outcome ({_describe(existing)}); "
            "an outcome cannot be changed"
        )
        self.index, self.grasp_id, self.existing = index, grasp_id, existing


def _describe(o: dict) -> str:
    out = "success" if o["success"] else "failure"
    if o.get("cause"):
        out += f", cause {o['cause']}"
    if o.get("note"):
        out += f", note {o['note']!r}"
    return out


def utcnow() -> dt.datetime:
    return dt.datetime.now(dt.UTC)


def _aware(value: dt.datetime | None) -> dt.datetime | None:
    """SQLite hands back naive datetimes (stored UTC): make them aware again."""
    if value is not None and value.tzinfo is None:
        return value.replace(tzinfo=dt.UTC)
    return value


def normalise_url(url: str) -> str:
    """``postgresql://`` → the psycopg 3 driver (SQLAlchemy would pick psycopg2)."""
    if url.startswith("postgres://"):
        url = "postgresql://" + url.removeprefix("postgres://")
    if url.startswith("postgresql://"):
        url = "postgresql+psycopg://" + url.removeprefix("postgresql://")
    return url


def redact(url: str) -> str:
    """The URL without its password, for logs and cards."""
    try:
        return make_url(url).render_as_string(hide_password=True)
    except Exception:  # noqa: BLE001
        return "<unparseable url>"


@dataclass
class ServedGrasp:
    grasp_id: int
    type: str
    type_index: int
    probability: float
    probabilities: dict[str, float]
    pose: dict[str, Any]
    crop: bytes | None
    crop_points: int


@dataclass
class ServedRecord:
    """Everything stored for one answered request."""

    id: str
    created_at: dt.datetime
    trace_id: str | None
    model_name: str
    model_version: str
    model_hash: str
    gripper_name: str
    gripper_hash: str
    type_names: list[str]
    options: dict[str, Any]
    grasps: list[ServedGrasp]
    clouds: bytes | None = None
    cloud_points: int = 0


@dataclass
class ReportResult:
    request_id: str
    outcomes: list[dict] = field(default_factory=list)
    recorded: int = 0
    repeated: int = 0


def _is_unavailable(exc: BaseException) -> bool:
    """A failure of the database (down, unreachable, locked, timed out), not of our SQL."""
    if isinstance(exc, (sa.exc.OperationalError, sa.exc.InterfaceError, sa.exc.TimeoutError)):
        return True
    return isinstance(exc, sa.exc.DBAPIError) and bool(exc.connection_invalidated)


class OutcomeStore:
    """One database. Thread-safe (a pooled engine); every method is one transaction."""

    def __init__(self, url: str, timeout_s: float = 5.0):
        self.url = normalise_url(url)
        self.timeout_s = timeout_s
        parsed = make_url(self.url)
        self.dialect = parsed.get_backend_name()
        if self.dialect == "sqlite":
            db = parsed.database
            if not db or db == ":memory:":
                raise ValueError("an in-memory SQLite store loses everything at exit; give a file path")
            Path(db).parent.mkdir(parents=True, exist_ok=True)
            self.path: Path | None = Path(db)
            self.engine: Engine = sa.create_engine(
                self.url, connect_args={"timeout": timeout_s, "check_same_thread": False}, pool_pre_ping=False
            )
            self._sqlite_events(self.engine, timeout_s)
        elif self.dialect == "postgresql":
            self.path = None
            ms = int(timeout_s * 1000)
            self.engine = sa.create_engine(
                self.url,
                pool_pre_ping=True,
                pool_size=4,
                max_overflow=4,
                pool_timeout=timeout_s,
                connect_args={
                    "connect_timeout": max(1, round(timeout_s)),
                    "options": f"-c statement_timeout={ms} -c lock_timeout={ms}",
                },
            )
        else:
            raise ValueError(f"outcome store URL {redact(url)!r}: use sqlite:///PATH or postgresql://…")

    @staticmethod
    def _sqlite_events(engine: Engine, timeout_s: float) -> None:
        @event.listens_for(engine, "connect")
        def _connect(dbapi_conn, _record) -> None:
            dbapi_conn.isolation_level = None  # we issue BEGIN ourselves (below)
            cur = dbapi_conn.cursor()
            # 8 KiB pages for a new file (no-op on an existing one): a served grasp's row (≈ 2.2 kB: the
            # float16 crop and its JSON) fits 3 to a page, not 1 to a 4 KiB page (27 vs 41 KiB a request)
            cur.execute("PRAGMA page_size=8192")
            cur.execute("PRAGMA journal_mode=WAL")
            cur.execute("PRAGMA synchronous=FULL")
            cur.execute(f"PRAGMA busy_timeout={int(timeout_s * 1000)}")
            cur.close()

        @event.listens_for(engine, "begin")
        def _begin(conn) -> None:
            conn.exec_driver_sql("BEGIN IMMEDIATE")

    def close(self) -> None:
        self.engine.dispose()

    def describe(self) -> str:
        return redact(self.url)

    @contextmanager
    def _tx(self) -> Iterator[Connection]:
        try:
            with self.engine.begin() as conn:
                yield conn
        except sa.exc.SQLAlchemyError as exc:
            if _is_unavailable(exc):
                raise StoreUnavailable(
                    f"outcome store {self.describe()} unavailable: {exc.orig or exc}"
                ) from exc
            raise

    # ------------------------------------------------------------------------- migrations
    def _alembic_config(self, conn: Connection):
        cfg = Config()
        cfg.set_main_option("script_location", str(MIGRATIONS))
        cfg.attributes["connection"] = conn
        return cfg

    @contextmanager
    def _migration_lock(self) -> Iterator[None]:
        """SQLite: a lock file beside the database; BEGIN IMMEDIATE alone does not cover the
        version-table check alembic makes before its transaction. PostgreSQL: an advisory lock."""
        if self.path is None:
            yield
            return
        lock_path = self.path.with_name(self.path.name + ".migrate.lock")
        with open(lock_path, "a") as fh:
            fcntl.flock(fh, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(fh, fcntl.LOCK_UN)

    def migrate(self, revision: str = "head") -> str:
        """Bring the schema to ``revision`` (an empty database included); returns the revision."""
        with self._migration_lock(), self._tx() as conn:
            if self.dialect == "postgresql":
                conn.exec_driver_sql("SELECT pg_advisory_xact_lock(7244107157)")  # 'mgrasp' in hex-ish
            command.upgrade(self._alembic_config(conn), revision)
        return self.revision() or ""

    def downgrade(self, revision: str) -> str:
        with self._migration_lock(), self._tx() as conn:
            command.downgrade(self._alembic_config(conn), revision)
        return self.revision() or ""

    def revision(self) -> str | None:
        with self._tx() as conn:
            return MigrationContext.configure(conn).get_current_revision()

    # ----------------------------------------------------------------------------- writes
    def record(self, records: Sequence[ServedRecord]) -> None:
        """Store served requests (one transaction for the batch)."""
        if not records:
            return
        reqs, grasps, clouds = [], [], []
        for r in records:
            reqs.append(
                {
                    "id": r.id,
                    "created_at": r.created_at,
                    "trace_id": r.trace_id,
                    "model_name": r.model_name[:128],
                    "model_version": r.model_version[:64],
                    "model_hash": r.model_hash,
                    "gripper_name": r.gripper_name[:64],
                    "gripper_hash": r.gripper_hash,
                    "type_names": r.type_names,
                    "options": r.options,
                    "n_grasps": len(r.grasps),
                }
            )
            for g in r.grasps:
                grasps.append(
                    {
                        "request_id": r.id,
                        "grasp_id": g.grasp_id,
                        "type": g.type,
                        "type_index": g.type_index,
                        "probability": g.probability,
                        "probabilities": g.probabilities,
                        "pose": g.pose,
                        "crop": g.crop,
                        "crop_points": g.crop_points,
                    }
                )
            if r.clouds is not None:
                clouds.append(
                    {"request_id": r.id, "format": "npz", "n_points": r.cloud_points, "data": r.clouds}
                )
        with self._tx() as conn:
            conn.execute(S.served_requests.insert(), reqs)
            if grasps:
                conn.execute(S.served_grasps.insert(), grasps)
            if clouds:
                conn.execute(S.served_clouds.insert(), clouds)

    def has_request(self, request_id: str) -> bool:
        with self._tx() as conn:
            q = sa.select(S.served_requests.c.id).where(S.served_requests.c.id == request_id)
            return conn.execute(q).first() is not None

    def report(self, request_id: str, entries: Sequence[dict]) -> ReportResult:
        """Record outcomes ``entries`` (``grasp_id``, ``success``, ``cause``, ``note``) of one
        request, all or none. The same report again is accepted (``repeated``); a different
        one for a grasp that has an outcome raises :class:`Conflict`."""
        for attempt in range(2):
            try:
                return self._report_once(request_id, entries)
            except sa.exc.IntegrityError:
                # another worker recorded one of these grasps between our read and our insert:
                # read again, and the second pass answers repeated or Conflict
                if attempt:
                    raise
        raise AssertionError("unreachable")

    def _report_once(self, request_id: str, entries: Sequence[dict]) -> ReportResult:
        g, o = S.served_grasps, S.outcomes
        with self._tx() as conn:
            exists = conn.execute(
                sa.select(S.served_requests.c.id).where(S.served_requests.c.id == request_id)
            ).first()
            if exists is None:
                raise NotFound(request_id)
            rows = conn.execute(
                sa.select(g.c.grasp_id, g.c.type, g.c.probability).where(g.c.request_id == request_id)
            )
            served = {r.grasp_id: r for r in rows}
            have = {
                r.grasp_id: r._asdict()
                for r in conn.execute(sa.select(o).where(o.c.request_id == request_id))
            }
            now = utcnow()
            result, new = ReportResult(request_id), []
            seen: dict[int, dict] = {}
            for i, e in enumerate(entries):
                gid = int(e["grasp_id"])
                if gid not in served:
                    raise GraspNotServed(i, gid, len(served))
                mine = {"success": bool(e["success"]), "cause": e.get("cause"), "note": e.get("note")}
                prior = have.get(gid) or seen.get(gid)
                if prior is not None:
                    if (bool(prior["success"]), prior.get("cause"), prior.get("note")) != (
                        mine["success"],
                        mine["cause"],
                        mine["note"],
                    ):
                        raise Conflict(i, gid, prior)
                    if gid in have:
                        result.repeated += 1
                        result.outcomes.append(self._out(served[gid], have[gid], new=False))
                    continue
                row = {"request_id": request_id, "grasp_id": gid, **mine, "reported_at": now}
                seen[gid] = row
                new.append(row)
                result.outcomes.append(self._out(served[gid], row, new=True))
            if new:
                conn.execute(o.insert(), new)
            result.recorded = len(new)
            return result

    @staticmethod
    def _out(grasp, row: dict, new: bool) -> dict:
        reported = _aware(row["reported_at"])
        return {
            "grasp_id": int(row["grasp_id"]),
            "type": grasp.type,
            "probability": float(grasp.probability),
            "success": bool(row["success"]),
            "cause": row.get("cause"),
            "note": row.get("note"),
            "reported_at": reported.isoformat() if reported else None,
            "new": new,
        }

    # ------------------------------------------------------------------------------ reads
    def _filters(self, model: str | None, since: dt.datetime | None, until: dt.datetime | None) -> list:
        conds = []
        if model:
            conds.append(S.served_requests.c.model_name == model)
        if since is not None:
            conds.append(S.outcomes.c.reported_at >= since)
        if until is not None:
            conds.append(S.outcomes.c.reported_at < until)
        return conds

    def _joined(self):
        r, g, o = S.served_requests, S.served_grasps, S.outcomes
        return o.join(g, sa.and_(g.c.request_id == o.c.request_id, g.c.grasp_id == o.c.grasp_id)).join(
            r, r.c.id == o.c.request_id
        )

    def calibration_rows(
        self, model: str | None = None, since: dt.datetime | None = None, until: dt.datetime | None = None
    ) -> list[dict]:
        """Per (type, probability bin): n, successes, Σp, Σ(p − y)² — aggregated in the
        database, so a summary of a million outcomes moves a few hundred rows."""
        g, o = S.served_grasps, S.outcomes
        p = g.c.probability
        bin_ = sa.case(*[(p < (b + 1) / BINS, b) for b in range(BINS - 1)], else_=BINS - 1)
        y = sa.case((o.c.success, 1.0), else_=0.0)
        q = (
            sa.select(
                g.c.type,
                g.c.type_index,
                bin_.label("bin"),
                sa.func.count().label("n"),
                sa.func.sum(y).label("k"),
                sa.func.sum(p).label("sum_p"),
                sa.func.sum((p - y) * (p - y)).label("sum_sq"),
            )
            .select_from(self._joined())
            .where(*self._filters(model, since, until))
            .group_by(g.c.type, g.c.type_index, bin_)
        )
        with self._tx() as conn:
            return [dict(r._mapping) for r in conn.execute(q)]

    def cause_counts(self, model: str | None = None, since=None, until=None) -> list[dict]:
        g, o = S.served_grasps, S.outcomes
        q = (
            sa.select(g.c.type, o.c.cause, sa.func.count().label("n"))
            .select_from(self._joined())
            .where(o.c.success.is_(False), *self._filters(model, since, until))
            .group_by(g.c.type, o.c.cause)
        )
        with self._tx() as conn:
            return [dict(r._mapping) for r in conn.execute(q)]

    def counts(self) -> dict[str, int]:
        with self._tx() as conn:
            return {
                "served_requests": conn.execute(
                    sa.select(sa.func.count()).select_from(S.served_requests)
                ).scalar_one(),
                "served_grasps": conn.execute(
                    sa.select(sa.func.count()).select_from(S.served_grasps)
                ).scalar_one(),
                "outcomes": conn.execute(sa.select(sa.func.count()).select_from(S.outcomes)).scalar_one(),
                "served_clouds": conn.execute(
                    sa.select(sa.func.count()).select_from(S.served_clouds)
                ).scalar_one(),
            }

    def served(self, request_id: str) -> dict | None:
        """One served request: its metadata, its grasps (without crops) and their outcomes."""
        r, g, o = S.served_requests, S.served_grasps, S.outcomes
        with self._tx() as conn:
            req = conn.execute(sa.select(r).where(r.c.id == request_id)).first()
            if req is None:
                return None
            grasps = conn.execute(
                sa.select(g.c.grasp_id, g.c.type, g.c.probability)
                .where(g.c.request_id == request_id)
                .order_by(g.c.grasp_id)
            ).all()
            outs = {x.grasp_id: x for x in conn.execute(sa.select(o).where(o.c.request_id == request_id))}
        req = req._asdict()
        return {
            "request_id": req["id"],
            "created_at": _aware(req["created_at"]).isoformat(),
            "model": {"name": req["model_name"], "version": req["model_version"], "hash": req["model_hash"]},
            "gripper": {"name": req["gripper_name"], "hash": req["gripper_hash"]},
            "grasps": [
                {
                    "grasp_id": x.grasp_id,
                    "type": x.type,
                    "probability": x.probability,
                    "outcome": None
                    if x.grasp_id not in outs
                    else {
                        "success": bool(outs[x.grasp_id].success),
                        "cause": outs[x.grasp_id].cause,
                        "note": outs[x.grasp_id].note,
                        "reported_at": _aware(outs[x.grasp_id].reported_at).isoformat(),
                    },
                }
                for x in grasps
            ],
        }

    def list_outcomes(
        self, limit: int = 50, model: str | None = None, since: dt.datetime | None = None
    ) -> list[dict]:
        """The newest outcomes first, with the grasp they were about."""
        r, g, o = S.served_requests, S.served_grasps, S.outcomes
        q = (
            sa.select(
                o.c.reported_at,
                o.c.request_id,
                o.c.grasp_id,
                g.c.type,
                g.c.probability,
                o.c.success,
                o.c.cause,
                o.c.note,
                r.c.model_name,
                r.c.model_version,
            )
            .select_from(self._joined())
            .where(*self._filters(model, since, None))
            .order_by(o.c.reported_at.desc(), o.c.request_id, o.c.grasp_id)
            .limit(limit)
        )
        with self._tx() as conn:
            out = []
            for row in conn.execute(q):
                d = dict(row._mapping)
                d["reported_at"] = _aware(d["reported_at"]).isoformat()
                d["success"] = bool(d["success"])
                out.append(d)
            return out

    def examples(self, model: str | None = None, since: dt.datetime | None = None) -> Iterable[dict]:
        """Every reported grasp with its crop and the request's gripper (for export)."""
        r, g, o = S.served_requests, S.served_grasps, S.outcomes
        q = (
            sa.select(
                o.c.request_id,
                o.c.grasp_id,
                o.c.success,
                o.c.cause,
                o.c.reported_at,
                g.c.type,
                g.c.type_index,
                g.c.probability,
                g.c.crop,
                g.c.crop_points,
                r.c.type_names,
                r.c.gripper_name,
                r.c.gripper_hash,
                r.c.model_name,
                r.c.model_version,
                r.c.model_hash,
            )
            .select_from(self._joined())
            .where(*self._filters(model, since, None))
            .order_by(o.c.reported_at, o.c.request_id, o.c.grasp_id)
        )
        with self._tx() as conn:
            rows = [dict(row._mapping) for row in conn.execute(q)]
        for d in rows:
            if isinstance(d["type_names"], str):  # a JSON column read back as text by an old driver
                d["type_names"] = json.loads(d["type_names"])
            d["success"] = bool(d["success"])
            d["reported_at"] = _aware(d["reported_at"])
            yield d

    # -------------------------------------------------------------------------- retention
    def prune(
        self, days: float = 0.0, rows: int = 0, unreported_hours: float = 0.0, now: dt.datetime | None = None
    ) -> dict[str, int]:
        """Enforce retention: delete served requests (with their grasps, clouds, outcomes)
        older than ``days``, those without any outcome older than ``unreported_hours``, and
        the oldest beyond ``rows``. Returns how many requests each rule removed."""
        now = now or utcnow()
        r, o = S.served_requests, S.outcomes
        out = {"days": 0, "unreported": 0, "rows": 0}
        with self._tx() as conn:
            if days > 0:
                ids = conn.execute(
                    sa.select(r.c.id).where(r.c.created_at < now - dt.timedelta(days=days))
                ).scalars()
                out["days"] = self._delete(conn, list(ids))
            if unreported_hours > 0:
                has = sa.select(o.c.request_id).where(o.c.request_id == r.c.id).exists()
                q = sa.select(r.c.id).where(r.c.created_at < now - dt.timedelta(hours=unreported_hours), ~has)
                out["unreported"] = self._delete(conn, list(conn.execute(q).scalars()))
            if rows > 0:
                total = conn.execute(sa.select(sa.func.count()).select_from(r)).scalar_one()
                if total > rows:
                    q = sa.select(r.c.id).order_by(r.c.created_at, r.c.id).limit(total - rows)
                    out["rows"] = self._delete(conn, list(conn.execute(q).scalars()))
        return out

    @staticmethod
    def _delete(conn: Connection, ids: list[str], chunk: int = 500) -> int:
        for s in range(0, len(ids), chunk):
            part = ids[s : s + chunk]
            for table in (S.outcomes, S.served_grasps, S.served_clouds):
                conn.execute(table.delete().where(table.c.request_id.in_(part)))
            conn.execute(S.served_requests.delete().where(S.served_requests.c.id.in_(part)))
        return len(ids)
