find_package(GTest REQUIRED)

# One ctest per GoogleTest suite (tests/cmake/gtest_suites.cmake), listed after
# the binary links; a failing suite's output names its failing cases.
function(facestyler_gtest_suites target)
  cmake_parse_arguments(ARG "" "ENVIRONMENT" "" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${target}_suites.cmake")
  add_custom_command(TARGET ${target} POST_BUILD BYPRODUCTS "${out}"
    COMMAND ${CMAKE_COMMAND} -D "EXE=$<TARGET_FILE:${target}>" -D "OUT=${out}" "-DENV=${ARG_ENVIRONMENT}"
            -D TIMEOUT=600 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/gtest_suites.cmake
    VERBATIM)
  # Before the binary is built there is no list: ctest then says so as a failing test.
  set(include "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE "${include}" "if(EXISTS [==[${out}]==])\n  include([==[${out}]==])\nelse()\n"
       "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include}")
endfunction()

set(FACESTYLER_TEST_ARTIFACTS ${CMAKE_BINARY_DIR}/test_artifacts)
file(MAKE_DIRECTORY ${FACESTYLER_TEST_ARTIFACTS})

# CPU-only unit tests.
add_executable(facestyler_unit_tests
  test_image_io.cpp
  test_png_codec.cpp
  test_jpeg_codec.cpp
  test_head_cache.cpp
  test_input_memory.cpp
  test_parse_messages.cpp
  test_fuzz_regressions.cpp
  fuzz/properties.cpp
  image_writers.cpp
  test_resample.cpp
  test_atomic_file.cpp
  test_output_set.cpp
  test_gltf_export.cpp
  test_feature_points.cpp
  test_generic_head.cpp
  test_cylinder_seam.cpp
  test_calibration.cpp
  test_project_files.cpp
  test_hair.cpp
  test_landmarks.cpp
  test_segmentation.cpp
  test_fap.cpp
  test_speech.cpp
  test_forced_alignment.cpp
  test_control.cpp
  test_live.cpp
  test_languages.cpp
  test_flite.cpp
  test_recognition.cpp
  test_editor_document.cpp
  test_lighting.cpp
  test_track.cpp
  # Last among the cases: in one process (tools/sanitize.sh), the cases run in
  # this order, and espeak-ng's one instance keeps something of another voice
  # (en+m3) into the next synthesis (a word more in Synthesis' sentence).
  test_lips_at_rest.cpp
  speech_timing.cpp
  leak_check.cpp)
target_link_libraries(facestyler_unit_tests PRIVATE facestyler_engine facestyler_editor_core GTest::gtest_main facestyler_warnings)
target_link_libraries(facestyler_unit_tests PRIVATE PNG::PNG JPEG::JPEG PkgConfig::LibExif)  # write every kind of PNG and JPEG for the codec tests
find_package(assimp REQUIRED)
target_link_libraries(facestyler_unit_tests PRIVATE assimp::assimp)  # the glTF export's second reader
# The eight xface FAP files: from ../shared beside the checkout (CI lays it there),
# else the copy in tests/data (same files, with their licence).
get_filename_component(FACESTYLER_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)
if(NOT EXISTS ${FACESTYLER_SHARED_DIR}/data/fap/xface/joy.fap)
  set(FACESTYLER_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data/shared)
endif()
message(STATUS "xface FAP files: ${FACESTYLER_SHARED_DIR}/data/fap/xface")
target_compile_definitions(facestyler_unit_tests PRIVATE FACESTYLER_SHARED_DIR="${FACESTYLER_SHARED_DIR}"
  FACESTYLER_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz"
  FACESTYLER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FACESTYLER_VIDEO_DIR="${PROJECT_SOURCE_DIR}/../shared/data/video")
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(facestyler_unit_tests PRIVATE Eigen3::Eigen)
facestyler_gtest_suites(facestyler_unit_tests)

# GPU tests: lavapipe (or any device) with VK_LAYER_KHRONOS_validation on;
# any validation message fails the test (see gpu_test.h).
add_executable(facestyler_gpu_tests
  gpu_test.cpp
  test_gpu_core.cpp
  golden.cpp
  test_golden.cpp
  test_bake.cpp
  test_head_stages.cpp
  test_weights.cpp
  test_preview_golden.cpp
  test_talking_head.cpp
  test_soak.cpp
  test_fae_api.cpp
  test_realism.cpp
  test_real_photos.cpp
  test_profile_align.cpp
  test_ui_renderer.cpp
  test_light_fit.cpp
  test_live_server.cpp
  speech_timing.cpp
  leak_check.cpp)
target_link_libraries(facestyler_gpu_tests PRIVATE facestyler_engine facestyler_editor_ui facestyler_realism GTest::gtest_main facestyler_warnings)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_include_directories(facestyler_gpu_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler_gpu_tests PRIVATE ${OpenCV_LIBS})
target_compile_definitions(facestyler_gpu_tests PRIVATE
  FACESTYLER_SHARED_DIR="${FACESTYLER_SHARED_DIR}"
  FACESTYLER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FACESTYLER_ARTIFACT_DIR="${FACESTYLER_TEST_ARTIFACTS}")
facestyler_gtest_suites(facestyler_gpu_tests ENVIRONMENT "LP_NUM_THREADS=2")
# The GPU suite again in one process, on one rasterizer thread and with
# synchronization validation (one run for both). Every shader and pass is in
# it; left out are Soak (its length), Realism and RealPhotos (three quarters of
# the time: the same bake and render passes on more photographs, already run above).
add_test(NAME gpu_suite_one_thread_sync_validation COMMAND facestyler_gpu_tests --gtest_filter=-Soak.*:Realism.*:RealPhotos.*)
set_tests_properties(gpu_suite_one_thread_sync_validation PROPERTIES COST 30 ENVIRONMENT
  "FACESTYLER_SYNC_VALIDATION=1;LP_NUM_THREADS=1;FACESTYLER_TEST_ARTIFACT_DIR=${FACESTYLER_TEST_ARTIFACTS}/suite_one_thread_sync")

# The engine's modules include only modules below them (and no window code);
# the module graph is left in the build folder (graphviz: dot -Tsvg).
add_test(NAME engine_module_layers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/module_layers.sh ${CMAKE_BINARY_DIR}/engine_modules.dot)

# The same layers as the build enforces them: each module a library whose links
# are its includes (cmake --graphviz), a higher module's header "No such file"
# from its compile command, and the figure in ARCHITECTURE.md CMake's graph.
add_test(NAME engine_module_targets
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/module_targets.py ${CMAKE_BINARY_DIR})

# The engine knows no command line: no engine string names a CLI flag.
add_test(NAME engine_messages_name_no_cli_flag COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/engine_messages.py)

# The README and docs/ hold together: links, anchors and docs/ paths resolve, the README is short.
add_test(NAME docs_links_resolve COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/doc_links.py ${PROJECT_SOURCE_DIR})

# Every C++ file changed since the formatting baseline is as clang-format writes it.
add_test(NAME format_of_changed_files COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)

# The command-line tool.
add_test(NAME cli_info_names_device
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/info_names_device.sh $<TARGET_FILE:facestyler>)
add_test(NAME cli_no_vulkan_device
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/no_vulkan_device.sh $<TARGET_FILE:facestyler>)

# The README's main job builds the demo head the viewer and player tests use.
set(FACESTYLER_TEST_DEMO ${CMAKE_BINARY_DIR}/test_demo)
add_test(NAME demo_builds_the_default_head
  COMMAND $<TARGET_FILE:facestyler> --validate demo -o ${FACESTYLER_TEST_DEMO})
set_tests_properties(demo_builds_the_default_head PROPERTIES FIXTURES_SETUP demo_head TIMEOUT 300)

add_test(NAME cli_play_writes_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/play.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head
          ${FACESTYLER_SHARED_DIR}/data/fap/xface)
set_tests_properties(cli_play_writes_frames PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)

# facestyler track: a real recording to FAPs on the command line, and bad input.
add_test(NAME cli_track_video_to_faps
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/track.sh $<TARGET_FILE:facestyler>
          ${PROJECT_SOURCE_DIR}/../shared/data/video/talk_b.mp4 ${FACESTYLER_TEST_DEMO}/head)
set_tests_properties(cli_track_video_to_faps PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)
# --track: a live face puppeteers the head (serve, and the viewer under Xvfb).
if(TARGET facestyler-viewer)
  add_test(NAME track_live_in_serve_and_the_viewer
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/track_live.sh $<TARGET_FILE:facestyler> $<TARGET_FILE:facestyler-viewer>
            ${PROJECT_SOURCE_DIR}/../shared/data/video/talk_b.mp4 ${FACESTYLER_TEST_DEMO}/head)
  set_tests_properties(track_live_in_serve_and_the_viewer PROPERTIES RUN_SERIAL TRUE FIXTURES_REQUIRED demo_head TIMEOUT 300)
endif()
# The round trip with ground truth: our head (from the astronaut's portrait)
# driven by known FAPs into a video, tracked back, compared (jaw, lips, brows,
# head rotation, blinks).
add_test(NAME track_round_trip_with_ground_truth
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/track_roundtrip.py $<TARGET_FILE:facestyler>
          ${FACESTYLER_TEST_ARTIFACTS}/track_round_trip --photo /usr/lib/python3/dist-packages/skimage/data/astronaut.png
          --report ${FACESTYLER_TEST_ARTIFACTS}/track_round_trip/report.json)
set_tests_properties(track_round_trip_with_ground_truth PROPERTIES COST 15 TIMEOUT 400)

add_test(NAME cli_say_writes_video_stream_and_sound
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/say.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head)
set_tests_properties(cli_say_writes_video_stream_and_sound PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)

# The viewer in a real (virtual) X window: 300 frames of a FAP file on the demo
# head with its environment, resize events, validation on (any validation
# message makes it exit non-zero), and its screenshot checked.
if(TARGET facestyler-viewer)
  find_program(XVFB Xvfb REQUIRED)  # window tests run on displays of their own: tests/cli/xvfb_run.sh
  add_test(NAME viewer_xvfb_300_frames_with_resizes
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer_screenshot.py $<TARGET_FILE:facestyler-viewer>
            ${FACESTYLER_TEST_DEMO}/head ${FACESTYLER_SHARED_DIR}/data/fap/xface)
  set_tests_properties(viewer_xvfb_300_frames_with_resizes PROPERTIES COST 8 FIXTURES_REQUIRED demo_head TIMEOUT 300)
  add_test(NAME viewer_window_bench_smoke
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/window_bench.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/xvfb_run.sh $<TARGET_FILE:facestyler-viewer>
            ${FACESTYLER_TEST_DEMO}/head)
  set_tests_properties(viewer_window_bench_smoke PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)
  add_test(NAME viewer_says_a_line_on_the_audio_clock
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer_say.sh $<TARGET_FILE:facestyler-viewer> $<TARGET_FILE:facestyler>
            ${FACESTYLER_TEST_DEMO}/head)
  set_tests_properties(viewer_says_a_line_on_the_audio_clock PROPERTIES COST 25 FIXTURES_REQUIRED demo_head TIMEOUT 300)
  add_test(NAME viewer_control_channel
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer_control.py $<TARGET_FILE:facestyler-viewer>
            ${FACESTYLER_TEST_DEMO}/head)
  set_tests_properties(viewer_control_channel PROPERTIES COST 25 FIXTURES_REQUIRED demo_head TIMEOUT 300)
endif()
add_test(NAME serve_control_channel
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/serve_control.py $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head)
set_tests_properties(serve_control_channel PROPERTIES COST 12 FIXTURES_REQUIRED demo_head TIMEOUT 300)
add_executable(facestyler_golden_check golden_check_main.cpp golden.cpp)
target_link_libraries(facestyler_golden_check PRIVATE facestyler_engine GTest::gtest facestyler_warnings)
target_compile_definitions(facestyler_golden_check PRIVATE FACESTYLER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  FACESTYLER_ARTIFACT_DIR="${FACESTYLER_TEST_ARTIFACTS}")
if(TARGET facestyler-editor)
  add_test(NAME editor_session_drag_save_bake
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/editor.sh $<TARGET_FILE:facestyler-editor> $<TARGET_FILE:facestyler>
            $<TARGET_FILE:facestyler_golden_check>)
  set_tests_properties(editor_session_drag_save_bake PROPERTIES COST 30 TIMEOUT 400)
endif()

# gtest's EXPECT_* inside an unbraced if trips -Wdangling-else.
foreach(t facestyler_unit_tests facestyler_gpu_tests)
  target_compile_options(${t} PRIVATE -Wno-dangling-else)
endforeach()

# First contact: --version, examples in every help, the nearest name, make, the version in the outputs.
add_test(NAME cli_first_contact_make_help_version
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/first_contact.sh $<TARGET_FILE:facestyler> ${PROJECT_VERSION})
set_tests_properties(cli_first_contact_make_help_version PROPERTIES COST 10 TIMEOUT 300)

# A campaign of malformed inputs (points through a project, projects, photos, masks, FAP files, a
# head's files, recordings, batch files, the editor): each one message, first, naming its file.
set(campaign_editor "")
if(TARGET facestyler-editor)
  set(campaign_editor $<TARGET_FILE:facestyler-editor>)
endif()
add_test(NAME cli_error_campaign_names_every_file
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/error_campaign.py $<TARGET_FILE:facestyler> ${campaign_editor})
set_tests_properties(cli_error_campaign_names_every_file PROPERTIES COST 20 TIMEOUT 400)

add_test(NAME cli_init_bake_outputs_and_errors
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct.sh $<TARGET_FILE:facestyler>)
set_tests_properties(cli_init_bake_outputs_and_errors PROPERTIES COST 15 TIMEOUT 300)

add_test(NAME cli_bake_output_switch_kill_concurrent_full_disk
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_output.sh $<TARGET_FILE:facestyler>)
set_tests_properties(cli_bake_output_switch_kill_concurrent_full_disk PROPERTIES COST 40 TIMEOUT 300)

add_test(NAME cli_export_gltf_validated
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/export.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head
          ${FACESTYLER_SHARED_DIR}/data/fap/xface ${CMAKE_BINARY_DIR}/gltf-validator)
set_tests_properties(cli_export_gltf_validated PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)

# facestyler web's page in headless Chromium (puppeteer-core): no console
# error, the avatar on screen (golden), the mouth moving with the line and
# still in its pauses, the weights on our track, no WebGL handled.
add_test(NAME web_page_in_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/web_page.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head
          ${CMAKE_BINARY_DIR}/web-vendor $<TARGET_FILE:facestyler_golden_check>)
set_tests_properties(web_page_in_chromium PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 400)

# Blender imports the full-body avatar and the ARKit head: shape keys, bones,
# the action's length, jawOpen deforming the skin.
add_test(NAME blender_imports_the_avatar
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/blender_import.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head
          ${FACESTYLER_SHARED_DIR}/data/fap/xface)
set_tests_properties(blender_imports_the_avatar PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 300)

# facestyler batch here and on a one-node Slurm cluster started by the test:
# bad files refused whole, resume, a killed run and a cancelled array task
# resumed to byte-identical outputs.
add_test(NAME cli_batch_local_and_slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch.sh $<TARGET_FILE:facestyler>)
set_tests_properties(cli_batch_local_and_slurm PROPERTIES COST 60 TIMEOUT 600)

# Installed like a Debian tool: the prefix moved, the demo run with the trees
# hidden, a C host built with pkg-config and find_package, the .deb and its dependencies.
if(TARGET facestyler-viewer)
  add_test(NAME install_relocated_demo_c_host_and_deb
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/install.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${PROJECT_VERSION})
  set_tests_properties(install_relocated_demo_c_host_and_deb PROPERTIES COST 20 TIMEOUT 600)
endif()

add_test(NAME cli_bench_smoke
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_smoke.sh $<TARGET_FILE:facestyler> ${FACESTYLER_TEST_DEMO}/head)
set_tests_properties(cli_bench_smoke PROPERTIES FIXTURES_REQUIRED demo_head TIMEOUT 600)
