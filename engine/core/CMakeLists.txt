# aeroform_core: models, the controller and feature interfaces, the fixed-step loop (Eigen; nlohmann_json for the feature interface)
set(git_commit_cc ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cc)
add_custom_target(aeroform_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_cc}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_cc}
  COMMENT "Reading the git commit"
  VERBATIM)
add_library(aeroform_core STATIC
  controller.cc
  hcw.cc
  relative_model.cc
  number_text.cc
  plate.cc
  sim.cc
  slew.cc
  version.cc
  zone.cc
  ${git_commit_cc})
add_dependencies(aeroform_core aeroform_git_commit)
target_include_directories(aeroform_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
# nlohmann_json: the feature interface (feature.h) names its JSON type
target_link_libraries(aeroform_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json aeroform_io PRIVATE aeroform_flags)
target_compile_definitions(aeroform_core PRIVATE AEROFORM_VERSION="${PROJECT_VERSION}")
