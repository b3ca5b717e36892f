#!/usr/bin/env bash
# The plain Python reference (tools/reference/reference.py) against tillsim on 210 fields: every
# method's total, which methods cannot work a field, and the best. 200 come from tillsim sweep over
# the ranges of scenarios/sweeps/million.yaml, in the paper's setting and four others (headland,
# plow width, turning radius, land width, rounding, inner pattern, corner distance, one mixed
# headland strip, arc radius, speed); 10 from tillsim run, on the edges of what can be worked; and
# the operations of every method on three fields, one by one, against tillsim run's events.csv.
#   reference_test.sh TILLSIM REPO_ROOT
# tillsim prints 12 significant digits, so a total must print the same 12 digits from the
# reference: closer than 1e-9 is not enough, as the reference is meant to be the same arithmetic.
# Exit 77 (skip) without a Python 3.
set -euo pipefail
tillsim=${1:?usage: reference_test.sh TILLSIM REPO_ROOT}
root=${2:?usage: reference_test.sh TILLSIM REPO_ROOT}
root=$(cd "$root" && pwd)  # the sweep files name the base scenario from another directory
py=/usr/bin/python3
[ -x "$py" ] || py=$(command -v python3 || true)
if [ -z "$py" ]; then
  echo "reference_test: no python3, skipped"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# NAME COUNT_RATIO COUNT_AREA 'SET KEYS (YAML)' REFERENCE OPTIONS…
check() {
  local name=$1 nr=$2 na=$3 set=$4
  shift 4
  cat > "$tmp/$name.yaml" <<EOF
schema_version: 1
name: reference $name
scenario: "$root/scenarios/paper/default.yaml"
set: {plan.peripheral: best$set}
axes:
  ratio: {from: 1, to: 10, count: $nr}
  area_m2: {from: 1000, to: 10000, count: $na}
outputs: [totals, methods]
EOF
  if ! "$tillsim" sweep "$tmp/$name.yaml" --out "$tmp/$name.tillsim.csv" -q > /dev/null 2> "$tmp/err"; then
    echo "reference_test: FAILED: tillsim sweep ($name):" && cat "$tmp/err" && exit 1
  fi
  if ! "$py" "$root/tools/reference/reference.py" --count-ratio "$nr" --count-area "$na" "$@" \
      > "$tmp/$name.reference.csv" 2> "$tmp/err"; then
    echo "reference_test: FAILED: reference.py $* ($name):" && cat "$tmp/err" && exit 1
  fi
  echo "$name $*" >> "$tmp/settings"
}

check paper 10 10 ''
check narrow 5 5 ', field.headland_m: 5, implement.width_m: 0.5' --headland 5 --plow-width 0.5
check wide 5 5 ', field.headland_m: 10.3, implement.width_m: 1.23, tractor.min_turn_radius_m: 4.1' \
  --headland 10.3 --plow-width 1.23 --radius 4.1
check options 5 5 ', plan.inner_pattern: casting, plan.corner_distance: physical, plan.mixed_headland_strips: 1, plan.arc_radius_m: 6, plan.section_m: 10' \
  --inner-pattern casting --corner-distance physical --mixed-headland-strips 1 --arc-radius 6 --section 10
check rounding 5 5 ', plan.pass_rounding: nearest, implement.width_m: 0.9, plan.section_m: 2.9, field.headland_m: 4.4, implement.speed_m_s: 1.3' \
  --pass-rounding nearest --plow-width 0.9 --section 2.9 --headland 4.4 --speed 1.3

# -B: importing the reference leaves no __pycache__ in the source tree.
"$py" -B - "$tmp" "$tillsim" "$root" <<'EOF'
import csv, importlib.util, json, subprocess, sys
tmp, tillsim, root = sys.argv[1:4]
columns = ["total_s", "mixed_s", "back_s", "semi_continuous_s", "continuous_s"]
fields = values = skipped = refused = 0
bad = []
for line in open(tmp + "/settings"):
    name = line.split()[0]
    t = list(csv.DictReader(open("%s/%s.tillsim.csv" % (tmp, name), newline="")))
    r = list(csv.DictReader(open("%s/%s.reference.csv" % (tmp, name), newline="")))
    if len(t) != len(r):
        bad.append("%s: %d fields in tillsim's CSV, %d from the reference" % (name, len(t), len(r)))
        continue
    for a, b in zip(t, r):
        fields += 1
        where = "%s: point %s, W = %s m, L = %s m" % (name, a["point"], a["width_m"], a["length_m"])
        # The same field: tillsim's W and L are the reference's, to the digits printed.
        if a["point"] != b["point"] or a["width_m"] != "%.12g" % float(b["width_m"]) \
                or a["length_m"] != "%.12g" % float(b["length_m"]):
            bad.append("%s: the reference has another field: W = %s, L = %s" % (where, b["width_m"], b["length_m"]))
            continue
        if (a["status"] == "skipped") != (b["method"] == "skipped"):
            bad.append("%s: tillsim %s (%s), the reference %s" % (where, a["status"], a["reason"],
                                                                   "skipped" if b["method"] == "skipped" else "works it"))
            continue
        if a["status"] == "skipped":
            skipped += 1
            continue
        if a["method"] != b["method"]:
            bad.append("%s: best is %s in tillsim, %s in the reference" % (where, a["method"], b["method"]))
        for c in columns:
            if (a[c] == "") != (b[c] == ""):
                bad.append("%s: %s is %s in tillsim, %s in the reference" % (
                    where, c, repr(a[c]) if a[c] else "unworkable", repr(b[c]) if b[c] else "unworkable"))
                continue
            if a[c] == "":
                refused += 1
                continue
            values += 1
            mine = float(b[c])
            if "%.12g" % mine != a[c]:
                rel = abs(mine - float(a[c])) / abs(float(a[c]))
                bad.append("%s: %s is %s in tillsim, %r in the reference (relative difference %.3g%s)" % (
                    where, c, a[c], mine, rel, "" if rel > 1e-9 else ", within 1e-9 but not the same 12 digits"))

