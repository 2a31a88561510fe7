"""Grasp outcomes: what the service served, what the robot reported back, and training data
made from the two (issue 20).

``store`` (SQLAlchemy Core over SQLite or PostgreSQL, Alembic migrations in ``migrations/``),
``service`` (the writer thread and the request hook), ``api`` (the HTTP endpoints),
``stats`` (calibration figures), ``examples`` (export to the trainer's format), ``plot``
(reliability diagrams). Settings: :mod:`multigrasp.outcomes.settings`.
"""
