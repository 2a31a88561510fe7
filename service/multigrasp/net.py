"""A free TCP port on 127.0.0.1, for starting a local service (``multigrasp clear-table``'s
local servers, the benchmarks', the tests').

Why bind port 0: the kernel then picks a port no socket is bound to; we read it back and
close the socket. A fixed port would collide whenever two runs share the machine (a test
session, a benchmark, another developer's server).

Why the race is acceptable: the port is free when this socket closes, not when the caller's
server binds it, so another process can take it in between. That is rare, and it never goes
unnoticed: the server fails to bind ("address already in use") and exits. Callers that must
not fail start again on a new port (the tests' ``start_server`` retries, and checks that the
process listening on the port is its own); a one-off run (a benchmark, a local clearing run)
just reports the failed start. A caller that needs a port nobody listens on *for certain*
(to see a connection refused) must keep its own socket bound instead of using this.
"""

from __future__ import annotations

import socket


def free_port() -> int:
    """A TCP port on 127.0.0.1 that was free a moment ago (see the module docstring for the race)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


__all__ = ["free_port"]
