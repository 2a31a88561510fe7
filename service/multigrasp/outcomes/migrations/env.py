"""Alembic environment of the outcome store: always run on a connection the store hands in.

Why one outer transaction: SQLite's DDL is not transactional for Alembic by default, so two
service workers starting together could both read "no version" and both create tables. The
store opens the connection with ``BEGIN IMMEDIATE`` (SQLite) or takes a transaction-level
advisory lock (PostgreSQL) first, so migrations of one database run one at a time and a
failed one leaves nothing half-done.
"""

from __future__ import annotations

from alembic import context
from multigrasp.outcomes.schema import metadata

connection = context.config.attributes.get("connection")
if connection is None:
    raise RuntimeError(
        "run the outcome store's migrations through multigrasp.outcomes.store.OutcomeStore.migrate"
    )
context.configure(connection=connection, target_metadata=metadata, render_as_batch=True)
with context.begin_transaction():
    context.run_migrations()
