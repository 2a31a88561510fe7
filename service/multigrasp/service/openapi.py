"""OpenAPI additions FastAPI cannot infer: request bodies that routes read themselves.

``POST /grasps`` and ``POST /grasps/{id}/outcomes`` read their bodies by hand (content
types, size limits), so their pydantic models are put into ``components`` here and the
routes' ``openapi_extra`` refers to them.
"""

from __future__ import annotations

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
                    "required": ["request", "cloud"],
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
                    },
                },
                "encoding": {"request": {"contentType": "application/json"}},
            },
            "application/msgpack": {
                "schema": ref,
                "x-description": "the JSON structure in msgpack; `points.data` may be raw bytes",
            },
        },
    }
