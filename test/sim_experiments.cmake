# The thesis' experiments (issue 4) as regression cases: each runs kick_sim closed loop and
# checks the outcome with tools/check_run.py (or the direction suite). Label "experiments".
if(NOT TARGET kick_sim)
  return()
endif()

include(NaokickExperiment)  # naokick_experiment()

# 1. both feet, 20 ms pushes on the torso: 60 N from either side, 55 N from behind, 30 N from
#    the front (the thesis' survived pushes).
naokick_experiment(push_both_feet_60N_left CHECKS --status ok ARGS --scenario stand --push 1:0,60)
naokick_experiment(push_both_feet_60N_right CHECKS --status ok ARGS --scenario stand --push 1:0,-60)
naokick_experiment(push_both_feet_55N_back CHECKS --status ok ARGS --scenario stand --push 1:-55,0)
naokick_experiment(push_both_feet_30N_front CHECKS --status ok ARGS --scenario stand --push 1:30,0)
# 2. CoM over the support foot, both feet down: 90 N towards the other foot and 30 N outwards,
#    with the default configuration; 120 N inwards with the CoM stabiliser (config/stabilizer.yaml).
set(_stab --config ${PROJECT_SOURCE_DIR}/config/stabilizer.yaml)
naokick_experiment(push_lean_left_90N_inwards CHECKS --status ok ARGS --scenario lean --support left --push 2:0,-90)
naokick_experiment(push_lean_right_90N_inwards CHECKS --status ok ARGS --scenario lean --support right --push 2:0,90)
naokick_experiment(push_lean_left_120N_inwards_stabilizer CHECKS --status ok ARGS --scenario lean --support left --push 2:0,-120 ${_stab})
naokick_experiment(push_lean_left_30N_outwards CHECKS --status ok ARGS --scenario lean --support left --push 2:0,30)
naokick_experiment(push_lean_right_30N_outwards CHECKS --status ok ARGS --scenario lean --support right --push 2:0,-30)
# 3. on one foot: lift and hold (3 s after lifting), and a small push while holding. (The CoM's
#    distance from its start includes the planned shift over the support foot: the tracking error
#    is the check here.)
naokick_experiment(lift_hold_4s CHECKS --status ok --max-com-tracking-error 0.02
                   ARGS --scenario lift --support left --duration 4)
naokick_experiment(lift_hold_push_15N CHECKS --status ok
                   ARGS --scenario lift --support right --duration 4 --push 2:0,15)
# 3b. 30 N, 20 ms side pushes on one foot, outwards and inwards, at 1.5 s and at 6 seeded random
#     times of the hold: the closed loop moves the CoM less than --no-feedback, at most 1.25x the
#     inverted pendulum's least travel (ZMP at the sole's edge from the first instant), and at
#     1.5 s both directions at least 1.5x less than --no-feedback, or 0.9x of the best ratio
#     where the bound rules 1.5x out (tools/one_foot_push.py)
#     On the scene without leg-leg contacts (tools/gen_models.py --no-leg-contacts): with them, the
#     --no-feedback run of the inward push at 1.5 s swings the lifted leg against the support leg,
#     which braces it (5.26 mm instead of 5.9-6.3 mm at the other times; the closed loop's 4.24 mm
#     is unchanged), so the ratio fell to 1.24: the experiment compares the balance control, not a
#     leg brace.
add_test(NAME experiment_one_foot_push_feedback
         COMMAND sh -c "d=$(mktemp -d) && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/gen_models.py --no-leg-contacts --out-dir \"$d\" >/dev/null && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/one_foot_push.py $<TARGET_FILE:kick_sim> --times 1.5 --random 6 --seed 11 --check --model \"$d/kick_scene.xml\"; rc=$?; rm -rf \"$d\"; exit $rc")
set_tests_properties(experiment_one_foot_push_feedback PROPERTIES LABELS "experiments;sim" TIMEOUT 300)
# 4. precise full-speed kicks over the full circle (ball in front of, beside or behind a foot, at
#    naokick_region's geometric placements: without distance control the query does not use the
#    region table). Measured median 4.0°, worst 9.2°.
add_test(NAME experiment_directions_full_circle
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/direction_suite.py $<TARGET_FILE:kick_sim>
                 --max-median 10 --max-each 10 --distance-model none)
