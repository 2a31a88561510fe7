"""Schemathesis' stateful run against the LIVE service: chains of requests that follow the
schema's OpenAPI links.

``test_schemathesis.py`` sends each operation requests on their own; the outcome routes then
only ever see ids that do not exist (a 404 before the body matters). Here schemathesis' state
machine (``schema.as_state_machine()``) starts from ``POST /grasps`` (or another root) and
follows the links the schema declares (``multigrasp.service.openapi.LINKS``): the response's
``outcome_id`` into ``POST``/``GET /grasps/{request_id}/outcomes``, its ``request_id`` into
``GET /requests/recent/{request_id}``, a report into the read-back, and so on — so reports of
real requests, repeated reports and conflicting ones go over real HTTP to a real server with
outcome storage and the UI on. Every step: no 5xx, documented status codes, content types and
response schemas, and schemathesis' stateful checks (a just-created request id must not 404).
The floors on followed links fail the test when a link stops naming its target or its value.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import httpx
import pytest
import schemathesis
from helpers.paths import ROOT
from helpers.server import start_server
from hypothesis import HealthCheck, Phase, seed, settings
from hypothesis.errors import Flaky
from hypothesis.stateful import get_state_machine_test
from multigrasp.service.app import create_app
from multigrasp.service.settings import Settings
from multigrasp.service.ui.settings import UISettings
from schemathesis.core.failures import FailureGroup
from schemathesis.core.parameters import ParameterLocation
from schemathesis.engine.errors import is_inconsistent_replay
from schemathesis.specs.openapi.stateful import collect_transitions

# the msgpack serializer and the real-cloud body hook, shared with the stateless run
from test_schemathesis import SMALL_LIMITS, with_real_clouds

if TYPE_CHECKING:
    from schemathesis.core.transport import Response
    from schemathesis.generation.case import Case
    from schemathesis.generation.stateful.state_machine import StepInput, StepOutput

SCENARIOS = 60  # hypothesis examples: each a fresh scenario (chain) of up to STEPS requests
STEPS = 8
SUITES = 6  # at most this many seeded hypothesis runs to reach SCENARIOS (see run_suites)
GRASPS = "POST /grasps"
OUTCOME_ROUTES = ("POST /grasps/{request_id}/outcomes", "GET /grasps/{request_id}/outcomes")
# the links (source -> target) the schema must declare with outcome storage and the UI on
EXPECTED_LINKS = {
    (GRASPS, "POST /grasps/{request_id}/outcomes"),
    (GRASPS, "GET /grasps/{request_id}/outcomes"),
    (GRASPS, "GET /requests/recent/{request_id}"),
    ("POST /grasps/{request_id}/outcomes", "GET /grasps/{request_id}/outcomes"),
    ("GET /grasps/{request_id}/outcomes", "POST /grasps/{request_id}/outcomes"),
    ("GET /requests/recent", "GET /requests/recent/{request_id}"),
    ("GET /requests/recent/{request_id}", "POST /grasps/{request_id}/outcomes"),
    ("GET /requests/recent/{request_id}", "GET /grasps/{request_id}/outcomes"),
}


def _links(spec: dict[str, Any]) -> set[tuple[str, str]]:
    """(source, target) labels of the declared links, as schemathesis resolves them (a link
    naming no operation raises here)."""
    schema = schemathesis.openapi.from_dict(spec)
    schema.validate()  # against the OpenAPI 3.1 meta-schema, links included
    operations = [result.ok() for result in schema.get_all_operations()]
    transitions = collect_transitions(operations)
    return {
        (source, link.target.label)
        for source, entry in transitions.operations.items()
        for link in entry.outgoing
        if not link.is_inferred
    }


def test_links_resolve_with_the_ui_on_and_off():
    """Every link names an operation the schema has, with a parameter it takes; with the UI off
    the links into its recent-requests routes are left out instead of dangling. (Building the
    schema loads no model: the file only has to exist.)"""
    model = ROOT / "models" / "default.pt"
    on = _links(create_app(Settings(model_path=model)).openapi())
    assert on == EXPECTED_LINKS, on ^ EXPECTED_LINKS
    off = _links(create_app(Settings(model_path=model, ui=UISettings(ui=False))).openapi())
    assert off == {link for link in EXPECTED_LINKS if "/requests/recent" not in "".join(link)}, off


def grasps_everywhere(body: Any) -> Any:
    """Unless the fuzzed body sets it, ``auto_workspace: false``: the sparse test clouds lie
    mostly beyond the table's extent, where the automatic workspace returns no grasp, and a
    response without grasps leaves its outcome route nothing to record."""
    if isinstance(body, dict) and isinstance(body.get("clouds"), list) and body["clouds"]:
        return {"auto_workspace": False, **body}
    return body


def plausible_outcomes(body: Any) -> Any:
    """Keep every fuzzed field of an outcome report but make its grasp ids ones a response can
    have returned (0..3) and leave out ``cause`` on successes, so reports of linked ids get
    recorded, repeated and conflict instead of all stopping at one 422."""
    if not (isinstance(body, dict) and isinstance(body.get("outcomes"), list)):
        return body
    outcomes = []
    for item in body["outcomes"]:
        if isinstance(item, dict):
            item = dict(item)
            if isinstance(item.get("grasp_id"), int) and not isinstance(item["grasp_id"], bool):
                item["grasp_id"] %= 4
            if item.get("success") is True:
                item.pop("cause", None)
        outcomes.append(item)
    return {**body, "outcomes": outcomes}


@pytest.fixture(scope="module")
def stateful_server(model_path, tmp_path_factory):
    """Outcome storage and the UI on; small limits keep the accepted requests cheap."""
    srv = start_server(
        model_path,
        tmp_path_factory.mktemp("stateful"),
        env={
            "MULTIGRASP_OUTCOMES": "true",
            "MULTIGRASP_DATA_DIR": str(tmp_path_factory.mktemp("stateful-data")),
            **SMALL_LIMITS,
        },
    )
    yield srv
    srv.stop()


@dataclass
class Tally:
    """What the scenarios did: every step's (operation, status), the followed links, failures."""

    statuses: Counter[tuple[str, int]] = field(default_factory=Counter)
    links: Counter[tuple[str, int]] = field(default_factory=Counter)  # (transition, status)
    failures: list[str] = field(default_factory=list)
    why: Counter[tuple] = field(default_factory=Counter)  # 4xx by (operation, status, field, message)
    scenarios: int = 0
    with_grasps: int = 0  # POST /grasps answers with at least one grasp
    flaky_suites: int = 0  # hypothesis runs ended as flaky (see run_suites)
    recorded: int = 0  # outcomes the service said it stored

    def record(self, step: StepInput, response: Response) -> None:
        label = step.case.operation.label
        self.statuses[(label, response.status_code)] += 1
        if label == GRASPS and response.status_code == 200 and response.json()["grasps"]:
            self.with_grasps += 1
        if response.status_code in (400, 404, 409, 422):
            error = (response.json() or {}).get("error") or {}
            self.why[(label, response.status_code, error.get("field"), str(error.get("message"))[:60])] += 1
        if label == OUTCOME_ROUTES[0] and response.status_code == 200:
            self.recorded += response.json()["recorded"]
        if step.transition is not None and (ParameterLocation.PATH, "request_id") in step.applied_parameters:
            self.links[(step.transition.id, response.status_code)] += 1

    def linked(self, statuses: tuple[int, ...], target: str | None = None, source: str | None = None) -> int:
        """Steps (on ``target``, if given) whose path id a link took from an earlier response
        (of ``source``, if given), answered with one of ``statuses``."""
        total = 0
        for (tid, status), n in self.links.items():  # "SOURCE -> [200] NAME -> TARGET"
            src, dst = tid.split(" -> ")[0], tid.rsplit(" -> ", 1)[1]
            if status in statuses and target in (None, dst) and source in (None, src):
                total += n
        return total

    def report(self) -> str:
        by_op: Counter[str] = Counter()
        for (label, _), n in self.statuses.items():
            by_op[label] += n
        return (
            f"stateful: {self.scenarios} scenarios ({self.flaky_suites} runs ended as flaky), "
            f"{sum(by_op.values())} steps, "
            f"{sum(self.links.values())} followed a link with its id; "
            f"{self.with_grasps} POST /grasps answers held grasps\n"
            f"  by operation {dict(by_op)}\n  by (operation, status) {dict(sorted(self.statuses.items()))}\n"
            f"  links followed (transition, status): {dict(sorted(self.links.items()))}\n"
            f"  4xx by (operation, status, field, message): {self.why.most_common(25)}"
        )


