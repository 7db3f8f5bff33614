#!/usr/bin/env bash
# The soak: the visualiser's window under Xvfb for MINUTES (default 60), driven by script like a user who
# never stops: at the start of every minute it picks a manoeuvre (cycling through the manoeuvre picker,
# shipped scenarios included), a preset and a speed (dragging the speed slider), through real X mouse
# events (xdotool) aimed at the rectangles the window publishes (YAWLAB_PROBE_FILE), then lets it run.
# Every minute it samples the process' resident memory, the frame rate and the ratio of simulated to wall
# time (the YAWLAB_STATS=1 line), and at the end prints the table and the figures the README reports.
#
#   scripts/soak.sh [MINUTES]          # needs xvfb, xdotool, python3; builds the release binary
#   SOAK_WRAP="heaptrack -o target/soak/heap" scripts/soak.sh 20   # the same under a heap profiler
#
# Output in target/soak/: soak.tsv (one row a minute), stderr.log (the window's), summary.txt.
set -euo pipefail
cd "$(dirname "$0")/.."

minutes="${1:-60}"
out=target/soak
mkdir -p "$out"
rm -f "$out"/probe.json "$out"/stderr.log "$out"/soak.tsv "$out"/summary.txt

for tool in Xvfb xdotool python3; do
    command -v "$tool" >/dev/null || { echo "soak.sh: $tool is not installed (apt-get install xvfb xdotool python3)" >&2; exit 2; }
done
cargo build --release --locked --bin yawlab

display=":$((90 + RANDOM % 9))"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
xvfb=$!
cleanup() { kill "${app:-}" "$xvfb" 2>/dev/null || true; }
trap cleanup EXIT
sleep 1

XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"
export XDG_RUNTIME_DIR
# SOAK_WRAP (optional) is a command the window runs under, such as a heap profiler; the memory sampled is
# then the window's own process, found by its command line.
# shellcheck disable=SC2086
DISPLAY="$display" YAWLAB_STATS=1 YAWLAB_PROBE_FILE="$out/probe.json" ${SOAK_WRAP:-} target/release/yawlab gui \
    2>"$out/stderr.log" &
app=$!
if [ -n "${SOAK_WRAP:-}" ]; then
    for _ in $(seq 50); do
        pid="$(pgrep -n -f '^target/release/yawlab gui' || true)"
        [ -n "$pid" ] && break
        sleep 0.2
    done
    app="${pid:?soak.sh: the window under SOAK_WRAP did not start}"
fi

DISPLAY="$display" python3 - "$minutes" "$app" "$out" <<'PY'
import json, os, re, subprocess, sys, time

minutes, pid, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
probe_path = os.path.join(out, "probe.json")
stats_re = re.compile(r"yawlab: ([\d.]+) fps \| our UI\+scene ([\d.]+) ms mean.*sim/wall (\S+) \(1 s\), (.*)$")
since_re = re.compile(r"([\d.]+) over ([\d.]+) s")

def probe(settled_after=None):
    """The newest probe, waiting for one written after `settled_after` (a wall time)."""
    for _ in range(100):
        try:
            if settled_after is None or os.path.getmtime(probe_path) > settled_after:
                with open(probe_path) as f:
                    return json.load(f)
        except (OSError, ValueError):
            pass
        time.sleep(0.1)
    raise SystemExit("soak.sh: the window wrote no probe")

def xdo(*args):
    subprocess.run(["xdotool", *map(str, args)], check=True)

def centre(rect):
    x, y, w, h = rect
    return int(x + w / 2), int(y + h / 2)

def click(name):
    """Clicks the widget `name`; returns False when the window does not show it."""
    rect = probe(time.time())["widgets"].get(name)
    if rect is None:
        return False
    xdo("mousemove", *centre(rect))
    time.sleep(0.1)
    xdo("click", 1)
    time.sleep(0.6)
    return True

def pick(combo, prefix, k):
    """Opens `combo` and clicks its k-th item (cyclic) among the marks named prefix:*."""
    if not click(combo):
        return None
    items = sorted(n for n in probe(time.time())["widgets"] if n.startswith(prefix + ":"))
    if not items:
        xdo("key", "Escape")
        return None
    item = items[k % len(items)]
    click(item)
    return item.split(":", 1)[1]

