# aeroform_engine: models, controllers and the fixed-step loop (Eigen only)
add_library(aeroform_engine STATIC
  assets.cc
  controller.cc
  hcw.cc
  number_text.cc
  plate.cc
  sim.cc
  slew.cc
  zone.cc)
target_include_directories(aeroform_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_engine PUBLIC Eigen3::Eigen PRIVATE aeroform_flags)
target_compile_definitions(aeroform_engine PRIVATE AEROFORM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
