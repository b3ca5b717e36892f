#!/usr/bin/python3
"""The Python reference (reference.py) and tillsim on the same fields, in one sitting, one core each.

  tools/reference/side_by_side.py [--rounds 4] [--count-ratio 100 --count-area 100]
                                  [--tillsim build/bin/tillsim] [--bench build/bin/tillsim_bench]

Rounds alternate, Python then tillsim, so that whatever else loads the machine weighs on both:
(a) one field, the paper's 1 ha field, semi_continuous and best (tillsim: BM_OneField/2 and /4 of
tillsim_bench; Python: the same plan and prices in a loop), (b) a sweep of count-ratio ×
count-area fields over the ranges of scenarios/sweeps/million.yaml with best (tillsim sweep -j 1;
the reference in one process). Every round checks that the reference's totals are the CSV's.
"""

import argparse
import csv
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ left in the source tree
import reference  # noqa: E402

METHOD_COLUMNS = ["total_s"] + [m + "_s" for m in reference.METHODS]


def python_one_field(methods, min_time_s):
    # As Google Benchmark does: repeat until the loop has run long enough, report the mean.
    s = dict(reference.PAPER)
    n = 0
    wall0, cpu0 = time.perf_counter(), time.process_time()
    while True:
        reference.simulate(s, methods)
        n += 1
        wall = time.perf_counter() - wall0
        if wall >= min_time_s:
            break
    return 1e6 * wall / n, 1e6 * (time.process_time() - cpu0) / n


def tillsim_one_field(bench):
    try:
        out = subprocess.run([bench, "--benchmark_filter=BM_OneField/(2|4)$", "--benchmark_format=json"],
                             check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        sys.exit("cannot run %s: %s" % (bench, e))
    times = {}
    for b in json.loads(out)["benchmarks"]:
        assert b["time_unit"] == "us", b
        times[b["name"]] = (b["real_time"], b["cpu_time"])
    return times["BM_OneField/2"], times["BM_OneField/4"]


def timed(cmd, stdout):
    start = time.perf_counter()
    try:
        r = subprocess.run(cmd, stdout=stdout, stderr=subprocess.PIPE, text=True)
    except OSError as e:  # e.g. a binary being relinked by a build
        sys.exit("cannot run %s: %s" % (cmd[0], e))
    took = time.perf_counter() - start
    if r.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stderr))
    return took, r.stderr


def compare(tillsim_csv, reference_csv):
    """Mismatches between tillsim's rows and the reference's, to the 12 digits tillsim prints."""
    with open(tillsim_csv, newline="") as f:
        t = list(csv.DictReader(f))
    with open(reference_csv, newline="") as f:
        r = list(csv.DictReader(f))
    bad, values = [], 0
    if len(t) != len(r):
        return ["%d rows in tillsim's CSV, %d in the reference's" % (len(t), len(r))], 0
    for a, b in zip(t, r):
        where = "point %s (W %s, L %s)" % (a["point"], a["width_m"], a["length_m"])
        if a["point"] != b["point"] or a["width_m"] != "%.12g" % float(b["width_m"]) \
                or a["length_m"] != "%.12g" % float(b["length_m"]):
            bad.append("%s: another field in the reference: %s" % (where, b))
            continue
        if (a["status"] == "skipped") != (b["method"] == "skipped"):
            bad.append("%s: tillsim %s (%s), reference %s" % (where, a["status"], a["reason"], b["method"]))
            continue
        if a["status"] == "skipped":
            continue
        if a["method"] != b["method"]:
            bad.append("%s: best is %s in tillsim, %s in the reference" % (where, a["method"], b["method"]))
        for c in METHOD_COLUMNS:
            mine = "%.12g" % float(b[c]) if b[c] else ""
            if mine != a[c]:
                bad.append("%s: %s is %r in tillsim, %r in the reference" % (where, c, a[c], b[c]))
            values += 1
    return bad, values


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=4)
    ap.add_argument("--count-ratio", type=int, default=100)
    ap.add_argument("--count-area", type=int, default=100)
    ap.add_argument("--tillsim", default=os.path.join(ROOT, "build", "bin", "tillsim"))
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "bin", "tillsim_bench"))
    ap.add_argument("--min-time", type=float, default=1.0, help="seconds of each Python one-field loop")
    args = ap.parse_args()
    start_load = os.getloadavg()
    print("load average at the start: %.2f %.2f %.2f (%d cores)" % (start_load + (os.cpu_count(),)))

    tmp = tempfile.mkdtemp(prefix="side_by_side.")
    try:
        side_by_side(args, tmp, start_load)
    finally:
        shutil.rmtree(tmp)


