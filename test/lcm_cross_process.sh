#!/bin/sh
# Cross-process LCM test (issue 5): in a private network namespace (only its own loopback, so
# nothing can leave this machine) run naokick_bridge, lcm-logger and kick_sim --lcm over
# udpm://239.255.76.67:7667?ttl=0; the CSV must equal the in-process run's byte for byte, the JSON
# every non-timing key, and the lcm-logger log must decode with the generated Python types.
# Exit 77 (ctest SKIP_RETURN_CODE) when no namespace can be created (no root / no CAP_SYS_ADMIN).
#   lcm_cross_process.sh BRIDGE KICK_SIM OUTDIR PYTHON_TYPES_DIR DECODE_PY
set -u
bridge=$1; sim=$2; out=$3; pytypes=$4; decode=$5
python=/usr/bin/python3
url='udpm://239.255.76.67:7667?ttl=0'
ns="naokick_lcm_$$_$(date +%N)"
bp=""; lp=""
cleanup() {
  [ -n "$bp" ] && kill -TERM "$bp" 2>/dev/null
  [ -n "$lp" ] && kill -INT "$lp" 2>/dev/null
  wait 2>/dev/null
  ip netns del "$ns" 2>/dev/null
}
trap cleanup EXIT
trap 'exit 1' INT TERM
fail() { echo "CHECK FAILED: $*"; exit 1; }

if ! command -v ip >/dev/null 2>&1 || ! ip netns add "$ns" 2>"$out/netns.err"; then
  echo "SKIP: cannot create a network namespace ('ip netns add' needs root and iproute2: $(cat "$out/netns.err" 2>/dev/null))"
  exit 77
fi
ip netns exec "$ns" ip link set lo up || fail "lo up in $ns"
ip netns exec "$ns" ip route add 224.0.0.0/4 dev lo || fail "multicast route on lo in $ns"

cd "$out" || fail "cd $out"
rm -f inproc.csv inproc.json lcm.csv lcm.json bridge.json kick.lcmlog bridge.err logger.err

# 1. the in-process reference (no network involved)
"$sim" --json inproc.json --log inproc.csv; rc_in=$?

# 2. logger and bridge inside the namespace, then kick_sim --lcm
ip netns exec "$ns" lcm-logger -f --lcm-url="$url" kick.lcmlog >logger.err 2>&1 &
lp=$!
ip netns exec "$ns" "$bridge" --lcm "$url" --stats bridge.json --exit-after 60 2>bridge.err &
bp=$!
i=0
while [ ! -e kick.lcmlog ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
sleep 1
ip netns exec "$ns" "$sim" --lcm "$url" --lcm-timeout 5 --json lcm.json --log lcm.csv; rc_lcm=$?
sleep 1
kill -TERM "$bp" 2>/dev/null; wait "$bp"; rc_bridge=$?; bp=""
kill -INT "$lp" 2>/dev/null; wait "$lp" 2>/dev/null; lp=""
cat bridge.err

[ "$rc_in" -eq 0 ] || fail "in-process kick_sim exit $rc_in"
[ "$rc_lcm" -eq "$rc_in" ] || fail "kick_sim --lcm exit $rc_lcm, in-process $rc_in"
[ "$rc_bridge" -eq 0 ] || fail "naokick_bridge exit $rc_bridge"
cmp inproc.csv lcm.csv || fail "the CSV of the LCM run differs from the in-process run"
echo "CSV identical: $(($(wc -l <lcm.csv) - 1)) ticks"
"$python" - <<'PY' || fail "JSON or bridge stats"
import json, sys
a, b = json.load(open("inproc.json")), json.load(open("lcm.json"))
timing = {"engine_tick_us", "mj_step_us", "wall_time_s", "realtime_factor"}
diff = [k for k in a if k not in timing and a[k] != b.get(k)]
if diff or set(a) != set(b):
    sys.exit("JSON keys differ: %s" % diff)
s = json.load(open("bridge.json"))
if s["ticks"] != a["ticks"] or s["undecodable"] or s["stale"] or s["publish_errors"]:
    sys.exit("bridge stats: %s" % s)
lat = s["latency_us"]
print("bridge latency state received -> command published over %d ticks: median %.0f us, p99 %.0f us, max %.0f us; "
      "command %d bytes; kick_sim round trip median %.0f us" %
      (lat["count"], lat["median"], lat["p99"], lat["max"], s["command_bytes"], b["engine_tick_us"]["median"]))
PY
PYTHONPATH="$pytypes" "$python" "$decode" kick.lcmlog lcm.csv || fail "the lcm-logger log does not decode"
echo "lcm_cross_process: passed"