def _machine(schema: schemathesis.schemas.BaseSchema, url: str, tally: Tally) -> type:
    """The schema's state machine, calling ``url``, tallying every step and collecting check
    failures (instead of stopping at the first, so one run reports them all)."""
    base = schema.as_state_machine()

    class Stateful(base):  # type: ignore[misc, valid-type]
        def setup(self) -> None:
            tally.scenarios += 1

        def get_call_kwargs(self, case: Case) -> dict[str, Any]:
            return {"base_url": url, "timeout": 120}

        def step(self, input: StepInput) -> StepOutput:
            output = super().step(input)
            tally.record(input, output.response)
            return output

        def validate_response(self, response: Response, case: Case, additional_checks=None, **kwargs: Any):
            # as RecordingStateMachine's (the recorder feeds the stateful checks), less one check:
            # see test_schemathesis.py for why positive_data_acceptance does not apply here
            try:
                case.validate_response(
                    response,
                    additional_checks=additional_checks,
                    excluded_checks=[schemathesis.checks.positive_data_acceptance],
                    transport_kwargs=kwargs or None,
                    recorder=self.recorder,
                )
            except FailureGroup as group:
                # a body over the route's size limit is refused with 413 before it is read: a
                # rejection, which schemathesis' negative-data check does not count as one
                rest = [
                    f for f in group.exceptions if not (response.status_code == 413 and f.code == "ST201")
                ]
                if rest:
                    tally.failures.append(f"{case.operation.label} FailureGroup: {str(group)[:600]}")
            except Exception as exc:  # noqa: BLE001 — collect every check failure
                tally.failures.append(f"{case.operation.label} {type(exc).__name__}: {str(exc)[:600]}")

    return Stateful


