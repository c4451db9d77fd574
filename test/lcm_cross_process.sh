#!/bin/sh
# Cross-process LCM test (issue 5): in a private network namespace (only its own loopback, so
# nothing can leave this machine) run naokick_bridge, lcm-logger and kick_sim --lcm over
# udpm://239.255.76.67:7667?ttl=0; the CSV must equal the in-process run's byte for byte, the JSON
# every non-timing key, and the lcm-logger log must decode with the generated Python types.
# Exit 77 (ctest SKIP_RETURN_CODE) when no namespace can be created (no root / no CAP_SYS_ADMIN).
# LCM's tools by path: Debian's /usr/bin/lcm-logger (LCM 1.3.1, the library the bridge links); a
# `pip install lcm` puts a newer lcm-logger first on PATH that never wrote the log here.
# The script gives up after NAOKICK_LCM_TEST_TIMEOUT seconds (default 120, below ctest's 300):
# a watchdog sends it SIGTERM, and the EXIT trap stops the bridge, the logger and kick_sim and
# deletes the namespace, so a hang leaves nothing behind.
#   lcm_cross_process.sh BRIDGE KICK_SIM OUTDIR PYTHON_TYPES_DIR DECODE_PY
set -u
bridge=$1; sim=$2; out=$3; pytypes=$4; decode=$5
python=/usr/bin/python3
logger=/usr/bin/lcm-logger
limit=${NAOKICK_LCM_TEST_TIMEOUT:-120}
url='udpm://239.255.76.67:7667?ttl=0'
ns="naokick_lcm_$$_$(date +%N)"
bp=""; lp=""; sp=""; wd=""
# stop PID with SIGNAL, then SIGKILL after 5 s
stop() {
  [ -n "$1" ] || return 0
  kill -"$2" "$1" 2>/dev/null
  i=0
  while kill -0 "$1" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
  kill -KILL "$1" 2>/dev/null
  wait "$1" 2>/dev/null
}
cleanup() {
  trap '' TERM INT
  stop "$sp" TERM; stop "$bp" TERM; stop "$lp" INT
  # the watchdog: its sleep, killed, ends it without the kill (&&)
  [ -n "$wd" ] && { pkill -P "$wd" 2>/dev/null; kill "$wd" 2>/dev/null; }
  ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null
  ip netns del "$ns" 2>/dev/null
}
trap cleanup EXIT
trap 'echo "CHECK FAILED: lcm_cross_process: interrupted or timed out after ${limit} s"; exit 1' INT TERM
fail() { echo "CHECK FAILED: $*"; exit 1; }
[ -x "$logger" ] || fail "$logger not found (apt-get install liblcm-bin)"
( sleep "$limit" && kill -TERM $$ ) >/dev/null 2>&1 &
wd=$!
# run a command in the background and wait for it, so that the traps fire while it runs
run() { "$@" & sp=$!; wait "$sp"; rc=$?; sp=""; return $rc; }

if ! command -v ip >/dev/null 2>&1 || ! ip netns add "$ns" 2>"$out/netns.err"; then
  echo "SKIP: cannot create a network namespace ('ip netns add' needs root and iproute2: $(cat "$out/netns.err" 2>/dev/null))"
  exit 77
fi
ip netns exec "$ns" ip link set lo up || fail "lo up in $ns"
ip netns exec "$ns" ip route add 224.0.0.0/4 dev lo || fail "multicast route on lo in $ns"

cd "$out" || fail "cd $out"
rm -f inproc.csv inproc.json lcm.csv lcm.json bridge.json kick.lcmlog bridge.err logger.err

# 1. the in-process reference (no network involved)
run "$sim" --json inproc.json --log inproc.csv; rc_in=$?

# 2. logger and bridge inside the namespace, then kick_sim --lcm
ip netns exec "$ns" "$logger" -f --lcm-url="$url" kick.lcmlog >logger.err 2>&1 &
lp=$!
# --state-timeout 2: this test is about byte identity across processes, not the watchdog (its own
# test: lcm_bridge_test StateTimeout...); at 0.1 s a loaded CI machine that stalls the plant for
# 0.1 s between two states made the bridge start a new session mid-kick
ip netns exec "$ns" "$bridge" --lcm "$url" --state-timeout 2 --stats bridge.json --exit-after 60 2>bridge.err &
bp=$!
i=0
while [ ! -e kick.lcmlog ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
sleep 1
[ -e kick.lcmlog ] || fail "$logger wrote no kick.lcmlog within 5 s: $(cat logger.err)"
# at the robot's 10 ms (--lcm-period 0.01): lock-step alone runs about 1200 ticks/s, and the logger,
# a passive receiver that cannot ask again, lost up to a third of them on a loaded machine (ctest with
# three busy loops: 6 of 8 runs under the 90 % below; a 4 MiB socket buffer did not help)
run ip netns exec "$ns" "$sim" --lcm "$url" --lcm-timeout 5 --lcm-period 0.01 --json lcm.json --log lcm.csv; rc_lcm=$?
sleep 1
kill -TERM "$bp" 2>/dev/null; wait "$bp"; rc_bridge=$?; bp=""
stop "$lp" INT; lp=""
cat bridge.err

[ "$rc_in" -eq 0 ] || fail "in-process kick_sim exit $rc_in"
[ "$rc_lcm" -eq "$rc_in" ] || fail "kick_sim --lcm exit $rc_lcm, in-process $rc_in"
[ "$rc_bridge" -eq 0 ] || fail "naokick_bridge exit $rc_bridge"
cmp inproc.csv lcm.csv || fail "the CSV of the LCM run differs from the in-process run; bridge stats: $(cat bridge.json 2>/dev/null)"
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
run env PYTHONPATH="$pytypes" "$python" "$decode" kick.lcmlog lcm.csv || fail "the lcm-logger log does not decode"
echo "lcm_cross_process: passed"
