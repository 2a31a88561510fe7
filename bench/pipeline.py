"""Per-stage time of the proposal side (cloud → GEN → filters → TF) on a two-camera
640×480 scene with k = 400: median of repeated runs, as a table and as
``bench/results/pipeline.json``.

Scenes: the headline figures are on the analytic ray-cast table scene of
``multigrasp.testing.scenes`` — two full 640×480 views (614 400 points), which is what the issue asks
to time. The simulator's ``service/multigrasp/examples/scene.npz`` (PyBullet-rendered, but
subsampled to 150 k points per view to keep the file small) is timed too when it exists,
under ``other_scenes``. The table plane is given (the service's usual case); ``--table
auto`` measures RANSAC instead.

Also measured, to justify the hand-written paths: open3d's voxel grid and normals against
ours (the kernels' numpy references live in ``tests/oracles.py`` as test oracles). The machine is shared: CPU time
(``cpu_ms``) is printed beside wall time so a busy neighbour shows up as the difference.

    .venv/bin/python bench/pipeline.py [--repeats 15] [--k 400]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
EXAMPLE = HERE.parent / "service" / "multigrasp" / "examples" / "scene.npz"

STAGES = [
    ("assembly_ms", "assembly (merge, workspace, table, voxel, neighbour grid)"),
    ("merge_crop_ms", "  transform + workspace + table (fused)"),
    ("voxel_ms", "  voxel grid 3 mm"),
    ("kdtree_ms", "  neighbour grid"),
    ("normals_ms", "normals (only where GEN needs them)"),
    ("gen_ms", "GEN incl. normals"),
    ("cloud_filters_ms", "filters: cloud collision + points between fingers"),
    ("approach_ms", "filters: approach sanity"),
    ("scene_ms", "filters: scene (table plane, analytic)"),
    ("tf_ms", "TF crop → k×1024×3 (feasible candidates)"),
    ("proposal_ms", "whole proposal"),
]


def load_scenes():
    """[(name, clouds, poses, description)], the full-resolution analytic scene first."""
    from multigrasp.testing.scenes import two_camera_scene

    clouds, poses = two_camera_scene()
    out = [
        (
            "analytic_640x480",
            clouds,
            poses,
            "multigrasp.testing.scenes analytic ray-cast (table + 6 objects), 2 × 640×480 = 614 400 points",
        )
    ]
    if EXAMPLE.exists():
        from multigrasp.cloud_io import load_scene as load

        clouds, poses = load(EXAMPLE)
        n = sum(len(c) for c in clouds)
        out.append(
            (
                "simulator_example",
                clouds,
                poses,
                f"{EXAMPLE.relative_to(HERE.parent)} (PyBullet, {len(clouds)} views, {n} points)",
            )
        )
    return out


def run(clouds, poses, options, spec, repeats):
    from multigrasp.detect import propose

    propose(clouds, poses, options, spec)  # warm-up: numba cache load, gripper grid
    rows, cpu = [], []
    for _ in range(repeats):
        c0 = time.process_time()
        prop = propose(clouds, poses, options, spec)
        cpu.append((time.process_time() - c0) * 1e3)
        rows.append(prop.timings)
    med = {k: statistics.median(r.get(k, 0.0) for r in rows) for k, _ in STAGES}
    med["proposal_best_ms"] = min(r["proposal_ms"] for r in rows)  # the least disturbed run
    return med, statistics.median(cpu), prop


def side_by_side(clouds, poses, options, spec):
    """The hand-written paths against the library / numpy alternatives on the same data."""
    import open3d as o3d
    from multigrasp import _kernels
    from multigrasp.cloud import assemble, voxel_downsample

    out = {}
    scene = assemble(clouds, poses, workspace=options.workspace, table=options.table, voxel_size=0)
    pts = scene.points

    def best(f, n=5):
        ts = []
        for _ in range(n):
            t = time.perf_counter()
            f()
            ts.append((time.perf_counter() - t) * 1e3)
        return min(ts)

    out["voxel_ours_ms (keeps camera index)"] = best(lambda: voxel_downsample(pts, 0.003, scene.camera_index))
    out["voxel_open3d_ms (no camera index)"] = best(
        lambda: o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts)).voxel_down_sample(0.003)
    )
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    out["voxel_open3d_and_trace_ms (keeps indices)"] = best(
        lambda: o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts)).voxel_down_sample_and_trace(
            0.003, lo, hi
        )
    )
    vox = assemble(clouds, poses, workspace=options.workspace, table=options.table)
    vpc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(vox.points))
    out["normals_open3d_all_points_ms (radius 1 cm)"] = best(
        lambda: vpc.estimate_normals(o3d.geometry.KDTreeSearchParamRadius(0.01)), n=3
    )
    from multigrasp.cloud import SceneCloud
    from multigrasp.filters import _cloud_filters
    from multigrasp.gen import generate

    # the cloud filters' first pass (every PROBE_STRIDE-th point) against one full scan
    cands = generate(vox, options.num_candidates, seed=options.seed)
    out[f"cloud_filters_probe_stride_{_kernels.PROBE_STRIDE}_ms"] = best(
        lambda: _cloud_filters(vox.points, cands, spec)
    )
    out["cloud_filters_single_full_scan_ms"] = best(
        lambda: _cloud_filters(vox.points, cands, spec, probe_stride=1)
    )
    # GEN's frame neighbours: the cell grid (built once, shared with the normals) vs a KD-tree
    sample = np.random.default_rng(0).choice(len(vox.points), options.num_candidates // 2, replace=False)

    def grid_query():
        s_ = SceneCloud(vox.points, vox.camera_index, vox.camera_positions, vox.table_plane, {})
        s_.neighbours(sample, 48, 0.02)

    def kdtree_query():
        s_ = SceneCloud(vox.points, vox.camera_index, vox.camera_positions, vox.table_plane, {})
        s_.kdtree.query(vox.points[sample], k=48, distance_upper_bound=0.02)

    out["gen_neighbours_grid_build_and_query_ms"] = best(grid_query)
    out["gen_neighbours_kdtree_build_and_query_ms"] = best(kdtree_query)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--k", type=int, default=400)
    parser.add_argument("--table", default="plane", choices=["plane", "auto"])
    parser.add_argument("--out", type=Path, default=HERE / "results" / "pipeline.json")
    parser.add_argument("--no-compare", action="store_true", help="skip the numpy/open3d comparisons")
    args = parser.parse_args()

    from multigrasp.detect import DetectOptions
    from multigrasp.gripper import load_gripper
    from multigrasp.testing.scenes import TABLE_PLANE, WORKSPACE

    spec = load_gripper()
    scenes = load_scenes()
    options = DetectOptions(
        num_candidates=args.k,
        table=TABLE_PLANE if args.table == "plane" else "auto",
        workspace=np.array(WORKSPACE),
        max_retries=0,
    )
    result: dict = {}
    for n_scene, (name, clouds, poses, source) in enumerate(scenes):
        med, cpu_ms, prop = run(clouds, poses, options, spec, args.repeats)
        print(f"\nscene: {source}; k = {args.k}; median of {args.repeats} runs")
        print(f"{'stage':<55} {'ms':>8}")
        for key, label in STAGES:
            print(f"{label:<55} {med[key]:8.1f}")
        print(f"{'whole proposal, best run':<55} {med['proposal_best_ms']:8.1f}")
        print(f"{'whole proposal, CPU time (all threads)':<55} {cpu_ms:8.1f}")
        c = prop.counts
        print(
            f"points {c['points_in']} → workspace {c['after_workspace']} → table {c['after_table']} → voxel "
            f"{c['after_voxel']}; pairs {c['generated']} → collision {c['after_collision']} → points "
            f"{c['after_point_count']} → approach {c['after_approach']} → scene {c['after_scene']}; "
            f"{c['cropped_candidates']} candidates cropped"
        )
        figures = {k: round(v, 2) for k, v in med.items()}
        figures.update(
            {
                "proposal_cpu_ms": round(cpu_ms, 2),
                "scene": source,
                "counts": {k: int(v) for k, v in c.items()},
            }
        )
        if n_scene == 0:
            result.update(figures)
            result.update(
                {
                    "k": args.k,
                    "repeats": args.repeats,
                    "table": args.table,
                    "machine": f"{platform.machine()}, {os.cpu_count()} CPUs, load average "
                    f"{os.getloadavg()[0]:.2f} at the end of the run",
                }
            )
            first = (clouds, poses)
        else:
            result.setdefault("other_scenes", {})[name] = figures
    clouds, poses = first
    if not args.no_compare:
        comp = side_by_side(clouds, poses, options, spec)
        result["comparisons"] = {k: (round(v, 2) if isinstance(v, float) else v) for k, v in comp.items()}
        print("hand-written vs alternatives (best of a few runs, ms):")
        for k, v in comp.items():
            print(f"  {k}: {v if isinstance(v, dict) else round(v, 1)}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"-> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
