"""Grasp outcomes: what the service served, what the robot reported back, and training data
made from the two. Domain code: it imports only the core, never the service or the trainer.

``store`` (SQLAlchemy Core over SQLite or PostgreSQL, Alembic migrations in ``migrations/``),
``service`` (the writer thread, the answered-request subscriber, the reports), ``stats``
(calibration figures), ``examples`` (export to the trainer's format), ``plot`` (reliability
diagrams). Settings: :mod:`multigrasp.outcomes.settings`. The HTTP routes are the service's
(``multigrasp.service.routes.outcomes``).
"""
