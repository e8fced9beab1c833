"""polycube-layout batch: many models at once, each exactly as a single run, on this machine's cores or on a Dask
cluster.

    ./polycube-layout batch INPUTS... -o DIR [--workers N | --scheduler ADDRESS] [options of a single run]

Each model runs in a process of its own (modelrun.py) into DIR/<name>/, under --model-time-limit and
--model-memory-limit: one that crashes, hangs or fails is recorded with its error and the others go on. A model
whose folder holds a complete result of the same input and options (its batch.json) is skipped, so the same
command continues an interrupted batch. DIR/summary.csv, summary.md and summary.png gather the results.
Exit status: 0 when every model succeeded, 1 when one failed (the summary says which), 2 on usage.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import time
import warnings

from . import batchsummary, cli, modelrun
from .io import SURFACE_EXTENSIONS

RUNNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "modelrun.py")
# The Python of a single run (the one with ParaView's VTK), and the virtual environment Dask comes from.
RUN_PYTHON = os.environ.get("POLYCUBE_RUN_PYTHON", "/usr/bin/python3")
DEFAULT_TIME_LIMIT_S = 1800.0


class BatchError(Exception):
    pass


def parse_arguments(argv):
    p = argparse.ArgumentParser(
        prog="polycube-layout batch",
        description="Runs polycube-layout on many models: each exactly as a single run with the options given, in "
                    "a process of its own, into DIR/<name>/; then DIR/summary.csv, summary.md and summary.png. The "
                    "same command continues an interrupted batch.",
        epilog="Options of a single run (see polycube-layout --help) apply to every model; --original and "
               "--save-models name one model's files and have no batch form.")
    p.add_argument("inputs", nargs="+", metavar="INPUT",
                   help="a surface file (%s), a folder (searched, with its subfolders, for those), or a text file "
                        "listing paths, one a line (# starts a comment; relative to the list's folder)"
                        % ", ".join(e[1:].upper() for e in SURFACE_EXTENSIONS))
    p.add_argument("-o", "--output", required=True, metavar="DIR", help="the batch's folder, made if missing")
    engine = p.add_mutually_exclusive_group()
    engine.add_argument("--workers", type=positive_int, metavar="N",
                        help="models run at once on this machine (default: its %d cores)" % (os.cpu_count() or 1))
    engine.add_argument("--scheduler", metavar="ADDRESS",
                        help="run the models on an existing Dask cluster, e.g. tcp://HOST:8786 (its workers need "
                             "this build and the inputs and DIR at the same paths: README, 'Batches')")
    p.add_argument("--model-time-limit", type=non_negative, default=DEFAULT_TIME_LIMIT_S, metavar="SECONDS",
                   help="a model still running after this is stopped and recorded as 'timeout' (0: none; default "
                        "%(default)g)")
    p.add_argument("--model-memory-limit", type=non_negative, default=None, metavar="MB",
                   help="address space a model may take, in MB; past it the model is stopped and recorded as "
                        "'memory' (0: none; default: the machine's memory shared among the workers)")
    p.add_argument("--force", action="store_true", help="run every model again, even one with a complete result")
    p.add_argument("--retry-failed", action="store_true",
                   help="run again the models recorded as failed (by default a recorded failure is a result)")
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors and the summary's path")
    actions = cli.add_run_options(p, single_model=False)
    args = p.parse_args(argv)
    cli.check_run_options(p, args)
    if os.path.exists(args.output) and not os.path.isdir(args.output):
        p.error("-o %s: is a file; a batch's output is a folder" % args.output)
    if args.workers is None:
        args.workers = os.cpu_count() or 1
    if args.model_memory_limit is None:
        args.model_memory_limit = machine_memory_mb() / (1 if args.scheduler else args.workers)
    args.run_options = cli.run_options_argv(args, actions)
    return args


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a whole number" % text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1; got %s" % text)
    return value


def non_negative(text):
    return cli.distance(text)  # a finite number >= 0, the same check


def machine_memory_mb():
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2.0 ** 20


def collect_inputs(arguments):
    """The surface files the arguments name, in their order (a folder's sorted), each once."""
    found, seen = [], set()

    def add(path):
        path = os.path.abspath(path)
        if path not in seen:
            seen.add(path)
            found.append(path)

    for argument in arguments:
        if os.path.isdir(argument):
            files = [os.path.join(root, name) for root, _, names in os.walk(argument) for name in names
                     if os.path.splitext(name)[1].lower() in SURFACE_EXTENSIONS]
            if not files:
                raise BatchError("folder '%s' holds no surface file (%s)" % (argument, ", ".join(SURFACE_EXTENSIONS)))
            for path in sorted(files):
                add(path)
        elif os.path.splitext(argument)[1].lower() in SURFACE_EXTENSIONS:
            add(argument)  # a missing or broken file is that model's failure, recorded, not the batch's
        elif os.path.isfile(argument):
            for path in listed_paths(argument):
                add(path)
        else:
            raise BatchError("input '%s': no such file or folder" % argument)
    return found


def listed_paths(list_file):
    paths = []
    with open(list_file, errors="replace") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            path = os.path.join(os.path.dirname(os.path.abspath(list_file)), line)
            if os.path.splitext(path)[1].lower() not in SURFACE_EXTENSIONS:
                raise BatchError("%s:%d: '%s' is not a surface file (%s)"
                                 % (list_file, number, line, ", ".join(SURFACE_EXTENSIONS)))
            paths.append(path)
    return paths


def model_names(paths):
    """A folder name per input: its file name without extension, then -2, -3, ... for the next ones that share it
    (in the inputs' order, so the same command gives the same names)."""
    names, used = [], set()
    for path in paths:
        stem = "".join(c if c.isalnum() or c in "-_." else "_" for c in os.path.splitext(os.path.basename(path))[0])
        name, k = stem or "model", 1
        while name.lower() in used or name.startswith("."):
            k += 1
            name = "%s-%d" % (stem, k)
        used.add(name.lower())
        names.append(name)
    return names


def model_job(path, folder, args):
    """The JSON object modelrun.py runs: everything a worker needs, with absolute paths."""
    package_site = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return {"input": path, "folder": folder, "options": args.run_options, "python": RUN_PYTHON,
            "pythonpath": package_site, "time_limit": args.model_time_limit,
            "memory_limit_mb": args.model_memory_limit}


def recorded(folder):
    """The record in a model folder (batch.json), or None."""
    try:
        with open(os.path.join(folder, modelrun.RECORD)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def to_do(job, args):
    """Whether `job` must run: no complete result of the same input and options in its folder."""
    record = recorded(job["folder"])
    if args.force or record is None:
        return True
    if record.get("input") != job["input"] or record.get("options") != job["options"]:
        return True  # another input or other options: that result is not this batch's
    return record.get("status") != "ok" and args.retry_failed


def check_folders(jobs):
    """A model folder that exists and is not a batch result is the user's: never overwritten."""
    for job in jobs:
        folder = job["folder"]
        if os.path.isdir(folder) and os.listdir(folder) and recorded(folder) is None:
            raise BatchError("%s exists and holds no batch result (%s); move it away or choose another -o"
                             % (folder, modelrun.RECORD))


def runner_command(job):
    return [RUN_PYTHON, "-I", RUNNER, json.dumps(job)]


# How modelrun.py is run, locally and as a Dask task: its record is its standard output's last line.
RUNNER_OUTPUT = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, "text": True}


def record_of(done):
    """The record a finished modelrun.py printed (a CompletedProcess); RuntimeError if the runner itself failed."""
    if done.returncode != 0:
        raise RuntimeError("the model runner failed (%d): %s" % (done.returncode, done.stderr.strip()[-2000:]))
    return json.loads(done.stdout.strip().splitlines()[-1])


def run_model(job):
    """One model through modelrun.py in a local thread; its record."""
    return record_of(subprocess.run(runner_command(job), **RUNNER_OUTPUT))


def local_engine(jobs, workers, on_done):
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=workers)
    try:
        futures = {pool.submit(run_model, job): job for job in jobs}
        for future in concurrent.futures.as_completed(futures):
            on_done(futures[future], future)
    finally:  # interrupted: the models not started never start (the running ones' runners stop on the signal)
        pool.shutdown(wait=True, cancel_futures=True)


