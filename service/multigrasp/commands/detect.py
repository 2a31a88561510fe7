"""``multigrasp detect SCENE``: send a scene to a running service, save its grasps (and a plot).

Why through HTTP and not in-process: this is the robot's view of the service — the same
client SDK, encoding, retries and errors a cell controller gets — so it doubles as a smoke
test of a deployment (``--url`` of the container). ``multigrasp propose`` is the in-process,
model-free counterpart.

SCENE: ``.npz`` with ``points_0, camera_pose_0, points_1, …`` (camera-frame clouds + 4×4
camera→world poses, like the bundled example), or one ``.ply`` / ``.pcd`` / ``.npy`` cloud
with ``--camera-pose`` (default: the PCD's VIEWPOINT, else identity — the cloud is then
already in the world frame), or a depth image — a 16-bit ``.png`` (millimetres) or an H×W
``.npy`` — with ``--intrinsics`` (fx fy cx cy, the 9 numbers of CameraInfo K, or a JSON file
holding either) and optionally ``--depth-scale`` and ``--camera-pose`` (default: none, the
camera frame). ``--table none`` says there is no table (a segmented object).
``--segments`` turns on object-aware candidates; ``--failed FILE`` sends recent failed grasps
(a JSON list of ``{"pose", "type"}``, e.g. entries of an earlier ``grasps.json``'s ``grasps``,
or such a file itself) so the service down-weights them (``multigrasp.history``).

The list is distinct poses by default (each with its pose's other feasible types);
``--per-type`` asks for every (pose, type) pair. ``--approach DX DY DZ DEG`` keeps only
approaches within DEG of a world direction (``0 0 -1 30``: top-down), ``--tool-frame`` gives the
robot's TCP in the palm frame so the table prints (and the JSON holds) the TCP pose to command.
``--plot`` frames the grasps and the points around them, not the stray points of a real frame.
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
        "scene",
        type=Path,
        help="scene file: .npz (points_i + camera_pose_i), .ply, .pcd or .npy; or a depth image .png / .npy "
        "with --intrinsics",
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
    parser.add_argument(
        "--intrinsics",
        nargs="+",
        metavar="V",
        help="the scene is a depth image (.png, or an H×W .npy) with these pinhole intrinsics: fx fy cx cy, "
        "the 9 numbers of CameraInfo K, or a JSON file ({fx, fy, cx, cy, width, height} or {K})",
    )
    parser.add_argument(
        "--depth-scale",
        type=float,
        help="metres per depth unit (default 0.001 for 16-bit images, 1 for float)",
    )
    parser.add_argument("--k", type=int, default=None, help="num_candidates (server default 400)")
    parser.add_argument(
        "--max-scored",
        type=int,
        default=None,
        help="scoring budget: at most this many candidate crops scored per round, a spread of the feasible "
        "ones (server default 64; 0: every feasible candidate)",
    )
    parser.add_argument("--top-k", type=int, default=10)
    parser.add_argument("--types", nargs="+", help="grasp types to consider (default all)")
    parser.add_argument(
        "--table",
        default="auto",
        help="'auto' (RANSAC, kept only if it looks like a table), 'none' (no table: keep every point), "
        "or a,b,c,d of a·x+b·y+c·z+d=0",
    )
    parser.add_argument(
        "--workspace", type=float, nargs=6, metavar=("XMIN", "YMIN", "ZMIN", "XMAX", "YMAX", "ZMAX")
    )
    parser.add_argument(
        "--target", type=float, nargs=6, metavar=("XMIN", "YMIN", "ZMIN", "XMAX", "YMAX", "ZMAX")
    )
    parser.add_argument(
        "--segments",
        action="store_true",
        help="object-aware candidates: reject grasps whose closing volume holds two objects",
    )
    parser.add_argument(
        "--failed",
        type=Path,
        metavar="FILE",
        help="JSON of recent failed grasps: a list of {pose, type} (as in a response's grasps), "
        '{"failures": [...]}, or a response whose grasps all failed',
    )
    parser.add_argument(
        "--per-type",
        action="store_true",
        help="every feasible (pose, type) pair, the paper's list (default: distinct poses, best type each)",
    )
    parser.add_argument(
        "--distinct",
        type=float,
        nargs=2,
        metavar=("RADIUS_M", "ANGLE_DEG"),
        help="two poses are the same grasp within this contact-point distance and frame angle "
        "(server default 0.02 20)",
    )
    parser.add_argument(
        "--approach",
        type=float,
        nargs=4,
        metavar=("DX", "DY", "DZ", "DEG"),
        help="only approaches within DEG of the world direction (DX, DY, DZ); 0 0 -1 30 = top-down",
    )
    parser.add_argument(
        "--tool-frame",
        type=float,
        nargs="+",
        metavar="V",
        help="the robot's TCP in the palm frame: x y z qx qy qz qw, or 16 numbers of a row-major 4×4",
    )
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=60.0)


def read_intrinsics(values: list[str]) -> dict:
    """``--intrinsics``: 4 numbers (fx fy cx cy), 9 (K, row-major) or a JSON file."""
    from multigrasp.errors import InputError

    if len(values) == 1 and not _is_number(values[0]):
        path = Path(values[0])
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(f"cannot read {path} as JSON ({exc})", "--intrinsics") from None
        if not isinstance(data, dict):
            raise InputError("the JSON file must hold {fx, fy, cx, cy, width, height} or {K}", "--intrinsics")
        return data
    if not all(_is_number(v) for v in values):
        raise InputError("give numbers (fx fy cx cy, or the 9 of K) or one JSON file", "--intrinsics")
    nums = [float(v) for v in values]
    if len(nums) == 4:
        return dict(zip(("fx", "fy", "cx", "cy"), nums))
    if len(nums) == 9:
        return {"K": nums}
    raise InputError(f"{len(nums)} numbers; give 4 (fx fy cx cy) or 9 (CameraInfo K)", "--intrinsics")


def read_failures(path: Path) -> list[dict]:
    """``--failed FILE`` → ``[{"pose", "type"}, …]`` for the SDK's ``failed_grasps`` (a
    response grasp's ``pose`` dict is taken as its position + quaternion)."""
    from multigrasp.errors import InputError

    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read {path} as JSON ({exc})", "--failed") from None
    if isinstance(data, dict):
        data = data.get("failures", data.get("grasps"))
    if not isinstance(data, list) or not all(
        isinstance(f, dict) and {"pose", "type"} <= set(f) for f in data
    ):
        raise InputError(
            f'{path}: give a JSON list of {{pose, type}} (or {{"failures": [...]}}, or a response)',
            "--failed",
        )
    return [{"pose": f["pose"], "type": f["type"]} for f in data]


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_depth_scene(
    path: Path, intrinsics: list[str] | None, depth_scale: float | None, camera_pose: list[float] | None
):
    """A depth image file → ([DepthImage], poses or None): sent as the file's own bytes, the
    intrinsics checked here (by the core's parser) so a typo fails before the upload."""
    from multigrasp_client import DepthImage

    from multigrasp.depth import check_size, parse_intrinsics, read_depth_bytes
    from multigrasp.errors import InputError

    if intrinsics is None:
        raise InputError(
            f"{path} is a depth image: give --intrinsics (fx fy cx cy, or CameraInfo K)", "--intrinsics"
        )
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise InputError(f"cannot be read ({exc.strerror})", str(path)) from None
    intr = read_intrinsics(intrinsics)
    image = read_depth_bytes(data, str(path))
    check_size(image.shape, parse_intrinsics(intr, "--intrinsics"), "--intrinsics")
    poses = None if camera_pose is None else [_pose(camera_pose)]
    return [DepthImage(data, intr, depth_scale)], poses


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
    """``--table``: 'auto', 'none' (no table: JSON null, not the server's default) or a,b,c,d."""
    if text.lower() in ("auto", "none", "null", ""):
        return "none" if text.lower() in ("none", "null", "") else "auto"
    try:
        parts = [float(v) for v in text.split(",")]
    except ValueError:
        parts = []
    if len(parts) != 4:
        raise SystemExit("--table takes 'auto', 'none' or a,b,c,d")
    return parts


