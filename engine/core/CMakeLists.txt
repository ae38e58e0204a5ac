# aeroform_engine: models, controllers and the fixed-step loop (Eigen only)
set(git_commit_cc ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cc)
add_custom_target(aeroform_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_cc}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_cc}
  COMMENT "Reading the git commit"
  VERBATIM)
add_library(aeroform_engine STATIC
  controller.cc
  hcw.cc
  number_text.cc
  plate.cc
  sim.cc
  slew.cc
  version.cc
  zone.cc
  ${git_commit_cc})
add_dependencies(aeroform_engine aeroform_git_commit)
target_include_directories(aeroform_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
target_link_libraries(aeroform_engine PUBLIC Eigen3::Eigen aeroform_io PRIVATE aeroform_flags)
target_compile_definitions(aeroform_engine PRIVATE AEROFORM_VERSION="${PROJECT_VERSION}")
