# The Face Styler engine: no window-system code (GLFW and the swapchain live in viewer/).
#
# Each module (engine/<module>/) is a library of its own, facestyler_<module>,
# that links only the modules below it in engine/layers.txt and sees only their
# headers: its include root (build/engine/module_include/<module>/) holds links
# to itself and the modules it links, directly or through them, and nothing
# else, so including a higher module's header is "No such file" at compile
# time. tests/cli/module_targets.py checks that, and that the graph CMake
# builds (cmake --graphviz) is the include graph and the figure in
# ARCHITECTURE.md (its mermaid block). Programs and tests link
# facestyler_engine: every module, included from engine/ as before.

file(STRINGS layers.txt layer_lines REGEX "^[a-z]")
set(FACESTYLER_LAYERS "")
foreach(line IN LISTS layer_lines)
  string(REGEX MATCH "^[a-z_0-9]+" module "${line}")
  list(APPEND FACESTYLER_LAYERS ${module})
endforeach()
set(FACESTYLER_MODULE_INCLUDE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/module_include)

# facestyler_module(<name> SOURCES <cpp...> [MODULES <lower modules>]
#                   [PUBLIC <libraries>] [PRIVATE <libraries>])
function(facestyler_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;MODULES;PUBLIC;PRIVATE")
  list(FIND FACESTYLER_LAYERS ${name} rank)
  if(rank EQUAL -1)
    message(FATAL_ERROR "engine/${name}: not in engine/layers.txt")
  endif()
  set(closure ${name})
  foreach(dep IN LISTS arg_MODULES)
    list(FIND FACESTYLER_LAYERS ${dep} dep_rank)
    if(dep_rank EQUAL -1 OR NOT dep_rank LESS rank)
      message(FATAL_ERROR "engine/${name} may link only modules below it in engine/layers.txt, not ${dep}")
    endif()
    get_property(dep_closure GLOBAL PROPERTY FACESTYLER_MODULE_CLOSURE_${dep})
    list(APPEND closure ${dep_closure})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY FACESTYLER_MODULE_CLOSURE_${name} ${closure})
  # The include root: links (never the modules themselves) replaced on each configure.
  set(root ${FACESTYLER_MODULE_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${root})
  file(GLOB stale LIST_DIRECTORIES true ${root}/*)
  if(stale)
    file(REMOVE ${stale})
  endif()
  foreach(module IN LISTS closure)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${module} ${root}/${module} SYMBOLIC)
  endforeach()
  add_library(facestyler_${name} STATIC ${arg_SOURCES})
  target_include_directories(facestyler_${name} PUBLIC ${root})
  list(TRANSFORM arg_MODULES PREPEND facestyler_ OUTPUT_VARIABLE module_targets)
  target_link_libraries(facestyler_${name}
    PUBLIC ${module_targets} ${arg_PUBLIC}
    PRIVATE ${arg_PRIVATE} facestyler_warnings)
  set_property(GLOBAL APPEND PROPERTY FACESTYLER_MODULES ${name})
endfunction()

find_package(nlohmann_json REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(dlib REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d photo)
# CMU Flite, the second speech engine: its library, US English front end and four voices.
set(FLITE_LIBRARIES)
foreach(lib flite_cmu_us_slt flite_cmu_us_rms flite_cmu_us_awb flite_cmu_us_kal16 flite_usenglish flite_cmulex flite)
  find_library(FLITE_LIB_${lib} ${lib} REQUIRED)
  list(APPEND FLITE_LIBRARIES ${FLITE_LIB_${lib}})
endforeach()
# PocketSphinx, phoneme recognition (say --audio without a transcript). Found by
# hand: Debian 12's pocketsphinx.pc names /usr/include/sphinxbase, which does
# not exist (its headers are under the multiarch include folder).
find_path(POCKETSPHINX_INCLUDE_DIR pocketsphinx.h PATH_SUFFIXES pocketsphinx REQUIRED)
find_path(SPHINXBASE_INCLUDE_DIR sphinxbase/cmd_ln.h PATHS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE} REQUIRED)
find_library(POCKETSPHINX_LIBRARY pocketsphinx REQUIRED)
find_library(SPHINXBASE_LIBRARY sphinxbase REQUIRED)
add_library(facestyler_pocketsphinx INTERFACE)
target_include_directories(facestyler_pocketsphinx SYSTEM INTERFACE ${POCKETSPHINX_INCLUDE_DIR} ${SPHINXBASE_INCLUDE_DIR}
                           ${SPHINXBASE_INCLUDE_DIR}/sphinxbase)
target_link_libraries(facestyler_pocketsphinx INTERFACE ${POCKETSPHINX_LIBRARY} ${SPHINXBASE_LIBRARY})
pkg_check_modules(FFmpeg REQUIRED IMPORTED_TARGET libavformat libavcodec libavdevice libswscale libswresample libavutil)
pkg_check_modules(EspeakNg REQUIRED IMPORTED_TARGET espeak-ng)
# glTF 2.0 export (Debian's libtinygltf-dev: its header, implementation compiled in tinygltf_impl.cpp).
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
add_library(facestyler_opencv INTERFACE)
target_include_directories(facestyler_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(facestyler_opencv INTERFACE ${OpenCV_LIBS})

facestyler_module(core
  SOURCES core/error.cpp core/atomic_file.cpp core/durable_file.cpp core/fault_injection.cpp
          core/file_lock.cpp core/output_set.cpp core/cache_dir.cpp core/input_file.cpp core/extent_list.cpp
          core/quote.cpp core/program.cpp)
target_compile_definitions(facestyler_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
  FACESTYLER_VERSION="${PROJECT_VERSION}")  # core/version.h

facestyler_module(image
  SOURCES image/image_io.cpp image/png_codec.cpp image/jpeg_codec.cpp image/orientation.cpp
          image/image_limits.cpp image/oiio_module.cpp image/resample.cpp image/compare.cpp
          image/tiny_text.cpp image/colour.cpp
  MODULES core
  PUBLIC glm::glm
  PRIVATE PNG::PNG JPEG::JPEG PkgConfig::LibExif ${CMAKE_DL_LIBS})
# OpenImageIO, in a module the engine opens on first use (image/internal/oiio_module.h):
# linked into every program, its ~260 libraries cost each start ~0.45 s.
add_library(facestyler_oiio MODULE image/oiio_plugin.cpp image/image_limits.cpp core/error.cpp core/quote.cpp)
target_include_directories(facestyler_oiio PRIVATE ${FACESTYLER_MODULE_INCLUDE_ROOT}/image)
target_link_libraries(facestyler_oiio PRIVATE PkgConfig::OpenImageIO glm::glm facestyler_warnings)
set_target_properties(facestyler_oiio PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
add_dependencies(facestyler_image facestyler_oiio)
target_compile_definitions(facestyler_image PRIVATE FACESTYLER_IMAGE_MODULE_PATH="$<TARGET_FILE:facestyler_oiio>"
  FACESTYLER_BUILD_TREE="${PROJECT_BINARY_DIR}")

facestyler_module(fill
  SOURCES fill/map_completion.cpp
  MODULES core image
  PUBLIC glm::glm
  PRIVATE facestyler_opencv Threads::Threads)

pkg_check_modules(WebPMux REQUIRED IMPORTED_TARGET libwebpmux)  # animated WebP (media/animated_webp.h)
facestyler_module(media
  SOURCES media/av_error.cpp media/video_writer.cpp media/video_reader.cpp media/media_probe.cpp media/audio_decode.cpp media/base64.cpp
          media/animated_webp.cpp
  MODULES core image
  PRIVATE PkgConfig::FFmpeg PkgConfig::WebPMux Threads::Threads)

facestyler_module(fdp
  SOURCES fdp/feature_points.cpp fdp/feature_point_set.cpp
  MODULES core
  PUBLIC glm::glm)

facestyler_module(mesh
  SOURCES mesh/triangle_mesh.cpp mesh/mesh_import.cpp mesh/mesh_ops.cpp
  MODULES core image
  PUBLIC glm::glm
  PRIVATE assimp::assimp)

facestyler_module(project
  SOURCES project/text_reader.cpp project/fsp.cpp project/fdp_file.cpp project/vrml.cpp
          project/semantics_file.cpp project/lighting_file.cpp
  MODULES core fdp mesh
  PRIVATE nlohmann_json::nlohmann_json)

facestyler_module(fap
  SOURCES fap/fap_table.cpp fap/fap_file.cpp fap/high_level.cpp fap/synthetic_stream.cpp fap/fap_sequencer.cpp
  MODULES core fdp project)

facestyler_module(control
  SOURCES control/protocol.cpp control/channel.cpp
  MODULES core
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

facestyler_module(speech
  SOURCES speech/synthesis.cpp speech/phoneme_visemes.cpp speech/speech_animation.cpp speech/forced_alignment.cpp
          speech/speech_features.cpp
          speech/flite_synthesis.cpp speech/word_recognition.cpp speech/loudness_speech.cpp speech/recorded_speech.cpp
  MODULES core media fap
  PRIVATE PkgConfig::EspeakNg facestyler_pocketsphinx facestyler_opencv ${FLITE_LIBRARIES})

facestyler_module(live
  SOURCES live/audio_sink.cpp live/phrases.cpp live/speech_session.cpp live/gaze.cpp live/fap_feed.cpp
  MODULES core fap media speech
  PRIVATE Threads::Threads)

facestyler_module(gpu
  SOURCES gpu/pipeline_cache.cpp gpu/check.cpp gpu/validation_log.cpp gpu/instance.cpp
          gpu/physical_device.cpp gpu/device.cpp gpu/memory.cpp gpu/buffer.cpp gpu/gpu_image.cpp
          gpu/sync.cpp gpu/sampler.cpp gpu/command_pool.cpp gpu/barrier.cpp gpu/shader_module.cpp
          gpu/descriptors.cpp gpu/pipeline.cpp gpu/query_pool.cpp gpu/frame_ring.cpp
          gpu/context.cpp gpu/upload.cpp gpu/readback.cpp gpu/render_pass.cpp gpu/gpu_mesh.cpp
  MODULES core image mesh
  PUBLIC Vulkan::Vulkan facestyler_shaders)

facestyler_module(head
  SOURCES head/makehuman.cpp head/head_cache.cpp head/head_regions.cpp head/eye_texture.cpp
          head/mouth.cpp head/head_semantics.cpp head/bust.cpp
  MODULES core fdp image mesh project)

facestyler_module(calibration
  SOURCES calibration/rbf.cpp calibration/calibrate.cpp
  MODULES core fdp head mesh
  PRIVATE Eigen3::Eigen)

facestyler_module(projection
  SOURCES projection/cylinder.cpp projection/cylinder_raster.cpp projection/view_projection.cpp
  MODULES core mesh project)

facestyler_module(lighting
  SOURCES lighting/sh.cpp lighting/light_fit.cpp
  MODULES core head image project projection
  PRIVATE Eigen3::Eigen facestyler_shaders)

facestyler_module(iris
  SOURCES iris/iris.cpp
  MODULES core fdp head image projection)

facestyler_module(segment
  SOURCES segment/person_mask.cpp segment/person_colours.cpp segment/profile_align.cpp
          segment/head_raster.cpp segment/body_mask.cpp
  MODULES core head image mesh project projection
  PUBLIC facestyler_opencv)  # internal/head_raster.h hands out cv::Mat (the tests read it)

facestyler_module(landmarks
  SOURCES landmarks/face_landmarks.cpp landmarks/auto_place.cpp
  MODULES calibration core fdp head image project projection
  PRIVATE dlib::dlib facestyler_opencv)

facestyler_module(hair
  SOURCES hair/hair_mesh.cpp hair/hair_fit.cpp hair/hair_style.cpp hair/hair_shell.cpp
  MODULES core fdp head image mesh projection segment)

facestyler_module(animation
  SOURCES animation/fapu.cpp animation/animation_rig.cpp animation/eyewear.cpp
  MODULES core fap head image mesh
  PUBLIC facestyler_shaders)

facestyler_module(track
  SOURCES track/fap_fit.cpp track/face_tracker.cpp track/one_euro.cpp track/pupil.cpp track/stream_shaper.cpp track/frame_fit.cpp
          track/video_track.cpp track/live_tracker.cpp
  MODULES animation core fap head landmarks media
  PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)

facestyler_module(render
  SOURCES render/offscreen_target.cpp render/mesh_pipeline.cpp render/head_preview.cpp
          render/head_assets.cpp render/environment.cpp render/animated_head.cpp
          render/talking_head.cpp
  MODULES animation core fap gpu head image lighting mesh project projection)

facestyler_module(bake
  SOURCES bake/view_weights.cpp bake/bake_geometry.cpp bake/bake_pipelines.cpp bake/push_pull.cpp
          bake/baker.cpp
  MODULES core gpu image mesh project projection)

facestyler_module(export
  SOURCES export/avatar_body.cpp export/avatar_shapes.cpp export/gltf_buffer.cpp export/head_morphs.cpp export/head_gltf.cpp
          export/tinygltf_impl.cpp
  MODULES animation core fap head image mesh render
  PRIVATE dlib::dlib nlohmann_json::nlohmann_json)
target_include_directories(facestyler_export SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(facestyler_export PUBLIC
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)

facestyler_module(pipeline
  SOURCES pipeline/head_builder.cpp pipeline/head_stages.cpp pipeline/map_finish.cpp pipeline/project_init.cpp pipeline/playable_head.cpp
          pipeline/fap_clock.cpp pipeline/headless_player.cpp pipeline/speech_video.cpp pipeline/reenact.cpp
  MODULES animation bake calibration core fap fill gpu hair head image iris landmarks lighting media
          mesh project projection render segment track)

facestyler_module(serve
  SOURCES serve/control_session.cpp serve/live_server.cpp
  MODULES control core fap live media pipeline render speech)

facestyler_module(embed
  SOURCES embed/fae_api.cpp
  MODULES animation calibration core gpu head image lighting project projection render)

# The C API as a shared library, for other programs to build against (installed:
# lib/libfacestyler.so, include/facestyler/fae_api.h, facestyler.pc, FaceStylerConfig.cmake).
add_library(facestyler_c SHARED embed/fae_library.cpp)
target_link_libraries(facestyler_c PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,facestyler_embed>" facestyler_warnings
  PUBLIC Vulkan::Vulkan)
target_link_options(facestyler_c PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/embed/fae_exports.map"
  "LINKER:--no-undefined")
set_target_properties(facestyler_c PROPERTIES OUTPUT_NAME facestyler EXPORT_NAME facestyler VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR} LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embed/fae_exports.map
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_include_directories(facestyler_c INTERFACE $<INSTALL_INTERFACE:include>)

# Every module left out of the code above would be a folder nothing builds.
get_property(built GLOBAL PROPERTY FACESTYLER_MODULES)
if(NOT built STREQUAL FACESTYLER_LAYERS)
  message(FATAL_ERROR "engine/CMakeLists.txt builds [${built}], engine/layers.txt lists [${FACESTYLER_LAYERS}]")
endif()

# The whole engine, for the programs and the tests, which include any module.
add_library(facestyler_engine INTERFACE)
target_include_directories(facestyler_engine INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
list(TRANSFORM FACESTYLER_LAYERS PREPEND facestyler_ OUTPUT_VARIABLE all_modules)
target_link_libraries(facestyler_engine INTERFACE ${all_modules})
