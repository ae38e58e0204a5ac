# aeroform_scene: scene files (toml++) → SceneSpec → const Model
add_library(aeroform_scene STATIC
  compile.cc
  diagnostic.cc
  format.cc
  reader.cc
  study.cc
  writer.cc)
target_link_libraries(aeroform_scene PUBLIC aeroform_engine aeroform_atmosphere aeroform_avoidance aeroform_formation aeroform_perturbed aeroform_thrust PRIVATE tomlplusplus::tomlplusplus aeroform_flags)
