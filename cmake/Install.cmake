# cmake --install build --prefix P, and the .deb (cpack -G DEB in build/):
#   bin/                          facestyler, facestyler-viewer, facestyler-editor
#   lib/libfacestyler.so*         the C API (embed/fae_api.h)
#   lib/facestyler/               the OpenImageIO module the programs open on first use
#   include/facestyler/           fae_api.h
#   lib/pkgconfig/facestyler.pc, lib/cmake/FaceStyler/   to build against the C API
#   share/facestyler/             what the project carries itself (the control channel's client)
#   share/man/man1/               a page per program (help2man over --help)
#   share/bash-completion/completions/
#   share/doc/facestyler/         the README, and the licences of the JavaScript the web page embeds
# Installed programs find lib/facestyler/ from their own location (image/oiio_module.cpp);
# Debian's data (MakeHuman, dlib's model, PocketSphinx, espeak-ng) are the package's dependencies.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(FACESTYLER_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/facestyler)
set(web_vendor ${CMAKE_BINARY_DIR}/web-vendor/node_modules)  # tools/CMakeLists.txt embeds from here

set(FACESTYLER_PROGRAMS facestyler)
if(TARGET facestyler-viewer)
  list(APPEND FACESTYLER_PROGRAMS facestyler-viewer)
endif()
if(TARGET facestyler-editor)
  list(APPEND FACESTYLER_PROGRAMS facestyler-editor)
endif()
install(TARGETS ${FACESTYLER_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
install(TARGETS facestyler_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/facestyler COMPONENT programs)
install(TARGETS facestyler_c EXPORT FaceStylerTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT programs NAMELINK_COMPONENT programs)
install(FILES ${PROJECT_SOURCE_DIR}/engine/embed/fae_api.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/facestyler
        COMPONENT programs)

# pkg-config and CMake's find_package(FaceStyler).
# The .pc names its prefix from its own folder, so a moved install still resolves.
file(RELATIVE_PATH FACESTYLER_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/tools/install/facestyler.pc.in ${PROJECT_BINARY_DIR}/facestyler.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/facestyler.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT programs)
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/FaceStyler)
install(EXPORT FaceStylerTargets NAMESPACE FaceStyler:: DESTINATION ${config_dir} COMPONENT programs)
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/install/FaceStylerConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FaceStylerConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FaceStylerConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FaceStylerConfig.cmake ${PROJECT_BINARY_DIR}/FaceStylerConfigVersion.cmake
        DESTINATION ${config_dir} COMPONENT programs)

install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/control_client.py DESTINATION ${CMAKE_INSTALL_DATADIR}/facestyler
        COMPONENT programs)
install(FILES ${PROJECT_SOURCE_DIR}/tools/install/facestyler.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME facestyler COMPONENT programs)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${FACESTYLER_DOC_DIR} COMPONENT programs)
foreach(vendor three talkinghead)
  if(vendor STREQUAL "three")
    set(licence ${web_vendor}/three/LICENSE)
  else()
    set(licence ${web_vendor}/@met4citizen/talkinghead/LICENSE)
  endif()
  if(EXISTS ${licence})
    install(FILES ${licence} DESTINATION ${FACESTYLER_DOC_DIR} RENAME LICENSE.${vendor} COMPONENT programs)
  endif()
endforeach()

# Man pages: help2man over each program's --help and --version (facestyler's
# with every subcommand's help), made with the programs.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man_pages)
  foreach(program IN LISTS FACESTYLER_PROGRAMS)
    set(page ${PROJECT_BINARY_DIR}/man/${program}.1)
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
      COMMAND bash ${PROJECT_SOURCE_DIR}/tools/install/man_page.sh ${HELP2MAN} $<TARGET_FILE:${program}> ${page}
      DEPENDS ${program} ${PROJECT_SOURCE_DIR}/tools/install/man_page.sh
      COMMENT "Man page ${program}.1" VERBATIM)
    list(APPEND man_pages ${page})
  endforeach()
  add_custom_target(facestyler_man_pages ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT programs)
else()
  message(WARNING "help2man not found (tools/setup.sh installs it): no man pages are installed")
endif()

# What the first README command builds (tools/setup.sh without --tests).
add_custom_target(facestyler_programs)
add_dependencies(facestyler_programs ${FACESTYLER_PROGRAMS} facestyler_c facestyler_oiio)
if(TARGET facestyler_man_pages)
  add_dependencies(facestyler_programs facestyler_man_pages)
endif()

# The .deb: cpack -G DEB in the build folder. Libraries' packages come from
# dpkg-shlibdeps; the data the programs read from Debian's folders are named.
set(CPACK_PACKAGE_NAME facestyler)
set(CPACK_PACKAGE_VENDOR "Face Styler")
set(CPACK_PACKAGE_CONTACT "Face Styler developers <facestyler@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "photographs to an animatable MPEG-4 talking head (Vulkan)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "assimp-testmodels, libdlib-data, pocketsphinx-en-us, espeak-ng-data, python-matplotlib-data, mesa-vulkan-drivers | vulkan-icd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "vulkan-validationlayers, python3")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
set(CPACK_GENERATOR DEB)
include(CPack)
