#!/usr/bin/python3
"""A plain Python implementation of tillsim's discrete model under the paper time model.

It builds each peripheral method's operations from the field's geometry the way the discrete
planner does (sim/plan/: the inner block in lands, then the method's headland work, transfers
where an operation does not start where the last one ended) and prices them with the paper's
regressions (sim/timing/paper_time_model.cpp), summing the durations in order as the event
kernel's clock does. Clearance is off and nothing places the machine: under the paper model a
total reads only each operation's kind, paper measures and turn type, which placing the
machine never changes. Standard library only, no state kept from one field to the next.

  reference.py --width 50 --length 200 [--headland 7] [setting options]
  reference.py --count-ratio 100 --count-area 100 [setting options]

The first prints each method's total (repr) and the best; the second plans the grid of
scenarios/sweeps/million.yaml with those counts and prints one CSV line per field, with the time
it took on stderr.

Keys it takes (the paper's values by default, scenarios/paper/default.yaml): field.width_m,
length_m, headland_m; tractor.min_turn_radius_m; implement.width_m, speed_m_s (a moldboard
plow); plan.section_m, pass_rounding, inner_pattern, mixed_headland_strips, corner_distance,
arc_radius_m. Fixed: plan.turn_policy paper, time_model.kind paper with the paper's lines and
transfer_speed_m_s 0, accounting discrete, clearance.mode off. The footprint's keys and
clearance.margin_m move the machine, not the operations, so they change no total; they are left
at their defaults, so the check that the tractor's rear overhang is shorter than the tractor
always passes and is left out.
"""

import argparse
import math
import sys
import time

METHODS = ("mixed", "back", "semi_continuous", "continuous")  # the registry's order (best's ties)

# The paper's setting (scenarios/paper/default.yaml, and the defaults of the keys it leaves out).
PAPER = {
    "width_m": 50.0,
    "length_m": 200.0,
    "headland_m": 7.0,
    "min_turn_radius_m": 2.65,
    "implement_width_m": 0.7,
    "speed_m_s": 1.0,
    "section_m": 7.0,
    "pass_rounding": "ceil",
    "inner_pattern": "gathering",
    "mixed_headland_strips": 2,
    "corner_distance": "headland",
    "arc_radius_m": 3.5,
}

# The paper's measured times (analytic::MeasuredTimes): (slope, intercept) of each line, and V3.
TIMES = {
    "u": (1.1, 4.0),
    "omega": (-0.6, 13.0),
    "figure8": (0.78, 12.0),
    "v": (0.32, 16.0),
    "reverse_run": (1.8, 5.0),
    "corner": (0.8, 8.0),
    "arc_speed_m_s": 0.8,
}

MAX_OPERATIONS = 250000  # plan::kMaxOperations
PI = math.pi
SQRT2 = math.sqrt(2.0)


class Refused(Exception):
    """The method (or, from check_field, every method) cannot work this field."""


def lround(x):
    # C's lround: halves away from zero (Python's round() takes halves to even).
    r = math.floor(abs(x))
    if abs(x) - r >= 0.5:
        r += 1
    return int(r) if x >= 0 else -int(r)


def angle_diff(a, b):
    # path::angle_diff: a − b in (−π, π].
    d = math.fmod(a - b, 2 * PI)
    if d <= -PI:
        d += 2 * PI
    if d > PI:
        d -= 2 * PI
    return d


def norm(dx, dy):
    # Eigen's norm(): the square root of the sum of squares, no hypot scaling.
    return math.sqrt(dx * dx + dy * dy)


def land_range(land, passes, per_land, upwards):
    lo = land * per_land if upwards else max(0, passes - (land + 1) * per_land)
    hi = min(passes, lo + per_land) if upwards else passes - land * per_land
    return lo, hi


def gathering(passes, n):
    # Each land from its centre slot outwards; odd lands are swept downwards from the high end.
    out = []
    upwards = n % 2 == 0 or passes <= n
    land = 0
    while land * n < passes:
        lo, hi = land_range(land, passes, n, upwards)
        m = hi - lo
        c = (m - 1) // 2
        out.append(lo + c)
        for k in range(1, m):
            if c + k < m:
                out.append(lo + c + k)
            if c - k >= 0:
                out.append(lo + c - k)
        land += 1
    return out


