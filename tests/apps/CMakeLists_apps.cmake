# Tests of the `motive` commands (apps/motive), included by tests/CMakeLists.txt.
motive_add_test(test_tire_rig apps/test_tire_rig.cpp)
target_compile_definitions(test_tire_rig PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>")
add_dependencies(test_tire_rig motive)
target_compile_definitions(test_tire_rig PRIVATE MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motive_add_test(test_suspension_rig apps/test_suspension_rig.cpp)
target_compile_definitions(test_suspension_rig PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>"
                                                     MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_suspension_rig motive)
motive_add_test(test_rig_measures apps/test_rig_measures.cpp ${PROJECT_SOURCE_DIR}/apps/motive/rig_measures.cpp)
target_include_directories(test_rig_measures PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_rig_measures PRIVATE motive_plugin_api)
# --output run.h5 (issues 15, 17): read back with libhdf5's C API
motive_add_test(test_output_hdf5 apps/test_output_hdf5.cpp)
target_link_libraries(test_output_hdf5 PRIVATE motive_hdf5)
target_compile_definitions(test_output_hdf5 PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>"
                                                  MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_output_hdf5 motive)
motive_add_test(test_output_hdf5_divergence apps/test_output_hdf5_divergence.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/run_divergence.cpp ${PROJECT_SOURCE_DIR}/apps/motive/run_output.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/output_hdf5.cpp ${PROJECT_SOURCE_DIR}/apps/motive/channel_table.cpp)
target_include_directories(test_output_hdf5_divergence PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_output_hdf5_divergence PRIVATE motive_hdf5 motive_plugin_api motive_registry)
# the CSV rows' bytes against an ostream's (apps/motive/channel_table.cpp)
motive_add_test(test_channel_table apps/test_channel_table.cpp ${PROJECT_SOURCE_DIR}/apps/motive/channel_table.cpp)
target_include_directories(test_channel_table PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
# the same file through h5py (python3-h5py), when the Python that has it is found
find_program(MOTIVE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MOTIVE_PYTHON3)
  execute_process(COMMAND ${MOTIVE_PYTHON3} -c "import h5py" RESULT_VARIABLE _no_h5py OUTPUT_QUIET ERROR_QUIET)
  if(_no_h5py EQUAL 0)
    add_test(NAME test_output_hdf5_h5py
             COMMAND ${MOTIVE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/read_run_h5.py $<TARGET_FILE:motive>
                     ${PROJECT_SOURCE_DIR}/configs ${CMAKE_CURRENT_BINARY_DIR}/output_hdf5_h5py)
  endif()
endif()
# --live's message checks (apps/motive/live_protocol.cpp), a pure function
find_package(nlohmann_json 3.11 REQUIRED)
motive_add_test(test_live_protocol apps/test_live_protocol.cpp ${PROJECT_SOURCE_DIR}/apps/motive/live_protocol.cpp)
target_include_directories(test_live_protocol PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_live_protocol PRIVATE motive_plugin_api nlohmann_json::nlohmann_json)

# --replay and --povray (apps/motive/scene*, replay_*, povray_*): the scene's
# shapes against hand calculations, base64 against RFC 4648's vectors, the
# 20 s DLC replay's size and its frames against the CSV's rows, bad paths.
motive_add_test(test_replay apps/test_replay.cpp apps/test_replay_meshes.cpp ${PROJECT_SOURCE_DIR}/apps/motive/scene.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/scene_meshes.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/scene_recorder.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/replay_html.cpp ${PROJECT_SOURCE_DIR}/apps/motive/replay_assets.cpp
  ${PROJECT_SOURCE_DIR}/apps/motive/channel_table.cpp)
target_include_directories(test_replay PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_link_libraries(test_replay PRIVATE motive_registry motive_plugin_api)
target_compile_definitions(test_replay PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>" MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIVE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/lib/motive/plugins")
add_dependencies(test_replay motive)
# The browser and POV-Ray checks, in Python: Debian's python3 (/usr/bin),
# whose python3-selenium the install script adds, before any other on PATH.
find_program(MOTIVE_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MOTIVE_SYSTEM_PYTHON3)
  find_program(MOTIVE_SYSTEM_PYTHON3 python3)
endif()
if(MOTIVE_SYSTEM_PYTHON3)
  add_test(NAME replay_browser COMMAND ${MOTIVE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_replay_browser.py
           $<TARGET_FILE:motive> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/replay_browser)
  add_test(NAME povray_frame COMMAND ${MOTIVE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_povray.py
           $<TARGET_FILE:motive> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/povray_frame)
  set_tests_properties(replay_browser povray_frame PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS "replay")
  # --live end to end (apps/motive/live_*): a WebSocket client (Debian's
  # python3-websocket) drives the DLC's HMMWV in real time; label "live", out
  # of the sanitizer job's `-L fast`; live_browser drives the page itself
  # with the keyboard in headless Chromium (Selenium), as replay_browser does
  add_test(NAME live_run COMMAND ${MOTIVE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_live_run.py
           $<TARGET_FILE:motive> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live_run)
  add_test(NAME live_browser COMMAND ${MOTIVE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_live_browser.py
           $<TARGET_FILE:motive> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live_browser)
  # the SCM soil live: the pages' heights against the soil's own sinkage file
  add_test(NAME live_soil COMMAND ${MOTIVE_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/apps/test_live_soil.py
           $<TARGET_FILE:motive> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live_soil)
  set_tests_properties(live_run live_browser live_soil PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "live")
  # two headless Chromiums with software WebGL at once starve each other on a
  # 2-core machine (the driver then times out waiting for a renderer)
  set_tests_properties(replay_browser live_browser PROPERTIES RESOURCE_LOCK headless_browser)
endif()
# Issue 16: vehicle bundles, the validate listing, and every corpus vehicle
# through configs/scenarios/straight_line.yaml (tests/support/chrono_data.h)
foreach(t test_vehicle_bundle test_corpus_drive)
  motive_add_test(${t} apps/${t}.cpp)
  target_compile_definitions(${t} PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>" MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${t} motive)
endforeach()
# Issue 17: --checkpoint-at / --restart, bit for bit against the uninterrupted
# run (each DLC tire, SCM soil) and the refusals (apps/motive/checkpoint_file.h)
motive_add_test(test_checkpoint_restart apps/test_checkpoint_restart.cpp ${PROJECT_SOURCE_DIR}/apps/motive/checkpoint_file.cpp)
target_include_directories(test_checkpoint_restart PRIVATE ${PROJECT_SOURCE_DIR}/apps/motive)
target_compile_definitions(test_checkpoint_restart PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>"
                                                         MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_checkpoint_restart motive)
motive_add_test(test_track_rig apps/test_track_rig.cpp)
target_compile_definitions(test_track_rig PRIVATE MOTIVE_CLI="$<TARGET_FILE:motive>"
                                                MOTIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_track_rig motive)
