"""Structured JSON logs: one object per line, every line of a request carrying its request id.

Why a context variable: the id is set once by the request middleware and then appears in
every log line of that request, including lines written in the worker thread that runs the
pipeline (``asyncio.to_thread`` copies the context). uvicorn's own access log cannot see the
id, so it is switched off and the middleware writes one ``request`` line per request instead.

What is logged: method, path, status, duration, client address, request id, the request's
sizes and counts. Never the points, poses or the API key.
"""

from __future__ import annotations

import contextvars
import json
import logging
import time
from typing import Any

request_id_var: contextvars.ContextVar[str | None] = contextvars.ContextVar("request_id", default=None)

_STANDARD = set(vars(logging.LogRecord("", 0, "", 0, "", None, None))) | {
    "message",
    "asctime",
    "color_message",
}


class JsonFormatter(logging.Formatter):
    """``{"ts", "level", "logger", "msg", "request_id", …extra}`` per record."""

    def format(self, record: logging.LogRecord) -> str:
        out: dict[str, Any] = {
            "ts": time.strftime("%Y-%m-%dT%H:%M:%S", time.gmtime(record.created))
            + f".{int(record.msecs):03d}Z",
            "level": record.levelname.lower(),
            "logger": record.name,
            "msg": record.getMessage(),
            "pid": record.process,
        }
        rid = getattr(record, "request_id", None) or request_id_var.get()
        if rid:
            out["request_id"] = rid
        for key, value in vars(record).items():
            if key not in _STANDARD and key != "request_id" and not key.startswith("_"):
                out[key] = value
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        return json.dumps(out, default=str)


class PlainFormatter(logging.Formatter):
    """Human-readable lines for a terminal (``MULTIGRASP_LOG_JSON=false``)."""

    def format(self, record: logging.LogRecord) -> str:
        rid = getattr(record, "request_id", None) or request_id_var.get()
        base = f"{self.formatTime(record, '%H:%M:%S')} {record.levelname:<7} {record.name}: {record.getMessage()}"
        extra = {k: v for k, v in vars(record).items() if k not in _STANDARD and not k.startswith("_")}
        extra.pop("request_id", None)
        tail = " ".join(f"{k}={v}" for k, v in extra.items())
        return f"{base}{' [' + rid + ']' if rid else ''}{' ' + tail if tail else ''}"


def log_config(level: str = "info", json_logs: bool = True) -> dict[str, Any]:
    """A ``logging.config.dictConfig`` dict for our loggers and uvicorn's (also given to
    ``uvicorn.run(log_config=…)`` so its worker processes log the same way)."""
    formatter = "json" if json_logs else "plain"
    lvl = level.upper()
    return {
        "version": 1,
        "disable_existing_loggers": False,
        "formatters": {
            "json": {"()": "multigrasp.service.logging.JsonFormatter"},
            "plain": {"()": "multigrasp.service.logging.PlainFormatter"},
        },
        "handlers": {
            "stderr": {"class": "logging.StreamHandler", "formatter": formatter, "stream": "ext://sys.stderr"}
        },
        "loggers": {
            "multigrasp": {"handlers": ["stderr"], "level": lvl, "propagate": False},
            "uvicorn": {"handlers": ["stderr"], "level": lvl, "propagate": False},
            "uvicorn.error": {"level": lvl},
            "uvicorn.access": {"handlers": [], "level": "WARNING", "propagate": False},
        },
    }


def configure(level: str = "info", json_logs: bool = True) -> None:
    import logging.config

    logging.config.dictConfig(log_config(level, json_logs))
