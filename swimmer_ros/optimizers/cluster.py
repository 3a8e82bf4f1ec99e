"""Talking to a Dask ``distributed`` scheduler with bounded waits and one-line failures.

Everything that can hang is bounded: connecting (``connect_timeout``, Dask's own default is
30 s), a listener that accepts the connection but does not speak Dask (the handshake is
bounded too), and waiting for results (``timeout`` seconds without any task finishing).
Every loss of the scheduler or of all workers becomes a :class:`ClusterError` naming what
was lost; the caller keeps its checkpoint. Needs the ``cluster`` extra (``dask[distributed]``).
"""
from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import logging
import socket
import threading
import time
from collections.abc import Iterator, Sequence
from typing import Any
from urllib.parse import urlsplit

from .errors import AddressError, ClusterError

SCHEMES = ("tcp", "tls")
DEFAULT_CONNECT_TIMEOUT = 10.0   # [s]
DEFAULT_TIMEOUT = 60.0           # [s] without any task finishing
_CLOSE_TIMEOUT = 3.0             # [s] closing a client whose scheduler may be gone
_POLL = 0.25                     # [s] between checks that the scheduler is still connected


def check_address(address: str) -> str:
    """``address`` if it reads ``tcp://HOST:PORT`` (or ``tls://``), else an AddressError."""
    usage = "expected tcp://HOST:PORT, e.g. tcp://127.0.0.1:8786"
    if not isinstance(address, str) or "://" not in address:
        raise AddressError(f"scheduler address {address!r}: {usage}")
    parts = urlsplit(address)
    try:
        port = parts.port
    except ValueError:
        port = -1
    if port is not None and not 1 <= port <= 65535:
        raise AddressError(f"scheduler address {address!r}: the port is not a number in "
                           f"[1, 65535]; {usage}")
    if parts.scheme not in SCHEMES:
        raise AddressError(f"scheduler address {address!r}: scheme {parts.scheme!r} is not one "
                           f"of {', '.join(SCHEMES)}; {usage}")
    if not parts.hostname or port is None or parts.path or parts.query:
        raise AddressError(f"scheduler address {address!r}: {usage}")
    return address


def _import_distributed() -> Any:
    try:
        import distributed
    except ImportError as error:
        raise ClusterError("a Dask cluster needs dask[distributed]: "
                           "pip install 'swimmer_ros[cluster]'") from error
    return distributed


async def _identity(address: str, timeout: float) -> Any:
    from distributed.comm import connect

    comm = await connect(address, timeout=timeout)
    try:
        await comm.write({"op": "identity", "reply": True})
        return await comm.read()
    finally:
        comm.abort()


def probe(address: str, connect_timeout: float = DEFAULT_CONNECT_TIMEOUT) -> dict:
    """The scheduler's identity, or a ClusterError within ``connect_timeout`` [s] if nothing
    listens there, or what listens does not answer as a Dask scheduler."""
    check_address(address)
    _import_distributed()
    try:
        with quiet():
            info = asyncio.run(asyncio.wait_for(_identity(address, connect_timeout),
                                                connect_timeout))
    except (TimeoutError, asyncio.TimeoutError):
        what = ("no Dask scheduler answered" if _accepts_connections(address)
                else "cannot connect: nothing accepted a connection")
        raise ClusterError(f"scheduler {address}: {what} within {connect_timeout:g} s "
                           "(--connect-timeout)") from None
    except (OSError, EOFError, ValueError, TypeError) as exc:
        raise ClusterError(f"scheduler {address}: cannot connect ({_reason(exc)})") from None
    if not isinstance(info, dict) or info.get("type") != "Scheduler":
        raise ClusterError(f"scheduler {address}: the listener there is not a Dask scheduler")
    return info


def _accepts_connections(address: str) -> bool:
    """Whether anything accepts a TCP connection at ``address`` now (to say which of the
    two ways a probe timed out: no listener, or one that does not speak Dask)."""
    parts = urlsplit(address)
    try:
        socket.create_connection((parts.hostname, parts.port), timeout=1.0).close()
    except OSError:
        return False
    return True


