# The identification (identification/lwr_identification, scripts/identify) and the FMU validation
# against the real LWR 4+ recordings (scripts/validate_fmu.py). The tests are Python (Debian's
# numpy, scipy and cvxopt); each ctest entry runs one unittest case and reports Skipped (exit 77)
# with the reason when what it needs is absent.

# lwr::physics::rnea() on the command line: the reference for the identification's numpy inverse
# dynamics and regressor.
add_executable(lwr-rnea rnea_tool.cpp)
target_link_libraries(lwr-rnea PRIVATE lwr_physics)
target_compile_options(lwr-rnea PRIVATE -Wall -Wextra)

# An interpreter with numpy, scipy and cvxopt: Debian's first (a pyenv or venv python3 earlier on the
# PATH usually has neither).
set(python_candidates /usr/bin/python3)
find_program(path_python3 python3)
if(path_python3)
  list(APPEND python_candidates ${path_python3})
endif()
set(LWR_IDENT_PYTHON "")
foreach(candidate IN LISTS python_candidates)
  if(EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import numpy, scipy.linalg, cvxopt"
                    RESULT_VARIABLE has_numpy OUTPUT_QUIET ERROR_QUIET)
    if(has_numpy EQUAL 0)
      set(LWR_IDENT_PYTHON ${candidate})
      break()
    endif()
  endif()
endforeach()
if(NOT LWR_IDENT_PYTHON)
  message(STATUS "tests/identification: no python3 with numpy, scipy and cvxopt (scripts/setup installs "
                 "python3-numpy python3-scipy python3-cvxopt); the identification tests are left out")
  return()
endif()

set(fmu_dir "")
if(TARGET LwrArm_fmu)
  get_target_property(fmu_dir LwrArm_fmu LWR_FMU_DIR)
endif()

set(suite ${CMAKE_CURRENT_SOURCE_DIR}/test_identification.py)
set(cases
  RneaMatchesPhysics
  RecordingReader
  RobotDescription
  IdentifiedDescription
  BaseParameters
  SyntheticIdentification
  RealRecordings
  ShippedModel
  ValidationShortWindow
  CommandLine)
foreach(case IN LISTS cases)
  add_test(NAME identification.${case}
           COMMAND ${LWR_IDENT_PYTHON} ${suite} ${case}
                   --rnea-tool $<TARGET_FILE:lwr-rnea>
                   --fmu "${fmu_dir}"
                   --shared "${LWR_SHARED_DIR}"
                   --python ${LWR_IDENT_PYTHON})
  set_tests_properties(identification.${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
