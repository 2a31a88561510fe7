"""The outcome store's tables (SQLAlchemy Core), as of the newest migration.

``served_requests`` (one row per answered ``POST /grasps``), ``served_grasps`` (one row per
grasp returned, with the network input crop), ``outcomes`` (at most one per served grasp),
``served_clouds`` (the request's clouds, only with ``MULTIGRASP_STORE_CLOUDS``). The
migrations in ``migrations/versions`` create exactly these; a test checks the two agree.
"""

from __future__ import annotations

import sqlalchemy as sa

metadata = sa.MetaData()

served_requests = sa.Table(
    "served_requests",
    metadata,
    sa.Column("id", sa.String(32), primary_key=True, comment="UUID4 hex: the response's outcome_id"),
    sa.Column("created_at", sa.DateTime(timezone=True), nullable=False, index=True),
    sa.Column(
        "trace_id", sa.String(64), nullable=True, comment="the X-Request-ID the request was logged under"
    ),
    sa.Column("model_name", sa.String(128), nullable=False),
    sa.Column("model_version", sa.String(64), nullable=False),
    sa.Column("model_hash", sa.String(64), nullable=False, comment="sha256 of the model file"),
    sa.Column("gripper_name", sa.String(64), nullable=False),
    sa.Column("gripper_hash", sa.String(64), nullable=False),
    sa.Column("type_names", sa.JSON, nullable=False, comment="the gripper's grasp types, in order"),
    sa.Column("options", sa.JSON, nullable=False, comment="the request without its points"),
    sa.Column("n_grasps", sa.Integer, nullable=False),
)

served_grasps = sa.Table(
    "served_grasps",
    metadata,
    sa.Column(
        "request_id", sa.String(32), sa.ForeignKey("served_requests.id", ondelete="CASCADE"), primary_key=True
    ),
    sa.Column("grasp_id", sa.Integer, primary_key=True, comment="the grasp's rank in the response"),
    sa.Column("type", sa.String(64), nullable=False),
    sa.Column("type_index", sa.Integer, nullable=False),
    sa.Column("probability", sa.Float, nullable=False),
    sa.Column("probabilities", sa.JSON, nullable=False),
    sa.Column("pose", sa.JSON, nullable=False, comment="palm/pre-grasp poses, contact point, axes"),
    sa.Column("crop", sa.LargeBinary, nullable=True, comment="N×3 float16, C order: the network input"),
    sa.Column("crop_points", sa.Integer, nullable=False),
)

outcomes = sa.Table(
    "outcomes",
    metadata,
    sa.Column("request_id", sa.String(32), primary_key=True),
    sa.Column("grasp_id", sa.Integer, primary_key=True),
    sa.Column("success", sa.Boolean, nullable=False),
    sa.Column("cause", sa.String(16), nullable=True),
    sa.Column("note", sa.String(1000), nullable=True),
    sa.Column("reported_at", sa.DateTime(timezone=True), nullable=False, index=True),
    sa.ForeignKeyConstraint(
        ["request_id", "grasp_id"], ["served_grasps.request_id", "served_grasps.grasp_id"], ondelete="CASCADE"
    ),
)

served_clouds = sa.Table(
    "served_clouds",
    metadata,
    sa.Column(
        "request_id", sa.String(32), sa.ForeignKey("served_requests.id", ondelete="CASCADE"), primary_key=True
    ),
    sa.Column("format", sa.String(16), nullable=False, comment="npz: points_i (float32), camera_pose_i"),
    sa.Column("n_points", sa.Integer, nullable=False),
    sa.Column("data", sa.LargeBinary, nullable=False),
)