def connect(address: str, connect_timeout: float = DEFAULT_CONNECT_TIMEOUT) -> Any:
    """A ``distributed.Client`` of the scheduler at ``address``, after ``probe``."""
    probe(address, connect_timeout)
    distributed = _import_distributed()
    try:
        with quiet():
            return distributed.Client(address, timeout=connect_timeout, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise ClusterError(f"scheduler {address}: cannot connect ({_reason(exc)})") from None


def close(client: Any) -> None:
    """Close ``client`` within a few seconds, even if its scheduler is gone."""
    with quiet(), contextlib.suppress(Exception):
        client.close(timeout=_CLOSE_TIMEOUT)


def thread_count(client: Any, timeout: float) -> int:
    """Worker threads of the cluster, waiting up to ``timeout`` [s] for a first worker."""
    import distributed

    with _translated(client):
        try:
            client.wait_for_workers(1, timeout=timeout)
        except (TimeoutError, asyncio.TimeoutError, distributed.TimeoutError):
            raise ClusterError(f"scheduler {client.scheduler.address}: no worker within "
                               f"{timeout:g} s (--timeout)") from None
        return max(1, sum(client.nthreads().values()))


_CALL_TIMEOUT = 2.0   # [s] for client calls made while a run fails (see _bounded)


def wait_for_results(client: Any, futures: Sequence[Any], timeout: float) -> list[Any]:
    """Results of ``futures`` in order; ClusterError if the scheduler is lost, tasks keep
    killing their workers, or ``timeout`` [s] passes without any of them finishing."""
    pending = set(futures)
    try:
        with _translated(client):
            while pending:
                done = _first_completed(client, pending, timeout)
                pending -= done
            return _gather(client, futures, timeout)
    finally:
        if pending:
            _bounded(lambda: client.cancel(list(pending)))


def first_completed(client: Any, futures: Sequence[Any], timeout: float) -> set[Any]:
    """Those of ``futures`` that have finished, waiting at most ``timeout`` [s] for one."""
    with _translated(client):
        return _first_completed(client, set(futures), timeout)


def _first_completed(client: Any, pending: set[Any], timeout: float) -> set[Any]:
    # distributed.wait() would need this client to be the process-wide default one. The done
    # callbacks only wake the wait: a future can finish and then go back to pending (its
    # result lost with its worker), so what counts is done() at the time of looking.
    finished = threading.Event()
    for future in pending:
        future.add_done_callback(lambda _: finished.set())
    deadline = time.monotonic() + timeout
    while True:
        finished.wait(min(_POLL, max(0.0, deadline - time.monotonic())))
        finished.clear()
        done = {future for future in pending if future.done()}
        if done:
            return done
        if client.status != "running":   # the scheduler connection dropped: do not wait it out
            raise ClusterError(f"scheduler {client.scheduler.address}: lost the scheduler "
                               f"(client {client.status})")
        if time.monotonic() >= deadline:
            workers = _worker_count(client)
            raise ClusterError(f"no task finished within {timeout:g} s (--timeout); "
                               + ("no worker is left" if workers == "0"
                                  else f"the cluster has {workers} worker(s)"))


def _gather(client: Any, futures: Sequence[Any], timeout: float) -> list[Any]:
    """``client.gather(futures)`` within ``timeout`` [s]: results stay on the workers, and a
    worker lost between its task's end and the gather leaves gather waiting for a recompute
    that no worker may be left to do (seen: a test hung 300 s after all workers were killed)."""
    outcome = _within(lambda: client.gather(list(futures)), timeout)
    if outcome is None:
        if client.status != "running":
            raise ClusterError(f"scheduler {client.scheduler.address}: lost the scheduler "
                               f"(client {client.status})")
        raise ClusterError(f"no result arrived within {timeout:g} s (--timeout) of the last task "
                           f"finishing; the cluster has {_worker_count(client)} worker(s)")
    ok, value = outcome
    if not ok:
        raise value
    return value


def _bounded(call: Any, seconds: float = _CALL_TIMEOUT) -> list[Any]:
    """``[call()]``, or ``[]`` if it raised or took longer than ``seconds``: a scheduler that has
    lost its workers can leave the client's own calls waiting forever (seen under load: a
    test hung for 300 s), so calls made while failing run with a bound."""
    outcome = _within(call, seconds)
    return [outcome[1]] if outcome is not None and outcome[0] else []


def _within(call: Any, seconds: float) -> tuple[bool, Any] | None:
    """``(True, call())`` or ``(False, the exception it raised)``, from a daemon thread; None
    if it took longer than ``seconds`` (the thread is left to finish on its own)."""
    outcome: list[tuple[bool, Any]] = []

    def run() -> None:
        try:
            outcome.append((True, call()))
        except BaseException as exc:   # handed to the caller's thread
            outcome.append((False, exc))

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(seconds)
    return outcome[0] if outcome else None


def _worker_count(client: Any) -> str:
    answer = _bounded(lambda: len(client.scheduler_info(n_workers=-1)["workers"]))
    return str(answer[0]) if answer else "an unknown number of"


@contextlib.contextmanager
def _translated(client: Any) -> Iterator[None]:
    """Dask's ways of saying the cluster is gone, as one ClusterError."""
    import distributed

    address = getattr(client.scheduler, "address", "the scheduler")
    try:
        yield
    except distributed.KilledWorker as exc:
        raise ClusterError(f"scheduler {address}: workers died running the same task "
                           f"repeatedly ({_reason(exc)})") from None
    except (concurrent.futures.CancelledError, asyncio.CancelledError,
            distributed.comm.CommClosedError) as exc:
        raise ClusterError(f"scheduler {address}: lost the scheduler ({_reason(exc)})") from None


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Silence Dask's and asyncio's logged tracebacks (a lost scheduler logs several from the
    client's background thread) while the failure is reported in one line instead. Dask
    sets levels on its child loggers, so each one is silenced, not just the parent."""
    prefixes = ("distributed", "asyncio", "tornado")
    names = [name for name in list(logging.root.manager.loggerDict)
             if name.split(".")[0] in prefixes] + list(prefixes)
    loggers = [logging.getLogger(name) for name in dict.fromkeys(names)]
    levels = [logger.level for logger in loggers]
    for logger in loggers:
        logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels):
            logger.setLevel(level)


def _reason(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0]}" if text else type(exc).__name__
