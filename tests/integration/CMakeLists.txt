# Opt-in tests against a real rcssserver 19: skipped (exit 77) unless $RCSSSERVER or
# rcssserver on PATH is found. Run them with: ctest -L integration
add_test(NAME integration_full_game
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_game.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(integration_full_game PROPERTIES LABELS integration SKIP_RETURN_CODE 77
                     TIMEOUT 600)
