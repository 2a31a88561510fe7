"""Helpers the tests import (``from helpers.server import start_server``); the fixtures and
pytest hooks stay in ``tests/conftest.py``, which imports from here.

* :mod:`helpers.paths` — the repository's root and the committed fixture shard;
* :mod:`helpers.server` — live ``multigrasp serve`` processes, requests held in admission;
* :mod:`helpers.scenes` — the small tabletop scene and small ray-cast views (the analytic
  scenes themselves are :mod:`multigrasp.testing.scenes`, shared with ``bench/``);
* :mod:`helpers.postgres` — a throw-away PostgreSQL server.

``tests/`` is on ``sys.path`` through pytest (``pythonpath`` in pyproject.toml), so this
package imports as ``helpers``.
"""
