"""Where things are: the repository's root and the committed fixture shard."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FIXTURE_SHARD = ROOT / "tests" / "fixtures" / "shard-fixture.npz"

__all__ = ["FIXTURE_SHARD", "ROOT"]
