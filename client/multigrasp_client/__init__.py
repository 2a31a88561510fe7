"""Robot-side client for the multigrasp grasp detection service (numpy + httpx only).

Example — two depth cameras, ask for the five best grasps::

    import numpy as np
    from multigrasp_client import GraspClient

    scene = np.load("scene.npz")                  # points_0, camera_pose_0, points_1, camera_pose_1
    clouds = [scene["points_0"], scene["points_1"]]          # N×3, metres, camera frame
    poses = [scene["camera_pose_0"], scene["camera_pose_1"]]  # 4×4 camera→world
    with GraspClient("http://127.0.0.1:8000") as client:
        result = client.detect(clouds, poses, table="auto", top_k=5, seed=0)
    for g in result:
        print(g.type, round(g.probability, 3), g.matrix[:3, 3])   # palm pose in the world frame
    # move to g.pregrasp_matrix, then straight along g.approach to g.matrix, set mode g.type, close.

A depth image with its intrinsics, a ROS PointCloud2, or a segmented object with no table::

    client.detect_depth("depth.png", {"fx": 615.0, "fy": 615.0, "cx": 320.0, "cy": 240.0}, camera_pose)
    client.detect_pointcloud2(msg, camera_pose)            # msg: sensor_msgs/PointCloud2 or a dict
    client.detect([object_points], table=NO_TABLE)         # no pose: camera frame, no table
"""

from multigrasp_client.client import NO_TABLE, AsyncGraspClient, GraspClient, build_options, encode_request
from multigrasp_client.errors import (
    ConnectionFailed,
    GraspServiceError,
    InvalidRequest,
    ServerError,
    ServiceUnavailable,
    Unauthorized,
)
from multigrasp_client.inputs import DepthImage, PointCloud2
from multigrasp_client.types import Grasp, GraspResult

__version__ = "0.1.0"

__all__ = [
    "NO_TABLE",
    "AsyncGraspClient",
    "ConnectionFailed",
    "DepthImage",
    "Grasp",
    "GraspClient",
    "GraspResult",
    "GraspServiceError",
    "InvalidRequest",
    "PointCloud2",
    "ServerError",
    "ServiceUnavailable",
    "Unauthorized",
    "build_options",
    "encode_request",
]