def main(args: argparse.Namespace) -> int:
    from multigrasp_client import GraspClient, GraspServiceError

    from multigrasp.errors import InputError

    is_depth = args.scene.suffix.lower() == ".png" or (
        args.scene.suffix.lower() == ".npy" and args.intrinsics is not None
    )
    try:
        if is_depth:
            clouds, poses = read_depth_scene(args.scene, args.intrinsics, args.depth_scale, args.camera_pose)
        else:
            if args.intrinsics is not None:
                raise InputError("--intrinsics go with a depth image (.png, or an H×W .npy)", "--intrinsics")
            clouds, poses = read_scene(args.scene, args.camera_pose)
        failed = read_failures(args.failed) if args.failed is not None else None
    except (InputError, OSError) as exc:
        print(f"multigrasp detect: {exc}", file=sys.stderr)
        return 2
    options = {
        "top_k": args.top_k,
        "seed": args.seed,
        "num_candidates": args.k,
        "max_scored": args.max_scored,
        "grasp_types": args.types,
        "table": _table(args.table),
        "workspace": None if args.workspace is None else (args.workspace[:3], args.workspace[3:]),
        "target_box": None if args.target is None else (args.target[:3], args.target[3:]),
        "segments": True if args.segments else None,
        "failed_grasps": failed,
        **_ranking_options(args),
    }
    try:
        with GraspClient(args.url, api_key=args.api_key, timeout=args.timeout) as client:
            result = client.detect(clouds, poses, **options)
    except GraspServiceError as exc:
        print(f"multigrasp detect: {exc}", file=sys.stderr)
        return 1
    except ValueError as exc:  # the SDK could not encode an option (e.g. a --failed entry's pose)
        print(f"multigrasp detect: {exc}", file=sys.stderr)
        return 2
    args.out.write_text(json.dumps(result.raw, indent=1))
    print(
        f"{len(result)} grasps from {args.url} (request {result.request_id}, {result.timings_ms['total']:.0f} ms) -> {args.out}"
    )
    for w in result.warnings:
        print(f"warning [{w.get('code')}]: {w.get('message')}", file=sys.stderr)
    _print_table(result, tool=args.tool_frame is not None)
    if args.plot is not None:
        _plot(clouds, poses, result, args.plot)
        print(f"plot -> {args.plot}")
    return 0


