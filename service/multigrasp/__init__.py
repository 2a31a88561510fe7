"""multigrasp: multi-modal grasp detection for a multi-finger gripper (Corsaro et al. 2021).

Where each stage of the paper lives (data between stages are plain arrays):

=====================  ===================================================================
stage                  module
=====================  ===================================================================
gripper (data)         :mod:`multigrasp.gripper`  — spec file → GripperSpec, frames, boxes
cloud                  :mod:`multigrasp.cloud`    — merge views, crop, table removal, normals
GEN                    :mod:`multigrasp.gen`      — k sampled points → positions k×3, rotations k×3×3
filters                :mod:`multigrasp.filters`  — collision / points-between / scene → mask k×n
TF                     :mod:`multigrasp.encode`   — crops k×N×3 in the gripper frame
EVAL                   :mod:`multigrasp.network`  — PointConv, n×2 logits → scores k×n
ranking                :mod:`multigrasp.detect`   — the whole pipeline, request → ranked grasps
=====================  ===================================================================

Around the core (they depend on it, never the other way): :mod:`multigrasp.service`
(HTTP), :mod:`multigrasp.sim` (PyBullet), :mod:`multigrasp.train` (datasets, training,
Table I), :mod:`multigrasp.cli` (verbs). The robot-side client is the separate package
``multigrasp_client``.
"""

__version__ = "0.1.0"
