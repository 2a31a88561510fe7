"""The real service with two injected faults, for tests/service/test_faults.py (run as a script).

Why injection: the faults that matter — a bug that raises inside one request's pipeline, a
model call that blows up — cannot be provoked by any correct request to a correct service,
yet the service must survive them. Everything else is the product: the real app, real
uvicorn, real model, real micro-batcher; only two functions are wrapped:

* ``Engine.detect`` raises ``RuntimeError`` when the request id starts with ``fault-raise``
  (``MemoryError`` for ``fault-memory``), i.e. a bug inside one request's thread, and sleeps
  ``MG_FAULT_SLOW_S`` for ``fault-slow`` (a request far over its time budget);
* the batcher's model call raises when its batch holds a job whose request id starts with
  ``fault-model``, i.e. the model failing on one request's crops.

The port comes from ``MULTIGRASP_PORT``, like the container's entrypoint.
"""

from __future__ import annotations

import logging
import os
import time

import uvicorn
from multigrasp.service import batching, engine
from multigrasp.service.logging import log_config

_detect = engine.Engine.detect
_init = batching.MicroBatcher.__init__
_score_jobs = batching.MicroBatcher._score_jobs


def detect(self, request, arrays, request_id=None, record=True):
    rid = request_id or ""
    if rid.startswith("fault-raise"):
        raise RuntimeError("injected fault: a bug inside this request's pipeline")
    if rid.startswith("fault-memory"):
        raise MemoryError("injected fault: this request ran out of memory")
    if rid.startswith("fault-slow"):  # a computation that takes far longer than its budget
        logging.getLogger("multigrasp.faulty").warning("fault-slow: holding a slot")  # tests wait for it
        time.sleep(float(os.environ.get("MG_FAULT_SLOW_S", "12")))
    return _detect(self, request, arrays, request_id=request_id, record=record)


def init(self, score, *args, **kwargs):
    """The real batcher around a model that fails on any batch holding a ``fault-model`` job."""

    def model(crops):
        if any(rid.startswith("fault-model") for rid in getattr(self, "_batch_ids", ())):
            raise RuntimeError("injected fault: the model call failed")
        return score(crops)

    _init(self, model, *args, **kwargs)


def score_jobs(self, jobs):
    """Remember whose crops are in the model call (the real method does the rest, including
    its fallback of scoring a failed batch's jobs one by one — through this wrapper again)."""
    outer = getattr(self, "_batch_ids", ())
    self._batch_ids = [job.request_id or "" for job in jobs]
    try:
        return _score_jobs(self, jobs)
    finally:
        self._batch_ids = outer


batching.MicroBatcher.__init__ = init
batching.MicroBatcher._score_jobs = score_jobs
engine.Engine.detect = detect

if __name__ == "__main__":
    uvicorn.run(
        "multigrasp.service.app:create_app",
        factory=True,
        host="127.0.0.1",
        port=int(os.environ["MULTIGRASP_PORT"]),
        log_config=log_config("info", True),
        access_log=False,
    )
