"""The ``multigrasp`` command line in a subprocess, and the scene file it reads."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from helpers.paths import ROOT


def run_cli(
    *args: str, env: Mapping[str, str] | None = None, timeout: float = 300, cwd: Path = ROOT
) -> subprocess.CompletedProcess:
    """``python -m multigrasp.cli ARGS``, its output captured as text; a non-zero exit does not
    raise. ``env``: run without the caller's ``MULTIGRASP_*`` variables, plus these (``{}``:
    none of them); None: the caller's environment as it is."""
    full = (
        None
        if env is None
        else {k: v for k, v in os.environ.items() if not k.startswith("MULTIGRASP_")} | dict(env)
    )
    return subprocess.run(
        [sys.executable, "-m", "multigrasp.cli", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=full,
        cwd=cwd,
        check=False,
    )


def save_scene(path: Path, scene: dict) -> Path:
    """``scene`` (its ``clouds`` and camera ``poses``) as the ``.npz`` that ``multigrasp detect``
    reads: ``points_0``, ``camera_pose_0``, ``points_1``, …"""
    arrays = {}
    for i, (cloud, pose) in enumerate(zip(scene["clouds"], scene["poses"], strict=True)):
        arrays[f"points_{i}"], arrays[f"camera_pose_{i}"] = cloud, pose
    np.savez(path, **arrays)
    return path
