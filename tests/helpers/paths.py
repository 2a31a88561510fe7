"""Where things are: the repository's root, the committed fixture shard, the bench scripts."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURE_SHARD = ROOT / "tests" / "fixtures" / "shard-fixture.npz"
FIXTURE_GRIPPER = "robotiq_3f"  # the hand the fixture shard was simulated with (spec v2)
BENCH = ROOT / "bench"


def load_bench_script(name: str) -> ModuleType:
    """``bench/NAME.py`` as a module (bench/ is scripts, not a package); the script imports
    ``bench/_machine.py`` as a sibling, so bench/ is on the path while it loads."""
    with pytest.MonkeyPatch.context() as mp:
        mp.syspath_prepend(str(BENCH))
        spec = importlib.util.spec_from_file_location(name, BENCH / f"{name}.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    return module


__all__ = ["BENCH", "FIXTURE_SHARD", "ROOT", "load_bench_script"]