# Fields on the edges of what can be worked, one `tillsim run` each, against the reference's module:
# W and L at 2l + b and just under, min(W, L) at the continuous ring's 2·r1 + 2·(l − b/2) and just
# under, the headland and the land at b and just under.
spec = importlib.util.spec_from_file_location("reference", root + "/tools/reference/reference.py")
reference = importlib.util.module_from_spec(spec)
spec.loader.exec_module(reference)
edges = [(14.7, 100, {}), (14.69, 100, {}), (100, 14.7, {}), (100, 14.69, {}), (20.3, 50, {}), (20.29, 50, {}),
         (30, 60, {"headland_m": 0.7}), (30, 60, {"headland_m": 0.69}), (30, 60, {"section_m": 0.7}),
         (30, 60, {"section_m": 0.69})]
keys = {"headland_m": "field.headland_m", "section_m": "plan.section_m"}
for width, length, more in edges:
    fields += 1
    where = "edge: W = %g m, L = %g m%s" % (width, length, "".join(", %s = %g" % (keys[k], v) for k, v in more.items()))
    sets = ["field.width_m=%r" % width, "field.length_m=%r" % length, "clearance.mode=off"]
    sets += ["%s=%r" % (keys[k], v) for k, v in more.items()]
    cmd = [tillsim, "run", root + "/scenarios/paper/default.yaml", "--summary-json", tmp + "/edge.json"]
    for x in sets:
        cmd += ["--set", x]
    run = subprocess.run(cmd, capture_output=True, text=True)
    s = dict(reference.PAPER, width_m=float(width), length_m=float(length), **more)
    results, best = reference.simulate(s)
    if run.returncode not in (0, 2):
        bad.append("%s: tillsim run failed (%d): %s" % (where, run.returncode, run.stderr.strip()))
        continue
    if (run.returncode == 2) != (results is None):
        bad.append("%s: tillsim %s, the reference %s" % (where, "refuses it (%s)" % run.stderr.strip()
                                                         if run.returncode else "works it",
                                                         "refuses it (%s)" % best if results is None else "works it"))
        continue
    if results is None:
        skipped += 1
        continue
    with open(tmp + "/edge.json") as f:
        summary = json.load(f)
    if summary["method"] != best:
        bad.append("%s: best is %s in tillsim, %s in the reference" % (where, summary["method"], best))
    for m in reference.METHODS:
        theirs = summary["methods"].get(m)
        mine = results[m] if isinstance(results[m], float) else None
        if (theirs is None) != (mine is None):
            bad.append("%s: %s is %s in tillsim, %s in the reference" % (
                where, m, theirs["total_s"] if theirs else "unworkable", mine if mine is not None else results[m]))
        elif mine is None:
            refused += 1
        else:
            values += 1
            if "%.12g" % mine != "%.12g" % theirs["total_s"]:
                bad.append("%s: %s is %r in tillsim, %r in the reference" % (where, m, theirs["total_s"], mine))

# The order of the operations, which 12 digits of a total cannot show (summed in another order,
# the totals differ in their last bits): each method's operations on three fields against
# tillsim run's events.csv, kind, turn type and paper measure (printed to 6 decimals) one by one.
ops = 0
for width, length in ((50.0, 200.0), (31.6227766017, 31.6227766017), (33.3, 60.1)):
    s = dict(reference.PAPER, width_m=width, length_m=length)
    for m in reference.METHODS:
        where = "operations: W = %g m, L = %g m, %s" % (width, length, m)
        out = "%s/%s" % (tmp, m)
        run = subprocess.run([tillsim, "run", root + "/scenarios/paper/default.yaml", "--out", out, "--set",
                              "plan.peripheral=" + m, "--set", "clearance.mode=off", "--set", "field.width_m=%r" % width,
                              "--set", "field.length_m=%r" % length], capture_output=True, text=True)
        if run.returncode != 0:
            bad.append("%s: tillsim run failed (%d): %s" % (where, run.returncode, run.stderr.strip()))
            continue
        with open(out + "/events.csv", newline="") as f:
            events = list(csv.DictReader(f))
        plan = reference.build(s, m).ops
        if len(events) != len(plan):
            bad.append("%s: %d operations in tillsim, %d in the reference" % (where, len(events), len(plan)))
        for i, (e, (kind, x, turn_type)) in enumerate(zip(events, plan)):
            measure = float(e["interval_m"] if kind in ("turn", "corner") else e["length_m"])
            if e["kind"] != kind or (e["turn_type"] or None) != turn_type or (kind != "transfer" and abs(measure - x) > 1e-6):
                bad.append("%s: operation %d is %s %s %s in tillsim, %s %s %r in the reference" % (
                    where, i, e["kind"], e["turn_type"], measure, kind, turn_type or "", x))
                break
            ops += 1

if bad:
    print("reference_test: FAILED: %d differences between tillsim and the Python reference:" % len(bad))
    print("\n".join("  " + x for x in bad[:30]))
    if len(bad) > 30:
        print("  … and %d more" % (len(bad) - 30))
    sys.exit(1)
print("reference_test: %d fields (%d refused by both), %d totals equal to the 12 digits tillsim prints, "
      "%d methods unworkable in both; %d operations in tillsim's order" % (fields, skipped, values, refused, ops))
EOF
