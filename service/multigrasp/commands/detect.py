"""``multigrasp detect SCENE``: send a scene to a running service, save its grasps (and a plot).

Why through HTTP and not in-process: this is the robot's view of the service — the same
client SDK, encoding, retries and errors a cell controller gets — so it doubles as a smoke
test of a deployment (``--url`` of the container). ``multigrasp propose`` is the in-process,
model-free counterpart.

SCENE: ``.npz`` with ``points_0, camera_pose_0, points_1, …`` (camera-frame clouds + 4×4
camera→world poses, like the bundled example), or one ``.ply`` / ``.pcd`` / ``.npy`` cloud
with ``--camera-pose`` (default: the PCD's VIEWPOINT, else identity — the cloud is then
already in the world frame).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "scene", type=Path, help="scene file: .npz (points_i + camera_pose_i), .ply, .pcd or .npy"
    )
    parser.add_argument("--url", default=os.environ.get("MULTIGRASP_URL", "http://127.0.0.1:8000"))
    parser.add_argument(
        "--api-key", default=os.environ.get("MULTIGRASP_API_KEY"), help="or MULTIGRASP_API_KEY"
    )
    parser.add_argument(
        "--out", type=Path, default=Path("grasps.json"), help="response JSON (default grasps.json)"
    )
    parser.add_argument("--plot", type=Path, help="PNG of the cloud and the top grasps, coloured by type")
    parser.add_argument(
        "--camera-pose",
        type=float,
        nargs="+",
        metavar="V",
        help="for .ply/.pcd: x y z qx qy qz qw, or 16 numbers of a row-major 4×4 camera→world",
    )
    parser.add_argument("--k", type=int, default=None, help="num_candidates (server default 400)")
    parser.add_argument("--top-k", type=int, default=10)
    parser.add_argument("--types", nargs="+", help="grasp types to consider (default all)")
    parser.add_argument("--table", default="auto", help="'auto', 'none', or a,b,c,d of a·x+b·y+c·z+d=0")
    parser.add_argument(
        "--workspace", type=float, nargs=6, metavar=("XMIN", "YMIN", "ZMIN", "XMAX", "YMAX", "ZMAX")
    )
    parser.add_argument(
        "--target", type=float, nargs=6, metavar=("XMIN", "YMIN", "ZMIN", "XMAX", "YMAX", "ZMAX")
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=60.0)


def read_scene(path: Path, camera_pose: list[float] | None) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """(clouds in their camera frames, 4×4 camera→world poses) from a scene file
    (:func:`multigrasp.cloud_io.load_scene`); ``--camera-pose`` replaces a single cloud's pose."""
    from multigrasp.cloud_io import load_scene
    from multigrasp.errors import InputError

    clouds, poses = load_scene(path)
    if camera_pose is not None:
        if len(clouds) != 1:
            raise InputError(
                f"{path} holds {len(clouds)} clouds with their poses; drop --camera-pose", "--camera-pose"
            )
        poses = [_pose(camera_pose)]
    return clouds, poses


def _pose(values: list[float] | None) -> np.ndarray:
    from multigrasp.cloud import as_pose

    if values is None:
        return np.eye(4)
    if len(values) == 16:
        return as_pose(np.asarray(values).reshape(4, 4), "--camera-pose")
    if len(values) == 7:
        return as_pose(np.asarray(values), "--camera-pose")
    raise SystemExit("--camera-pose takes 7 numbers (x y z qx qy qz qw) or 16 (a 4×4 row-major)")


def _table(text: str):
    if text in ("auto", "none", "None", ""):
        return None if text.lower() in ("none", "") else "auto"
    parts = [float(v) for v in text.split(",")]
    if len(parts) != 4:
        raise SystemExit("--table takes 'auto', 'none' or a,b,c,d")
    return parts


def main(args: argparse.Namespace) -> int:
    from multigrasp_client import GraspClient, GraspServiceError

    from multigrasp.errors import InputError

    try:
        clouds, poses = read_scene(args.scene, args.camera_pose)
    except (InputError, OSError) as exc:
        print(f"multigrasp detect: {exc}", file=sys.stderr)
        return 2
    options = {
        "top_k": args.top_k,
        "seed": args.seed,
        "num_candidates": args.k,
        "grasp_types": args.types,
        "table": _table(args.table),
        "workspace": None if args.workspace is None else (args.workspace[:3], args.workspace[3:]),
        "target_box": None if args.target is None else (args.target[:3], args.target[3:]),
    }
    try:
        with GraspClient(args.url, api_key=args.api_key, timeout=args.timeout) as client:
            result = client.detect(clouds, poses, **options)
    except GraspServiceError as exc:
        print(f"multigrasp detect: {exc}", file=sys.stderr)
        return 1
    args.out.write_text(json.dumps(result.raw, indent=1))
    print(
        f"{len(result)} grasps from {args.url} (request {result.request_id}, {result.timings_ms['total']:.0f} ms) -> {args.out}"
    )
    print(f"{'#':>3} {'type':<16} {'p':>6}   palm position (m)")
    for g in result:
        x, y, z = g.position
        print(f"{g.id:>3} {g.type:<16} {g.probability:6.3f}   {x:+.3f} {y:+.3f} {z:+.3f}")
    if args.plot is not None:
        _plot(clouds, poses, result, args.plot)
        print(f"plot -> {args.plot}")
    return 0


def _plot(clouds: list[np.ndarray], poses: list[np.ndarray], result, path: Path) -> None:
    from multigrasp.gripper import load_gripper
    from multigrasp.plot import plot_grasps

    world = np.concatenate([c @ p[:3, :3].T + p[:3, 3] for c, p in zip(clouds, poses)])
    spec = load_gripper()
    positions = np.array([g.contact_point for g in result]).reshape(-1, 3)
    rotations = np.array([g.matrix[:3, :3] for g in result]).reshape(-1, 3, 3)
    types = np.array([g.type_index for g in result], dtype=int)
    probs = np.array([g.probability for g in result])
    plot_grasps(
        world,
        positions,
        rotations,
        types,
        spec,
        path,
        probabilities=probs,
        title=f"top {len(result)} grasps (request {result.request_id[:8]}, model {result.model_name})",
    )