def casting(passes, n):
    # Each land from its edges inwards: 0, m−1, 1, m−2, …
    out = []
    land = 0
    while land * n < passes:
        lo, hi = land_range(land, passes, n, True)
        i, j = 0, hi - lo - 1
        while i <= j:
            out.append(lo + i)
            if i != j:
                out.append(lo + j)
            i += 1
            j -= 1
        land += 1
    return out


PATTERNS = {"gathering": gathering, "casting": casting}


def check_field(s):
    """Why no method can work the field (plan::check_geometry), or None."""
    b, l, W, L = s["implement_width_m"], s["headland_m"], s["width_m"], s["length_m"]
    why = []
    if l < b:
        why.append("field.headland_m: must be >= implement.width_m")
    if W - 2 * l < b - 1e-9:
        why.append("field.width_m: must be >= 2*field.headland_m + implement.width_m")
    if L - 2 * l < b - 1e-9:
        why.append("field.length_m: must be >= 2*field.headland_m + implement.width_m")
    if s["section_m"] < b - 1e-9:
        why.append("plan.section_m: must be >= implement.width_m")
    if s["mixed_headland_strips"] not in (1, 2):
        why.append("plan.mixed_headland_strips: must be 1 or 2")
    if 2 * math.ceil(W / b) + 16 * math.ceil(l / b) + 16 > MAX_OPERATIONS:
        why.append("implement.width_m: too many operations per plan")
    return "; ".join(why) if why else None


