# facestyler-editor (issue: the Face Styler application). The document, its
# undo history and the point edits are a library of their own, without window
# code, so the unit tests drive them; the window, the panels and the ImGui
# renderer are the program's.
add_library(facestyler_editor_core STATIC document.cpp point_groups.cpp view_edit.cpp)
target_include_directories(facestyler_editor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facestyler_editor_core PUBLIC facestyler_engine PRIVATE facestyler_warnings)

# The user interface: Dear ImGui (Debian's libimgui-dev, core and GLFW input
# backend from its static library) drawn by our renderer (ui_renderer.cpp).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(facestyler_editor_ui STATIC ui_renderer.cpp head_view.cpp head_player.cpp bake_worker.cpp live_bakes.cpp)
target_include_directories(facestyler_editor_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facestyler_editor_ui PUBLIC facestyler_editor_core facestyler_engine PkgConfig::IMGUI
  PRIVATE facestyler_warnings)

if(FACESTYLER_BUILD_VIEWER)
  add_executable(facestyler-editor main.cpp app.cpp app_panels.cpp app_views.cpp app_head.cpp script.cpp view_canvas.cpp)
  # The package builds its backends into libimgui.a; the GLFW one's header sits in backends/.
  pkg_get_variable(IMGUI_INCLUDEDIR imgui includedir)
  target_include_directories(facestyler-editor PRIVATE ${IMGUI_INCLUDEDIR}/backends)
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(facestyler-editor PRIVATE facestyler_editor_ui facestyler_window facestyler_cli_help CLI11::CLI11
    nlohmann_json::nlohmann_json facestyler_warnings)
endif()
