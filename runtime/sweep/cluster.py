"""The sweep's Dask cluster: checked addresses, bounded connects, a watchdog (issue 13, item 5).

* :func:`check_address` -- ``--scheduler`` must be ``SCHEME://HOST:PORT`` with a known scheme
  and a port in 1..65535 (one line otherwise);
* :func:`tls_security` -- ``tls://`` with certificates: ``--tls-ca-file``, ``--tls-cert``,
  ``--tls-key`` (checked to be readable files), else Dask's own ``distributed.comm.tls``
  configuration; :func:`plain_tcp_warning` -- a one-line warning for ``tcp://`` to a host that
  is not this machine (whoever reaches such a scheduler runs code on its workers);
* :func:`connect` -- a TCP address is first probed: a Dask scheduler sends its handshake as
  soon as a connection is accepted, so a server that says nothing (or something else)
  within the timeout is reported as "not a Dask scheduler"; the client itself is created
  in a thread joined with the same timeout, so no address hangs the sweep;
* :class:`Watchdog` -- while chunks are pending: no worker for ``worker_timeout`` seconds,
  or for ``stall_timeout`` seconds no chunk finished and none was being computed (an event,
  not a time: a loaded machine is slow, not stalled), ends the sweep with a
  :class:`ClusterError` saying what was kept and how to resume.
"""

from __future__ import annotations

import ipaddress
import os
import socket
import threading
import time
from typing import Any
from urllib.parse import urlsplit

from runtime.config import ScenarioError

__all__ = ["SCHEMES", "ClusterError", "Watchdog", "check_address", "connect", "is_loopback",
           "plain_tcp_warning", "tls_security"]

SCHEMES = ("tcp", "tls", "ws", "wss", "ucx", "inproc")


class ClusterError(RuntimeError):
    """The cluster stopped making progress (lost workers, stalled); one line."""


def check_address(address: str) -> tuple[str, str, int | None]:
    """``(scheme, host, port)`` of a scheduler address, or a one-line ScenarioError."""
    flag = f"--scheduler {address!r}"
    if "://" not in address:
        raise ScenarioError(f"{flag}: expected SCHEME://HOST:PORT, e.g. tcp://127.0.0.1:8786")
    parts = urlsplit(address)
    if parts.scheme not in SCHEMES:
        raise ScenarioError(f"{flag}: unknown scheme {parts.scheme!r} (a Dask scheduler "
                            f"speaks {', '.join(SCHEMES[:4])}; e.g. tcp://HOST:8786)")
    if parts.scheme == "inproc":
        return parts.scheme, parts.netloc, None
    try:
        port = parts.port
    except ValueError:
        port = -1
    if not parts.hostname or port is None or not 1 <= port <= 65535 or parts.path not in ("", "/"):
        raise ScenarioError(f"{flag}: expected {parts.scheme}://HOST:PORT with a port in "
                            "1..65535")
    return parts.scheme, parts.hostname, port


def is_loopback(host: str) -> bool:
    """True for this machine's own addresses by name or number (localhost, 127.0.0.0/8,
    ::1); no name is resolved (nothing is sent anywhere)."""
    host = host.strip("[]").lower()
    if host in ("localhost", "localhost.localdomain", "ip6-localhost"):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def plain_tcp_warning(address: str) -> str | None:
    """The warning for an unencrypted scheduler address off this machine (None otherwise)."""
    scheme, host, _port = check_address(address)
    if scheme != "tcp" or is_loopback(host):
        return None
    return (f"--scheduler {address}: plain tcp:// to another host is unencrypted and "
            "unauthenticated (whoever reaches the scheduler runs code on its workers); use "
            "tls:// with --tls-ca-file, --tls-cert and --tls-key (docs/sweeps.md, 'Remote "
            "clusters over TLS')")


def tls_security(address: str, ca_file: str | None, cert: str | None,
                 key: str | None) -> Any:
    """A ``distributed.Security`` for ``--tls-*`` (None: Dask's own configuration applies).

    Raises a one-line ScenarioError for a flag given with a non-tls:// address, an unreadable
    file, or a certificate without a CA (or the reverse)."""
    given = {f: v for f, v in (("--tls-ca-file", ca_file), ("--tls-cert", cert),
                               ("--tls-key", key)) if v is not None}
    if not given:
        return None
    scheme = check_address(address)[0]
    if scheme not in ("tls", "wss"):
        raise ScenarioError(f"{', '.join(given)}: only with a tls:// scheduler address (not "
                            f"{scheme}://)")
    for flag, path in given.items():
        if not os.path.isfile(path) or not os.access(path, os.R_OK):
            raise ScenarioError(f"{flag} {path}: no such readable file (a PEM certificate or "
                                "key)")
    if ca_file is None or cert is None:
        raise ScenarioError("--tls-ca-file and --tls-cert go together (the CA that signed the "
                            "scheduler's certificate, and this client's certificate)")
    from distributed.security import Security

    return Security(tls_ca_file=ca_file, tls_client_cert=cert, tls_client_key=key,
                    require_encryption=True)