class Plan:
    """The operations of one method, in order: (kind, paper measure, turn type)."""

    def __init__(self, s):
        self.s = s
        self.b = s["implement_width_m"]
        self.r = s["min_turn_radius_m"]
        self.n = max(1, lround(s["section_m"] / self.b))
        self.pattern = PATTERNS[s["inner_pattern"]]
        self.ops = []
        self.incomplete = False
        # Where the tractor is, nominally: the end of the last operation and its heading.
        self.has_pos = False
        self.px = self.py = self.ph = 0.0

    def strips(self, extent):
        # field::strip_count: 1e-9 absorbs noise such as 21/0.7 = 30.000000000000004.
        ratio = extent / self.b
        if self.s["pass_rounding"] == "ceil":
            n = math.ceil(ratio - 1e-9)
        else:
            n = math.floor(ratio + 0.5 + 1e-9)
        return max(1, int(n))

    def strip_centre(self, j, extent):
        lo = j * self.b
        return lo + min(self.b, max(0.0, extent - lo)) / 2

    def add(self, kind, measure, turn_type, sx, sy, heading, ex, ey, end_heading):
        # A transfer (0 s under the paper model) joins an operation that starts elsewhere; the
        # count of operations, transfers included, is capped.
        if self.has_pos and (norm(sx - self.px, sy - self.py) > 1e-9 or abs(angle_diff(heading, self.ph)) > 1e-9):
            self.ops.append(("transfer", 0.0, None))
        self.px, self.py, self.ph = ex, ey, end_heading
        self.has_pos = True
        if len(self.ops) + 1 >= MAX_OPERATIONS:
            raise Refused("the plan needs more than %d operations" % MAX_OPERATIONS)
        self.ops.append((kind, measure, turn_type))

    def work(self, fx, fy, tx, ty):
        heading = math.atan2(ty - fy, tx - fx)
        self.add("work", norm(tx - fx, ty - fy), None, fx, fy, heading, tx, ty, heading)

    def turn(self, fx, fy, tx, ty, heading, interval):
        # The paper's rule: Ω below 2r, U at or above.
        turn_type = "omega" if interval < 2.0 * self.r - 1e-9 else "u"
        lx, ly = -math.sin(heading), math.cos(heading)
        side = -1.0 if (tx - fx) * lx + (ty - fy) * ly < 0 else 1.0
        k = side * interval
        self.add("turn", interval, turn_type, fx, fy, heading, fx + k * lx, fy + k * ly, heading + PI)

    def reverse_run(self, x, y, heading, length):
        self.add("reverse", length, None, x, y, heading, x, y, heading)

    def corner(self, tx, ty, reverse_m):
        self.add("corner", reverse_m, None, self.px, self.py, self.ph, tx, ty, self.ph + PI / 2)

    def arc(self, fx, fy, tx, ty, heading, radius):
        self.add("arc", PI * radius / 2, None, fx, fy, heading, tx, ty, heading + PI / 2)

    def pass_block(self, x0, y0, x1, y1, along_y, per_land):
        # Passes across the block in the pattern's order, alternating in direction, a turn
        # between each two; a last strip narrower than b is plowed against the block's edge.
        b = self.b
        across = x1 - x0 if along_y else y1 - y0
        lo_across = x0 if along_y else y0
        lo, hi = (y0, y1) if along_y else (x0, x1)
        order = self.pattern(self.strips(across), per_land)

        def centre(j):
            c = (j + 0.5) * b
            return lo_across + (c if (j + 1) * b <= across + 1e-9 else max(across - b / 2, across / 2))

        def ends(i, c):
            a, z = (lo, hi) if i % 2 == 0 else (hi, lo)
            return ((c, a), (c, z)) if along_y else ((a, c), (z, c))

        for i, slot in enumerate(order):
            c = centre(slot)
            (fx, fy), (tx, ty) = ends(i, c)
            self.work(fx, fy, tx, ty)
            if i + 1 == len(order):
                break
            heading = self.ph  # the pass's
            nslot = order[i + 1]
            nc = centre(nslot)
            (nx, ny), _ = ends(i + 1, nc)
            # Between whole slots the interval is |Δj|·b exactly (the turn rule compares it with 2r).
            if (max(slot, nslot) + 1) * b <= across + 1e-9:
                interval = abs(nslot - slot) * b
            else:
                interval = abs(nc - c)
            self.turn(tx, ty, nx, ny, heading, interval)

    def reverse_strips(self, places, band, run):
        # One reverse run per strip of the band at every placement; strips stack along +y.
        for x, y, heading in places:
            for j in range(self.strips(band)):
                self.reverse_run(x, y + self.strip_centre(j, band), heading, run)

    def centred_runs(self, cx, cy, heading, count, run):
        runs = math.ceil(count - 1e-9)
        ax, ay = -math.sin(heading), math.cos(heading)
        for j in range(int(runs)):
            k = (j - (runs - 1) / 2.0) * self.b
            self.reverse_run(cx + k * ax, cy + k * ay, heading, run)

    def ring(self, band, lap, corner_reverse):
        # Laps from the outside in; every lap begins at the straight nearest to where the inner
        # block ended; with corners, one before every straight but the first of the ring.
        first = True
        start = 0
        for k in range(1, self.strips(band) + 1):
            d = self.strip_centre(k - 1, band)
            pieces = lap(d)
            if k == 1 and self.has_pos:
                best = math.inf
                for j, (is_arc, fx, fy, tx, ty, h, radius) in enumerate(pieces):
                    away = norm(fx - self.px, fy - self.py)
                    if not is_arc and away < best - 1e-9:
                        best, start = away, j
            m = start % len(pieces)
            for is_arc, fx, fy, tx, ty, h, radius in pieces[m:] + pieces[:m]:
                if is_arc:
                    self.arc(fx, fy, tx, ty, h, radius)
                    continue
                if corner_reverse is not None and not first:
                    self.corner(fx, fy, corner_reverse(d))
                first = False
                self.work(fx, fy, tx, ty)


def plan_mixed(p, W, L, l):
    # Each headland's middle strip as one land, then its two l × l corners reverse-plowed.
    strips = p.s["mixed_headland_strips"]
    for h in range(2):
        y0, y1 = (0.0, l) if h == 0 else (L - l, L)
        if h < strips:
            p.pass_block(l, y0, W - l, y1, False, p.strips(l))
        else:
            p.incomplete = True
        p.reverse_strips([(l, y0, 0.0), (W - l, y0, PI)], l, l)


def plan_back(p, W, L, l):
    # Each headland in two halves from the middle, reverse-plowed in runs of W/2.
    for h in range(2):
        y0 = 0.0 if h == 0 else L - l
        p.reverse_strips([(W / 2, y0, PI), (W / 2, y0, 0.0)], l, W / 2)


