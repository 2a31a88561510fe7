"""No body on any route gives a 5xx, and every 4xx carries ``X-Request-ID``.

Beside schemathesis (``test_schemathesis.py``: schema-shaped data), this sends what a parser
chokes on to every operation the live service documents, outcomes and UI routes included:
JSON nested thousands deep, numbers beyond float range and 400-digit integers, NaN and
Infinity literals, invalid UTF-8, msgpack nested or truncated, wrong and missing content
types, multipart without a boundary, and path and query parameters of the same kinds. A
client must always get an answer it can act on and an id to report — never a 500 or a
dropped connection.
"""

from __future__ import annotations

import json
import re

import httpx
import msgpack
import pytest
from helpers.server import start_server

UUID = "0123456789abcdef0123456789abcdef"

DEEP = 3000
BODIES: dict[str, tuple[str, bytes]] = {
    "json-deep-list": ("application/json", b"[" * DEEP),
    "json-deep-object": ("application/json", b'{"a":' * DEEP),
    "json-deep-closed": ("application/json", b"[" * DEEP + b"]" * DEEP),
    "json-deep-in-clouds": ("application/json", b'{"clouds": [' + b"[" * DEEP + b"]" * DEEP + b"]}"),
    "json-deep-outcomes": ("application/json", b'{"outcomes": ' + b"[" * DEEP + b"]" * DEEP + b"}"),
    "json-huge-float": ("application/json", b'{"clouds": [{"points": [[1e999, 0, 0]]}], "seed": 1e999}'),
    "json-huge-int": ("application/json", b'{"num_candidates": ' + b"9" * 400 + b', "clouds": []}'),
    "json-huge-int-outcomes": (
        "application/json",
        b'{"outcomes": [{"grasp_id": ' + b"9" * 400 + b', "success": true}]}',
    ),
    "json-nan": ("application/json", b'{"clouds": [{"points": [[NaN, Infinity, -Infinity]]}]}'),
    "json-nan-outcomes": ("application/json", b'{"outcomes": [{"grasp_id": NaN, "success": true}]}'),
    "json-bad-utf8": ("application/json", b'{"clouds": "\xff\xfe\xfa"}'),
    "json-scalar": ("application/json", b"12"),
    "json-empty": ("application/json", b""),
    "msgpack-deep": ("application/msgpack", b"\x91" * DEEP),
    "msgpack-truncated": ("application/msgpack", msgpack.packb({"clouds": [[1.0] * 10]})[:-3]),
    "msgpack-huge-array-header": ("application/msgpack", b"\xdd\xff\xff\xff\xff"),
    "msgpack-int-keys": ("application/msgpack", msgpack.packb({1: 2})),
    "text-plain": ("text/plain", b"hello"),
    "xml": ("application/xml", b"<clouds/>"),
    "no-content-type": ("", b'{"clouds": []}'),
    "multipart-no-boundary": ("multipart/form-data", b"--x\r\n\r\n--x--"),
    "multipart-garbage": ("multipart/form-data; boundary=zz", b"--zz\r\nnot a header\r\n\r\n\x00\x01--zz"),
    "form-urlencoded": ("application/x-www-form-urlencoded", b"a=1&b=" + b"%" * 100),
}
QUERIES = ["?hours=" + "9" * 400, "?hours=nan", "?since=" + "[" * 200, "?model=%00%ff", "?limit=-1e999"]
PATH_IDS = [UUID, "9" * 400, "%5B" * 500, "..%2F..%2Fmetrics", "%00"]


@pytest.fixture(scope="module")
def fuzzed(model_path, tmp_path_factory):
    """A live service with every feature on (outcome storage, the UI) and small limits."""
    data = tmp_path_factory.mktemp("fuzz-data")
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("fuzz"),
        env={
            "MULTIGRASP_OUTCOMES": "true",
            "MULTIGRASP_DATA_DIR": str(data),
            "MULTIGRASP_MAX_POINTS": "3000",
            "MULTIGRASP_MAX_QUEUE": "64",  # one client: never shed, so a 503 would be a real failure
            "MULTIGRASP_LOG_LEVEL": "warning",
        },
    )
    yield srv
    srv.stop()


def _operations(url: str) -> list[tuple[str, str]]:
    """(method, path template) of every documented operation, plus the UI's pages."""
    spec = httpx.get(f"{url}/openapi.json", timeout=60).json()
    ops = [
        (m.upper(), p)
        for p, item in spec["paths"].items()
        for m in item
        if m in ("get", "post", "put", "delete")
    ]
    assert any(p == "/grasps" for _, p in ops) and any("outcomes" in p for _, p in ops), ops
    return ops


