#!/bin/sh
# kick_sim --lola + naokick_lola (issue 14), two processes over a Unix socket in the build tree.
#   lola_closed_loop.sh kick   KICK_SIM NAOKICK_LOLA CONFIG OUTDIR
#     the default kick through LoLA must reach the same ball outcome as kick_sim --config CONFIG
#     --fixed-ball in-process (final ball within 1 cm; naokick_lola's request keeps its --ball, so
#     the in-process engine is given the same: it decides from the ball it sees whether the foot's
#     way back rises over it), both runs status ok, no bad message, one answer per
#     sensor message; prints both balls, the difference and naokick_lola's cycle timing.
#   lola_closed_loop.sh sigterm KICK_SIM NAOKICK_LOLA CONFIG OUTDIR
#     SIGTERM to naokick_lola while it holds the stand: it ramps the stiffness down over --ramp-out
#     (answering every message meanwhile) and exits 0 in mode off.
set -u
mode=$1; sim=$2; lola=$3; config=$4; out=$5
python=/usr/bin/python3
fail() { echo "CHECK FAILED: $*"; exit 1; }
# one directory per mode: ctest -j runs both at once
out="$out/$mode"
mkdir -p "$out" && cd "$out" || fail "cd $out"
sock="$out/robocup"
rm -f "$sock" inproc.json lola.json stats.json lola.err sim.err

if [ "$mode" = kick ]; then
  "$sim" --config "$config" --fixed-ball --json inproc.json >/dev/null; rc_in=$?
  "$sim" --config "$config" --lola "$sock" --json lola.json 2>sim.err &
  sp=$!
  "$lola" --socket "$sock" --config "$config" --kick --ball 0.17,-0.05 --target 2,0 --stats stats.json 2>lola.err
  rc_lola=$?
  wait "$sp"; rc_sim=$?
  cat lola.err sim.err
  [ "$rc_in" -eq 0 ] || fail "in-process kick_sim exit $rc_in"
  [ "$rc_sim" -eq 0 ] || fail "kick_sim --lola exit $rc_sim"
  [ "$rc_lola" -eq 1 ] || fail "naokick_lola exit $rc_lola (expected 1: LoLA closed the connection)"
  grep -q "LoLA closed the connection" lola.err || fail "naokick_lola did not report the closed connection"
  "$python" - <<'PY' || fail "outcome"
import json, math, sys
a, b, s = json.load(open("inproc.json")), json.load(open("lola.json")), json.load(open("stats.json"))
fa, fb = a["ball"]["final"], b["ball"]["final"]
d = math.dist(fa, fb)
print("in-process ball %.4f, %.4f (%.3f m); through LoLA %.4f, %.4f (%.3f m); difference %.1f mm" %
      (fa[0], fa[1], a["ball"]["distance_m"], fb[0], fb[1], b["ball"]["distance_m"], 1000 * d))
t = s["cycle_us"]
print("naokick_lola: %d cycles, %d engine ticks; decode+tick+encode median %.1f us, p99 %.1f us, max %.1f us"
      % (s["cycles"], s["engine_ticks"], t["median"], t["p99"], t["max"]))
errors = []
if a["status"] != "ok" or b["status"] != "ok": errors.append("status %s / %s" % (a["status"], b["status"]))
if b["kick_leg"] != a["kick_leg"] or b["kick_mode"] != a["kick_mode"]: errors.append("leg/mode differ")
if d > 0.01: errors.append("balls %.1f mm apart (> 10 mm)" % (1000 * d))
if s["bad"] or s["write_failures"]: errors.append("bad messages or failed writes: %s" % s)
if s["cycles"] != b["ticks"]: errors.append("%d answers for %d sensor messages" % (s["cycles"], b["ticks"]))
if errors: sys.exit("; ".join(errors))
PY
  echo "lola_closed_loop kick: passed"
  exit 0
fi

# sigterm: stand (up to 60 s of simulated time, longer than the second of wall time before the
# signal); SIGTERM after 1 s; the ramp-out takes 0.5 s (42 cycles); then naokick_lola is gone and
# kick_sim ends (the robot fell, or no answer came)
"$sim" --config "$config" --lola "$sock" --scenario stand --duration 60 --json lola.json 2>sim.err &
sp=$!
"$lola" --socket "$sock" --config "$config" --ramp-out 0.5 --stats stats.json 2>lola.err &
lp=$!
sleep 1
kill -TERM "$lp"
wait "$lp"; rc_lola=$?
wait "$sp"; rc_sim=$?
cat lola.err sim.err
[ "$rc_lola" -eq 0 ] || fail "naokick_lola exit $rc_lola after SIGTERM (expected 0)"
grep -q "shut down after" lola.err || fail "naokick_lola did not report its shutdown"
"$python" - <<'PY' || fail "stats"
import json, sys
s = json.load(open("stats.json"))
print("after SIGTERM: mode %s after %d cycles (%d engine ticks)" % (s["mode"], s["cycles"], s["engine_ticks"]))
if s["mode"] != "off": sys.exit("mode %s, expected off" % s["mode"])
if s["cycles"] - s["engine_ticks"] < 42: sys.exit("ramp-out shorter than 42 cycles")
PY
echo "lola_closed_loop sigterm: passed (kick_sim exit $rc_sim)"
