"""Initial schema: served requests, the grasps they returned (with crops), outcomes.

Revision ID: 0001
Revises:
Create Date: 2027-01-05
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "served_requests",
        sa.Column("id", sa.String(32), primary_key=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("model_name", sa.String(128), nullable=False),
        sa.Column("model_version", sa.String(64), nullable=False),
        sa.Column("model_hash", sa.String(64), nullable=False),
        sa.Column("gripper_name", sa.String(64), nullable=False),
        sa.Column("gripper_hash", sa.String(64), nullable=False),
        sa.Column("type_names", sa.JSON, nullable=False),
        sa.Column("options", sa.JSON, nullable=False),
        sa.Column("n_grasps", sa.Integer, nullable=False),
    )
    op.create_table(
        "served_grasps",
        sa.Column(
            "request_id",
            sa.String(32),
            sa.ForeignKey("served_requests.id", ondelete="CASCADE"),
            primary_key=True,
        ),
        sa.Column("grasp_id", sa.Integer, primary_key=True),
        sa.Column("type", sa.String(64), nullable=False),
        sa.Column("type_index", sa.Integer, nullable=False),
        sa.Column("probability", sa.Float, nullable=False),
        sa.Column("probabilities", sa.JSON, nullable=False),
        sa.Column("pose", sa.JSON, nullable=False),
        sa.Column("crop", sa.LargeBinary, nullable=True),
        sa.Column("crop_points", sa.Integer, nullable=False),
    )
    op.create_table(
        "outcomes",
        sa.Column("request_id", sa.String(32), primary_key=True),
        sa.Column("grasp_id", sa.Integer, primary_key=True),
        sa.Column("success", sa.Boolean, nullable=False),
        sa.Column("cause", sa.String(16), nullable=True),
        sa.Column("note", sa.String(1000), nullable=True),
        sa.Column("reported_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["request_id", "grasp_id"],
            ["served_grasps.request_id", "served_grasps.grasp_id"],
            ondelete="CASCADE",
        ),
    )


def downgrade() -> None:
    op.drop_table("outcomes")
    op.drop_table("served_grasps")
    op.drop_table("served_requests")
