# The start gate, the done signal and the perceived ball in closed loop (issue 13), checked with
# tools/check_run.py on kick_sim's summary. Label "experiments".
if(NOT TARGET kick_sim)
  return()
endif()
include(NaokickExperiment)  # naokick_experiment()

# the default kick: the gate passes at once (no wait), the done signal says finished with the
# request's id, and the body is still again (motion_stable) before the run ends; the ball rests
# within 20 % of the requested distance (distance control, models/kick_distance.yaml)
naokick_experiment(done_signal_default_kick
  CHECKS --status ok --outcome finished --kick-id 1 --max-wait 0 --motion-stable-at-end --max-error 5 --distance-within 0.2
  ARGS --duration 15)
# a ball rolling towards the robot when the kick is asked for (0.1 s into the run; the engine has
# watched it roll since t = 0): the kick waits until the ball has stopped at the right toe, then kicks it
naokick_experiment(gate_rolling_ball_waits_then_kicks
  CHECKS --status ok --outcome finished --min-wait 0.5 --wait-reason ball_rolling --max-error 10 --distance-within 0.2
  ARGS --ball 0.30,-0.05 --ball-velocity -0.18,0 --request-at 0.1 --duration 15)
# a 60 N side push at 1 s, the kick asked for 50 ms later: it waits while the robot sways (at most
# gate.max_wait_s), then kicks
naokick_experiment(gate_push_sway_waits_then_kicks
  CHECKS --status ok --outcome finished --min-wait 0.1 --max-wait 2.5 --wait-reason robot_swaying --max-error 10
         --distance-within 0.2
  ARGS --push 1:0,60 --request-at 1.05 --duration 15)
# the same with gate.max_wait_s 0.1: the engine gives the kick up (exit 1, status gave_up), standing
naokick_experiment(gate_push_sway_gives_up
  CHECKS --status gave_up --outcome gave_up --min-wait 0.1 --max-wait 0.1 --wait-reason robot_swaying
  ARGS --push 1:0,60 --request-at 1.05 --config ${PROJECT_SOURCE_DIR}/test/config/gate_short_wait.yaml)
# the perceived ball: 2 ticks old and 1 cm of noise per coordinate; the default kick stays within
# 10° and goes as far as asked (within 20 %) on each of 5 seeds
foreach(_seed 1 2 3 4 5)
  naokick_experiment(perceived_ball_latency2_noise1cm_seed${_seed}
    CHECKS --status ok --max-error 10 --distance-within 0.2
    ARGS --ball-latency 2 --ball-noise 0.01 --noise-seed ${_seed} --duration 15)
endforeach()
# ... and one precise kick per 30° bearing from naokick_region's placement (tools/perceived_ball_suite.py,
# seeds 1-5, 65 kicks): at most 5 % of the perceived kicks that run go over 10°, none falls. Measured
# on 2026-12-24 with seeds 1-5, 6-10 and 11-15 (--first-seed): 0 of 63, 60 and 61 over 10°, no fall
# (the ball filter off, test/config/ball_filter_off.yaml: 1 of 59 over 10°, 30.6°).
if(TARGET naokick_region)
  add_test(NAME experiment_perceived_ball_full_circle
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/perceived_ball_suite.py $<TARGET_FILE:kick_sim>
                   --region $<TARGET_FILE:naokick_region> --jobs 2 --max-share-over-10 0.05 --max-falls 0)
  set_tests_properties(experiment_perceived_ball_full_circle PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
endif()
