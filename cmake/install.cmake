# Install rules, exported targets (aeroform::engine, the umbrella, and aeroform::core, aeroform::scene, ...) and the Debian package.
#   cmake --install build --prefix P   ->  P/bin/aeroform, P/share/aeroform/{fonts,gost2004,scenes},
#                                          P/share/doc/aeroform, P/include/aeroform, P/lib/cmake/aeroform
#   cd build && cpack -G DEB           ->  aeroform_<version>_amd64.deb
include(CMakePackageConfigHelpers)

# every library, exported without its aeroform_ prefix
set(aeroform_libraries
  aeroform_io aeroform_core aeroform_atmosphere aeroform_avoidance aeroform_lqr aeroform_perturbed
  aeroform_thrust aeroform_external aeroform_scene_base aeroform_scene aeroform_output aeroform_study
  aeroform_draw aeroform_text aeroform_chart aeroform_glad aeroform_gl aeroform_image aeroform_frames
  aeroform_dashboard_kit aeroform_lqr_view aeroform_thrust_view aeroform_dashboard aeroform_offscreen aeroform_review aeroform_run)
foreach(target IN LISTS aeroform_libraries)
  string(REPLACE "aeroform_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
endforeach()
set_target_properties(aeroform_flags PROPERTIES EXPORT_NAME flags)
# aeroform::engine, the front door: every library at once, for a consumer that does not pick
add_library(aeroform_engine INTERFACE)
target_link_libraries(aeroform_engine INTERFACE ${aeroform_libraries})
set_target_properties(aeroform_engine PROPERTIES EXPORT_NAME engine)
add_library(aeroform::engine ALIAS aeroform_engine)

# component "runtime": the program and what it reads
install(TARGETS aeroform RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aeroform COMPONENT runtime)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aeroform/scenes COMPONENT runtime)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# component "dev": the libraries, their headers and the CMake package
install(TARGETS ${aeroform_libraries} aeroform_engine aeroform_flags EXPORT aeroformTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY engine render DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeroform COMPONENT dev
        FILES_MATCHING PATTERN "*.h" PATTERN "cli" EXCLUDE)
install(DIRECTORY ${CMAKE_BINARY_DIR}/render/gl/glad/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aeroform/glad
        COMPONENT dev)
# `--strip` (and the package) drops the archives' debug information, 90 % of their size
install(CODE "
  if(CMAKE_INSTALL_DO_STRIP)
    file(GLOB archives \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/libaeroform_*.a\")
    foreach(a IN LISTS archives)
      execute_process(COMMAND strip --strip-debug \"\${a}\")
    endforeach()
  endif()" COMPONENT dev)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/aeroform)
install(EXPORT aeroformTargets NAMESPACE aeroform:: DESTINATION ${config_dir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/aeroformConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/aeroformConfig.cmake INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/aeroformConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/aeroformConfig.cmake ${CMAKE_BINARY_DIR}/aeroformConfigVersion.cmake
        DESTINATION ${config_dir} COMPONENT dev)

# the Debian packages: aeroform (runtime; Depends from the shared libraries it links) and
# aeroform-dev (the libraries for find_package)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME aeroform)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME aeroform-dev)
set(dev_depends "aeroform (= ${PROJECT_VERSION})" libeigen3-dev libsundials-dev libtomlplusplus-dev
    nlohmann-json3-dev libpng-dev libdeflate-dev libfreetype-dev pkg-config cmake)
if(AEROFORM_EGL)
  list(APPEND dev_depends libegl-dev)
endif()
if(AEROFORM_OSMESA)
  list(APPEND dev_depends libosmesa6-dev)
endif()
list(JOIN dev_depends ", " CPACK_DEBIAN_DEV_PACKAGE_DEPENDS)
if(AEROFORM_EGL)
  # EGL's surfaceless platform renders with Mesa's DRI drivers (llvmpipe), which no library links
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libgl1-mesa-dri")
endif()
if(AEROFORM_PYTHON)
  # the Python module, built for this interpreter's version, imports numpy
  set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}.99), python3-numpy")
endif()
set(CPACK_PACKAGE_NAME aeroform)
set(CPACK_PACKAGE_VENDOR "aeroform")
set(CPACK_PACKAGE_CONTACT "aeroform developers <aeroform@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "formation flying by aerodynamic forces, simulated and drawn headlessly")
set(CPACK_PACKAGE_DESCRIPTION
    "Two satellites in low Earth orbit steered by turning their solar-panel plates in the oncoming air\n"
    "(differential drag and lift): a fixed-step simulator that writes telemetry and headless PNG frames.")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # aeroform_<version>_<arch>.deb, aeroform-dev_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES ON)
include(CPack)
