find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

# The realism measures (a synthetic person photographed and seen from new
# angles; seams in CIEDE2000): bench-real's and the Realism test's, one library
# both link, so no test compiles a tool's sources.
add_library(facestyler_realism STATIC realism/realism.cpp)
target_include_directories(facestyler_realism PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/realism)
target_include_directories(facestyler_realism SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler_realism PUBLIC facestyler_engine PRIVATE ${OpenCV_LIBS} facestyler_warnings)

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
  facestyler/scene_args.cpp
  facestyler/cmd_export.cpp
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
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
target_include_directories(facestyler SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler PRIVATE ${OpenCV_LIBS})
find_package(OpenSSL REQUIRED)  # SHA-256 of a batch job's inputs (batch/batch_hash.cpp)
target_link_libraries(facestyler PRIVATE OpenSSL::Crypto)
target_compile_definitions(facestyler PRIVATE FACESTYLER_VERSION="${PROJECT_VERSION}")
target_link_libraries(facestyler PRIVATE facestyler_engine facestyler_realism CLI11::CLI11 nlohmann_json::nlohmann_json facestyler_warnings)
