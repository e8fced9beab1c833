"""One model of a batch (polycube-layout batch), in a process of its own: the single run's command, under a
time limit and a memory cap, its output moved into place only when it ended, and its record (batch.json).

Run by path as `python -I modelrun.py JOB` (JOB: a JSON object, see batch.model_job) and needing nothing but
the standard library, so that a Dask worker runs it without importing the project's package or VTK; the local
pool runs the same command. Prints the record as JSON on standard output.
"""
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time

RECORD = "batch.json"  # written last: a model folder holding it holds a complete result
LOG = "batch.log"  # the single run's standard output and error
POLL_S = 0.05
# What running out of the address space looks like, from Python, the loader, VTK and C++.
OUT_OF_MEMORY = ("MemoryError", "bad_alloc", "Unable to allocate", "failed to map segment", "Cannot allocate memory",
                 "out of memory")
ANSI = re.compile(r"\x1b\[[0-9;]*m")


def limit_memory(megabytes):
    """A preexec function capping the child's address space (RLIMIT_AS) at `megabytes`, or None."""
    if not megabytes:
        return None
    cap = int(megabytes * 1024 * 1024)
    return lambda: resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def wait(process, time_limit):
    """Waits for `process` (its own session); kills its whole group past `time_limit` s (0: none).
    Returns (exit status, peak resident memory of it and its children in MB, seconds, timed out)."""
    started = time.monotonic()
    timed_out = False
    while True:
        pid, status, usage = os.wait4(process.pid, os.WNOHANG)
        if pid == process.pid:
            break
        if time_limit and time.monotonic() - started > time_limit and not timed_out:
            timed_out = True
            os.killpg(process.pid, signal.SIGKILL)
        time.sleep(POLL_S)
    process.returncode = os.waitstatus_to_exitcode(status)
    return process.returncode, usage.ru_maxrss / 1024.0, time.monotonic() - started, timed_out


def log_lines(log_path):
    """The single run's log, a line each, colours stripped, blank lines left out."""
    try:
        with open(log_path, errors="replace") as log:
            return [ANSI.sub("", line).strip() for line in log if line.strip()]
    except OSError:
        return []


def last_error(lines):
    """The single run's own error line ("polycube-layout: error: ..."), else the log's last line."""
    errors = [line for line in lines if line.startswith("polycube-layout: error:")]
    if errors:
        return errors[-1][len("polycube-layout: error:"):].strip()
    return lines[-1] if lines else ""


def outcome(job, exit_code, peak_mb, timed_out, folder, log_path):
    """(status, error) of a finished single run."""
    if timed_out:
        return "timeout", "stopped after the model time limit of %g s" % job["time_limit"]
    if exit_code == 0 and os.path.isfile(os.path.join(folder, "report.json")):
        return "ok", ""
    lines = log_lines(log_path)
    error = last_error(lines)
    cap = job.get("memory_limit_mb")
    if cap and (any(sign in line for line in lines for sign in OUT_OF_MEMORY) or peak_mb > 0.95 * cap):
        return "memory", "stopped at the memory cap of %g MB (%s)" % (cap, error or "no message")
    if exit_code < 0:
        name = signal.Signals(-exit_code).name if -exit_code in signal.valid_signals() else str(-exit_code)
        return "crashed", "killed by %s%s" % (name, ": " + error if error else "")
    return "failed", error or "exit status %d, no message" % exit_code


def write_record(folder, record):
    """batch.json, atomically (a half-written record would pass for a complete result)."""
    path = os.path.join(folder, RECORD)
    with open(path + ".tmp", "w") as f:
        json.dump(record, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(path + ".tmp", path)


def put_in_place(staging, folder):
    """Replaces `folder` (an earlier result of this batch, if any) by `staging` in two renames."""
    old = os.path.join(os.path.dirname(staging), "old")
    shutil.rmtree(old, ignore_errors=True)
    if os.path.isdir(folder):
        os.rename(folder, old)
    os.rename(staging, folder)
    shutil.rmtree(old, ignore_errors=True)


def stop_with(process):
    """The single run has a session of its own (so a time-out kills all of it): when this runner is interrupted
    or terminated, it takes the single run with it rather than leaving it running."""
    def stop(signum, frame):
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        sys.exit(128 + signum)

    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, stop)


def command(job):
    """The single run's command; under a private Xvfb when pictures are wanted and there is no display."""
    cmd = [job["python"], "-m", "polycubelayout.cli", job["input"], "-o", None] + job["options"]
    wants_pictures = "--no-pictures" not in job["options"] and "--count-only" not in job["options"]
    if wants_pictures and not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] + cmd
    return cmd


def run(job):
    folder = job["folder"]
    # Staging inside DIR/.running/<name>/: the single run writes into its "result" folder (its own temporary
    # folder beside it), which becomes DIR/<name> once the record is in; an interrupted run leaves only staging.
    staging = os.path.join(os.path.dirname(folder), ".running", os.path.basename(folder))
    result = os.path.join(staging, "result")
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    log_path = os.path.join(staging, LOG)
    cmd = command(job)
    cmd[cmd.index(None)] = result
    env = dict(os.environ, PYTHONPATH=job["pythonpath"], PYTHONUNBUFFERED="1")
    with open(log_path, "w") as log:
        process = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT, env=env,
                                   start_new_session=True, preexec_fn=limit_memory(job.get("memory_limit_mb")))
        stop_with(process)
        exit_code, peak_mb, seconds, timed_out = wait(process, job.get("time_limit") or 0)
    status, error = outcome(job, exit_code, peak_mb, timed_out, result, log_path)
    record = {"input": job["input"], "name": os.path.basename(folder), "options": job["options"],
              "status": status, "error": error, "exit_code": exit_code, "time_s": round(seconds, 3),
              "peak_memory_mb": round(peak_mb, 1), "host": os.uname().nodename}
    os.makedirs(result, exist_ok=True)  # a failed run wrote nothing: the folder holds its record and log alone
    os.replace(log_path, os.path.join(result, LOG))
    write_record(result, record)
    put_in_place(result, folder)
    shutil.rmtree(staging, ignore_errors=True)
    return record


def main():
    if len(sys.argv) != 2:
        print("usage: python -I modelrun.py JOB_JSON", file=sys.stderr)
        return 2
    print(json.dumps(run(json.loads(sys.argv[1]))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