def _check(r: httpx.Response, what: str, problems: list[str]) -> None:
    if r.status_code >= 500:
        problems.append(f"{what}: {r.status_code} {r.text[:200]}")
    elif r.status_code >= 400 and not r.headers.get("x-request-id"):
        problems.append(f"{what}: {r.status_code} without X-Request-ID")


def test_no_body_on_any_route_gives_a_5xx(fuzzed):
    """Every (operation, hostile body) and (operation, hostile path id / query): < 500, and each
    4xx names its request id; the server is still healthy afterwards and logged no internal error."""
    problems: list[str] = []
    statuses: dict[int, int] = {}
    with httpx.Client(base_url=fuzzed.url, timeout=120) as http:
        for method, template in _operations(fuzzed.url):
            paths = (
                [re.sub(r"\{[^}]+\}", pid, template) for pid in PATH_IDS] if "{" in template else [template]
            )
            for path in paths:
                for query in QUERIES:
                    try:
                        r = http.request(method, path + query)
                    except httpx.TransportError as exc:
                        problems.append(f"{method} {path}{query[:30]}: connection dropped ({exc!r})")
                        continue
                    statuses[r.status_code] = statuses.get(r.status_code, 0) + 1
                    _check(r, f"{method} {path[:60]}{query[:30]}", problems)
                if method != "POST":
                    continue
                for name, (ctype, body) in BODIES.items():
                    headers = {"content-type": ctype} if ctype else {}
                    try:
                        r = http.post(path, content=body, headers=headers)
                    except httpx.TransportError as exc:
                        problems.append(f"POST {path[:60]} {name}: connection dropped ({exc!r})")
                        continue
                    statuses[r.status_code] = statuses.get(r.status_code, 0) + 1
                    _check(r, f"POST {path[:60]} {name}", problems)
        assert http.get("/healthz").status_code == 200
    assert not problems, "\n".join(problems[:30]) + f"\n({len(problems)} problems; statuses {statuses})"
    assert statuses.get(400, 0) and statuses.get(422, 0) and statuses.get(404, 0), statuses
    log = fuzzed.log_path.read_text()
    assert "internal error" not in log, log[-3000:]


def test_the_fuzz_bodies_are_what_they_claim():
    """The deep bodies really are deeper than Python's parsers take (so the test above
    exercises the RecursionError path), and the others parse as intended."""
    with pytest.raises(RecursionError):
        json.loads(BODIES["json-deep-closed"][1])
    assert json.loads(BODIES["json-huge-float"][1])["seed"] == float("inf")  # Python reads 1e999 as inf
    with pytest.raises(msgpack.StackError):
        msgpack.unpackb(BODIES["msgpack-deep"][1])


@pytest.mark.parametrize(
    ("outcome_id", "own_route"),
    [("x?y=1", True), ("frag#ment", True), ("a b;c", True), ("../../healthz", False), ("a/b", False)],
)
def test_report_outcome_quotes_the_id_into_one_path_segment(fuzzed, outcome_id, own_route):
    """The SDK's ``report_outcome`` sends any id quoted as one path segment: ``?``, ``#`` and
    spaces stay in the id and reach the outcomes route (its own 404, ``field`` request_id); an id
    with ``/`` (which the server decodes before routing) is a plain 404, never another route."""
    import asyncio

    from multigrasp_client import AsyncGraspClient, GraspClient
    from multigrasp_client.client import outcome_request
    from multigrasp_client.errors import InvalidRequest

    path, _ = outcome_request(outcome_id, 0, True, None, None)
    assert path.count("/") == 3 and path.startswith("/grasps/") and path.endswith("/outcomes"), path
    assert not set(path[len("/grasps/") : -len("/outcomes")]) & set("/?# "), path
    with GraspClient(fuzzed.url, retries=0) as client, pytest.raises(InvalidRequest) as info:
        client.report_outcome(outcome_id, 0, success=True)
    assert info.value.status == 404 and (info.value.field == "request_id") == own_route, info.value

    async def report() -> InvalidRequest:
        async with AsyncGraspClient(fuzzed.url, retries=0) as client:
            try:
                await client.report_outcome(outcome_id, 0, success=False, cause="missed")
            except InvalidRequest as exc:
                return exc
        raise AssertionError("no error for an unknown id")

    exc = asyncio.run(report())
    assert exc.status == 404 and (exc.field == "request_id") == own_route, exc
