# Issue 17's corpus of bad inputs: every program, every kind of input.
add_test(NAME Hardening.BadInputsAreRefusedWithoutCrashHangOrSilence
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/in_netns.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(Hardening.BadInputsAreRefusedWithoutCrashHangOrSilence PROPERTIES TIMEOUT 600)
