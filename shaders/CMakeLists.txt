# GLSL is compiled at build time and embedded as SPIR-V (cmake/EmbedShaders.cmake).
facestyler_embed_shaders(
  TARGET facestyler_shaders
  INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES
    mesh.vert
    mesh.frag
    pattern.comp
    depth.vert
    depth.frag
    bake.vert
    bake_accumulate.frag
    bake_map.frag
    bake_fill.frag
    pushpull_down.comp
    pushpull_up.comp
    animated.vert
    animated.frag
    animated_soft.frag
    animated_culled.frag
    fullscreen.vert
    background.frag
    env_fit.comp
    blur.comp
    ui.vert
    ui.frag)
# shader_abi.h: the layouts C++ and GLSL share.
target_include_directories(facestyler_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(facestyler_shaders PUBLIC glm::glm)
