cmake_minimum_required(VERSION 3.22)
project(FaceStyler VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The engine's libraries also make the C API's shared library (libfacestyler.so).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FACESTYLER_WERROR "Treat compiler warnings as errors" OFF)
option(FACESTYLER_BUILD_TESTS "Build the test suite" ON)
option(FACESTYLER_BUILD_VIEWER "Build the GLFW viewer" ON)
option(FACESTYLER_FUZZ "Build the libFuzzer targets (clang; see tools/fuzz.sh)" OFF)

# Every dependency is a Debian 12 package (see tools/setup.sh).
find_package(Vulkan 1.3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian 12's OpenImageIO CMake package references tools from openimageio-tools;
# pkg-config finds the library without them.
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
pkg_check_modules(LibExif REQUIRED IMPORTED_TARGET libexif)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

add_library(facestyler_warnings INTERFACE)
target_compile_options(facestyler_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wimplicit-fallthrough
  # Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO};`, the rest zero.
  -Wno-missing-field-initializers)
if(FACESTYLER_WERROR)
  target_compile_options(facestyler_warnings INTERFACE -Werror)
endif()

include(cmake/EmbedShaders.cmake)
add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)
if(FACESTYLER_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
add_subdirectory(editor)  # its document model always (the tests), its window with the viewer
if(FACESTYLER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FACESTYLER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/Install.cmake)  # cmake --install, man pages, bash completion, the .deb