def run_suites(machine: type, tally: Tally) -> None:
    """Run the state machine, seeded, until ``SCENARIOS`` scenarios ran.

    Why more than one run: the service keeps state across scenarios (the recent-requests list,
    stored reports), so replaying a choice sequence can meet different responses and bundles,
    and hypothesis then stops the run as flaky. Schemathesis' own runner starts a new suite
    then; so does this, with the next seed (never a failure: check failures are collected by the
    machine, not raised)."""
    for suite in range(SUITES):
        remaining = SCENARIOS - tally.scenarios
        if remaining <= 0:
            return
        test = get_state_machine_test(
            machine,
            settings=settings(
                max_examples=remaining,
                stateful_step_count=STEPS,
                database=None,
                deadline=None,
                phases=[Phase.generate],
                suppress_health_check=list(HealthCheck),
            ),
            _min_steps=2,  # as schemathesis' own run_state_machine_as_test
        )
        try:
            seed(suite)(test)()
        except Exception as exc:
            if not (isinstance(exc, Flaky) or is_inconsistent_replay(exc)):
                raise
            tally.flaky_suites += 1


def test_stateful_chains_follow_the_links_without_a_5xx(stateful_server):
    """Scenarios of up to ``STEPS`` linked requests: no check fails on any step, no 5xx, the
    links were followed with ids from real ``POST /grasps`` responses and those ids were found
    (the outcome routes answered them, not 404), and outcomes got recorded along the way."""
    url = stateful_server.url
    schema = schemathesis.openapi.from_url(f"{url}/openapi.json")

    @schema.hook("before_generate_body")
    def plausible(context, strategy):  # bodies keep every fuzzed option, on real clouds / grasp ids
        if context.operation is not None and context.operation.label == OUTCOME_ROUTES[0]:
            return strategy.map(plausible_outcomes)
        return strategy.map(with_real_clouds).map(grasps_everywhere)

    tally = Tally()
    machine = _machine(schema, url, tally)
    run_suites(machine, tally)
    report = tally.report()
    print("\n" + report)
    assert not tally.failures, (
        "\n".join(tally.failures[:20]) + f"\n({len(tally.failures)} failures)\n{report}"
    )
    assert not [k for k in tally.statuses if k[1] >= 500], report
    # the links work: ids from POST /grasps responses reached both outcome routes, directly ...
    report_route, read_route = OUTCOME_ROUTES
    assert tally.linked((200,), read_route, GRASPS) >= 5, report
    assert tally.linked((200, 400, 409, 413, 422), report_route, GRASPS) >= 3, report
    # ... and along chains, where reports of them were stored (200) or refused as conflicts (409);
    # how many varies between runs (the links carry the server's fresh ids), so the floor is one
    assert tally.linked((200, 409), report_route) >= 1, report
    assert not tally.linked((404,)), report  # an id a link took from a response is never unknown
    with httpx.Client(base_url=url, timeout=60) as http:
        summary = http.get("/outcomes/summary").json()
        assert http.get("/healthz").status_code == 200
    # every outcome the reports said they stored is counted once
    assert tally.recorded >= 1 and summary["all"]["executed"] == tally.recorded, (summary["all"], report)
    log = stateful_server.log_path.read_text()
    assert "internal error" not in log and '"level": "error"' not in log, log[-3000:]