def dask_engine(jobs, address, on_done):
    distributed = import_dask()
    try:
        client = distributed.Client(address, timeout=15)
    except (OSError, TimeoutError) as e:
        raise BatchError("cannot reach the Dask scheduler at %s: %s" % (address, e))
    with client:
        # subprocess.run, not run_model: the task is then the standard library's, which a worker has without
        # this package on its path.
        futures = {client.submit(subprocess.run, runner_command(job), **RUNNER_OUTPUT, pure=False,
                                 key="polycube-layout-%s-%d" % (os.path.basename(job["folder"]), time.time_ns())): job
                   for job in jobs}
        for future in distributed.as_completed(futures):
            on_done(futures[future], DaskResult(future))


class DaskResult:
    """A finished Dask future as run_model's result (the record, or the error)."""

    def __init__(self, future):
        self.future = future

    def result(self):
        return record_of(self.future.result())


def import_dask():
    """dask.distributed, from this Python or the project's virtual environment (POLYCUBE_VENV, which the
    launcher sets: build/venv). Appended to the path, so this Python's own packages (VTK's NumPy) come first."""
    venv = os.environ.get("POLYCUBE_VENV")
    site = os.path.join(venv or "", "lib", "python%d.%d" % sys.version_info[:2], "site-packages")
    for extra in ([None, site] if venv and os.path.isdir(site) else [None]):
        if extra:
            sys.path.append(extra)
        try:
            import distributed
            from distributed.versions import VersionMismatchWarning
        except ImportError:
            continue
        # The client sends argument lists and gets finished processes back: this Python's own NumPy and msgpack
        # (those VTK uses) may differ from the workers' without consequence, so Dask's warning would only alarm.
        warnings.simplefilter("ignore", VersionMismatchWarning)
        return distributed
    raise BatchError("--scheduler needs Dask (dask[distributed]), which is not installed for %s%s; "
                     "scripts/setup-venv.sh installs it into the project's virtual environment"
                     % (sys.executable, " nor in %s" % venv if venv else ""))


