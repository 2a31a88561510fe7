"""Schemathesis against the LIVE service's own OpenAPI schema.

Generated requests (schema-valid and schema-invalid) go over real HTTP to a real server;
every answer must be no 5xx, conform to the documented status codes, content types and
response schemas. A dedicated server with small limits (few points, few candidates) keeps
the requests that get through validation cheap, so ≥ 500 requests fit in about two minutes
on two cores. ``derandomize=True``: the same strategies every run (the bodies still vary a little
between processes, see the floor on accepted requests).
"""

from __future__ import annotations

from collections import Counter

import msgpack
import numpy as np
import pytest
import schemathesis
from helpers.scenes import tabletop_scene
from helpers.server import start_server
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from hypothesis.errors import Unsatisfiable
from schemathesis.core.failures import FailureGroup
from schemathesis.generation import GenerationMode

MIN_REQUESTS = 500
# examples per (operation, generation mode); the parameterless GETs exhaust after one or two
EXAMPLES = {"POST /grasps": 300, "default": 20}


def _no_bigints(value):
    """msgpack has no integers beyond 64 bits; a client could only send such a number as a float."""
    if isinstance(value, bool) or not isinstance(value, (int, list, dict)):
        return value
    if isinstance(value, int):
        return value if -(2**63) <= value < 2**64 else float(value)
    if isinstance(value, list):
        return [_no_bigints(v) for v in value]
    return {k: _no_bigints(v) for k, v in value.items()}


@schemathesis.serializer("application/msgpack")
def msgpack_serializer(ctx, value):
    """The service's documented binary twin of the JSON body; schemathesis has none built in."""
    return msgpack.packb(_no_bigints(value), use_bin_type=True)


SCENE = tabletop_scene()
REAL_CLOUDS = [
    {"points": c[::50].astype(float).round(5).tolist(), "camera_pose": np.asarray(p).round(9).tolist()}
    for c, p in zip(SCENE["clouds"], SCENE["poses"])
]


def _ordered(box: dict) -> bool:
    try:
        return all(lo < hi for lo, hi in zip(box["min"], box["max"], strict=True))
    except (KeyError, TypeError, ValueError):
        return False


def with_real_clouds(body):
    """Keep every fuzzed option but give each cloud real points and a real camera pose, so the
    request gets past validation and the options reach the pipeline (random 4×4 numbers are
    almost never a rotation)."""
    if isinstance(body, dict) and isinstance(body.get("clouds"), list) and body["clouds"]:
        clouds = []
        for i, cloud in enumerate(body["clouds"][:2]):
            extra = {k: v for k, v in cloud.items() if k == "frame_id"} if isinstance(cloud, dict) else {}
            clouds.append({**REAL_CLOUDS[i % 2], **extra})
        body = {**body, "clouds": clouds}
        for key in ("workspace", "target"):  # boxes with min ≥ max are tested by the raw bodies
            box = (
                body.get(key, {}).get("box")
                if key == "target" and isinstance(body.get(key), dict)
                else body.get(key)
            )
            if isinstance(box, dict) and not _ordered(box):
                body.pop(key)
        target = body.get("target")
        if isinstance(target, dict) and isinstance(target.get("mask"), list):  # one flag per real point
            body["target"] = {"mask": [[j % 3 == 0 for j in range(len(c["points"]))] for c in clouds]}
    return body


# small limits keep the requests that get through validation cheap
SMALL_LIMITS = {
    "MULTIGRASP_MAX_POINTS": "3000",
    "MULTIGRASP_MAX_CANDIDATES": "400",  # the schema's default k must be allowed
    "MULTIGRASP_REQUEST_TIMEOUT_S": "120",
    "MULTIGRASP_MAX_BODY_BYTES": str(2**20),
    "MULTIGRASP_MAX_QUEUE": "64",  # one client: never shed, so a 503 would be a real failure
    "MULTIGRASP_LOG_LEVEL": "warning",
}


