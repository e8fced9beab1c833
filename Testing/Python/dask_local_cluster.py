"""A Dask LocalCluster on the loopback address, for test_batch.py: real scheduler and worker processes (two, one
thread each). Prints the scheduler's address on a line and runs until its standard input closes. Run with the
project's virtual environment's Python (it has Dask)."""
import sys

from distributed import LocalCluster

if __name__ == "__main__":  # the workers are spawned processes: they import this file again
    with LocalCluster(host="127.0.0.1", n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        print(cluster.scheduler_address, flush=True)
        sys.stdin.read()
