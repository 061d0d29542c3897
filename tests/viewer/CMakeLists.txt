# Tests of the 3D replay (viewer/, scripts/view): the writer's units on files they write, its
# link frames against the arm FMU's outputs, a system run through the ContactWorld, and the
# page in headless Chromium. They are
# Python (Debian's python3, standard library only); the browser test exits 77, which ctest
# reports as skipped, when there is no Chromium.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/viewer: no python3; the viewer's tests are left out")
  return()
endif()

add_test(NAME viewer.replay_writer
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_writer.py)

if(TARGET lwr-cosim AND TARGET LwrArm_fmu)
  get_property(arm_fmu TARGET LwrArm_fmu PROPERTY LWR_FMU_FILE)
  add_test(NAME viewer.link_frames_match_arm_fmu
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_arm_frames.py
      --lwr-cosim $<TARGET_FILE:lwr-cosim> --fmu ${arm_fmu} --work ${CMAKE_CURRENT_BINARY_DIR}/frames)
  add_test(NAME viewer.browser
    COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_browser.py
      --lwr-cosim $<TARGET_FILE:lwr-cosim> --fmu ${arm_fmu} --work ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  if(TARGET ContactWorld_fmu)
    get_property(contact_fmu TARGET ContactWorld_fmu PROPERTY LWR_FMU_FILE)
    add_test(NAME viewer.system_replay
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_system_replay.py --lwr-cosim $<TARGET_FILE:lwr-cosim>
        --arm-fmu ${arm_fmu} --contact-fmu ${contact_fmu} --work ${CMAKE_CURRENT_BINARY_DIR}/system)
  endif()
else()
  message(STATUS "tests/viewer: no lwr-cosim or LwrArm_fmu target; the tests that run the arm are left out")
endif()
