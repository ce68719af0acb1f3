find_package(glfw3 REQUIRED)
add_executable(facestyler-viewer
  main.cpp
  window.cpp
  swapchain.cpp
  fps_overlay.cpp
  window_bench.cpp)
target_link_libraries(facestyler-viewer PRIVATE facestyler_engine glfw CLI11::CLI11 facestyler_warnings)
