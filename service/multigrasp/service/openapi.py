"""OpenAPI additions FastAPI cannot infer: request bodies that routes read themselves.

``POST /grasps`` and ``POST /grasps/{id}/outcomes`` read their bodies by hand (content
types, size limits), so their pydantic models are put into ``components`` here and the
routes' ``openapi_extra`` refers to them. :data:`LINKS` are the schema's OpenAPI links: which
value of one response another route takes (a response's ``outcome_id`` is the outcome routes'
``request_id``), declared in one table because some targets exist only with the UI on.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI
from pydantic import BaseModel


def add_component_schemas(app: FastAPI, *models: type[BaseModel]) -> None:
    """Make ``app.openapi()`` also hold ``models`` (and their sub-models) as components."""
    build = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        schema = build()
        components = schema.setdefault("components", {}).setdefault("schemas", {})
        for model in models:
            defs = model.model_json_schema(ref_template="#/components/schemas/{model}")
            for name, sub in defs.pop("$defs", {}).items():
                components.setdefault(name, sub)
            components[model.__name__] = defs
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]


def grasps_request_body() -> dict[str, Any]:
    """``POST /grasps``: JSON, multipart (request + cloud files) or msgpack."""
    ref = {"$ref": "#/components/schemas/GraspRequest"}
    return {
        "required": True,
        "content": {
            "application/json": {"schema": ref},
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "required": ["request"],
                    "properties": {
                        "request": {
                            "type": "string",
                            "description": "the JSON request (GraspRequest) without `points`",
                        },
                        "cloud": {
                            "type": "array",
                            "items": {"type": "string", "format": "binary"},
                            "description": "one file per cloud, in order: *.npy (N×3 float), *.ply or *.pcd",
                        },
                        "depth": {
                            "type": "array",
                            "items": {"type": "string", "format": "binary"},
                            "description": "a depth image (16-bit PNG, *.npy) for a cloud given by `intrinsics`",
                        },
                        "pointcloud2": {
                            "type": "array",
                            "items": {"type": "string", "format": "binary"},
                            "description": "the `data` bytes of a cloud given by its `pointcloud2` layout",
                        },
                    },
                    # the service refuses other parts (422 naming them)
                    "additionalProperties": False,
                    "description": "one file part per entry of request.clouds, in order: `cloud`, "
                    "`depth` or `pointcloud2` as the entry says",
                },
                "encoding": {"request": {"contentType": "application/json"}},
            },
            "application/msgpack": {
                "schema": ref,
                "x-description": "the JSON structure in msgpack; `points.data` may be raw bytes",
            },
        },
    }


@dataclass(frozen=True)
class Link:
    """An OpenAPI link: a value in one operation's 200 response that another operation takes.

    Operations are named by ``(method, path)`` and their ``operationId`` is looked up in the
    generated schema, so a link always names an operation that exists under its current id;
    a link whose source or target is not served (the recent-requests routes with the UI off)
    is left out rather than left dangling."""

    source: tuple[str, str]
    name: str
    target: tuple[str, str]
    parameters: dict[str, str]
    description: str


_REPORT = ("post", "/grasps/{request_id}/outcomes")
_READ = ("get", "/grasps/{request_id}/outcomes")
_RECENT_ONE = ("get", "/requests/recent/{request_id}")
_BY_OUTCOME_ID = {"request_id": "$response.body#/outcome_id"}

LINKS: tuple[Link, ...] = (
    Link(
        ("post", "/grasps"),
        "ReportOutcomes",
        _REPORT,
        _BY_OUTCOME_ID,
        "report what happened when these grasps were executed (`outcome_id` is null when storage is off)",
    ),
    Link(
        ("post", "/grasps"),
        "ReadOutcomes",
        _READ,
        _BY_OUTCOME_ID,
        "what was served and reported for this response",
    ),
    Link(
        ("post", "/grasps"),
        "RecentRequest",
        _RECENT_ONE,
        {"request_id": "$response.body#/request_id"},
        "this response with its display cloud, as the web page shows it",
    ),
    Link(
        _REPORT,
        "ReadOutcomes",
        _READ,
        {"request_id": "$response.body#/request_id"},
        "the request's outcomes, this report included",
    ),
    Link(
        _READ,
        "ReportOutcomes",
        _REPORT,
        {"request_id": "$request.path.request_id"},
        "report outcomes of the grasps not reported yet",
    ),
    Link(
        ("get", "/requests/recent"),
        "RecentRequest",
        _RECENT_ONE,
        {"request_id": "$response.body#/requests/0/request_id"},
        "the newest request with its display cloud",
    ),
    Link(_RECENT_ONE, "ReportOutcomes", _REPORT, _BY_OUTCOME_ID, "report outcomes for this request"),
    Link(_RECENT_ONE, "ReadOutcomes", _READ, _BY_OUTCOME_ID, "the outcomes reported for this request"),
)


def add_links(app: FastAPI, links: tuple[Link, ...] = LINKS) -> None:
    """Make ``app.openapi()`` carry ``links`` on the 200 responses: a reader (and a stateful
    fuzzer such as schemathesis) sees which response value feeds which route."""
    build = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema:
            return app.openapi_schema
        schema = build()
        paths = schema.get("paths", {})
        for link in links:
            source = paths.get(link.source[1], {}).get(link.source[0])
            target = paths.get(link.target[1], {}).get(link.target[0])
            if source is None or target is None:
                continue
            ok = source.setdefault("responses", {}).setdefault("200", {"description": "Successful Response"})
            ok.setdefault("links", {})[link.name] = {
                "operationId": target["operationId"],
                "parameters": dict(link.parameters),
                "description": link.description,
            }
        app.openapi_schema = schema
        return schema

    app.openapi = openapi  # type: ignore[method-assign]
