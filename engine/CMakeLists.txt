# The Face Styler engine: no window-system code (GLFW and the swapchain live in viewer/).
#
# Layers, each a library that links only those below it:
#   facestyler_core     errors, atomic output, input-file checks, caches
#   facestyler_image    image files (PNG, JPEG, the OpenImageIO module), resampling
#   facestyler_formats  the text formats: FDP catalogue, FSP, FDP, FAP (and its
#                       visemes, expressions, built-in stream), hair VRML, semantic
#                       JSON (what the fuzz targets in tests/fuzz/ link)
#   facestyler_media    video and WAV files with FFmpeg's libraries (H.264 + AAC in MP4)
#   facestyler_speech   text to speech (espeak-ng) and its visemes as a FAP stream
#   facestyler_engine   GPU, head, calibration, bake, animation, render, pipeline
add_library(facestyler_core STATIC
  core/error.cpp
  core/atomic_file.cpp
  core/durable_file.cpp
  core/fault_injection.cpp
  core/file_lock.cpp
  core/output_set.cpp
  core/cache_dir.cpp
  core/input_file.cpp)
target_include_directories(facestyler_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(facestyler_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(facestyler_core PRIVATE facestyler_warnings)

add_library(facestyler_image STATIC
  image/image_io.cpp
  image/png_codec.cpp
  image/jpeg_codec.cpp
  image/orientation.cpp
  image/image_limits.cpp
  image/oiio_module.cpp
  image/resample.cpp
  image/compare.cpp
  image/tiny_text.cpp)
target_link_libraries(facestyler_image
  PUBLIC facestyler_core glm::glm
  PRIVATE PNG::PNG JPEG::JPEG PkgConfig::LibExif ${CMAKE_DL_LIBS} facestyler_warnings)

find_package(nlohmann_json REQUIRED)
add_library(facestyler_formats STATIC
  fdp/feature_points.cpp
  fdp/feature_point_set.cpp
  mesh/triangle_mesh.cpp
  project/text_reader.cpp
  project/fsp.cpp
  project/fdp_file.cpp
  fap/fap_table.cpp
  fap/fap_file.cpp
  fap/high_level.cpp
  fap/synthetic_stream.cpp
  hair/vrml.cpp
  head/semantics_file.cpp)
target_link_libraries(facestyler_formats
  PUBLIC facestyler_core glm::glm
  PRIVATE nlohmann_json::nlohmann_json facestyler_warnings)

pkg_check_modules(FFmpeg REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libswresample libavutil)
add_library(facestyler_media STATIC
  media/av_error.cpp
  media/video_writer.cpp
  media/media_probe.cpp)
target_link_libraries(facestyler_media
  PUBLIC facestyler_core
  PRIVATE PkgConfig::FFmpeg Threads::Threads facestyler_warnings)

pkg_check_modules(EspeakNg REQUIRED IMPORTED_TARGET espeak-ng)
add_library(facestyler_speech STATIC
  speech/synthesis.cpp
  speech/phoneme_visemes.cpp
  speech/speech_animation.cpp)
target_link_libraries(facestyler_speech
  PUBLIC facestyler_formats
  PRIVATE PkgConfig::EspeakNg facestyler_warnings)

add_library(facestyler_engine STATIC
  gpu/pipeline_cache.cpp
  gpu/check.cpp
  gpu/validation_log.cpp
  gpu/instance.cpp
  gpu/physical_device.cpp
  gpu/device.cpp
  gpu/memory.cpp
  gpu/buffer.cpp
  gpu/gpu_image.cpp
  gpu/sync.cpp
  gpu/sampler.cpp
  gpu/command_pool.cpp
  gpu/barrier.cpp
  gpu/shader_module.cpp
  gpu/descriptors.cpp
  gpu/pipeline.cpp
  gpu/query_pool.cpp
  gpu/frame_ring.cpp
  gpu/context.cpp
  gpu/upload.cpp
  gpu/readback.cpp
  gpu/render_pass.cpp
  render/offscreen_target.cpp
  gpu/gpu_mesh.cpp
  render/mesh_pipeline.cpp)
target_include_directories(facestyler_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/shaders/include)
target_link_libraries(facestyler_engine
  PUBLIC facestyler_formats facestyler_image Vulkan::Vulkan glm::glm facestyler_shaders
  PRIVATE facestyler_warnings)

# OpenImageIO, in a module the engine opens on first use (image/oiio_module.h):
# linked into every program, its ~260 libraries cost each start ~0.45 s.
add_library(facestyler_oiio MODULE image/oiio_plugin.cpp image/image_limits.cpp core/error.cpp)
target_include_directories(facestyler_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(facestyler_oiio PRIVATE PkgConfig::OpenImageIO glm::glm facestyler_warnings)
set_target_properties(facestyler_oiio PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_dependencies(facestyler_image facestyler_oiio)
target_compile_definitions(facestyler_image PRIVATE FACESTYLER_IMAGE_MODULE_PATH="$<TARGET_FILE:facestyler_oiio>")
target_sources(facestyler_engine PRIVATE
  mesh/mesh_import.cpp
  mesh/mesh_ops.cpp
  head/makehuman.cpp
  head/head_cache.cpp
  head/head_regions.cpp
  head/eye_texture.cpp
  head/mouth.cpp
  head/head_semantics.cpp)
find_package(assimp REQUIRED)
target_link_libraries(facestyler_engine PRIVATE assimp::assimp)
find_package(Eigen3 REQUIRED NO_MODULE)
target_sources(facestyler_engine PRIVATE
  calibration/rbf.cpp
  calibration/calibrate.cpp)
target_link_libraries(facestyler_engine PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_sources(facestyler_engine PRIVATE
  projection/cylinder.cpp
  projection/view_projection.cpp
  bake/view_weights.cpp
  bake/bake_geometry.cpp
  bake/bake_pipelines.cpp
  bake/push_pull.cpp
  bake/baker.cpp)
target_sources(facestyler_engine PRIVATE
  hair/hair_mesh.cpp
  hair/hair_fit.cpp)
target_sources(facestyler_engine PRIVATE iris/iris.cpp)
find_package(dlib REQUIRED)
target_sources(facestyler_engine PRIVATE landmarks/face_landmarks.cpp landmarks/auto_place.cpp)
target_link_libraries(facestyler_engine PRIVATE dlib::dlib)
target_sources(facestyler_engine PRIVATE render/head_preview.cpp)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
target_sources(facestyler_engine PRIVATE segment/person_mask.cpp segment/person_colours.cpp segment/profile_align.cpp segment/head_raster.cpp)
target_include_directories(facestyler_engine SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler_engine PRIVATE ${OpenCV_LIBS})
target_sources(facestyler_engine PRIVATE pipeline/head_builder.cpp pipeline/project_init.cpp pipeline/playable_head.cpp)
target_sources(facestyler_engine PRIVATE animation/fapu.cpp animation/animation_rig.cpp)
target_sources(facestyler_engine PRIVATE
  render/head_assets.cpp
  render/environment.cpp
  render/animated_head.cpp
  render/talking_head.cpp)
target_sources(facestyler_engine PRIVATE
  pipeline/fap_clock.cpp
  pipeline/headless_player.cpp
  pipeline/speech_video.cpp)
target_link_libraries(facestyler_engine PUBLIC facestyler_media facestyler_speech)
target_sources(facestyler_engine PRIVATE embed/fae_api.cpp)
# glTF 2.0 export (Debian's libtinygltf-dev: its header, implementation compiled in tinygltf_impl.cpp).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
target_sources(facestyler_engine PRIVATE export/gltf_buffer.cpp export/head_morphs.cpp export/head_gltf.cpp export/tinygltf_impl.cpp)
target_include_directories(facestyler_engine SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(facestyler_engine PUBLIC TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
