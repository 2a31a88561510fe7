"""A real PostgreSQL server for tests: ``initdb`` into a temporary folder, ``pg_ctl`` on a free port.

Why not a system service: CI starts nothing for us, and runs as root, which PostgreSQL
refuses to run as, so the server runs as the ``postgres`` user (``runuser``) that Debian's
``postgresql`` package creates (``scripts/install-system-deps.sh`` installs it). A developer
who is not root runs it as themselves. Trust authentication on 127.0.0.1 only; the socket
directory and the data live in the temporary folder and go with it.
"""

from __future__ import annotations

import glob
import os
import re
import shutil
import socket
import subprocess
import tempfile
import time
import uuid
from pathlib import Path

import pytest
from multigrasp.net import free_port


def pg_bindir() -> Path | None:
    """The newest PostgreSQL's bin folder (Debian: /usr/lib/postgresql/N/bin), or initdb's on PATH."""
    dirs = [Path(d) for d in glob.glob("/usr/lib/postgresql/*/bin") if (Path(d) / "initdb").is_file()]
    if dirs:
        return max(dirs, key=lambda d: int(re.sub(r"\D", "", d.parent.name) or 0))
    found = shutil.which("initdb")
    return Path(found).resolve().parent if found else None


def require_pg() -> Path:
    """The bin folder, or fail (in CI: the install script must have provided PostgreSQL) / skip."""
    bindir = pg_bindir()
    if bindir is None or (os.geteuid() == 0 and not shutil.which("runuser")):
        message = (
            "PostgreSQL server binaries not found (initdb, pg_ctl): run scripts/install-system-deps.sh, "
            "which installs Debian's postgresql package"
        )
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return bindir


class PostgresServer:
    """One throw-away cluster. ``url(db)`` for SQLAlchemy/psycopg; ``stop``/``start`` to
    simulate an outage; ``close`` stops it and removes its folder."""

    def __init__(self, bindir: Path | None = None):
        self.bindir = bindir or require_pg()
        self.root = os.geteuid() == 0
        self.dir = Path(tempfile.mkdtemp(prefix="multigrasp-pg-"))
        if self.root:
            shutil.chown(self.dir, "postgres", "postgres")
        os.chmod(self.dir, 0o700)
        self.data = self.dir / "data"
        self.port = free_port()
        self._run("initdb", "-D", str(self.data), "-U", "postgres", "--auth=trust", "-E", "UTF8", "--no-sync")
        self.start()

    def _run(self, tool: str, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
        cmd = [str(self.bindir / tool), *args]
        if self.root:
            cmd = ["runuser", "-u", "postgres", "--", *cmd]
        proc = subprocess.run(cmd, check=False, capture_output=True, text=True, timeout=timeout, cwd=self.dir)
        if proc.returncode != 0:
            raise RuntimeError(
                f"{tool} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}\n{self.log_tail()}"
            )
        return proc

    def log_tail(self) -> str:
        log = self.dir / "server.log"
        return log.read_text(errors="replace")[-3000:] if log.is_file() else ""

    def start(self) -> None:
        opts = f"-p {self.port} -k {self.dir} -c listen_addresses=127.0.0.1 -c max_connections=60"
        self._run(
            "pg_ctl",
            "-D",
            str(self.data),
            "-l",
            str(self.dir / "server.log"),
            "-w",
            "-t",
            "60",
            "-o",
            opts,
            "start",
        )
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:  # -w waits for the postmaster; make sure TCP answers too
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=1):
                    return
            except OSError:
                time.sleep(0.1)
        raise RuntimeError(f"PostgreSQL did not listen on {self.port}:\n{self.log_tail()}")

    def stop(self) -> None:
        self._run("pg_ctl", "-D", str(self.data), "-m", "fast", "-w", "-t", "60", "stop")

    def url(self, db: str = "postgres") -> str:
        return f"postgresql://postgres@127.0.0.1:{self.port}/{db}"

    def create_database(self, name: str | None = None) -> str:
        """A fresh, empty database; returns its URL."""
        import psycopg

        name = name or f"t_{uuid.uuid4().hex[:12]}"
        with psycopg.connect(self.url(), autocommit=True) as conn:
            conn.execute(f'CREATE DATABASE "{name}"')
        return self.url(name)

    def close(self) -> None:
        try:
            if (self.data / "postmaster.pid").exists():
                self.stop()
        finally:
            shutil.rmtree(self.dir, ignore_errors=True)


__all__ = ["PostgresServer", "pg_bindir", "require_pg"]
