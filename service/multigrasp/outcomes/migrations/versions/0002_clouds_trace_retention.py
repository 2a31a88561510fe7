"""Optional full clouds (MULTIGRASP_STORE_CLOUDS), the request's trace id, and the indexes
retention and the time-windowed summary scan by.

Revision ID: 0002
Revises: 0001
Create Date: 2027-01-05
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("served_requests") as batch:
        batch.add_column(sa.Column("trace_id", sa.String(64), nullable=True))
    op.create_index("ix_served_requests_created_at", "served_requests", ["created_at"])
    op.create_index("ix_outcomes_reported_at", "outcomes", ["reported_at"])
    op.create_table(
        "served_clouds",
        sa.Column(
            "request_id",
            sa.String(32),
            sa.ForeignKey("served_requests.id", ondelete="CASCADE"),
            primary_key=True,
        ),
        sa.Column("format", sa.String(16), nullable=False),
        sa.Column("n_points", sa.Integer, nullable=False),
        sa.Column("data", sa.LargeBinary, nullable=False),
    )


def downgrade() -> None:
    op.drop_table("served_clouds")
    op.drop_index("ix_outcomes_reported_at", "outcomes")
    op.drop_index("ix_served_requests_created_at", "served_requests")
    with op.batch_alter_table("served_requests") as batch:
        batch.drop_column("trace_id")