set_tests_properties(experiment_directions_full_circle PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
# the same with distance control (the shipped configuration; the target 2 m from the ball) from
# the calibrated placements (models/kick_regions.yaml: without a distance model, as above, the
# query gives the geometric ones), the face turned against the model's measured bias
# (aim.correct_bias): measured median 0.5°, worst 1.4° (180°); issue 11 asks for the 0.8° of the
# hand placements at most. The ablation kicks the same balls without the trim
# (test/config/bias_trim_off.yaml: median 1.2°, worst 3.9°) and must be worse.
add_test(NAME experiment_directions_full_circle_distance_control
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/direction_suite.py $<TARGET_FILE:kick_sim>
                 --max-median 0.8 --max-each 5 --ablation ${PROJECT_SOURCE_DIR}/test/config/bias_trim_off.yaml)
set_tests_properties(experiment_directions_full_circle_distance_control PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
# the left leg's bias trim just counter-clockwise of 0°, between the 0° table (right-leg kicks only)
# and the 15° one (left-leg), asks for the mirrored right-leg kick: from naokick_region's placement
# for 3° the kick goes 1.0° off (5.3° when the 0° table was blended unmirrored and turned the face the
# wrong way; over 2-8°, 6 balls each within 1 cm of the placement: median 0.9-1.3° against 2.6-6.1°)
naokick_experiment(bias_trim_left_leg_at_3deg CHECKS --status ok --max-error 2.5
                   ARGS --ball 0.185542,0.092268 --target 2.182801,0.196936)
# 4b. the placement regions (models/kick_regions.yaml, tools/calibrate_regions.py): for the 12
#     30° bearings and 6 seeded random ones, every claimed region holds the 2 cm disk around its
#     placement and covers >= 16 cm^2, and 24 balls drawn uniformly inside each (seeded;
#     tools/region_suite.py takes any --seed) go >= 95 % within 10° of a target 2 m away and none
#     falls; precise: >= 10 of the 12 main bearings claim a region (none at ±150°: README,
#     "What is not there yet"). The regions were checked at fixed speed commands 0.25-0.9 m/s,
#     those at 172.5-180° only at 0.9-1.2 m/s (calibrate_regions.py --fallback-speeds), and every
#     precise distance table a claimed kick uses lies within its claims' band
#     (models_calibrations_agree), so the claim holds for any requested distance. Measured with 24
#     balls, seeds 1-3: 336/336, 264/264, 288/288; with 6 balls seeds 1-4 all 288, with 12 balls
#     seeds 5-16 all 1656 within 10°. The same with targets drawn from 1-3.5 m (seed 2; seeds 1-4
#     with 6 balls: 288/288 within 10°).
#     DISABLED: the strong kick claims no region (at 0.7 and 0.9 m/s it goes beyond 8° over most of
#     the grid), so its check would check nothing.
if(TARGET naokick_region)
  add_test(NAME experiment_placement_regions
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/region_suite.py ${PROJECT_BINARY_DIR}
                   --kick-sim $<TARGET_FILE:kick_sim> --region $<TARGET_FILE:naokick_region> --seed 1 --balls 24
                   --random-bearings 6 --modes precise --min-claimed 10)
  set_tests_properties(experiment_placement_regions PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
  add_test(NAME experiment_placement_regions_distances
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/region_suite.py ${PROJECT_BINARY_DIR}
                   --kick-sim $<TARGET_FILE:kick_sim> --region $<TARGET_FILE:naokick_region> --seed 2 --balls 6
                   --random-bearings 6 --modes precise --min-claimed 10 --distance precise:1..3.5)
  set_tests_properties(experiment_placement_regions_distances PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
  # 4b'. the same claims on a grid instead of random balls: every point of the 1 cm grid inside each
  #     region (the 30° bearings and 6 seeded random ones), so no part of a region goes unchecked.
  #     Measured: 519/519 within 10° (median 1.2°, worst 7.7°, none fell), 34 s; on the 5 mm grid
  #     over the 30° bearings (--grid 0.005 --random-bearings 0) 1450/1452 (median 1.2°, worst 11.9°;
  #     with the per-joint output limiter 1452/1452, worst 7.1°).
  add_test(NAME experiment_placement_regions_grid
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/region_suite.py ${PROJECT_BINARY_DIR}
                   --kick-sim $<TARGET_FILE:kick_sim> --region $<TARGET_FILE:naokick_region> --seed 1 --grid 0.01
                   --random-bearings 6 --modes precise --min-claimed 10)
  set_tests_properties(experiment_placement_regions_grid PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
  add_test(NAME experiment_placement_regions_strong
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/region_suite.py ${PROJECT_BINARY_DIR}
                   --kick-sim $<TARGET_FILE:kick_sim> --region $<TARGET_FILE:naokick_region> --seed 1 --balls 6
                   --random-bearings 6 --extra-bearings 15,-15 --modes strong --min-claimed 0)
  set_tests_properties(experiment_placement_regions_strong PROPERTIES LABELS "sim;experiments" TIMEOUT 300 DISABLED TRUE)
endif()
# 4c. a seeded random sample (400 of 9072) of the README's kick map grid (2 cm, x -0.26..0.28,
#     y -0.26..0.26, 12 bearings, target 2 m away, tools/sweep.py): no accepted kick falls and
#     every refusal names its reason.
add_test(NAME experiment_kick_map_sample
         COMMAND sh -c "out=$(mktemp) && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweep.py kick --out \"$out\" --kick-sim $<TARGET_FILE:kick_sim> --jobs 2 --ball-x=-0.26:0.28:28 --ball-y=-0.26:0.26:27 --bearing=-180:150:12 --sample 400 --seed 1 && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweep_maps.py \"$out\" --check --no-plot; rc=$?; rm -f \"$out\"; exit $rc")
set_tests_properties(experiment_kick_map_sample PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
# 4d. the straight-ahead kick from a ball in front of the robot's centre (x 0.17-0.25, |y| <= 0.04):
#     kicked within 10°, or refused for a reason tools/central_ball.py's own geometry confirms.
add_test(NAME experiment_central_ball_straight
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/central_ball.py $<TARGET_FILE:kick_sim> --jobs 2)
set_tests_properties(experiment_central_ball_straight PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
# 5. cross kick: the right foot's inside kicks the ball 65° to the left, from the ball kick_sim names
#    for the request with the ball in front of the left foot (kick_sim_cli_cross_kick_feet_too_close)
naokick_experiment(cross_kick CHECKS --status ok --leg right --max-error 10 --min-distance 0.5 --max-leg-contact-ticks 0
                   ARGS --ball 0.152516,-0.0177812 --target 0.982516,1.7322188)
# 5b. the plant shows a collision of the legs: the same cross kick with the kicking hip pitch
#     broken at 0.8 s, in the kick (the foot hangs in front of the left foot; the engine aborts),
#     and aborted by a ball moved in its swing back: the foot goes down from where it is
#     commanded, without touching the other leg (it went down from the swing back's start pose
#     and touched it in 4 ticks, 2.7 mm deep). (Its swing back pushes the ball before the move, as
#     README's cross-kick row says, so the ball counts as touched.)
naokick_experiment(legs_touch_broken_hip CHECKS --status aborted --min-leg-contact-ticks 1
                   ARGS --ball 0.152516,-0.0177812 --target 0.982516,1.7322188 --broken-joint RHipPitch:0.8)
naokick_experiment(cross_kick_aborted_in_swing_back CHECKS --status aborted --max-leg-contact-ticks 0
                   --reason "\\(ball_moved\\)"
                   ARGS --ball 0.152516,-0.0177812 --target 0.982516,1.7322188 --move-ball 0.55:0.40,0.3)
# 6. strong kick at full speed (no distance control): farther than the thesis' 1.6 m, and farther than the precise kick (2.8 m).
naokick_experiment(strong_kick CHECKS --status ok --min-distance 3.2 --max-error 10
                   ARGS --kick strong --distance-model none)
# 6b. the real kicking foot follows its command: over the kick phase its yaw (relative to the
#     support sole) stays within 5 deg of where FK of the commanded joints puts it (kick_sim's
#     kick_foot_tracking, the servos' lag included; measured 3.0, 2.6 and 2.0 deg for the default,
#     side and back kick). In the kick map's one fall (README "What is not there yet") it is 14.7 deg.
naokick_experiment(kick_foot_follows_command_default CHECKS --status ok --max-kick-foot-yaw-error 5
                   ARGS --ball 0.17,-0.05 --target 2,0)
naokick_experiment(kick_foot_follows_command_side CHECKS --status ok --max-kick-foot-yaw-error 5
                   ARGS --ball 0.05,-0.16 --target 0.05,-2.16)
naokick_experiment(kick_foot_follows_command_back CHECKS --status ok --max-kick-foot-yaw-error 5
                   ARGS --ball -0.15,-0.05 --target -2.15,-0.05)
# 7. the ball moved 2 cm during the swing back (0.50-0.75 s), at 0.55 s, before the plan freezes
#    at half of it (ball_filter.freeze_swing_back): re-planned for the moved ball, the
#    distance-controlled kick rests within 20 % of the moved ball's distance. (A ball moved later,
#    e.g. at 0.8 s in the kick phase, is not re-planned: README "What is not there yet".)
naokick_experiment(ball_moved_during_swing_back CHECKS --status ok --max-error 10 --distance-within 0.2
                   ARGS --move-ball 0.55:0.19,-0.06 --duration 15)
# 7b. the ball moved before the plan freezes to where the kick cannot be done: 13 cm forward
#     (out of the leg's reach), or beside the kicking foot (kicked on, it went 157 deg off). The
#     engine aborts before the curve (AbortReason::kBallMoved, with the refusal a fresh request
#     there gets), the ball is not touched and the robot stands.
naokick_experiment(ball_moved_out_of_reach CHECKS --status aborted --outcome aborted --untouched
                   --reason "the ball moved where it is out of the kicking leg's reach \\(ball_moved\\)"
                   ARGS --move-ball 0.6:0.30,-0.05)
naokick_experiment(ball_moved_beside_the_foot CHECKS --status aborted --outcome aborted --untouched
                   --reason "the ball moved where .*\\(ball_moved\\)"
                   ARGS --move-ball 0.6:0.12,-0.20)
# 8. the whole 7-phase kick lasts the sum of its phases, with the default phase durations and
#    with longer and shorter ones (test/config/phases_*.yaml; the kick phase lasts at least its
#    points, the engine stretches it for the joints' velocity limits); default kick accurate: within
#    5 deg and, at rest (15 s), within 20 % of the 1.83 m asked (it was "1.5 m at the run's end,
#    2 s after the kick", a floor the ball still rolling passed or not by how fast the distance
#    model's table launched it: 1.95 m at rest, 1.44 m at 2 s with today's table).
naokick_experiment(kick_duration_default CHECKS --status ok --leg right --max-error 5 --distance-within 0.2
                   --phases-of ${PROJECT_SOURCE_DIR}/config/default.yaml ARGS --duration 15)
foreach(_speed slow fast)
  set(_conf ${PROJECT_SOURCE_DIR}/test/config/phases_${_speed}.yaml)
  naokick_experiment(kick_duration_${_speed}_phases CHECKS --status ok --phases-of ${_conf} ARGS --config ${_conf})
endforeach()
# 8a. the output limiter's coordinated leg limit (docs/method.md, "Where the timing falls short"):
#     beside the right foot's toe towards -40 deg the knee meets its velocity limit in the kick.
#     Slowing the lifted leg as a whole keeps the sole off the floor; clamping each joint alone
#     (the ablation) pitches the sole toe-down and it scuffs the floor (5 ticks; with the distance
#     tables at +-45 deg measured before the placements there moved, 2026-12-25, it also fell).
#     Towards -20 deg from (0.07, -0.17), one of the 4 balls of the 5 mm grid beside the toe where
#     the ablation falls (README results), the coordinated limit kicks within 10 deg. The grid:
#     README results.
set(_toe_40 --ball 0.015,-0.195 --target 1.547089,-1.480575)
naokick_experiment(limiter_coordinated_kick_beside_toe CHECKS --status ok --max-kick-foot-floor-ticks 0 ARGS ${_toe_40})
naokick_experiment(limiter_per_joint_kick_beside_toe_scuffs CHECKS --min-kick-foot-floor-ticks 1
                   ARGS ${_toe_40} --config ${PROJECT_SOURCE_DIR}/test/config/per_joint_limit.yaml)
set(_toe_20 --ball 0.07,-0.17 --target 1.949385,-0.854040)
naokick_experiment(limiter_coordinated_kick_beside_toe_m20 CHECKS --status ok --max-error 10 ARGS ${_toe_20})
naokick_experiment(limiter_per_joint_kick_beside_toe_m20_falls CHECKS --status fell
                   ARGS ${_toe_20} --config ${PROJECT_SOURCE_DIR}/test/config/per_joint_limit.yaml)
# 8b. the whole full-speed kick (no distance control: a slower foot takes longer) at most 1.6 s
#     (the default timing), precise and strong, with the default and
#     strong kicks' aim, and the robot calm after the put-down (true ZMP near a toe/heel edge in at
#     most 2 % of the post-kick ticks); the same calm with the earlier 2.2 s timing
#     (config/slow_kick.yaml)
naokick_experiment(kick_at_most_1_6s_precise CHECKS --status ok --max-duration 1.6 --max-error 5 --min-distance 1.5
                   --max-edge-share 0.02 ARGS --distance-model none)
naokick_experiment(kick_at_most_1_6s_strong CHECKS --status ok --max-duration 1.6 --max-error 10 --min-distance 3.2
                   --max-edge-share 0.02 ARGS --kick strong --distance-model none)
set(_slow_kick --config ${PROJECT_SOURCE_DIR}/config/slow_kick.yaml --distance-model none)
naokick_experiment(slow_kick_precise CHECKS --status ok --max-error 5 --min-distance 1.5
                   --max-edge-share 0.02 --phases-of ${PROJECT_SOURCE_DIR}/config/slow_kick.yaml ARGS ${_slow_kick})
naokick_experiment(slow_kick_strong CHECKS --status ok --max-error 10 --min-distance 3.2
                   --max-edge-share 0.02 ARGS ${_slow_kick} --kick strong)
# 9. a fast lean (0.15 s) where preview control is what keeps the robot up: with preview the
#    default kick stands and kicks; following the ZMP reference open loop (--no-preview) it falls.
set(_fast_lean --config ${PROJECT_SOURCE_DIR}/test/config/fast_lean.yaml)
naokick_experiment(fast_lean_preview CHECKS --status ok --min-distance 1.0 --max-error 10 ARGS ${_fast_lean})
naokick_experiment(fast_lean_no_preview_falls CHECKS --status fell ARGS ${_fast_lean} --no-preview)
# ... and the default 0.3 s lean is such a lean too: without preview the default kick falls.
naokick_experiment(default_kick_no_preview_falls CHECKS --status fell ARGS --no-preview)

# kick_sim --kick auto picks the strength by distance: without a distance model by
# phases.strong_distance_m (2.5 m): 1.5 m precise, 4 m strong; with the shipped one precise up to
# the longest precise kick it knows in the request's direction (straight ahead about 5 m),
# strong beyond: 1.5 m precise, 8 m strong.
naokick_experiment(auto_near_is_precise CHECKS --status ok --mode precise
                   ARGS --kick auto --target 1.67,-0.05 --distance-model none)
naokick_experiment(auto_far_is_strong CHECKS --status ok --mode strong
                   ARGS --kick auto --target 4.17,-0.05 --distance-model none)
naokick_experiment(auto_model_near_is_precise CHECKS --status ok --mode precise --distance-limit none
                   ARGS --kick auto --target 1.67,-0.05)
naokick_experiment(auto_model_far_is_strong CHECKS --status ok --mode strong --distance-limit none
                   ARGS --kick auto --target 8.17,-0.05)
# distance control with the shipped calibration (models/kick_distance.yaml; issue 13):
# - requests of 0.5-3 m straight ahead and at +-45 / +-90 deg and of 4-6 m straight ahead, the
#   ball within 1 cm of naokick_region's placement (seeded), 3 balls per request (114 kicks, 30
#   straight ahead): at least 90 % straight ahead and 70 % of all within +-20 % (sides +-30 %, at
#   least 0.15 m) of the request and 10 deg of its direction. One ball per request put the 90 % on
#   a single kick of 10 (seed 1 with the bias trim: 8 of 10, its 3 m request 0.1 deg off but 2.03 m;
#   without the trim 9); the README's distance table gives the figures per seed, trim on and off;
# - a target beyond the longest kick gives the longest one and says so; one closer than the
#   shortest, the shortest one, and says so.
add_test(NAME experiment_distance_control
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/distance_suite.py ${CMAKE_BINARY_DIR}
                 --jitter 0.01 --seed 1 --repeats 3 --min-share 0.7 --min-share-straight 0.9 --jobs 2)
set_tests_properties(experiment_distance_control PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
# (towards -45 deg the strong toe reaches further, but from this ball, the precise kick's placement,
#  the strong kick's foot would pass too close to the support foot: kAuto falls back to the precise
#  toe's longest kick; 9.9 m asked)
naokick_experiment(distance_beyond_longest_kick CHECKS --status ok --mode precise --distance-limit longest --max-error 10
                   ARGS --kick auto --ball 0.117,-0.177 --target 7.1,-7.16)
naokick_experiment(distance_below_shortest_kick CHECKS --status ok --mode precise --distance-limit shortest
                   ARGS --kick auto --target 0.27,-0.05)
# distance control end to end with a hand-written (uncalibrated) model: the side kick's speed is
# chosen for 1 m and the request lies inside the model's range; 20 m is beyond it: the longest kick.
naokick_experiment(distance_model_in_range CHECKS --status ok --distance-limit none
                   ARGS --distance-model ${PROJECT_SOURCE_DIR}/test/config/distance_model_uncalibrated.yaml
                        --ball 0.05,0.16 --target 0.05,1.16 --kick precise)
naokick_experiment(distance_model_beyond_range CHECKS --status ok --distance-limit longest
                   ARGS --distance-model ${PROJECT_SOURCE_DIR}/test/config/distance_model_uncalibrated.yaml
                        --ball 0.05,0.16 --target 0.05,8.16 --kick precise)
# slow straight toe kicks at fixed foot speeds (issue 13): the toe rises from the contact on
# (distance.lift_slope), so the ball is not wedged under it and keeps its aim; level, the same
# kicks went 18.5, 14.8 and 8.0 deg off.
foreach(_speed 0_35 0_5 0_7)
  naokick_experiment(slow_toe_kick_${_speed} CHECKS --status ok --max-error 5 --min-distance 0.5
                     ARGS --config ${PROJECT_SOURCE_DIR}/test/config/foot_speed_${_speed}.yaml --target 2.17,-0.05)
endforeach()

# tools/kick_grid.py (one bearing's calibration grid) on a 2 x 3 grid in front of the right foot:
# the straight kicks from there pass; bad speeds are refused with the accepted range.
add_test(NAME tool_kick_grid_small
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/kick_grid.py ${PROJECT_BINARY_DIR} --bearing 0
                 --speeds 0.45 --u-min 0 --u-max 0.01 --v-max 0.01 --jobs 2)
set_tests_properties(tool_kick_grid_small PROPERTIES LABELS "sim;tools" TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "pass at every speed \\(within 8 deg\\): [4-6] of 6")
add_test(NAME tool_region_suite_bad_grid
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/region_suite.py ${PROJECT_BINARY_DIR} --seed 1 --grid 0.1)
set_tests_properties(tool_region_suite_bad_grid PROPERTIES LABELS "tools"
                     PASS_REGULAR_EXPRESSION "error: --grid 0.1: the grid step must lie in \\[0.001, 0.05\\] m")
add_test(NAME tool_kick_grid_bad_speeds
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/kick_grid.py ${PROJECT_BINARY_DIR} --bearing 0 --speeds 0)
set_tests_properties(tool_kick_grid_bad_speeds PROPERTIES LABELS "tools"
                     PASS_REGULAR_EXPRESSION "kick_grid.py: a speed.*out of range; accepted: speeds in")

# calibrate_regions.py's aim pass on a small grid (3 x 3 samples, 2 cm along the kick from 2 cm past
# the geometric placement, one speed) at -60, 60 and 180 deg: the ±60° outside kicks go short on
# one side, and turned against their median error they pass (a 4 cm^2 region at this grid's size);
# 180° needs no turn.
# the aim pass on prepared results (a --runs file): the secant's turns, the claimed turn of two equal
# regions (the median closer to zero) and the mirror step (-60 deg tries the negated turn of 60's
# claim; kick_sim runs only those 9 samples)
add_test(NAME tool_calibrate_regions_mirror_step
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/calibrate_regions_mirror_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calibrate_regions_mirror)
set_tests_properties(tool_calibrate_regions_mirror_step PROPERTIES LABELS "sim;tools" TIMEOUT 120)
# centre_placements.py on a table whose only precise bearing without a region is 150 deg: that
# placement moves towards its room's centre, has more room there, kicks within 8 deg at the speeds
# it was checked at, and no other entry changes
add_test(NAME tool_centre_placements
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/centre_placements_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/centre_placements)
set_tests_properties(tool_centre_placements PROPERTIES LABELS "sim;tools" TIMEOUT 120)
# the same for a strong bearing (30 deg, the toe kick): the strong kick errs 5-13 deg at its slower
# commands from most placements, so a candidate also passes a kick at most 1 deg worse than before
add_test(NAME tool_centre_placements_strong
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/centre_placements_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/centre_placements_strong strong 30 0.7/1.4 6 10 1)
set_tests_properties(tool_centre_placements_strong PROPERTIES LABELS "sim;tools" TIMEOUT 120)
# the polygon claim on prepared results (an ellipse of passing samples with a hole): convex, its
# vertices passing samples, no failing sample within 5 mm, larger than the rectangle, the same
# placement, and the library reads it (no kick_sim runs)
add_test(NAME tool_calibrate_regions_polygon
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/calibrate_regions_polygon_test.py ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calibrate_regions_polygon)
set_tests_properties(tool_calibrate_regions_polygon PROPERTIES LABELS "tools" TIMEOUT 60)
add_test(NAME tool_calibrate_regions_aim_pass
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/calibrate_regions.py ${PROJECT_BINARY_DIR} --modes precise
                 --step 120 --u-min 0.02 --u-max 0.04 --v-max 0.01 --min-half 0.01 --min-area 1 --max-error 8
                 --foot-speeds precise:0.45 --aim-modes precise --jobs 2 --out ${CMAKE_CURRENT_BINARY_DIR}/regions_aim_pass.yaml)
set_tests_properties(tool_calibrate_regions_aim_pass PROPERTIES LABELS "sim;tools" TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "precise -60 deg: aim pass: 0 deg -> median \\+[0-9.]+ deg, -[0-9.]+ deg -> median [-+][0-9.]+ deg \\(a region\\)[^\n]*\nprecise 60 deg: aim pass: 0 deg -> median -[0-9.]+ deg, [0-9.]+ deg -> median [-+][0-9.]+ deg \\(a region\\)")
# 8c. the predicted foot (tracking.check, on by default; KickPlanner::PredictedFootGap): the heel
#     kicks to +-150 deg from (-0.11, +-0.13) pass the planner's 1 cm margin between the commanded
#     outlines, but the real foot overshoots its command and the feet touch (3 ticks, 1.8 mm deep)
#     when the check is off; with it (-5.0 mm predicted, under the 2 mm kept) the planner refuses
#     them, naming the feet. The default kick passes the check.
set(_heel_150 --ball -0.11,0.13 --target -1.842051,1.13)
naokick_experiment(tracking_unchecked_heel_kick_feet_touch CHECKS --status ok --min-leg-contact-ticks 1
                   ARGS ${_heel_150} --config ${PROJECT_SOURCE_DIR}/test/config/tracking_check_off.yaml)
foreach(_case "150;${_heel_150}" "m150;--ball;-0.11,-0.13;--target;-1.842051,-1.13")
  list(GET _case 0 _name)
  list(SUBLIST _case 1 -1 _args)
  add_test(NAME experiment_tracking_check_refuses_heel_kick_${_name} COMMAND $<TARGET_FILE:kick_sim> ${_args})
  set_tests_properties(experiment_tracking_check_refuses_heel_kick_${_name} PROPERTIES LABELS "sim;experiments" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "refused: the kicking foot would pass too close to the support foot")
endforeach()
naokick_experiment(tracking_check_default_kick CHECKS --status ok --max-error 5 --max-leg-contact-ticks 0)
# 8d. the prediction against kick_sim over a seeded sample of the kick map shifted by 1 cm (1500 of
#     its 8424 runs, about 70 accepted; the prediction on, refusing nothing): never more than 5 mm
#     wider than the real gap between the soles' outlines (over the 773 accepted kicks of both
#     whole maps at most 5.0 mm), median error within [-2.5, 0.5] mm (-0.9 mm on both
#     maps), and no kick the check keeps at its 2 mm has its feet touch (the sample holds one of
#     the two that do).
add_test(NAME experiment_tracking_prediction_sample
         COMMAND sh -c "out=$(mktemp) && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/sweep.py --out \"$out\" --kick-sim $<TARGET_FILE:kick_sim> --jobs 2 --ball-x=-0.25:0.27:27 --ball-y=-0.25:0.25:26 --bearing=-180:150:12 --sample 1500 --seed 2 kick -- --config ${PROJECT_SOURCE_DIR}/test/config/predict_feet_only.yaml >/dev/null && /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/feet_gaps.py \"$out\" --min-kicks 40 --max-wider 0.005 --median=-0.0025,0.0005 --no-touch-at 0.002; rc=$?; rm -f \"$out\"; exit $rc")
set_tests_properties(experiment_tracking_prediction_sample PROPERTIES LABELS "sim;experiments" TIMEOUT 300)
