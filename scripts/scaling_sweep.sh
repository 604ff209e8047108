#!/bin/sh
# Scaling sweep: both planners on generated scenes of 5, 10, 20, 40 and 60 objects; planning time
# and plan size against object count, as CSV and as an SVG plot (python3 standard library).
#   scripts/scaling_sweep.sh [DUET_BINARY] [PER_SIZE] [SEEDS] [OUT_DIR]
# Defaults: build/bin/duet, 3 scenes per size, 1 seed, docs/img. Writes OUT_DIR/scaling.csv,
# OUT_DIR/scaling_time.svg and OUT_DIR/scaling_size.svg.
# Env: SIZES (object counts, default 5,10,20,40,60); LAYOUT (generator layout, default sparse:
# targets apart with at most 3 blockers each, the other objects scattered over the table, so
# that large scenes stay mostly solvable; LAYOUT=dense gives the old sweep, in which nearly
# every scene of 20 or more objects has no solution).
set -eu
duet=${1:-build/bin/duet}
per_size=${2:-3}
seeds=${3:-1}
out=${4:-docs/img}
sizes=${SIZES:-5,10,20,40,60}
layout=${LAYOUT:-sparse}
mkdir -p "$out"
echo "layout $layout; load before: $(uptime)" >&2
"$duet" bench --generated "$sizes" --layout "$layout" --per-size "$per_size" --seeds "$seeds" \
  --csv -o "$out/scaling.csv"
echo "load after: $(uptime)" >&2

python3 - "$out/scaling.csv" "$out" <<'EOF'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
out = sys.argv[2]
data = {}  # planner -> n -> row (R1 row; plan-level columns are the same for both arms)
for r in rows:
    if r["arm"] != "R1":
        continue
    n = int(r["experiment"].split("-")[1])
    data.setdefault(r["planner"], {})[n] = r
colours = {"mcr": "#1f77b4", "rrtconnect": "#d62728"}

def plot(path, title, ylabel, series, logy):
    W, H, L, R, T, B = 560, 380, 70, 20, 40, 50
    xs = sorted({n for s in series.values() for n in s})
    ys = [v for s in series.values() for v in s.values() if v > 0 or not logy]
    if not xs or not ys:
        return
    xmax = max(xs)
    if logy:
        lo, hi = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
        hi = max(hi, lo + 1)
        fy = lambda v: T + (H - T - B) * (1 - (math.log10(max(v, 10**lo)) - lo) / (hi - lo))
        ticks = [10**k for k in range(lo, hi + 1)]
    else:
        top = max(ys) * 1.1 or 1
        fy = lambda v: T + (H - T - B) * (1 - v / top)
        step = 10 ** math.floor(math.log10(top)) if top >= 1 else 0.1
        ticks = [k * step for k in range(int(top / step) + 1)]
    fx = lambda n: L + (W - L - R) * n / xmax
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<text x="{W/2}" y="20" text-anchor="middle" font-size="14">{title}</text>',
         f'<line x1="{L}" y1="{H-B}" x2="{W-R}" y2="{H-B}" stroke="black"/>',
         f'<line x1="{L}" y1="{T}" x2="{L}" y2="{H-B}" stroke="black"/>',
         f'<text x="{(L+W-R)/2}" y="{H-12}" text-anchor="middle">objects in the scene</text>',
         f'<text x="16" y="{(T+H-B)/2}" transform="rotate(-90 16 {(T+H-B)/2})" text-anchor="middle">{ylabel}</text>']
    for n in xs:
        o.append(f'<text x="{fx(n):.1f}" y="{H-B+16}" text-anchor="middle">{n}</text>')
    for t in ticks:
        o.append(f'<line x1="{L}" y1="{fy(t):.1f}" x2="{W-R}" y2="{fy(t):.1f}" stroke="#ddd"/>')
        o.append(f'<text x="{L-6}" y="{fy(t)+4:.1f}" text-anchor="end">{t:g}</text>')
    for i, (name, s) in enumerate(sorted(series.items())):
        pts = sorted(s.items())
        c = colours.get(name.split()[0], "#2ca02c")
        dash = ' stroke-dasharray="5 3"' if "steps" in name else ""
        o.append('<polyline fill="none" stroke="%s" stroke-width="2"%s points="%s"/>' % (
            c, dash, " ".join(f"{fx(n):.1f},{fy(v):.1f}" for n, v in pts)))
        for n, v in pts:
            o.append(f'<circle cx="{fx(n):.1f}" cy="{fy(v):.1f}" r="3" fill="{c}"/>')
        o.append(f'<text x="{L+10}" y="{T+14+16*i}" fill="{c}">{name}</text>')
    o.append("</svg>")
    open(path, "w").write("\n".join(o) + "\n")

plot(f"{out}/scaling_time.svg", "Planning time (median per scene size)", "duet plan wall time (ms)",
     {p: {n: float(r["plan_wall_ms"]) for n, r in d.items()} for p, d in data.items()}, True)
size = {}
for p, d in data.items():
    size[f"{p} removals"] = {n: float(r["removals"]) for n, r in d.items()}
    size[f"{p} steps"] = {n: float(r["steps"]) for n, r in d.items()}
plot(f"{out}/scaling_size.svg", "Plan size (median per scene size)", "count", size, False)
print(f"wrote {out}/scaling.csv, {out}/scaling_time.svg, {out}/scaling_size.svg")
EOF
