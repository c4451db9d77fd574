# Rendering tests (label "render"): MuJoCo's OpenGL renderer needs an X display, so these run
# under `xvfb-run -a` and are skipped (exit 77) on a machine without xvfb-run.
#  - sim_recorder_test (projection of the ball, video frame count via ffprobe, PNG per phase);
#  - kick_sim --record: a 0.5 s stand run gives an mp4 with frames (ffprobe);
#  - kick_sim --snapshots: a kick gives one PNG per phase of its JSON summary;
#  - kick_sim --record without a display: exit 2, one line suggesting xvfb-run.
if(TARGET sim_recorder_test AND TARGET naokick_recorder)
  target_link_libraries(sim_recorder_test PRIVATE naokick_recorder)
  set(_render_out ${CMAKE_CURRENT_BINARY_DIR}/render)
  file(MAKE_DIRECTORY ${_render_out})
  set(_skip [=[command -v xvfb-run >/dev/null 2>&1 || { echo "SKIP: xvfb-run not installed (apt-get install xvfb xauth)"; exit 77; }]=])

  add_test(NAME render_recorder_under_xvfb
    COMMAND /bin/sh -c "${_skip}
exec xvfb-run -a -s '-screen 0 1280x1024x24' \"$0\" --gtest_brief=1" $<TARGET_FILE:sim_recorder_test>)
  set_tests_properties(render_recorder_under_xvfb PROPERTIES LABELS render TIMEOUT 120 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "SKIPPED")
endif()

if(TARGET kick_sim)
  set(_kick_sim $<TARGET_FILE:kick_sim>)
  set(_render_out ${CMAKE_CURRENT_BINARY_DIR}/render)
  file(MAKE_DIRECTORY ${_render_out})
  set(_skip [=[command -v xvfb-run >/dev/null 2>&1 || { echo "SKIP: xvfb-run not installed (apt-get install xvfb xauth)"; exit 77; }]=])

  add_test(NAME render_kick_sim_record
    COMMAND /bin/sh -c "${_skip}
bin=$0; out=$1; rm -f \"$out/stand.mp4\"
xvfb-run -a -s '-screen 0 1280x1024x24' \"$bin\" --scenario stand --duration 0.5 --record \"$out/stand.mp4\" --json \"$out/stand.json\" || { echo 'CHECK FAILED: kick_sim exit'; exit 1; }
n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \"$out/stand.mp4\")
echo \"frames: $n\"
[ \"$n\" -gt 0 ] 2>/dev/null || { echo 'CHECK FAILED: no frames in the mp4'; exit 1; }" ${_kick_sim} ${_render_out})
  set_tests_properties(render_kick_sim_record PROPERTIES LABELS render TIMEOUT 120 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  add_test(NAME render_kick_sim_snapshots
    COMMAND /bin/sh -c "${_skip}
bin=$0; out=$1/snapshots; rm -rf \"$out\"; mkdir -p \"$out\"
xvfb-run -a -s '-screen 0 1280x1024x24' \"$bin\" --duration 2.6 --snapshots \"$out\" --json \"$out/kick.json\" || { echo 'CHECK FAILED: kick_sim exit'; exit 1; }
/usr/bin/python3 - \"$out\" <<'PY'
import json, os, sys
d = sys.argv[1]
phases = [p['name'] for p in json.load(open(os.path.join(d, 'kick.json')))['phases']]
want = ['%02d_%s.png' % (i + 1, p) for i, p in enumerate(phases)]
have = sorted(f for f in os.listdir(d) if f.endswith('.png'))
print('phases:', phases)
print('pngs:  ', have)
if have != want or len(phases) < 7:
    sys.exit('CHECK FAILED: expected one PNG per phase')
for f in have:
    with open(os.path.join(d, f), 'rb') as fh:
        if fh.read(8) != bytes([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]):
            sys.exit('CHECK FAILED: %s is not a PNG' % f)
PY" ${_kick_sim} ${_render_out})
  set_tests_properties(render_kick_sim_snapshots PROPERTIES LABELS render TIMEOUT 180 SKIP_RETURN_CODE 77
    FAIL_REGULAR_EXPRESSION "CHECK FAILED")

  # no display at all: the one-line refusal that points at xvfb-run, and no video left behind
  add_test(NAME render_kick_sim_no_display
    COMMAND /bin/sh -c [=[
bin=$1; out=$2; rm -f "$out/nodisplay.mp4"
env -u DISPLAY -u WAYLAND_DISPLAY "$bin" --scenario stand --duration 0.1 --record "$out/nodisplay.mp4" 2>err.$$; rc=$?
err=$(cat err.$$); rm -f err.$$; printf '%s\n' "$err"
[ "$rc" -eq 2 ] || { echo "CHECK FAILED: exit $rc, expected 2"; exit 1; }
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "CHECK FAILED: expected one stderr line"; exit 1; }
case "$err" in *"xvfb-run -a kick_sim"*) ;; *) echo "CHECK FAILED: no xvfb-run hint"; exit 1;; esac
[ ! -e "$out/nodisplay.mp4" ] || { echo "CHECK FAILED: a video was left"; exit 1; }
]=] sh ${_kick_sim} ${_render_out})
  set_tests_properties(render_kick_sim_no_display PROPERTIES LABELS render TIMEOUT 60
    WORKING_DIRECTORY ${_render_out} FAIL_REGULAR_EXPRESSION "CHECK FAILED")
endif()
