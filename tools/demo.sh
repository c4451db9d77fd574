#!/usr/bin/env bash
# Set up, then run the default kick headless in MuJoCo (ball 0.17 m ahead, 0.05 m right; target
# 2 m ahead), print the outcome and write plots.   Output: results/demo/
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
out=results/demo
mkdir -p "$out"
status=0
build/sim/kick_sim --json "$out/kick.json" --log "$out/kick.csv" "$@" || status=$?
/usr/bin/python3 - "$out/kick.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
b = s["ball"]
print(f"status {s['status']}  leg {s['kick_leg']}  mode {s['kick_mode']}  kick {s['kick_duration_s']:.2f} s")
print(f"ball {b['distance_m']:.2f} m at {b['direction_deg']:.1f} deg (target {b['target_direction_deg']:.1f} deg, "
      f"error {b['direction_error_deg']:.1f} deg), launch {b['launch_speed_mps']:.2f} m/s")
print(f"CoM max deviation {s['com_max_deviation_m']*1000:.1f} mm, tick {s['engine_tick_us']['median']:.1f} us median, "
      f"realtime x{s['realtime_factor']:.0f}")
PY
/usr/bin/python3 tools/plot_kick.py "$out/kick.csv" --json "$out/kick.json" --out "$out/kick.png" >/dev/null
echo "wrote $out/kick.json, $out/kick.csv, $out/kick.png"
exit $status
