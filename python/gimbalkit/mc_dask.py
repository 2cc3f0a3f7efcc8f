"""The Dask side of a campaign: the ``--scheduler`` address, connecting to a cluster with a time
limit (a port that accepts TCP but does not speak Dask, a scheduler without workers), the local
cluster (its size capped at the cores, its workers deaf to the terminal's Ctrl-C) and a quiet
shutdown. It needs the ``mc`` extra (dask, distributed); gimbalkit.mc imports it when a campaign
runs."""
from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import logging
import math
import os
import re
import signal
import socket
import time
from typing import Any, Callable

import dask
from distributed import Client, LocalCluster
from distributed.comm import connect as comm_connect
from distributed.core import send_recv
from distributed.diagnostics.plugin import WorkerPlugin

from .campaign import CampaignError

__all__ = ["SchedulerError", "SCHEDULER_FORMS", "parse_scheduler",
           "check_connect_timeout", "local_workers", "connect", "start_local", "close_quietly"]

SCHEDULER_FORMS = ("tcp://HOST:PORT or HOST:PORT (a Dask scheduler's address as it prints it, "
                   "e.g. tcp://10.0.0.5:8786)")
_ADDRESS_RE = re.compile(r"(?:(?P<scheme>[A-Za-z][A-Za-z0-9+.-]*)://)?"
                         r"(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+):(?P<port>\d{1,5})/?")


class SchedulerError(CampaignError):
    """The Dask scheduler cannot be used (it names --scheduler, the address and why)."""


def parse_scheduler(text: Any) -> str:
    """``--scheduler``'s address as tcp://HOST:PORT; SchedulerError naming the flag, the value
    and the accepted forms."""
    if not isinstance(text, str) or not text.strip():
        raise SchedulerError(f"--scheduler {text!r} is empty: expected {SCHEDULER_FORMS}; leave "
                             "--scheduler out for a local cluster (--workers N)")
    m = _ADDRESS_RE.fullmatch(text.strip())
    scheme = text.split("://", 1)[0].lower() if "://" in text else "tcp"
    if scheme != "tcp":
        raise SchedulerError(f"--scheduler {text!r}: the {scheme}:// protocol is not supported "
                             f"(gimbalkit connects over TCP): expected {SCHEDULER_FORMS}")
    if not m or not 1 <= int(m.group("port")) <= 65535:
        raise SchedulerError(f"--scheduler {text!r} is not a scheduler address: expected "
                             f"{SCHEDULER_FORMS}, with a port in [1, 65535]")
    return f"tcp://{m.group('host')}:{int(m.group('port'))}"


def check_connect_timeout(seconds: Any) -> float:
    if (isinstance(seconds, bool) or not isinstance(seconds, (int, float))
            or not math.isfinite(seconds) or not 0.0 < seconds <= 86400.0):
        raise SchedulerError(f"--connect-timeout {seconds!r}: expected a number of seconds in "
                             "(0, 86400]")
    return float(seconds)


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def local_workers(requested: int | None, warn: Callable[[str], None]) -> int:
    """The local cluster's worker processes: ``requested`` (default: the cores), at most the
    cores this process may use (a run is one core's work: more processes only share them)."""
    cores = _cores()
    if requested is None:
        return cores
    if isinstance(requested, bool) or not isinstance(requested, int) or requested < 1:
        raise SchedulerError(f"--workers {requested!r}: expected a whole number of worker "
                             "processes >= 1")
    if requested > cores:
        warn(f"--workers {requested} is more than the {cores} cores this machine lets the "
             f"campaign use: starting {cores} worker processes (one run at a time each)")
        return cores
    return requested


# ---- connecting --------------------------------------------------------------------------------

def _host_port(address: str) -> tuple[str, int]:
    host, port = address[len("tcp://"):].rsplit(":", 1)
    return host.strip("[]"), int(port)


def _tcp_probe(address: str, timeout: float) -> None:
    host, port = _host_port(address)
    try:
        socket.create_connection((host, port), timeout=timeout).close()
    except ConnectionRefusedError:
        raise SchedulerError(f"--scheduler {address}: nothing listens there (connection "
                             "refused): start the scheduler (dask scheduler --port "
                             f"{port}) or check the address") from None
    except socket.timeout:
        raise SchedulerError(f"--scheduler {address}: no answer to a TCP connection within "
                             f"{timeout:g} s (--connect-timeout): check the address and any "
                             "firewall between here and there") from None
    except OSError as exc:
        raise SchedulerError(f"--scheduler {address}: cannot connect: {exc.strerror or exc}"
                             ) from None


async def _identity(address: str, timeout: float) -> dict:
    comm = await asyncio.wait_for(comm_connect(address, timeout=timeout), timeout)
    try:
        return await asyncio.wait_for(send_recv(comm, op="identity"), timeout)
    finally:
        comm.abort()