class Progress:
    """A line per finished model, and (on a terminal) a bar with the models done, failed and the time left."""

    def __init__(self, total, skipped, quiet):
        self.total, self.done, self.failed, self.quiet = total, skipped, 0, quiet
        self.to_run, self.started = total - skipped, time.monotonic()
        self.bar = sys.stderr.isatty() and not quiet
        if self.bar:
            print(self.bar_text(), end="", file=sys.stderr, flush=True)

    def finished(self, record):
        self.done += 1
        self.failed += record["status"] != "ok"
        if self.quiet:
            return
        line = "[%d/%d] %s: %s%s (%.1f s; %s left)" % (
            self.done, self.total, record["name"], record["status"], ", " + record["error"] if record["error"] else "",
            record["time_s"], clock(self.left()))
        print(("\r\033[K" if self.bar else "") + line, file=sys.stderr, flush=True)
        if self.bar:
            print(self.bar_text(), end="", file=sys.stderr, flush=True)

    def left(self):
        """Seconds left at the pace of the models run so far in this invocation (NaN before the first)."""
        ran = self.done - (self.total - self.to_run)
        return (time.monotonic() - self.started) / ran * (self.total - self.done) if ran else float("nan")

    def bar_text(self):
        left = self.left()
        filled = int(30 * self.done / max(self.total, 1))
        return "[%s%s] %d/%d done, %d failed, %s left" % ("#" * filled, "-" * (30 - filled), self.done, self.total,
                                                        self.failed, clock(left))

    def close(self):
        if self.bar:
            print(file=sys.stderr)


def plural(n, word):
    return "%d %s%s" % (n, word, "" if n == 1 else "s")


def clock(seconds_left):
    if seconds_left != seconds_left:
        return "?"
    s = int(round(seconds_left))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


def main(argv):
    args = parse_arguments(argv)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    output = os.path.abspath(args.output)
    try:
        paths = collect_inputs(args.inputs)
        jobs = [model_job(path, os.path.join(output, name), args) for path, name in zip(paths, model_names(paths))]
        check_folders(jobs)
        os.makedirs(output, exist_ok=True)
        pending = [job for job in jobs if to_do(job, args)]
        say("batch: %s, %d with a complete result already (skipped), %d to run %s" % (
            plural(len(jobs), "model"), len(jobs) - len(pending), len(pending),
            "on the Dask cluster at %s" % args.scheduler if args.scheduler else "on %d workers" % args.workers))
        progress = Progress(len(jobs), len(jobs) - len(pending), args.quiet)

        def on_done(job, future):
            try:
                record = future.result()
            except Exception as e:  # the runner itself died (a lost worker): recorded like a failed model
                record = {"input": job["input"], "name": os.path.basename(job["folder"]), "options": job["options"],
                          "status": "crashed", "error": str(e), "exit_code": None, "time_s": 0.0,
                          "peak_memory_mb": 0.0}
                os.makedirs(job["folder"], exist_ok=True)
                modelrun.write_record(job["folder"], record)
            progress.finished(record)

        if pending and args.scheduler:
            dask_engine(pending, args.scheduler, on_done)
        elif pending:
            local_engine(pending, args.workers, on_done)
        progress.close()
        try:
            os.rmdir(os.path.join(output, ".running"))  # the models' staging, empty once they all ended
        except OSError:
            pass
        rows = batchsummary.write(output, jobs)
    except BatchError as e:
        print("polycube-layout batch: error: %s" % e, file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("\npolycube-layout batch: interrupted; the same command runs the models not done", file=sys.stderr)
        return 130
    failed = [row for row in rows if row["status"] != "ok"]
    print("batch: %d ok, %d failed; %s" % (len(rows) - len(failed), len(failed),
                                          os.path.join(args.output, "summary.md")), flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
