# The shipped calibrations agree: every distance table of a strength that claims placement
# regions lies within the speed commands the regions were checked at (tools/calibrations_agree.py),
# so a region's claim holds for any requested distance, not only for the speeds a 2 m kick
# commands. Label "models".
add_test(NAME models_calibrations_agree
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/calibrations_agree.py
                 --regions ${PROJECT_SOURCE_DIR}/models/kick_regions.yaml
                 --distance ${PROJECT_SOURCE_DIR}/models/kick_distance.yaml)
set_tests_properties(models_calibrations_agree PROPERTIES LABELS "models" TIMEOUT 60)
