"""The worker pool of :func:`afmid.force.fit_many`: afmid's own processes and the runner.

:class:`Runner` submits tasks to a :class:`concurrent.futures.Executor` or a
``dask.distributed`` Client and waits for them; a process pool that broke (a worker
died) is replaced by a fresh one of afmid's own (:func:`own_pool`), and a task to run
alone gets a one-worker pool.  Workers of afmid's own pools exit when the parent
process dies (PR_SET_PDEATHSIG on Linux, a watcher thread everywhere:
:func:`worker_init`).
"""

from __future__ import annotations

import os
import sys
import threading
import time

__all__ = ["Runner", "own_pool", "is_broken", "worker_init"]

_PARENT_POLL = 0.5        # s between a worker's checks that its parent is alive


# Workers of afmid's own pools must not outlive the parent: a parent killed (kill -9,
# an unhandled SIGTERM, the out-of-memory killer) cannot shut its pool down, and the
# orphans would go on fitting, holding memory and files, indefinitely.

def worker_init(parent_pid, then=None, then_args=()):
    """Initializer of afmid's own worker processes: exit when the parent dies, then ``then``.

    Parameters
    ----------
    parent_pid : int
        The process that started the pool.
    then : callable, optional
        The initializer of a user's pool that afmid replaced.
    then_args : tuple, optional
        Its arguments.

    Returns
    -------
    None

    Examples
    --------
    >>> pool = own_pool(1)            # its workers run worker_init first
    >>> pool.shutdown()
    """
    _exit_with_parent(parent_pid)
    if then is not None:
        then(*then_args)


def _exit_with_parent(parent_pid):
    """Linux: the kernel kills this process when its parent dies (PR_SET_PDEATHSIG);
    everywhere: a daemon thread polls the parent and exits (the portable fallback,
    which also covers a parent that died before the signal was asked for)."""
    _ask_parent_death_signal()
    ppid = os.getppid()
    watcher = threading.Thread(target=_watch_parent, args=(parent_pid, ppid), daemon=True,
                               name="afmid-parent-watch")
    watcher.start()


def _ask_parent_death_signal():
    if not sys.platform.startswith("linux"):
        return
    import ctypes
    import signal

    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(signal.SIGKILL), 0, 0, 0)     # 1: PR_SET_PDEATHSIG
    except (OSError, AttributeError):                    # no prctl: the thread alone
        pass


def _watch_parent(parent_pid, ppid):
    """Exit once the process that started the pool is gone.  A dead parent's children are
    handed to another process, so the parent pid changes; a worker forked by a fork
    server (its parent) checks the pool's process itself too."""
    while os.getppid() == ppid:
        if parent_pid != ppid:
            try:
                os.kill(parent_pid, 0)
            except ProcessLookupError:
                break
            except OSError:     # exists, another user's: not ours to judge
                pass
        time.sleep(_PARENT_POLL)
    os._exit(1)


def own_pool(workers, like=None):
    """A ProcessPoolExecutor of afmid's own, its workers bound to this process.

    Parameters
    ----------
    workers : int
        Number of worker processes.
    like : concurrent.futures.ProcessPoolExecutor, optional
        A user's process pool to replace (same start method and initializer).

    Returns
    -------
    concurrent.futures.ProcessPoolExecutor

    Examples
    --------
    >>> pool = own_pool(1)
    >>> pool.submit(abs, -2).result()
    2
    >>> pool.shutdown()
    """
    from concurrent.futures import ProcessPoolExecutor

    then, then_args, context = None, (), None
    if like is not None:
        then, then_args = getattr(like, "_initializer", None), getattr(like, "_initargs", ())
        context = getattr(like, "_mp_context", None)
    return ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=worker_init,
                               initargs=(os.getpid(), then, then_args))


def is_broken(executor) -> bool:
    """Whether a process pool refuses any further task (a worker died).

    concurrent.futures marks the pool so before it fails the futures it held.

    Parameters
    ----------
    executor : concurrent.futures.Executor

    Returns
    -------
    bool

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> is_broken(ThreadPoolExecutor(1))
    False
    """
    return bool(getattr(executor, "_broken", False))