def _ranking_options(args: argparse.Namespace) -> dict:
    """``--per-type``, ``--distinct``, ``--approach`` and ``--tool-frame`` as SDK options."""
    out: dict = {"ranking": "per_type" if args.per_type else None}
    if args.distinct is not None:
        out["distinct_radius"], out["distinct_angle_deg"] = args.distinct
    if args.approach is not None:
        out["approach"] = (args.approach[:3], args.approach[3])
    if args.tool_frame is not None:
        if len(args.tool_frame) not in (7, 16):
            raise SystemExit("--tool-frame takes 7 numbers (x y z qx qy qz qw) or 16 (a 4×4 row-major)")
        tf = np.asarray(args.tool_frame)
        out["tool_frame"] = tf.reshape(4, 4) if len(tf) == 16 else (tf[:3], tf[3:])
    return out


def _print_table(result, tool: bool) -> None:
    """One line per grasp: type, probability, palm (or TCP) position, the pose's other feasible types."""
    where = "TCP position (m)" if tool else "palm position (m)"
    print(f"{'#':>3} {'type':<16} {'p':>6}   {where:<22} also feasible")
    for g in result:
        x, y, z = g.tool_matrix[:3, 3] if tool and g.tool_matrix is not None else g.position
        also = ", ".join(f"{t} {p:.2f}" for t, p in g.alternatives())
        print(f"{g.id:>3} {g.type:<16} {g.probability:6.3f}   {x:+.3f} {y:+.3f} {z:+.3f}   {also}")


def _plot(clouds: list, poses: list[np.ndarray] | None, result, path: Path) -> None:
    from multigrasp_client import DepthImage

    from multigrasp.depth import backproject
    from multigrasp.gripper import load_gripper
    from multigrasp.plot import plot_grasps

    clouds = [
        backproject(c.file()[1], c.intrinsics, c.depth_scale) if isinstance(c, DepthImage) else c
        for c in clouds
    ]
    clouds = [c[np.isfinite(c).all(axis=1)] for c in clouds]
    poses = poses or [np.eye(4)] * len(clouds)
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