def _probe_tcp(host: str, port: int, timeout: float, flag: str) -> None:
    """A Dask scheduler's handshake (msgpack with 'compression' and 'python') must arrive."""
    deadline = time.monotonic() + timeout
    try:
        sock = socket.create_connection((host, port), timeout=timeout)
    except OSError as exc:
        raise ScenarioError(f"{flag}: cannot connect to a Dask scheduler there "
                            f"({exc.strerror or exc})") from None
    data = b""
    with sock:
        while time.monotonic() < deadline and len(data) < 512:
            sock.settimeout(max(0.01, deadline - time.monotonic()))
            try:
                part = sock.recv(512)
            except (TimeoutError, OSError):
                break
            if not part:
                break
            data += part
            if b"compression" in data and b"python" in data:
                return
    what = "said nothing" if not data else f"answered {data[:16]!r}"
    raise ScenarioError(f"{flag}: not a Dask scheduler (the server {what} within "
                        f"{timeout:g} s)")


def connect(address: str, timeout: float = 10.0, security: Any = None) -> Any:
    """A ``dask.distributed.Client`` of ``address`` within ``timeout`` seconds, or a
    one-line ScenarioError (``security``: :func:`tls_security`, None for Dask's config)."""
    from dask.distributed import Client

    scheme, host, port = check_address(address)
    flag = f"--scheduler {address!r}"
    if scheme == "tcp" and port is not None:
        _probe_tcp(host, port, timeout, flag)
    box: dict[str, Any] = {}

    def make() -> None:
        try:
            kw = {} if security is None else {"security": security}
            box["client"] = Client(address, timeout=timeout, **kw)
        except Exception as exc:  # noqa: BLE001 - reported as one line below
            box["error"] = exc

    th = threading.Thread(target=make, daemon=True, name="nhgen-connect")
    th.start()
    th.join(timeout + 5.0)
    if "client" in box:
        return box["client"]
    why = box.get("error")
    detail = " ".join(str(why).split())[:200] if why is not None else "no answer"
    if scheme == "tls":
        hint = ("; a TLS scheduler needs this client's certificates: --tls-ca-file, "
                "--tls-cert, --tls-key (or Dask's distributed.comm.tls config)"
                if security is None else "; check that --tls-* are the certificates the "
                "scheduler trusts")
        raise ScenarioError(f"{flag}: TLS connection refused or failed within {timeout:g} s "
                            f"({detail[:120]}){hint}")
    raise ScenarioError(f"{flag}: cannot connect to a Dask scheduler there within "
                        f"{timeout:g} s ({detail})")


class Watchdog:
    """Progress of a sweep's pending chunks on a cluster.

    Parameters
    ----------
    client : dask.distributed.Client
    worker_timeout : float
        Seconds with no worker before giving up.
    stall_timeout : float
        Seconds with workers but no finished chunk before giving up.
    adaptive : bool
        Scale the stall timeout with the measured chunk time (:attr:`timeout`): the default
        of a sweep, so that machine load does not end it; an explicit ``--stall-timeout``
        is kept as given.
    """

    #: With ``adaptive``, the stall timeout is at least this many times the measured mean
    #: time per finished chunk (so a loaded machine, slow but progressing, is not a stall).
    SCALE = 10.0

    def __init__(self, client: Any, worker_timeout: float, stall_timeout: float,
                 adaptive: bool = False):
        self.client = client
        self.worker_timeout = worker_timeout
        self.stall_timeout = stall_timeout
        self.adaptive = adaptive
        self._start = self._last = time.monotonic()
        self._done = 0
        self._no_worker: float | None = None

    def progressed(self) -> None:
        """A chunk finished."""
        self._last = time.monotonic()
        self._done += 1

    @property
    def timeout(self) -> float:
        """The stall timeout now: the given one, or (adaptive) at least :data:`SCALE` times
        the mean time per chunk measured so far."""
        if not self.adaptive or not self._done:
            return self.stall_timeout
        return max(self.stall_timeout, self.SCALE * (self._last - self._start) / self._done)

    def check(self) -> None:
        """Raise :class:`ClusterError` if the cluster lost its workers or stalled."""
        now = time.monotonic()
        try:
            workers = len(self.client.scheduler_info()["workers"])
        except Exception as exc:  # noqa: BLE001 - a scheduler that went away
            raise ClusterError(f"lost the Dask scheduler ({type(exc).__name__})") from None
        if workers:
            self._no_worker = None
            if self._running():  # slow is not stalled: a chunk is being computed
                self._last = now
        elif self._no_worker is None:
            self._no_worker = now
        elif now - self._no_worker > self.worker_timeout:
            raise ClusterError(f"no Dask worker for {self.worker_timeout:g} s (all lost?)")
        if now - self._last > self.timeout:
            raise ClusterError(f"no chunk finished or running for {self.timeout:.0f} s "
                               "(--stall-timeout)")

    def _running(self) -> bool:
        """True if a worker is processing a task now (the scheduler's own record)."""
        try:
            return any(self.client.processing().values())
        except Exception:  # noqa: BLE001 - no answer is no evidence of progress
            return False
