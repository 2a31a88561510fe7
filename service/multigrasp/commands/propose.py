"""``multigrasp propose SCENE``: stages 1–5 of the pipeline on a scene file, no network.

Writes every candidate with its feasibility per grasp type (and why not), the per-stage
counts and timings, and with ``--plot`` a PNG of the feasible candidates' grippers.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from multigrasp.gripper import DEFAULT_GRIPPER


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "scene", type=Path, help="scene file: .npz (points_0.., camera_pose_0..), .ply, .pcd, .npy"
    )
    parser.add_argument(
        "--camera-pose",
        action="append",
        type=float,
        nargs="+",
        metavar="V",
        help="camera→world pose of a cloud: 7 numbers x y z qx qy qz qw or 16 (4×4 row-major); "
        "repeat once per cloud; overrides poses in the file",
    )
    parser.add_argument("--k", type=int, default=400, help="number of candidates (default 400)")
    parser.add_argument("--out", type=Path, default=Path("candidates.json"), help="output JSON")
    parser.add_argument("--plot", type=Path, help="also draw the feasible candidates to this PNG")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--table", default="auto", help="'auto' (RANSAC), 'none', or a,b,c,d of a·x+b·y+c·z+d=0"
    )
    parser.add_argument("--workspace", type=float, nargs=6, metavar=("X0", "Y0", "Z0", "X1", "Y1", "Z1"))
    parser.add_argument(
        "--target",
        type=float,
        nargs=6,
        metavar=("X0", "Y0", "Z0", "X1", "Y1", "Z1"),
        help="sample candidates only inside this box",
    )
    parser.add_argument("--types", nargs="+", help="grasp types allowed (default: all)")
    parser.add_argument("--voxel", type=float, default=0.003, help="voxel size in metres")
    parser.add_argument("--gripper", default=DEFAULT_GRIPPER, help="gripper spec name or .toml path")
    parser.add_argument(
        "--obstacles",
        type=Path,
        metavar="JSON",
        help="static obstacles the hand must miss: a JSON list of {type: box, center, half_extents, "
        "quaternion} / {type: mesh, vertices, faces}",
    )


def _table(text: str):
    if text.lower() in ("none", ""):
        return None
    if text == "auto":
        return "auto"
    from multigrasp.errors import InputError

    try:
        parts = [float(v) for v in text.split(",")]
    except ValueError:
        parts = []
    if len(parts) != 4:
        raise InputError("give 'auto', 'none' or four numbers a,b,c,d", "--table")
    return parts


def _poses(values, n_clouds, file_poses):
    import numpy as np

    from multigrasp.cloud import as_pose
    from multigrasp.errors import InputError

    if not values:
        return file_poses
    if len(values) != n_clouds:
        raise InputError(
            f"{len(values)} --camera-pose for {n_clouds} clouds in the file; give one per cloud",
            "--camera-pose",
        )
    out = []
    for i, v in enumerate(values):
        if len(v) == 16:
            out.append(as_pose(np.asarray(v).reshape(4, 4), f"--camera-pose[{i}]"))
        elif len(v) == 7:
            out.append(as_pose(np.asarray(v), f"--camera-pose[{i}]"))
        else:
            raise InputError(
                "takes 7 numbers (x y z qx qy qz qw) or 16 (4×4 row-major)", f"--camera-pose[{i}]"
            )
    return out


def main(args: argparse.Namespace) -> int:
    import numpy as np
    from scipy.spatial.transform import Rotation

    from multigrasp.cloud_io import load_scene
    from multigrasp.detect import DetectOptions, propose
    from multigrasp.errors import InputError
    from multigrasp.gripper import load_gripper

    try:
        spec = load_gripper(args.gripper)
        clouds, file_poses = load_scene(args.scene)
        poses = _poses(args.camera_pose, len(clouds), file_poses)
        obstacles = None
        if args.obstacles is not None:
            try:
                obstacles = json.loads(args.obstacles.read_text())
            except (OSError, ValueError) as exc:
                raise InputError(f"cannot read obstacles JSON ({exc})", "--obstacles") from None
        options = DetectOptions(
            num_candidates=args.k,
            seed=args.seed,
            table=_table(args.table),
            voxel_size=args.voxel,
            workspace=None if args.workspace is None else np.reshape(args.workspace, (2, 3)),
            target_box=None if args.target is None else np.reshape(args.target, (2, 3)),
            grasp_types=args.types,
            max_retries=0,
            obstacles=obstacles,
        )
        from multigrasp.detect import warm_up

        startup_s = warm_up(spec)  # load the compiled kernels first, so the timings are the steady state
        prop = propose(clouds, poses, options, spec)
    except InputError as exc:
        print(f"multigrasp propose: error: {exc}", file=sys.stderr)
        return 2

    names = spec.type_names
    feas = prop.feasibility
    cands = prop.candidates
    placed = prop.placement
    rows = []
    for i in range(len(cands)):
        r = cands.rotations[i]
        reasons = {}
        for t, name in enumerate(names):
            why = []
            if placed is not None and not placed.types[i, t]:
                # no depth clears the table/obstacles, or this type sits on another row
                moved = np.isfinite(placed.backoff[placed.source[i], t])
                why.append("placed_on_another_row" if moved else "no_placement")
            if feas.cloud_collision[i, t]:
                why.append("cloud_collision")
            if not feas.enough_points[i, t]:
                why.append("too_few_points_between_fingers")
            if not feas.approach_ok[i]:
                why.append("approach_from_below_table")
            if feas.scene_at_palm[i, t] or feas.scene_on_approach[i, t]:
                why.append("scene_collision")
            if not prop.mask[i, t] and not why:
                why.append("type_not_requested")
            reasons[name] = why
        rows.append(
            {
                "index": i,
                "candidate": int(placed.source[i]) if placed is not None else i,
                "backoff": float(cands.backoff[i]) if cands.backoff is not None else 0.0,
                "position": cands.positions[i].tolist(),
                "rotation": r.tolist(),
                "quaternion": Rotation.from_matrix(r).as_quat().tolist(),
                "approach": r[:, 2].tolist(),
                "closing": r[:, 0].tolist(),
                "feasible": {n: bool(prop.mask[i, t]) for t, n in enumerate(names)},
                "points_between_fingers": {n: int(feas.points_between[i, t]) for t, n in enumerate(names)},
                "infeasible_because": {n: w for n, w in reasons.items() if w},
            }
        )
    doc = {
        "scene": str(args.scene),
        "gripper": {"name": spec.name, "hash": spec.hash, "types": names},
        "table_plane": None if prop.scene.table_plane is None else prop.scene.table_plane.tolist(),
        "counts": prop.counts,
        "timings_ms": {k: round(float(v), 3) for k, v in prop.timings.items()},
        "candidates": rows,
    }
    args.out.write_text(json.dumps(doc, indent=1))
    c = prop.counts
    print(
        f"{c['points_in']} points -> {c['after_voxel']} after workspace/table/voxel; "
        f"{c.get('candidates', 0)} candidates, {c.get('feasible_candidates', 0)} with a feasible type; "
        f"{c.get('after_scene', 0)} feasible (candidate, type) pairs of {c.get('generated', 0)} "
        f"in {prop.timings['proposal_ms']:.0f} ms (+ {startup_s:.1f} s start-up) -> {args.out}"
    )
    if args.plot is not None:
        from multigrasp.plot import plot_grasps

        plot_grasps(
            prop.scene.points,
            cands,
            spec,
            args.plot,
            title=f"{args.scene.name}: feasible candidates",
            mask=prop.mask,
        )
        print(f"plot -> {args.plot}")
    return 0
