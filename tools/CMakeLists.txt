find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)

# The realism measures (a synthetic person photographed and seen from new
# angles; seams in CIEDE2000): bench-real's and the Realism test's, one library
# both link, so no test compiles a tool's sources.
add_library(facestyler_realism STATIC realism/realism.cpp realism/reenact_measure.cpp)
target_include_directories(facestyler_realism PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/realism)
target_include_directories(facestyler_realism SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler_realism PUBLIC facestyler_engine PRIVATE ${OpenCV_LIBS} facestyler_warnings)

# --version and the nearest-name suggestion, for the three programs' command lines.
add_library(facestyler_cli_help STATIC cli_help/cli_help.cpp)
target_include_directories(facestyler_cli_help PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli_help)
target_link_libraries(facestyler_cli_help PUBLIC facestyler_core CLI11::CLI11 PRIVATE facestyler_warnings)

add_executable(facestyler
  facestyler/main.cpp
  facestyler/progress.cpp
  facestyler/cmd_info.cpp
  facestyler/cmd_commands.cpp
  facestyler/cmd_reconstruct.cpp
  facestyler/cmd_demo.cpp
  facestyler/cmd_bench_bake.cpp
  facestyler/cmd_play.cpp
  facestyler/cmd_say.cpp
  facestyler/cmd_serve.cpp
  facestyler/cmd_track.cpp
  facestyler/cmd_reenact.cpp
  facestyler/track_live.cpp
  facestyler/cmd_bench_reenact.cpp
  facestyler/scene_args.cpp
  facestyler/cmd_export.cpp
  facestyler/cmd_web.cpp
  facestyler/cmd_bench.cpp
  facestyler/cmd_generic_head.cpp
  facestyler/bench/bench_frames.cpp
  facestyler/bench/bench_bake.cpp
  facestyler/bench/bench_report.cpp
  facestyler/bench/window_run.cpp
  facestyler/bench/spawn.cpp
  facestyler/bench/bench_say.cpp
  facestyler/bench/bench_align.cpp
  facestyler/cmd_bench_real.cpp
  facestyler/cmd_batch.cpp
  facestyler/batch/batch_jobs.cpp
  facestyler/batch/batch_hash.cpp
  facestyler/batch/batch_task.cpp
  facestyler/batch/batch_run.cpp
  facestyler/batch/batch_slurm.cpp
  facestyler/batch/process.cpp)
target_include_directories(facestyler PRIVATE facestyler)

# facestyler web's page: our player and the JavaScript it imports, embedded.
# three.js and TalkingHead's lip sync come from npm into the build folder
# (tools/setup.sh, pinned); without them the command says so.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake)
set(FACESTYLER_WEB_VENDOR ${CMAKE_BINARY_DIR}/web-vendor/node_modules)
set(web_files index.html=${CMAKE_CURRENT_SOURCE_DIR}/facestyler/web/index.html
              player.js=${CMAKE_CURRENT_SOURCE_DIR}/facestyler/web/player.js)
set(three ${FACESTYLER_WEB_VENDOR}/three)
set(talkinghead ${FACESTYLER_WEB_VENDOR}/@met4citizen/talkinghead)
if(EXISTS ${three}/build/three.module.js AND EXISTS ${talkinghead}/modules/lipsync-en.mjs)
  list(APPEND web_files
    vendor/three/three.module.js=${three}/build/three.module.js
    vendor/three/three.core.js=${three}/build/three.core.js
    vendor/three/addons/loaders/GLTFLoader.js=${three}/examples/jsm/loaders/GLTFLoader.js
    vendor/three/addons/utils/BufferGeometryUtils.js=${three}/examples/jsm/utils/BufferGeometryUtils.js
    vendor/three/addons/utils/SkeletonUtils.js=${three}/examples/jsm/utils/SkeletonUtils.js
    vendor/three/addons/controls/OrbitControls.js=${three}/examples/jsm/controls/OrbitControls.js
    vendor/three/LICENSE=${three}/LICENSE
    vendor/talkinghead/lipsync-en.mjs=${talkinghead}/modules/lipsync-en.mjs
    vendor/talkinghead/LICENSE=${talkinghead}/LICENSE)
else()
  message(WARNING "three.js and TalkingHead are not in ${FACESTYLER_WEB_VENDOR} (tools/setup.sh installs them): "
                  "facestyler web will refuse to write a page")
endif()
facestyler_embed_files(TARGET facestyler_web_assets NAMESPACE facestyler::web FILES ${web_files})
target_link_libraries(facestyler PRIVATE facestyler_web_assets)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_include_directories(facestyler SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler PRIVATE ${OpenCV_LIBS})
find_package(OpenSSL REQUIRED)  # SHA-256 of a batch job's inputs (batch/batch_hash.cpp)
target_link_libraries(facestyler PRIVATE OpenSSL::Crypto)
target_link_libraries(facestyler PRIVATE facestyler_engine facestyler_realism facestyler_cli_help CLI11::CLI11 nlohmann_json::nlohmann_json facestyler_warnings)
