# The shipped calibrations agree: every distance table that a kick inside a claimed placement
# region uses lies within the speed commands the regions were checked at (tools/calibrations_agree.py),
# so a region's claim holds for any requested distance, not only for the speeds a 2 m kick
# commands. Label "models".
# Each claimed bearing is asked of the library too (naokick_region): it must have a distance table.
add_test(NAME models_calibrations_agree
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/calibrations_agree.py
                 --regions ${PROJECT_SOURCE_DIR}/models/kick_regions.yaml
                 --distance ${PROJECT_SOURCE_DIR}/models/kick_distance.yaml
                 --region-tool $<TARGET_FILE:naokick_region>)
set_tests_properties(models_calibrations_agree PROPERTIES LABELS "models" TIMEOUT 60)
# The checker itself: a faster table that a claimed kick uses (the straight toe kick's, the 135 deg
# outside table that bounds the 120 deg kick's speed, the heel's at 165 deg beyond the 0.9-1.2 m/s
# band the 172.5-180 deg regions were checked at) is caught, the heel's at 150 deg is not; without
# the heel tables at +-165 and 180 deg, the library's query finds the 180 deg claim without a table.
add_test(NAME models_calibrations_agree_checker
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/test/calibrations_agree_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calibrations_agree_test
                 $<TARGET_FILE:naokick_region>)
set_tests_properties(models_calibrations_agree_checker PROPERTIES LABELS "models" TIMEOUT 60)
