"""A batch's results gathered: DIR/summary.csv and summary.md (a row per model) and summary.png (a plot to take
in at a glance), from each model folder's batch.json and report.json."""
import csv
import json
import os

from . import modelrun

# (column, heading in summary.md); summary.csv uses the column names.
COLUMNS = (
    ("name", "model"), ("input", "input"), ("status", "status"), ("error", "error"),
    ("triangles", "triangles"), ("charts", "charts"), ("corners", "corners"),
    ("input_patches", "patches in"), ("output_patches", "patches out"), ("reduction_percent", "reduction %"),
    ("distance_percent", "distance %"), ("patches_on_mesh", "patches on mesh"), ("hex_blocks", "hex blocks"),
    ("time_s", "time s"), ("peak_memory_mb", "peak MB"),
)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def row(job):
    """One model's row. Distances are in % of the input's bounding-box diagonal: for a voxelized mesh from the
    user's mesh; otherwise the simplified polycube's from the polycube it started from (a mapped mesh's own
    map is measured by its charts and distortion in report.json)."""
    record = read_json(os.path.join(job["folder"], modelrun.RECORD))
    report = read_json(os.path.join(job["folder"], "report.json")) if record.get("status") == "ok" else {}
    mapped = report.get("polycube_map") or {}
    distance = report.get("distance_from_mesh_percent", report.get("hausdorff_percent"))
    return {
        "name": os.path.basename(job["folder"]), "input": job["input"],
        "status": record.get("status", "not run"), "error": record.get("error", ""),
        "triangles": mapped.get("triangles_in"), "charts": mapped.get("charts"), "corners": report.get("corners"),
        "input_patches": report.get("input_patches"), "output_patches": report.get("output_patches"),
        "reduction_percent": report.get("reduction_percent"), "distance_percent": distance,
        "patches_on_mesh": report.get("original_patches"), "hex_blocks": report.get("output_hex_blocks"),
        "time_s": record.get("time_s"), "peak_memory_mb": record.get("peak_memory_mb"),
    }


def cell(value, precision=3):
    if value is None:
        return ""
    if isinstance(value, float):
        return "%.*g" % (precision + 1, value)
    return str(value)


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([column for column, _ in COLUMNS])
        for r in rows:
            writer.writerow([cell(r[column], 6) for column, _ in COLUMNS])


def markdown(rows):
    ok = [r for r in rows if r["status"] == "ok"]
    statuses = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    total_time = sum(r["time_s"] or 0.0 for r in rows)
    lines = ["# Batch summary", "",
             "%d models: %s. Model time %.1f s in all (the batch's wall time is less with several workers)."
             % (len(rows), ", ".join("%d %s" % (n, s) for s, n in sorted(statuses.items())), total_time)]
    reductions = sorted(r["reduction_percent"] for r in ok if r["reduction_percent"] is not None)
    if reductions:
        lines += ["Patch reduction over the %d that ran: median %.1f%%, from %.1f%% to %.1f%%."
                  % (len(reductions), reductions[len(reductions) // 2], reductions[0], reductions[-1])]
    lines += ["", "Distance: %% of the input's diagonal (a voxelized mesh: from the mesh; otherwise the simplified "
              "polycube's from the polycube it started from). Errors are each model's own; its log is "
              "`<model>/%s`." % modelrun.LOG, "",
              "| " + " | ".join(heading for column, heading in COLUMNS if column != "input") + " |",
              "|" + "---|" * (len(COLUMNS) - 1)]
    for r in rows:
        values = [cell(r[column]).replace("|", "\\|") for column, _ in COLUMNS if column != "input"]
        lines.append("| " + " | ".join(values) + " |")
    return "\n".join(lines) + "\n"


def plot(path, rows):
    """summary.png: patches in against out (log-log, the diagonal is no reduction), run times by status, and the
    statuses: readable for ten models or a thousand."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot

    figure, (patches, times, statuses) = pyplot.subplots(1, 3, figsize=(15, 4.6),
                                                         gridspec_kw={"width_ratios": [1.2, 1.2, 0.8]})
    ok = [r for r in rows if r["status"] == "ok" and r["input_patches"] and r["output_patches"]]
    if ok:
        for mapped, colour, label in ((True, "tab:blue", "mapped mesh"), (False, "tab:orange", "polycube input")):
            chosen = [r for r in ok if (r["charts"] is not None) == mapped]
            if chosen:
                patches.scatter([r["input_patches"] for r in chosen], [r["output_patches"] for r in chosen], s=18,
                                color=colour, label="%s (%d)" % (label, len(chosen)))
        top = max(r["input_patches"] for r in ok) * 1.3
        patches.plot([1, top], [1, top], color="0.6", linewidth=0.8, label="no reduction")
        patches.set_xscale("log")
        patches.set_yscale("log")
        patches.legend(fontsize=8, loc="upper left")
    else:
        patches.text(0.5, 0.5, "no model ran to the end", ha="center", transform=patches.transAxes)
    patches.set_xlabel("patches in")
    patches.set_ylabel("patches out")
    patches.set_title("Layout patches per model")

    kinds = sorted({r["status"] for r in rows}, key=lambda s: (s != "ok", s))
    colours = {"ok": "tab:green", "failed": "tab:red", "timeout": "tab:purple", "memory": "tab:brown",
               "crashed": "black"}
    timed = [[r["time_s"] for r in rows if r["status"] == s and r["time_s"] is not None] for s in kinds]
    if any(timed):
        times.hist(timed, bins=20, stacked=True, color=[colours.get(s, "0.5") for s in kinds], label=kinds)
        times.legend(fontsize=8)
    times.set_xlabel("seconds per model")
    times.set_ylabel("models")
    times.set_title("Run times")

    counts = [sum(r["status"] == s for r in rows) for s in kinds]
    statuses.bar(kinds, counts, color=[colours.get(s, "0.5") for s in kinds])
    for x, n in enumerate(counts):
        statuses.text(x, n, str(n), ha="center", va="bottom")
    statuses.set_title("%d models" % len(rows))
    figure.tight_layout()
    figure.savefig(path, dpi=100, metadata={"Software": None})
    pyplot.close(figure)


def write(output, jobs):
    """The three summary files for every model of the batch (those skipped as done too); returns the rows."""
    rows = [row(job) for job in jobs]
    write_csv(os.path.join(output, "summary.csv"), rows)
    with open(os.path.join(output, "summary.md"), "w") as f:
        f.write(markdown(rows))
    plot(os.path.join(output, "summary.png"), rows)
    return rows
