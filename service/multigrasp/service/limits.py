"""Per-request time budget: every ``POST /grasps`` is *answered* within ``request_timeout_s``.

Why answer instead of abandon: a robot cell's controller waits on the reply; a request that
silently outlives its caller's patience ties up the caller and, worse, looks like a hang. The
budget runs from the moment the request is admitted and covers the three places a request
can wait:

* reading the body (a client trickling bytes)        → 408 ``body_timeout``;
* waiting for a processing slot behind other requests → 503 ``overloaded`` + Retry-After;
* the pipeline itself (decode, detect, serialise)     → 504 ``timeout``.

A worker thread cannot be killed safely, so when the pipeline overruns, its thread finishes
in the background and the request's admission (its slot and its place in the bounded queue)
is held until it does — the overload bound keeps counting work that is really running, and a
burst of slow requests turns into 503s rather than into unbounded CPU debt.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Awaitable, Callable
from typing import Any, TypeVar

log = logging.getLogger("multigrasp.service.limits")

T = TypeVar("T")


class BudgetExceeded(Exception):
    """The request's time budget ran out; ``status``/``code``/``message`` are the answer."""

    def __init__(self, status: int, code: str, message: str):
        super().__init__(message)
        self.status, self.code, self.message = status, code, message


class Budget:
    """The time left to one request, on the event loop's clock."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        self.loop = asyncio.get_running_loop()
        self.deadline = self.loop.time() + seconds
        self.late = False  # True once the pipeline outlived the budget (its thread still runs)

    def left(self) -> float:
        return max(0.0, self.deadline - self.loop.time())

    async def wait(self, awaitable: Awaitable[T], status: int, code: str, what: str) -> T:
        """``awaitable`` if it completes within the budget, else :class:`BudgetExceeded`
        (the awaitable is cancelled: only for reads and queue waits, which cancel cleanly)."""
        try:
            return await asyncio.wait_for(awaitable, self.left())
        except TimeoutError:
            raise BudgetExceeded(
                status,
                code,
                f"{what} did not finish within the {self.seconds:g} s budget (MULTIGRASP_REQUEST_TIMEOUT_S)",
            ) from None

    async def finish(self, future: asyncio.Future[Any], on_late_done: Callable[[], None]) -> Any:
        """The worker thread's result if it comes within the budget. Otherwise answer 504 now,
        mark the request ``late`` and call ``on_late_done`` (on the loop) once the thread ends;
        its result or exception is then dropped (logged)."""
        try:
            return await asyncio.wait_for(asyncio.shield(future), self.left())
        except TimeoutError:
            pass
        self.late = True

        def done(f: asyncio.Future[Any]) -> None:
            if not f.cancelled() and f.exception() is not None:
                log.info("late request failed after its answer", extra={"error": repr(f.exception())})
            on_late_done()

        future.add_done_callback(done)
        raise BudgetExceeded(
            504,
            "timeout",
            f"detection did not finish within the {self.seconds:g} s budget (MULTIGRASP_REQUEST_TIMEOUT_S); "
            "ask for fewer candidates or retries, send fewer points, or raise the budget",
        )
