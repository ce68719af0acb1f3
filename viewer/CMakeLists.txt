find_package(glfw3 REQUIRED)
# The window programs' shell: the window, its surface, swapchain, frames in flight and the frame loop.
add_library(facestyler_window STATIC window.cpp swapchain.cpp surface.cpp presenter.cpp shell.cpp)
target_include_directories(facestyler_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facestyler_window PUBLIC facestyler_engine glfw PRIVATE facestyler_warnings)

add_executable(facestyler-viewer
  main.cpp
  fps_overlay.cpp
  window_bench.cpp
  audio_output.cpp
  controls.cpp
  playback.cpp)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
find_package(nlohmann_json REQUIRED)
target_link_libraries(facestyler-viewer PRIVATE facestyler_engine facestyler_window facestyler_cli_help CLI11::CLI11 PkgConfig::SDL2 nlohmann_json::nlohmann_json facestyler_warnings)
