#!/usr/bin/env bash
# UI frames per second of the studio in a real window (Xvfb, Mesa llvmpipe) while the Study
# panel sweeps a spatial Q map in the background and the shipped DQN flies at x1
# (docs/studio-sweep-fps.json: a 0.05 m grid, 81 x 81 cells). Samples the status file once a
# second and prints the median UI fps with the sweep running and without it.
#   scripts/studio_sweep_fps.sh [AVT_BINARY]   (default build/bin/avt)
set -euo pipefail
cd "$(dirname "$0")/.."
avt=${1:-build/bin/avt}
status=$(mktemp -d)/status.json
xvfb-run -a -s "-screen 0 1600x900x24" "$avt" studio --ui-script docs/studio-sweep-fps.json \
  --status-file "$status" --out "$(dirname "$status")/out" > "$(dirname "$status")/studio.log" 2>&1 &
pid=$!
samples=$(dirname "$status")/samples.txt
echo "# t_s ui_fps study_busy cells_done cells_total sim_step" > "$samples"
t=0
while kill -0 "$pid" 2> /dev/null; do
  sleep 1
  t=$((t + 1))
  [ -f "$status" ] || continue
  /usr/bin/python3 - "$status" "$t" >> "$samples" << 'PY' || true
import json, sys
s = json.load(open(sys.argv[1]))
st = s.get("study", {})
print(sys.argv[2], round(s["ui_fps"], 1), int(st.get("busy", False)), st.get("done", 0), st.get("total", 0), s["sim"]["step"])
PY
done
wait "$pid" || { cat "$(dirname "$status")/studio.log"; exit 1; }
cat "$samples"
/usr/bin/python3 - "$samples" << 'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if not l.startswith("#")]
busy = [float(r[1]) for r in rows if r[2] == "1"]
idle = [float(r[1]) for r in rows if r[2] == "0" and float(r[1]) > 0]
print(f"sweep running: median {statistics.median(busy):.1f} UI fps, min {min(busy):.1f} over {len(busy)} s" if busy else "no sample while sweeping")
print(f"no sweep:      median {statistics.median(idle):.1f} UI fps, min {min(idle):.1f} over {len(idle)} s" if idle else "no idle sample")
PY
