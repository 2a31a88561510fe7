"""``multigrasp outcomes``: list, summarise, plot and export the outcomes robots reported.

    multigrasp outcomes list [--limit 20]
    multigrasp outcomes summary [--hours 24] [--json]
    multigrasp outcomes report --plot calibration.png
    multigrasp outcomes export --out data/outcomes        # then: multigrasp train --init … --data …
    multigrasp outcomes migrate | prune

The database is the service's (``MULTIGRASP_OUTCOMES_URL``, else the SQLite file under
``MULTIGRASP_DATA_DIR``), or ``--url``. ``summary`` and ``report`` can ask a running service
instead (``--server URL [--api-key KEY]``), which needs no database access.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import sys
from pathlib import Path


def configure(parser: argparse.ArgumentParser) -> None:
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument(
        "--url",
        help="database URL (default: MULTIGRASP_OUTCOMES_URL, else "
        "sqlite:///<MULTIGRASP_DATA_DIR>/outcomes.sqlite3)",
    )
    common.add_argument("--model", help="only outcomes of grasps served by this model name")
    common.add_argument(
        "--since", help="only outcomes reported at or after this time (ISO 8601, UTC if no zone)"
    )
    remote = argparse.ArgumentParser(add_help=False)
    remote.add_argument(
        "--server", help="ask this running service (GET /outcomes/summary) instead of the database"
    )
    remote.add_argument("--api-key", default=os.environ.get("MULTIGRASP_API_KEY"), help="its API key")
    remote.add_argument("--hours", type=float, help="only the last N hours")
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    p = sub.add_parser("list", parents=[common], help="the newest outcomes")
    p.add_argument("--limit", type=int, default=20)
    p.add_argument("--json", action="store_true", help="JSON lines instead of a table")
    p = sub.add_parser(
        "summary", parents=[common, remote], help="success rate, interval, Brier per grasp type"
    )
    p.add_argument("--json", action="store_true", help="the summary as JSON")
    p = sub.add_parser("report", parents=[common, remote], help="the summary plus reliability diagrams")
    p.add_argument("--plot", required=True, help="PNG file for the reliability diagrams")
    p = sub.add_parser("export", parents=[common], help="training examples for `multigrasp train --init`")
    p.add_argument("--out", required=True, help="folder to write the examples to")
    p.add_argument("--gripper-hash", help="export this gripper's outcomes (default: the one with the most)")
    p = sub.add_parser("migrate", parents=[common], help="bring the database schema up to date")
    p.add_argument("--revision", default="head")
    p = sub.add_parser("prune", parents=[common], help="apply the retention settings now")
    p.add_argument("--days", type=float, help="default MULTIGRASP_OUTCOMES_RETENTION_DAYS")
    p.add_argument("--rows", type=int, help="default MULTIGRASP_OUTCOMES_RETENTION_ROWS")
    p.add_argument("--unreported-hours", type=float, help="default MULTIGRASP_OUTCOMES_UNREPORTED_HOURS")


def _since(text: str | None) -> dt.datetime | None:
    if not text:
        return None
    value = dt.datetime.fromisoformat(text)
    return value if value.tzinfo else value.replace(tzinfo=dt.UTC)


def _store(args: argparse.Namespace):
    from multigrasp.outcomes.settings import load_outcome_settings
    from multigrasp.outcomes.store import OutcomeStore, normalise_url

    settings = load_outcome_settings()
    url = args.url or settings.url
    if normalise_url(url).startswith("sqlite:///") and args.action != "migrate":
        path = Path(normalise_url(url).removeprefix("sqlite:///"))
        if not path.is_file():
            raise FileNotFoundError(
                f"no outcome database at {path}: the service creates it when started with "
                "MULTIGRASP_OUTCOMES=true (or pass --url)"
            )
    store = OutcomeStore(url, settings.outcomes_db_timeout_s)
    store.migrate()
    return store, settings


def _summary(args: argparse.Namespace) -> dict:
    since = _since(args.since)
    if getattr(args, "server", None):
        from multigrasp_client import GraspClient

        with GraspClient(args.server, api_key=args.api_key) as client:
            return client.outcome_summary(
                model=args.model, since=since.isoformat() if since else None, hours=args.hours
            )
    if getattr(args, "hours", None):
        cut = dt.datetime.now(dt.UTC) - dt.timedelta(hours=args.hours)
        since = max(since, cut) if since else cut
    from multigrasp.gripper import load_gripper
    from multigrasp.outcomes.stats import summarise

    store, _ = _store(args)
    try:
        return summarise(
            store.calibration_rows(args.model, since),
            store.cause_counts(args.model, since),
            list(load_gripper().type_names),
        )
    finally:
        store.close()


def _fmt(v, spec: str = ".3f") -> str:
    return "—" if v is None else format(v, spec)


def print_summary(summary: dict) -> None:
    print("| type | executed | succeeded | success rate [95 % CI] | mean predicted | Brier |")
    print("|---|---|---|---|---|---|")
    for name, b in [*summary["types"].items(), ("**all**", summary["all"])]:
        ci = b["ci95"]
        rate = "—" if b["success_rate"] is None else f"{b['success_rate']:.3f} [{ci[0]:.3f}, {ci[1]:.3f}]"
        print(
            f"| {name} | {b['executed']} | {b['succeeded']} | {rate} | {_fmt(b['mean_predicted'])} | "
            f"{_fmt(b['brier'])} |"
        )


def main(args: argparse.Namespace) -> int:
    from multigrasp.errors import InputError
    from multigrasp.outcomes.store import StoreUnavailable

    try:
        return _ACTIONS[args.action](args)
    except (InputError, FileNotFoundError, ValueError, StoreUnavailable) as exc:
        print(f"multigrasp outcomes {args.action}: {exc}", file=sys.stderr)
        return 2


def _list(args: argparse.Namespace) -> int:
    store, _ = _store(args)
    try:
        rows = store.list_outcomes(args.limit, args.model, _since(args.since))
    finally:
        store.close()
    if args.json:
        for r in rows:
            print(json.dumps(r))
        return 0
    print(f"{'reported (UTC)':<20} {'request':<32} {'grasp':>5} {'type':<16} {'p':>5}  result")
    for r in rows:
        result = "success" if r["success"] else f"failure ({r['cause'] or 'unspecified'})"
        print(
            f"{r['reported_at'][:19]:<20} {r['request_id']:<32} {r['grasp_id']:>5} {r['type']:<16} "
            f"{r['probability']:5.2f}  {result}"
        )
    print(f"{len(rows)} outcome(s)")
    return 0


def _summary_cmd(args: argparse.Namespace) -> int:
    summary = _summary(args)
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        print_summary(summary)
    return 0


def _report(args: argparse.Namespace) -> int:
    from multigrasp.outcomes.plot import reliability_png

    summary = _summary(args)
    print_summary(summary)
    if not summary["all"]["executed"]:
        print("no outcomes to plot", file=sys.stderr)
        return 1
    where = args.server or "the outcome store"
    path = reliability_png(summary, args.plot, title=f"served probability vs reported outcome ({where})")
    print(f"wrote {path}")
    return 0


def _export(args: argparse.Namespace) -> int:
    from multigrasp.outcomes.examples import export_examples

    store, _ = _store(args)
    try:
        rows = list(store.examples(args.model, _since(args.since)))
        meta = export_examples(rows, args.out, args.gripper_hash, source=store.describe())
    finally:
        store.close()
    per = ", ".join(f"{t} {c['succeeded']}/{c['executed']}" for t, c in meta["per_type"].items())
    print(
        f"wrote {meta['file']}: {meta['examples']} examples from {meta['requests']} requests ({per} held); "
        f"train with: multigrasp train --init models/default.pt --data {args.out}"
    )
    if meta["replaced"]:
        print(
            f"replaced the folder's earlier export ({', '.join(meta['replaced'])}): an export is a snapshot "
            "of the store; export to another folder to keep both"
        )
    if meta["skipped"]:
        print(f"skipped: {meta['skipped']}")
    return 0


def _migrate(args: argparse.Namespace) -> int:
    from multigrasp.outcomes.settings import load_outcome_settings
    from multigrasp.outcomes.store import OutcomeStore

    settings = load_outcome_settings()
    store = OutcomeStore(args.url or settings.url, settings.outcomes_db_timeout_s)
    try:
        print(f"{store.describe()}: schema at {store.migrate(args.revision)}")
    finally:
        store.close()
    return 0


def _prune(args: argparse.Namespace) -> int:
    store, s = _store(args)
    try:
        removed = store.prune(
            s.outcomes_retention_days if args.days is None else args.days,
            s.outcomes_retention_rows if args.rows is None else args.rows,
            s.outcomes_unreported_hours if args.unreported_hours is None else args.unreported_hours,
        )
    finally:
        store.close()
    print(f"removed served requests: {removed}")
    return 0


_ACTIONS = {
    "list": _list,
    "summary": _summary_cmd,
    "report": _report,
    "export": _export,
    "migrate": _migrate,
    "prune": _prune,
}