def drag_speed(fraction):
    rect = probe(time.time())["widgets"].get("speed")
    if rect is None:
        return
    x, y, w, h = rect
    xdo("mousemove", int(x + 2), int(y + h / 2))
    xdo("mousedown", 1)
    for i in range(1, 11):
        xdo("mousemove", int(x + 2 + (w - 4) * fraction * i / 10), int(y + h / 2))
        time.sleep(0.03)
    xdo("mouseup", 1)

def rss_mib(field="VmRSS"):
    """Resident memory in MiB: VmRSS in all, RssAnon (heap and anonymous maps), RssFile (mapped files,
    such as the rasteriser's LLVM code pages)."""
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024
    return float("nan")

def stats_lines(since_byte):
    with open(os.path.join(out, "stderr.log"), errors="replace") as f:
        f.seek(since_byte)
        text = f.read()
        return text, f.tell()

probe()  # the window is up
time.sleep(2)
fractions = [0.25, 0.35, 0.15, 0.45, 0.30, 0.20]
rows, offset, start = [], 0, time.time()
print("minute\tmanoeuvre\tpreset\tspeed_kmh\trss_mib\tfps\tsim_wall\tsim_wall_span_s\trss_anon_mib\trss_file_mib", flush=True)
for m in range(minutes):
    minute_start = start + 60 * m
    manoeuvre = pick("manoeuvre", "manoeuvre" if m % 3 else "scenario", m // 2)
    preset = pick("preset", "preset", m)
    drag_speed(fractions[m % len(fractions)])
    speed = probe(time.time())["state"]["speed_kmh"]
    time.sleep(max(0.0, minute_start + 60 - time.time()))
    text, offset = stats_lines(offset)
    fps, ratio, span = [], None, 0.0
    for line in text.splitlines():
        s = stats_re.search(line)
        if s:
            fps.append(float(s.group(1)))
            since = since_re.search(s.group(4))
            if since:
                ratio, span = float(since.group(1)), float(since.group(2))
    row = (m + 1, manoeuvre, preset, speed, rss_mib(), sum(fps) / max(len(fps), 1), ratio, span,
           rss_mib("RssAnon"), rss_mib("RssFile"))
    rows.append(row)
    print("\t".join(f"{v:.4f}" if isinstance(v, float) else str(v) for v in row), flush=True)

with open(os.path.join(out, "stderr.log"), errors="replace") as f:
    log = f.read()
errors = [l for l in log.splitlines() if not stats_re.search(l) and re.search(r"error|panic|fault", l, re.I)]
spans = [(r[6], r[7]) for r in rows if r[6] is not None and r[7] > 0]
weighted = sum(r * s for r, s in spans) / max(sum(s for _, s in spans), 1e-9)
worst = max((abs(r - 1) for r, _ in spans), default=float("nan"))
summary = [
    f"minutes: {minutes}",
    f"RSS at 1 min: {rows[0][4]:.1f} MiB; at {minutes} min: {rows[-1][4]:.1f} MiB "
    f"({100 * (rows[-1][4] / rows[0][4] - 1):+.2f} %); max {max(r[4] for r in rows):.1f} MiB",
    f"  of which anonymous: {rows[0][8]:.1f} -> {rows[-1][8]:.1f} MiB; mapped files: {rows[0][9]:.1f} -> {rows[-1][9]:.1f} MiB",
    f"frame rate: mean of the minutes {sum(r[5] for r in rows) / len(rows):.1f} fps, least {min(r[5] for r in rows):.1f}",
    f"sim/wall: {weighted:.5f} weighted over {sum(s for _, s in spans):.0f} s of runs "
    f"({100 * (weighted - 1):+.3f} %), worst minute {100 * worst:.3f} %",
    f"error lines in the log: {len(errors)}",
] + [f"  {e}" for e in errors[:20]]
print("\n".join(summary))
with open(os.path.join(out, "soak.tsv"), "w") as f:
    f.write("minute\tmanoeuvre\tpreset\tspeed_kmh\trss_mib\tfps\tsim_wall\tsim_wall_span_s\trss_anon_mib\trss_file_mib\n")
    for r in rows:
        f.write("\t".join(str(v) for v in r) + "\n")
with open(os.path.join(out, "summary.txt"), "w") as f:
    f.write("\n".join(summary) + "\n")
PY