def side_by_side(args, tmp, start_load):
    fields = args.count_ratio * args.count_area
    sweep_yaml = os.path.join(tmp, "sweep.yaml")
    with open(sweep_yaml, "w") as f:
        # million.yaml's ranges with smaller counts, and tillsim's default outputs.
        f.write("schema_version: 1\nname: side by side\nscenario: %s\nset: {plan.peripheral: best}\n"
                "axes:\n  ratio: {from: 1, to: 10, count: %d}\n  area_m2: {from: 1000, to: 10000, count: %d}\n"
                % (json.dumps(os.path.join(ROOT, "scenarios", "paper", "default.yaml")), args.count_ratio,
                   args.count_area))

    # The paper's field first: the reference's four totals against tillsim run's.
    summary_json = os.path.join(tmp, "summary.json")
    subprocess.run([args.tillsim, "run", os.path.join(ROOT, "scenarios", "paper", "default.yaml"),
                    "--set", "clearance.mode=off", "--summary-json", summary_json],
                   check=True, stdout=subprocess.DEVNULL)
    with open(summary_json) as f:
        summary = json.load(f)
    mine, best = reference.simulate(dict(reference.PAPER))
    for m in reference.METHODS:
        if "%.12g" % mine[m] != "%.12g" % summary["methods"][m]["total_s"]:
            sys.exit("the paper's field: %s is %r in tillsim, %r in the reference"
                     % (m, summary["methods"][m]["total_s"], mine[m]))
    print("the paper's field: the four totals agree with tillsim run (12 digits); best %s %.2f s" % (best, mine[best]))

    rows = []
    for k in range(1, args.rounds + 1):
        py_semi = python_one_field(["semi_continuous"], args.min_time)
        py_best = python_one_field(list(reference.METHODS), args.min_time)
        ts_semi, ts_best = tillsim_one_field(args.bench)
        ref_csv, ts_csv = os.path.join(tmp, "reference.csv"), os.path.join(tmp, "tillsim.csv")
        with open(ref_csv, "w") as out:
            py_sweep, py_err = timed([sys.executable, os.path.join(HERE, "reference.py"),
                                      "--count-ratio", str(args.count_ratio), "--count-area", str(args.count_area)], out)
        for p in (ts_csv, ts_csv + ".sums", ts_csv + ".meta.json"):
            if os.path.exists(p):
                os.remove(p)
        ts_sweep, _ = timed([args.tillsim, "sweep", sweep_yaml, "--out", ts_csv, "-q", "-j", "1"], subprocess.DEVNULL)
        bad, values = compare(ts_csv, ref_csv)
        if bad:
            print("\n".join(bad[:20]))
            sys.exit("round %d: %d of the sweep's values differ between the reference and tillsim" % (k, len(bad)))
        rows.append((py_semi, ts_semi, py_best, ts_best, py_sweep, ts_sweep))
        print("round %d: one field semi_continuous: python %.1f us, tillsim %.1f us (x%.1f); best: python %.1f us, "
              "tillsim %.1f us (x%.1f); sweep of %d fields: python %.2f s, tillsim %.2f s (x%.1f); "
              "%d totals equal to tillsim's 12 digits"
              % (k, py_semi[0], ts_semi[0], py_semi[0] / ts_semi[0], py_best[0], ts_best[0], py_best[0] / ts_best[0],
                 fields, py_sweep, ts_sweep, py_sweep / ts_sweep, values), flush=True)
        print("         (%s)" % py_err.strip(), flush=True)

    # Each round's ratios: one field by wall and by CPU time, the sweep by the processes' wall time.
    ratios = [(ps[0] / ts[0], ps[1] / ts[1], pb[0] / tb[0], pb[1] / tb[1], pw / tw) for ps, ts, pb, tb, pw, tw in rows]
    print("per-core ratios, python time / tillsim time (median of %d rounds, min-max):" % len(rows))
    names = ("one field, semi_continuous (wall)", "one field, semi_continuous (cpu)", "one field, best (wall)",
             "one field, best (cpu)", "sweep of %d fields, best (wall)" % fields)
    for i, name in enumerate(names):
        column = [r[i] for r in ratios]
        print("  %-40s x%.1f  (x%.1f-x%.1f)" % (name, statistics.median(column), min(column), max(column)))
    print("sweep: every round's reference totals equal tillsim's CSV on all %d fields" % fields)
    end_load = os.getloadavg()
    print("load average at the end: %.2f %.2f %.2f (%d cores)" % (end_load + (os.cpu_count(),)))
    # This script keeps one core busy; a load well above that is someone else's, and shows in the spread.
    if max(start_load[0], end_load[0]) > 1.5:
        print("note: other processes were loading the machine (load above 1.5 for this one-core run); the "
              "timings are noisy, see the rounds' spread")


if __name__ == "__main__":
    main()
