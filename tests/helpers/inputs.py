"""Inputs as real cells send them, built independently of the readers under test: ROS
PointCloud2 bytes laid out field by field with ``struct``, and a segmented object (no table)
cut from the bundled example scene."""

from __future__ import annotations

import struct

import numpy as np

from helpers.paths import ROOT

ROS_TYPES = {7: "f", 8: "d", 2: "B", 4: "H", 6: "I", 5: "i"}


def ros_pointcloud2(
    points: np.ndarray, *, height: int = 1, big_endian: bool = False, xyz: int = 7, row_pad: int = 0
) -> tuple[dict, bytes]:
    """(layout, data) of a PointCloud2 as a driver writes it, point by point with struct:
    x, y, z (FLOAT32 or FLOAT64), 4 padding bytes, rgb (FLOAT32), intensity (UINT16), 2 padding."""
    end = ">" if big_endian else "<"
    c = ROS_TYPES[xyz]
    size = struct.calcsize(c)
    fields = [
        {"name": "x", "offset": 0, "datatype": xyz, "count": 1},
        {"name": "y", "offset": size, "datatype": xyz, "count": 1},
        {"name": "z", "offset": 2 * size, "datatype": xyz, "count": 1},
        {"name": "rgb", "offset": 3 * size + 4, "datatype": 7, "count": 1},
        {"name": "intensity", "offset": 3 * size + 8, "datatype": 4, "count": 1},
    ]
    fmt = end + c * 3 + "4x" + "f" + "H" + "2x"
    step = struct.calcsize(fmt)
    width = len(points) // height
    rows = []
    for r in range(height):
        row = b"".join(struct.pack(fmt, *map(float, p), 1.5, 7) for p in points[r * width : (r + 1) * width])
        rows.append(row + b"\xee" * row_pad)
    layout = {
        "height": height,
        "width": width,
        "fields": fields,
        "is_bigendian": big_endian,
        "point_step": step,
        "row_step": step * width + row_pad,
        "is_dense": False,
    }
    return layout, b"".join(rows)


def example_views() -> tuple[list[np.ndarray], list[np.ndarray]]:
    """The bundled example scene's two camera-frame clouds and their camera→world poses."""
    z = np.load(ROOT / "service/multigrasp/examples/scene.npz")
    return [z["points_0"], z["points_1"]], [z["camera_pose_0"], z["camera_pose_1"]]


def segmented_object(centred: bool = False) -> np.ndarray:
    """One object of the bundled scene as a segmentation gives it: camera 0's points of the
    object only (in the camera frame), no table."""
    clouds, poses = example_views()
    world = clouds[0] @ poses[0][:3, :3].T + poses[0][:3, 3]
    inside = np.all((world >= (-0.3, -0.23, 0.012)) & (world <= (-0.145, -0.08, 0.2)), axis=1)
    obj = clouds[0][inside]
    return obj - obj.mean(axis=0) if centred else obj
