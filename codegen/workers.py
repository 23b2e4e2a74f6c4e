"""Worker processes of the command line: independent work of one run on several cores.

The identity catalog and the code generation of a craft are independent once the model is
derived, and so are the craft of one run. :func:`start` forks a child process that runs a
function of the parent's state (on Linux, ``fork``: the child inherits the derived model, so
nothing is pickled on the way in) and sends its result back through a pipe; :func:`ordered`
runs several such functions, at most ``jobs`` at a time, and yields their results in the
order given. The parent does all the printing and writing, after the results it needs are
in, so the log and the outputs are those of a serial run.

A failure in a child (an exception, or a child that dies) reaches the parent as
:class:`WorkerError`, whose message holds the child's traceback. ``jobs`` is 1 (everything in
the calling process, no fork) with ``--jobs 1``, with the environment variable
:data:`JOBS_ENV` set to 1, or where ``fork`` is not available.
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import threading
import traceback
from collections.abc import Callable, Iterator, Sequence
from typing import Any

#: Environment variable with the default number of worker processes (1: serial).
JOBS_ENV = "MARINE_PH_JOBS"
#: Worker processes by default: one per core, at most this many.
MAX_DEFAULT_JOBS = 2


class WorkerError(RuntimeError):
    """A worker process failed; the message carries its traceback."""


def can_fork() -> bool:
    """Whether child processes can be forked here (Linux and the other POSIX systems with ``fork``)."""
    return "fork" in multiprocessing.get_all_start_methods()


def default_jobs() -> int:
    """The number of worker processes: :data:`JOBS_ENV` when set, else one per core, at most :data:`MAX_DEFAULT_JOBS`."""
    text = os.environ.get(JOBS_ENV, "").strip()
    if text:
        try:
            jobs = int(text)
        except ValueError:
            raise ValueError(f"{JOBS_ENV}={text!r}: expected a positive integer") from None
        if jobs < 1:
            raise ValueError(f"{JOBS_ENV}={text!r}: expected a positive integer")
        return jobs if can_fork() else 1
    return min(MAX_DEFAULT_JOBS, os.cpu_count() or 1) if can_fork() else 1


def _child(fn: Callable[[], Any], conn: multiprocessing.connection.Connection) -> None:
    try:
        result = ("ok", fn())
    except BaseException as err:  # noqa: BLE001 - every failure goes back to the parent
        result = ("error", f"{type(err).__name__}: {err}", traceback.format_exc())
    try:
        conn.send(result)
    except Exception as err:  # noqa: BLE001 - e.g. a result that cannot be pickled
        conn.send(("error", f"the result cannot be sent back ({type(err).__name__}: {err})", traceback.format_exc()))
    finally:
        conn.close()


class Worker:
    """One forked child running a function; :meth:`result` waits for it and returns what it returned."""

    def __init__(self, fn: Callable[[], Any], label: str):
        self.label = label
        ctx = multiprocessing.get_context("fork")
        self._conn, child_conn = ctx.Pipe(duplex=False)
        self._process = ctx.Process(target=_child, args=(fn, child_conn), name=f"marine-ph {label}", daemon=True)
        self._process.start()
        child_conn.close()
        self._done = False
        self._value: Any = None

    @property
    def connection(self) -> multiprocessing.connection.Connection:
        return self._conn

    @property
    def collected(self) -> bool:
        """Whether the child's message has been received (it has finished its work)."""
        return self._done

    def collect(self) -> None:
        """Receive the child's message (waiting for it) and reap the child."""
        if self._done:
            return
        try:
            message = self._conn.recv()
        except EOFError:
            message = None
        finally:
            self._conn.close()
            self._process.join()
            self._done = True
        if message is None:
            message = ("error", f"the worker process ended without a result (exit code {self._process.exitcode})", "")
        self._value = message

    def result(self) -> Any:
        """The child's return value; :class:`WorkerError` when it raised or died."""
        self.collect()
        if self._value[0] == "ok":
            return self._value[1]
        _, summary, tb = self._value
        raise WorkerError(f"{self.label}: {summary}" + (f"\n\ntraceback of the worker process:\n{tb}" if tb else ""))

    def stop(self) -> None:
        """End the child if it still runs (after another worker failed)."""
        if not self._done:
            self._conn.close()
            if self._process.is_alive():
                self._process.terminate()
            self._process.join()
            self._done = True
            self._value = ("error", "stopped", "")


def channel() -> tuple[multiprocessing.connection.Connection, multiprocessing.connection.Connection]:
    """A one-way pipe (receiving end, sending end) for a parent to send a child something it computes after
    the fork: create it before :func:`start`, then each process closes the end it does not use."""
    return multiprocessing.get_context("fork").Pipe(duplex=False)


def send(conn: multiprocessing.connection.Connection, value: Any) -> None:
    """Send ``value`` through ``conn`` (waiting until the child reads it); a child that has already ended
    (its result says why) is not an error here."""
    try:
        conn.send(value)
    except (BrokenPipeError, ConnectionResetError):
        pass


def send_in_background(conn: multiprocessing.connection.Connection, value: Any) -> threading.Thread:
    """:func:`send` ``value`` through ``conn`` from a thread, then close ``conn``, and return the thread at once: a value
    larger than the pipe's buffer is written as the child reads it, and the caller works on meanwhile. ``join`` the
    thread once the child has ended (its write has then completed, or failed because the child ended first)."""

    def run() -> None:
        try:
            send(conn, value)
        finally:
            conn.close()

    thread = threading.Thread(target=run, name="marine-ph send", daemon=True)
    thread.start()
    return thread


def start(fn: Callable[[], Any], label: str) -> Worker:
    """Fork a child process that runs ``fn()`` (a function of the parent's state at this moment)."""
    return Worker(fn, label)


def ordered(tasks: Sequence[tuple[str, Callable[[], Any]]], jobs: int, priority: Sequence[int] | None = None) -> Iterator[Any]:
    """Run the (label, function) ``tasks``, at most ``jobs`` at a time, and yield their results in the order given.

    ``priority`` (default: the order given) is the order in which the tasks are started: the
    longest first keeps the cores busy to the end. With ``jobs`` 1 each task runs in this process.
    """
    if jobs <= 1 or len(tasks) <= 1:
        for _, fn in tasks:
            yield fn()
        return
    queue = list(priority) if priority is not None else list(range(len(tasks)))
    if sorted(queue) != list(range(len(tasks))):
        raise ValueError("priority must order every task once")
    workers: dict[int, Worker] = {}

    def busy() -> list[Worker]:
        return [w for w in workers.values() if not w.collected]

    def wait_for_one() -> None:
        ready = multiprocessing.connection.wait([w.connection for w in busy()])
        for w in busy():
            if w.connection in ready:
                w.collect()

    try:
        for k in range(len(tasks)):
            while True:
                while queue and len(busy()) < jobs:
                    i = queue.pop(0)
                    workers[i] = start(tasks[i][1], tasks[i][0])
                if k in workers and workers[k].collected:
                    break
                wait_for_one()  # a finished worker frees its core for the next task
            yield workers.pop(k).result()
    finally:
        for w in workers.values():
            w.stop()
