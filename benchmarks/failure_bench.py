"""Benchmark: time to failure of ``swimmer optimize`` under each cluster fault, with the
default ``--timeout`` and ``--connect-timeout``, as a user meets them (a fresh process).

    .venv/bin/python benchmarks/failure_bench.py [--out benchmarks/results/failures.json]

Each scenario starts real processes (``dask scheduler``, ``dask worker`` without a nanny,
the CLI) on 127.0.0.1, injects the fault by PID once the run has checkpointed 10
iterations (or at once, for the connection faults, whose time then includes the start-up
of Python and the package: the baseline scenario measures that alone), and records the
exit code, the seconds from the fault to the exit, and the last line of stderr. Takes
~4 minutes.
"""
from __future__ import annotations

import argparse
import http.server
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from swimmer_ros import __version__
from swimmer_ros.optimizers.cluster import DEFAULT_CONNECT_TIMEOUT, DEFAULT_TIMEOUT

DASK = str(Path(sys.executable).with_name("dask"))
RUN = ["optimize", "--speed", "0.1", "--population", "8", "--iterations", "3000", "--seed", "3",
       "--no-progress"]


class _QuietHandler(http.server.BaseHTTPRequestHandler):
    def log_message(self, *args) -> None:   # the Dask handshake it refuses is expected
        pass


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _cluster(workers: int = 2) -> tuple[str, list[subprocess.Popen]]:
    from distributed import Client

    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    procs = [subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], **quiet)]
    procs += [subprocess.Popen([DASK, "worker", address, "--nthreads", "1", "--no-nanny",
                                "--no-dashboard", "--host", "127.0.0.1"], **quiet)
              for _ in range(workers)]
    with Client(address, timeout=60, set_as_default=False) as client:
        client.wait_for_workers(workers, timeout=120)
    return address, procs


def _iterations(out: Path) -> int:
    try:
        return len(json.loads((out / "elapsed.json").read_text())["infeasible"]["diverged"])
    except (OSError, ValueError, KeyError):
        return 0


def _scenario(name: str, extra: list[str], fault, *, wait_for_progress: bool) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run"
        proc = subprocess.Popen([sys.executable, "-m", "swimmer_ros.cli.main", *RUN, "--out",
                                 str(out), *extra], stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)
        while wait_for_progress and _iterations(out) < 10 and proc.poll() is None:
            time.sleep(0.05)
        fault(proc)
        injected = time.monotonic()
        _, err = proc.communicate(timeout=600)
        seconds = time.monotonic() - injected
        lines = [line for line in err.splitlines() if line.strip()]
        result = {"scenario": name, "exit_code": proc.returncode, "seconds_to_exit": seconds,
                  "last_line": lines[-1] if lines else "", "stderr_lines": len(lines),
                  "traceback": "Traceback" in err, "checkpoint": (out / "checkpoint.pkl").is_file()}
    print(f"{name:38s} exit {result['exit_code']:>3}  {seconds:6.1f} s  {result['last_line'][:90]}")
    return result


def _kill(procs):
    return lambda _proc: [p.kill() for p in procs]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(Path(__file__).parent / "results" / "failures.json"))
    args = p.parse_args()
    results = []
    nothing = lambda _proc: None  # noqa: E731 - the fault is in the arguments
    results.append(_scenario("baseline: a refused option (start-up)", ["--population", "1"],
                             nothing, wait_for_progress=False))
    results.append(_scenario("malformed address tcp://127.0.0.1:notaport",
                             ["--scheduler", "tcp://127.0.0.1:notaport"], nothing,
                             wait_for_progress=False))
    results.append(_scenario("closed port on 127.0.0.1", ["--scheduler",
                             f"tcp://127.0.0.1:{_free_port()}"], nothing, wait_for_progress=False))
    server = http.server.HTTPServer(("127.0.0.1", 0), _QuietHandler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    results.append(_scenario("an HTTP server, not a scheduler",
                             ["--scheduler", f"tcp://127.0.0.1:{server.server_address[1]}"],
                             nothing, wait_for_progress=False))
    server.shutdown()
    for name, victims in (("both Dask workers SIGKILLed", slice(1, None)),
                          ("Dask scheduler SIGKILLed", slice(0, 1))):
        address, procs = _cluster()
        try:
            results.append(_scenario(name, ["--scheduler", address], _kill(procs[victims]),
                                     wait_for_progress=True))
        finally:
            for proc in procs:
                proc.kill()
                proc.wait()
    address, procs = _cluster()
    try:
        results.append(_scenario("SIGTERM during a Dask run", ["--scheduler", address],
                                 lambda proc: proc.send_signal(signal.SIGTERM),
                                 wait_for_progress=True))
    finally:
        for proc in procs:
            proc.kill()
            proc.wait()

    def kill_a_local_worker(proc):
        children = subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True,
                                  text=True).stdout.split()
        workers = [int(pid) for pid in children
                   if "spawn_main" in Path(f"/proc/{pid}/cmdline").read_text(errors="replace")]
        os.kill(workers[0], signal.SIGKILL)

    results.append(_scenario("one of --workers 2 SIGKILLed (survived)", ["--workers", "2"],
                             kill_a_local_worker, wait_for_progress=True))
    doc = {"benchmark": "failures", "swimmer_ros_version": __version__,
           "defaults": {"timeout": DEFAULT_TIMEOUT, "connect_timeout": DEFAULT_CONNECT_TIMEOUT},
           "load": os.getloadavg(), "scenarios": results}
    Path(args.out).write_text(json.dumps(doc, indent=1))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
