find_package(glfw3 REQUIRED)
add_executable(facestyler-viewer
  main.cpp
  window.cpp
  swapchain.cpp
  surface.cpp
  fps_overlay.cpp
  window_bench.cpp
  audio_output.cpp
  speech_session.cpp
  controls.cpp
  playback.cpp
  presenter.cpp)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
find_package(nlohmann_json REQUIRED)
target_link_libraries(facestyler-viewer PRIVATE facestyler_engine glfw CLI11::CLI11 PkgConfig::SDL2 nlohmann_json::nlohmann_json facestyler_warnings)