@pytest.fixture(scope="module")
def st_server(model_path, tmp_path_factory):
    srv = start_server(model_path, tmp_path_factory.mktemp("schemathesis"), env=SMALL_LIMITS)
    yield srv
    srv.stop()


def test_live_service_conforms_to_its_openapi_schema(st_server):
    """Each operation x {schema-valid, schema-invalid} data, through schemathesis' checks
    (no 5xx, documented status codes, content types, headers, response schemas, schema-invalid
    data rejected). One check is left out, ``positive_data_acceptance`` (every schema-valid
    request must get a 2xx): a JSON schema cannot say "a rotation matrix", "in metres" or "a
    box that contains points", so schema-valid requests that the service rightly refuses with
    a 422 naming the field are expected; that those 422s are well-formed is still checked."""
    # Why not ``schemathesis.pytest.from_fixture``: its lazy parametrisation breaks under pytest 9
    # (``Function._nodeid``); driving the strategies with hypothesis here is the same engine.
    schema = schemathesis.openapi.from_url(f"{st_server.url}/openapi.json")

    @schema.hook("before_generate_body")
    def half_real(context, strategy):  # schema-local: raw bodies, and bodies on real clouds
        return st.one_of(strategy, strategy.map(with_real_clouds))

    counts: Counter[str] = Counter()
    statuses: Counter[int] = Counter()
    failures: list[str] = []
    skipped: list[str] = []
    counts_200_grasps = [0]
    why: Counter[tuple] = Counter()

    def fuzz(operation, key: str, mode: GenerationMode, examples: int) -> None:
        @settings(
            max_examples=examples,
            deadline=None,
            derandomize=True,
            database=None,
            phases=[Phase.explicit, Phase.generate],
            suppress_health_check=list(HealthCheck),
        )
        @given(case=operation.as_strategy(generation_mode=mode))
        def run(case):
            try:
                response = case.call_and_validate(
                    base_url=st_server.url,
                    timeout=60,
                    excluded_checks=[schemathesis.checks.positive_data_acceptance],
                )
            except (Exception, FailureGroup) as exc:  # noqa: BLE001 — collect every check failure, report them all
                response = getattr(exc, "response", None)
                failures.append(f"{key} {type(exc).__name__}: {str(exc)[:600]}")
            counts[key] += 1
            if response is not None:
                statuses[response.status_code] += 1
                if response.status_code == 200 and operation.path == "/grasps":
                    counts_200_grasps[0] += 1
                elif response.status_code in (400, 422):
                    why[(response.status_code, response.json()["error"]["field"])] += 1

        try:
            run()
        except Unsatisfiable:  # no schema-invalid request exists for an operation without inputs
            skipped.append(key)

    for result in schema.get_all_operations():
        operation = result.ok()
        label = f"{operation.method.upper()} {operation.path}"
        for mode in (GenerationMode.POSITIVE, GenerationMode.NEGATIVE):
            fuzz(operation, f"{label} [{mode.value}]", mode, EXAMPLES.get(label, EXAMPLES["default"]))
    total = sum(counts.values())
    report = (
        f"schemathesis: {total} requests\n  by operation {dict(counts)}\n"
        f"  by status {dict(sorted(statuses.items()))}, POST /grasps answered 200: {counts_200_grasps[0]}\n"
        f"  no negative data possible: {skipped}\n  4xx by field: {why.most_common(12)}"
    )
    print("\n" + report)
    assert not failures, "\n".join(failures[:20]) + f"\n({len(failures)} failures)\n{report}"
    assert total >= MIN_REQUESTS, report
    assert not any(s >= 500 for s in statuses), report
    # how many of the 300 POST /grasps bodies get a 200 varies between processes (48 and 65 seen on
    # the same code: the generated bodies depend on string hashing, randomised per process), so
    # the floor only says that accepted requests were generated at all
    assert counts_200_grasps[0] >= 25 and statuses[422], (
        "accepted and rejected requests were generated: " + report
    )
    log = st_server.log_path.read_text()
    assert "internal error" not in log and '"level": "error"' not in log, log[-3000:]