def plan_semi_continuous(p, W, L, l):
    # Laps of four runs in a pinwheel, a corner manoeuvre between each two.
    r = p.r
    physical = p.s["corner_distance"] == "physical"

    def lap(d):
        return [(False, 0.0, d, W - l, d, 0.0, 0.0), (False, W - d, 0.0, W - d, L - l, 0.0, 0.0),
                (False, W, L - d, l, L - d, 0.0, 0.0), (False, d, L, d, l, 0.0, 0.0)]

    p.ring(l, lap, (lambda d: d + r) if physical else (lambda d: l))


def plan_continuous(p, W, L, l):
    # Laps with a working arc of r1 in each corner, then the corner squares in diagonal runs.
    r1 = p.s["arc_radius_m"]
    d_max = p.strip_centre(p.strips(l) - 1, l)
    if min(W, L) - 2 * d_max - 2 * r1 < -1e-9:
        raise Refused("continuous laps need 2*r1 + 2*(l - b/2) <= min(W, L)")

    def lap(d):
        q = [(d + r1, d), (W - d - r1, d), (W - d, d + r1), (W - d, L - d - r1),
             (W - d - r1, L - d), (d + r1, L - d), (d, L - d - r1), (d, d + r1)]
        pieces = []
        for side in range(4):
            a, z, nxt = q[2 * side], q[2 * side + 1], q[(2 * side + 2) % 8]
            pieces.append((False, a[0], a[1], z[0], z[1], 0.0, 0.0))
            pieces.append((True, z[0], z[1], nxt[0], nxt[1], side * PI / 2, r1))
        return pieces

    p.ring(l, lap, None)
    corners = [(l, l, -3 * PI / 4), (W - l, l, -PI / 4), (W - l, L - l, PI / 4), (l, L - l, 3 * PI / 4)]
    for x, y, h in corners:
        p.centred_runs(x, y, h + PI, r1 * SQRT2 / p.b, l * SQRT2)


PLANNERS = {"mixed": plan_mixed, "back": plan_back, "semi_continuous": plan_semi_continuous,
            "continuous": plan_continuous}


def build(s, method):
    """The plan of one method (raises Refused)."""
    W, L, l = s["width_m"], s["length_m"], s["headland_m"]
    p = Plan(s)
    if method in ("semi_continuous", "continuous"):
        p.pass_block(l, l, W - l, L - l, True, p.n)  # inside the ring
    else:
        p.pass_block(0.0, l, W, L - l, True, p.n)  # between the end headlands
    PLANNERS[method](p, W, L, l)
    return p


def duration(op, s):
    kind, x, turn_type = op
    if kind == "work":
        return x / s["speed_m_s"]
    if kind == "turn":
        slope, intercept = TIMES[turn_type]
        return slope * x + intercept
    if kind == "reverse":
        slope, intercept = TIMES["reverse_run"]
        return slope * x + intercept
    if kind == "corner":
        slope, intercept = TIMES["corner"]
        return slope * x + intercept
    if kind == "arc":
        return x / TIMES["arc_speed_m_s"]
    return 0.0  # a transfer


def total(p):
    """The clock after the last operation: each one starts when the one before ends."""
    t = 0.0
    for op in p.ops:
        d = duration(op, p.s)
        if not (math.isfinite(d) and d >= 0):
            raise ValueError("the time model gives %r s for a %s" % (d, op[0]))
        t += d
    return t


def simulate(s, methods=METHODS):
    """{method: total s or 'unworkable: why'} and the best method, or None (with the reason when
    the field is refused as a whole)."""
    why = check_field(s)
    if why:
        return None, why
    results = {}
    best = None
    best_rank = None
    for m in methods:
        try:
            p = build(s, m)
        except Refused as e:
            results[m] = "unworkable: " + str(e)
            continue
        try:
            t = total(p)
        except ValueError as e:
            return None, "%s: %s" % (m, e)
        results[m] = t
        # A plan that leaves part of the field by design is chosen only if nothing else is; then
        # the smallest total; the first in the registry's order on a tie.
        rank = (p.incomplete, t)
        if best_rank is None or rank < best_rank:
            best, best_rank = m, rank
    if best is None:
        return None, "no peripheral method can work this field"
    return results, best


