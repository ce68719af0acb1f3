add_executable(facestyler
  facestyler/main.cpp
  facestyler/cmd_info.cpp)
target_link_libraries(facestyler PRIVATE facestyler_engine CLI11::CLI11 facestyler_warnings)
