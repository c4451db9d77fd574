#!/usr/bin/env bash
# Set up, then run the default kick headless in MuJoCo (ball 0.17 m ahead, 0.05 m right; target
# 2 m ahead), print the outcome, write plots and (under Xvfb) a video and a filmstrip.
# Output: results/demo/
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
/usr/bin/python3 tools/plot_joints.py "$out/kick.csv" --out "$out/joints.png" >/dev/null
echo "wrote $out/kick.json, $out/kick.csv"
echo "plots: $out/kick.png (CoM/ZMP against time, top view), $out/joints.png (joint angles against limits)"

# the same kick rendered headless (MuJoCo under Xvfb): video, one PNG per phase, a filmstrip.
# NAOKICK_DEMO_RECORD=0 skips it (software rendering takes about half a minute).
if [ "${NAOKICK_DEMO_RECORD:-1}" != 0 ] && command -v xvfb-run >/dev/null; then
  rm -rf "$out/snapshots" && mkdir -p "$out/snapshots"
  xvfb-run -a -s '-screen 0 1280x1024x24' build/sim/kick_sim --record "$out/kick.mp4" \
    --snapshots "$out/snapshots" "$@" >/dev/null 2>&1 || true
  if [ -s "$out/kick.mp4" ]; then
    /usr/bin/python3 - "$out/snapshots" "$out/filmstrip.png" <<'PY'
import os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d, out = sys.argv[1], sys.argv[2]
files = sorted(f for f in os.listdir(d) if f.endswith(".png"))
fig, axes = plt.subplots(2, (len(files) + 1) // 2, figsize=(4 * ((len(files) + 1) // 2), 4.6))
for ax in axes.flat:
    ax.axis("off")
for ax, f in zip(axes.flat, files):
    img = plt.imread(os.path.join(d, f))
    h, w = img.shape[:2]
    ax.imshow(img[int(0.25 * h):int(0.7 * h), int(0.35 * w):int(0.85 * w)])  # around the robot and the ball
    ax.set_title(f[3:-4].replace("_", " "), fontsize=10)
fig.tight_layout()
fig.savefig(out, dpi=80)
PY
    echo "video: $out/kick.mp4, snapshots: $out/snapshots/ (one PNG per phase), filmstrip: $out/filmstrip.png"
  else
    echo "recording failed (try: xvfb-run -a build/sim/kick_sim --record $out/kick.mp4)"
  fi
fi
exit $status
