"""Reference scenes and helpers for the tests and the benchmarks.

Shipped in the package so that ``tests/`` and ``bench/`` import them the same way
(``from multigrasp.testing.scenes import two_camera_scene``), without path tricks. They import
only numpy and multigrasp's core (what the base install holds): never pytest, the simulator
(pybullet), torch or anything else from the optional extras, at import time.
"""
