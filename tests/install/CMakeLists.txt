# A program outside this project, built against an installed Face Styler with
# find_package (tests/cli/install.sh configures it with CMAKE_PREFIX_PATH).
cmake_minimum_required(VERSION 3.22)
project(fae_host LANGUAGES C)
find_package(FaceStyler 0.1 REQUIRED)
add_executable(fae_host fae_host.c)
target_link_libraries(fae_host PRIVATE FaceStyler::facestyler)
