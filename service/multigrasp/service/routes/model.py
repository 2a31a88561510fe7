"""``GET /model``: the loaded model's card."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from multigrasp.service.auth import ApiKey
from multigrasp.service.deps import ReadyEngine
from multigrasp.service.errors import ERROR_RESPONSES

router = APIRouter(tags=["model"])


@router.get("/model", responses={401: ERROR_RESPONSES[401], 503: ERROR_RESPONSES[503]})
async def model_card(_: ApiKey, engine: ReadyEngine) -> dict[str, Any]:
    """The model card: gripper, grasp types, architecture, training data, metrics."""
    return engine.card_json()
