"""A batch over a folder (default: the 45 polycube-eval meshes) with 1 and 2 local workers and through a local
Dask cluster of two workers (started here with the virtual environment's `dask scheduler` and `dask worker`,
as README says): wall time of each, the speed-up against 1 worker, and whether the three gave the same
statuses. Prints a Markdown table (BENCHMARKS.md, "Batches").

    /usr/bin/python3 benchmarks/batch_benchmark.py [FOLDER] [--out DIR] [--model-time-limit S] [-- OPTIONS]

OPTIONS go to every single run (default: --no-pictures, so the figures are the runs', not the renderer's).
"""
import argparse
import csv
import os
import shutil
import socket
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CLI = os.path.join(ROOT, "polycube-layout")
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
DASK = os.path.join(BUILD, "venv", "bin", "dask")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def statuses(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return {row["name"]: row["status"] for row in csv.DictReader(f)}


def timed_batch(inputs, folder, engine, args):
    shutil.rmtree(folder, ignore_errors=True)
    started = time.monotonic()
    done = subprocess.run([CLI, "batch", inputs, "-o", folder, "-q", "--model-time-limit",
                           str(args.model_time_limit)] + engine + args.options, capture_output=True, text=True)
    wall = time.monotonic() - started
    if done.returncode not in (0, 1):
        sys.exit("batch %s failed: %s" % (" ".join(engine), done.stderr))
    return wall, statuses(folder)


def dask_cluster(workers):
    port = free_port()
    address = "tcp://127.0.0.1:%d" % port
    scheduler = subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                  "--dashboard-address", ":0"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = subprocess.Popen([DASK, "worker", address, "--nworkers", str(workers), "--nthreads", "1",
                               "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # The workers have joined when the scheduler reports them.
    probe = ("from distributed import Client; c = Client(%r, timeout=30); c.wait_for_workers(%d, timeout=60); "
             "c.close()" % (address, workers))
    subprocess.run([os.path.join(BUILD, "venv", "bin", "python"), "-c", probe], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return address, (worker, scheduler)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("folder", nargs="?", default=os.path.join(ROOT, "..", "shared", "data", "polycube-eval"))
    p.add_argument("--out", default="/tmp/polycube-batch-benchmark")
    p.add_argument("--model-time-limit", type=float, default=300.0)
    p.add_argument("options", nargs="*", default=["--no-pictures"])
    args = p.parse_args()
    rows = []
    one, first = timed_batch(args.folder, os.path.join(args.out, "local1"), ["--workers", "1"], args)
    rows.append(("local, 1 worker", one, first))
    two, second = timed_batch(args.folder, os.path.join(args.out, "local2"), ["--workers", "2"], args)
    rows.append(("local, 2 workers", two, second))
    address, processes = dask_cluster(2)
    try:
        dask, third = timed_batch(args.folder, os.path.join(args.out, "dask2"), ["--scheduler", address], args)
        rows.append(("Dask, 2 workers (local cluster)", dask, third))
    finally:
        for process in processes:
            process.terminate()
            process.wait(30)
    ok = sum(status == "ok" for status in first.values())
    print("%d models (%s), %d ok; options: %s; %d cores" % (len(first), os.path.abspath(args.folder), ok,
                                                            " ".join(args.options) or "none", os.cpu_count()))
    print()
    print("| engine | wall time s | speed-up vs 1 worker | same statuses as 1 worker |")
    print("|---|---|---|---|")
    for name, wall, result in rows:
        print("| %s | %.1f | %.2f | %s |" % (name, wall, one / wall, "yes" if result == first else "no"))


if __name__ == "__main__":
    main()