class Runner:
    """submit + wait over a concurrent.futures Executor or a dask Client.

    A broken process pool is replaced by a fresh one of afmid's own
    (:meth:`heal`), and the tasks to run alone get a one-worker pool.

    Parameters
    ----------
    executor : concurrent.futures.Executor or distributed.Client or None
        None: a process pool of afmid's own with ``os.cpu_count()`` workers, shut
        down by :meth:`close`.

    Examples
    --------
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> runner = Runner(ThreadPoolExecutor(1))
    >>> future = runner.submit(abs, -3)
    >>> [f.result() for f in runner.wait_first([future])]
    [3]
    >>> runner.close()
    """

    def __init__(self, executor):
        from concurrent.futures import ProcessPoolExecutor

        self.mine = []              # the pools afmid made here, shut down by close()
        if executor is None:
            executor = self._make(own_pool(os.cpu_count() or 1))
        self.executor = executor
        self.dask = type(executor).__module__.split(".")[0] == "distributed"
        self.processes = isinstance(executor, ProcessPoolExecutor)
        self.alone = None           # the one-worker pool (process pools only)

    def _make(self, pool):
        self.mine.append(pool)
        return pool

    @property
    def n_workers(self) -> int:
        """How many tasks the pool runs at once (the dask cluster's threads, else the pool's workers)."""
        if self.dask:
            try:
                workers = self.executor.scheduler_info()["workers"].values()
                return max(1, sum(w.get("nthreads", 1) for w in workers))
            except Exception:   # noqa: BLE001
                return os.cpu_count() or 1
        return getattr(self.executor, "_max_workers", None) or os.cpu_count() or 1

    def submit(self, fn, *args, alone=False):
        """A future of ``fn(*args)``, on a healed pool.

        Parameters
        ----------
        fn : callable
            A picklable function (for process pools).
        *args
            Its arguments.
        alone : bool, optional
            On a worker that runs nothing else, so that a lost worker is this task's
            doing (for a process pool: a one-worker pool of its own; other executors
            lose one task, not the others, with a worker).

        Returns
        -------
        concurrent.futures.Future or distributed.Future

        Examples
        --------
        >>> from concurrent.futures import ThreadPoolExecutor
        >>> runner = Runner(ThreadPoolExecutor(1))
        >>> runner.submit(max, 2, 5).result()
        5
        >>> runner.close()
        """
        self.heal()
        executor = self.executor
        if alone and self.processes:
            if self.alone is None:
                self.alone = self._make(own_pool(1, like=self.executor))
            executor = self.alone
        if self.dask:
            return executor.submit(fn, *args, pure=False)
        return executor.submit(fn, *args)

    def heal(self):
        """Replace a broken process pool (a worker died) by a fresh pool of afmid's own.

        The broken one takes no task any more; a user's pool is replaced, not shut down.

        Returns
        -------
        None

        Examples
        --------
        >>> from concurrent.futures import ThreadPoolExecutor
        >>> runner = Runner(ThreadPoolExecutor(1))
        >>> runner.heal()                  # nothing broken: nothing to do
        >>> runner.close()
        """
        if self.processes and is_broken(self.executor):
            old = self.executor
            self.executor = self._make(own_pool(self.n_workers, like=old))
            self._drop(old)
        if self.alone is not None and is_broken(self.alone):
            self._drop(self.alone)
            self.alone = None

    def _drop(self, pool):
        if pool in self.mine:
            self.mine.remove(pool)
            pool.shutdown(wait=False, cancel_futures=True)

    def wait_first(self, futures):
        """The futures of ``futures`` done, after waiting for at least one.

        Parameters
        ----------
        futures : list
            Futures of this runner.

        Returns
        -------
        collection of futures

        Examples
        --------
        >>> from concurrent.futures import ThreadPoolExecutor
        >>> runner = Runner(ThreadPoolExecutor(1))
        >>> len(runner.wait_first([runner.submit(abs, -1)]))
        1
        >>> runner.close()
        """
        if self.dask:               # dask futures: polled (no cross-executor wait there)
            while True:
                done = [f for f in futures if f.done()]
                if done:
                    return done
                time.sleep(0.01)
        from concurrent.futures import FIRST_COMPLETED, wait

        return wait(futures, return_when=FIRST_COMPLETED).done

    def cancel(self, futures):
        """Cancel the futures not started yet.

        Parameters
        ----------
        futures : iterable

        Returns
        -------
        None

        Examples
        --------
        >>> from concurrent.futures import ThreadPoolExecutor
        >>> runner = Runner(ThreadPoolExecutor(1))
        >>> runner.cancel([runner.submit(abs, -1)])
        >>> runner.close()
        """
        for future in futures:
            future.cancel()

    def close(self):
        """Shut down the pools afmid made here (a user's executor is left running).

        Returns
        -------
        None

        Examples
        --------
        >>> from concurrent.futures import ThreadPoolExecutor
        >>> Runner(ThreadPoolExecutor(1)).close()
        """
        for pool in self.mine:
            pool.shutdown(wait=True, cancel_futures=True)
        self.mine = []
