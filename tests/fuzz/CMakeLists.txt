# libFuzzer targets (clang; tools/fuzz.sh configures build-fuzz/ with the
# sanitizers and runs them). Each links only the layers it reads with.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FACESTYLER_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json REQUIRED)
add_library(facestyler_fuzz_properties STATIC properties.cpp)
target_link_libraries(facestyler_fuzz_properties PUBLIC facestyler_fap facestyler_project facestyler_image facestyler_media facestyler_control
  PRIVATE nlohmann_json::nlohmann_json facestyler_warnings)
foreach(target fap fsp fdp vrml semantics lighting image audio video control)
  add_executable(fuzz_${target} fuzz_main.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE FACESTYLER_FUZZ_PROPERTY="${target}")
  target_link_libraries(fuzz_${target} PRIVATE facestyler_fuzz_properties facestyler_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND FACESTYLER_FUZZ_TARGETS fuzz_${target})
endforeach()
add_custom_target(fuzz_targets DEPENDS ${FACESTYLER_FUZZ_TARGETS})
