# Tests of the match runner (scripts/match.sh, Python package scripts/match), run by Debian's
# Python (/usr/bin/python3), not whichever python3 is first on PATH.
#
# scripts_faults plays short games on a real rcssserver: it takes the server from
# SS2D_RCSSSERVER / SS2D_RCSSSERVER_LIBRARY_PATH when set here, else from the environment
# (RCSSSERVER, RCSSSERVER_LIBRARY_PATH, PATH), and is reported as skipped without one.

set(SS2D_RCSSSERVER "" CACHE FILEPATH "rcssserver binary for the match runner tests")
set(SS2D_RCSSSERVER_LIBRARY_PATH "" CACHE STRING
    "colon-separated library dirs the rcssserver binary needs")

get_filename_component(_ss2d_scripts_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts ABSOLUTE)
set(_ss2d_scripts_env "PYTHONPATH=${_ss2d_scripts_dir}" "PYTHONDONTWRITEBYTECODE=1")

foreach(_mod logs stats report faults analysis plans decisions think_report)
  add_test(NAME scripts_${_mod}
           COMMAND /usr/bin/python3 -m unittest -v test_${_mod}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(scripts_${_mod} PROPERTIES LABELS scripts
                       ENVIRONMENT "${_ss2d_scripts_env}")
endforeach()

set(_ss2d_faults_env ${_ss2d_scripts_env})
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  # The team binaries of this build, for the one test that plays our own start.sh.
  list(APPEND _ss2d_faults_env "SS2D_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
endif()
if(SS2D_RCSSSERVER)
  list(APPEND _ss2d_faults_env "RCSSSERVER=${SS2D_RCSSSERVER}")
endif()
if(SS2D_RCSSSERVER_LIBRARY_PATH)
  list(APPEND _ss2d_faults_env "RCSSSERVER_LIBRARY_PATH=${SS2D_RCSSSERVER_LIBRARY_PATH}")
endif()
# The games use UDP ports 26000-31000 and 2 cores: not alongside another run of themselves.
set_tests_properties(scripts_faults PROPERTIES ENVIRONMENT "${_ss2d_faults_env}" TIMEOUT 900
                     RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "skipped 'no rcssserver")