def _dask_probe(address: str, timeout: float) -> dict:
    """The scheduler's identity, asked in an event loop of its own (the caller may be in one)
    and bounded by ``timeout``: a port that accepts TCP but does not answer Dask's handshake
    makes distributed.Client wait for ever."""
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        try:
            info = pool.submit(asyncio.run, _identity(address, timeout)).result()
        except (asyncio.TimeoutError, TimeoutError):
            raise SchedulerError(f"--scheduler {address}: something accepts TCP connections "
                                 f"there but did not answer as a Dask scheduler within "
                                 f"{timeout:g} s (--connect-timeout): is it the scheduler's "
                                 "port (dask scheduler prints it), not the dashboard's or "
                                 "another service's?") from None
        except Exception as exc:  # noqa: BLE001 - a protocol error: not a Dask scheduler
            raise SchedulerError(f"--scheduler {address}: the service there does not speak "
                                 f"Dask's protocol ({type(exc).__name__}: {exc}): expected a "
                                 "Dask scheduler's address") from None
    if not isinstance(info, dict) or info.get("type") != "Scheduler":
        kind = info.get("type") if isinstance(info, dict) else type(info).__name__
        raise SchedulerError(f"--scheduler {address}: the Dask service there is a {kind}, not "
                             "a scheduler: give the scheduler's address")
    return info


def _wait_for_workers(client: Any, address: str, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while not client.scheduler_info().get("workers"):
        if time.monotonic() > deadline:
            raise SchedulerError(f"--scheduler {address}: the scheduler has no workers after "
                                 f"{timeout:g} s (--connect-timeout): start some (dask worker "
                                 f"{address} --nthreads 1), or raise --connect-timeout")
        time.sleep(0.1)


def connect(address: str, timeout: float) -> Any:
    """A distributed.Client of the scheduler at ``address`` with at least one worker; every
    wait bounded by ``timeout`` seconds, every failure a SchedulerError saying which."""
    _tcp_probe(address, timeout)
    _dask_probe(address, timeout)
    try:
        client = Client(address, timeout=timeout, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise SchedulerError(f"--scheduler {address}: the scheduler did not accept the "
                             f"client within {timeout:g} s: {exc}") from None
    try:
        _wait_for_workers(client, address, timeout)
    except BaseException:
        client.close()
        raise
    return client


# ---- the local cluster -------------------------------------------------------------------------

class _IgnoreSigint(WorkerPlugin):
    """A worker plugin: the terminal's Ctrl-C reaches the whole process group; the client alone
    handles it (cancels, records, says so once), the workers are closed by it."""

    name = "gimbalkit-ignore-sigint"

    def setup(self, worker: Any) -> None:
        with contextlib.suppress(ValueError):  # not the worker process's main thread
            signal.signal(signal.SIGINT, signal.SIG_IGN)


#: Dask settings of the local cluster: no statistical profiler sampling the runs' stacks every
#: 10 ms and no GIL monitor (both cost the workers CPU, and nobody reads them without a
#: dashboard), and a short low-level log: with its default 1000 entries the scheduler (in the
#: client's process) keeps the arguments of recent tasks alive, and the client's memory grew by
#: about 0.75 kB a run (measured over 210 000 runs); with 100 it stays flat.
_LOCAL_CONFIG = {"distributed.worker.profile.enabled": False,
                 "distributed.admin.system-monitor.gil.enabled": False,
                 "distributed.admin.low-level-log-length": 100}


def start_local(workers: int) -> tuple[Any, Any]:
    """(cluster, client): ``workers`` processes of one thread each, no dashboard, Dask's own
    worker logging at errors only (its warnings, e.g. a busy event loop on a loaded machine, say
    nothing about the runs)."""
    with dask.config.set(_LOCAL_CONFIG):
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=":0", scheduler_kwargs={"dashboard": False},
                               silence_logs=logging.ERROR)
    try:
        client = Client(cluster, set_as_default=False)
        client.register_plugin(_IgnoreSigint())
    except BaseException:
        cluster.close()
        raise
    return cluster, client


def _silence() -> None:
    logging.getLogger("distributed").setLevel(logging.CRITICAL)


def close_quietly(owned: list[Any], local: bool = False) -> None:
    """Close clients and clusters without Dask's shutdown chatter (cancelled tasks, closed
    comms) on the terminal; ``local``: a cluster of ours, whose workers are silenced first (a
    remote cluster's logs are its own)."""
    log = logging.getLogger("distributed")
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        if local and owned:
            with contextlib.suppress(Exception):
                owned[0].run(_silence)
        for c in owned:
            with contextlib.suppress(Exception):
                c.close()
    finally:
        log.setLevel(level)