def axis(frm, to, count):
    # The sweep reader's range with a count, each value rounded to 12 significant digits.
    out = []
    for i in range(count):
        x = frm if count == 1 else frm + (to - frm) * float(i) / float(count - 1)
        if math.isfinite(x) and x != 0.0:
            x = float("%.12g" % x)
        out.append(x)
    return out


def sweep_fields(count_ratio, count_area, ratio_range=(1.0, 10.0), area_range=(1000.0, 10000.0)):
    """(point, ratio, area, W, L) in point order, the first axis slowest, as sweep::scenario_at."""
    fields = []
    point = 0
    for ratio in axis(ratio_range[0], ratio_range[1], count_ratio):
        for area in axis(area_range[0], area_range[1], count_area):
            width = math.sqrt(area / ratio)
            fields.append((point, ratio, area, width, ratio * width))
            point += 1
    return fields


def setting(args):
    s = dict(PAPER)
    for key in PAPER:
        value = getattr(args, key, None)
        if value is not None:
            s[key] = value
    return s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--width", dest="width_m", type=float)
    ap.add_argument("--length", dest="length_m", type=float)
    ap.add_argument("--count-ratio", type=int)
    ap.add_argument("--count-area", type=int)
    ap.add_argument("--ratio-range", type=float, nargs=2, default=(1.0, 10.0), metavar=("FROM", "TO"))
    ap.add_argument("--area-range", type=float, nargs=2, default=(1000.0, 10000.0), metavar=("FROM", "TO"))
    ap.add_argument("--headland", dest="headland_m", type=float, help="field.headland_m")
    ap.add_argument("--plow-width", dest="implement_width_m", type=float, help="implement.width_m")
    ap.add_argument("--speed", dest="speed_m_s", type=float, help="implement.speed_m_s")
    ap.add_argument("--radius", dest="min_turn_radius_m", type=float, help="tractor.min_turn_radius_m")
    ap.add_argument("--section", dest="section_m", type=float, help="plan.section_m")
    ap.add_argument("--arc-radius", dest="arc_radius_m", type=float, help="plan.arc_radius_m")
    ap.add_argument("--pass-rounding", choices=("ceil", "nearest"))
    ap.add_argument("--inner-pattern", choices=tuple(PATTERNS))
    ap.add_argument("--corner-distance", choices=("headland", "physical"))
    ap.add_argument("--mixed-headland-strips", type=int, choices=(1, 2))
    args = ap.parse_args(argv)
    s = setting(args)

    if args.count_ratio is not None or args.count_area is not None:
        if args.count_ratio is None or args.count_area is None or args.count_ratio < 1 or args.count_area < 1:
            ap.error("a sweep needs --count-ratio N and --count-area M, both >= 1")
        fields = sweep_fields(args.count_ratio, args.count_area, tuple(args.ratio_range), tuple(args.area_range))
        out = sys.stdout
        out.write("point,ratio,area_m2,width_m,length_m,method,total_s," + ",".join(m + "_s" for m in METHODS) + "\n")
        started = time.perf_counter()
        for point, ratio, area, width, length in fields:
            s["width_m"], s["length_m"] = width, length
            results, best = simulate(s)
            head = "%d,%r,%r,%r,%r" % (point, ratio, area, width, length)
            if results is None:
                out.write("%s,skipped,,%s\n" % (head, "," * (len(METHODS) - 1)))
                continue
            cells = [repr(results[m]) if isinstance(results[m], float) else "" for m in METHODS]
            out.write("%s,%s,%r,%s\n" % (head, best, results[best], ",".join(cells)))
        took = time.perf_counter() - started
        print("reference: %d fields in %.3f s (%.1f us a field)" % (len(fields), took, 1e6 * took / len(fields)),
              file=sys.stderr)
        return 0

    results, best = simulate(s)
    if results is None:
        print("unworkable: %s" % best)
        return 1
    for m in METHODS:
        print("%-16s %s" % (m, repr(results[m]) if isinstance(results[m], float) else results[m]))
    print("%-16s %s %r" % ("best", best, results[best]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
