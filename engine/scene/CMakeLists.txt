# aeroform_scene: scene files (toml++) → SceneSpec → const Model
add_library(aeroform_scene STATIC
  compile.cc
  controllers.cc
  format.cc
  reader.cc
  study.cc
  writer.cc)
target_link_libraries(aeroform_scene PUBLIC aeroform_core aeroform_atmosphere aeroform_avoidance aeroform_formation aeroform_perturbed aeroform_thrust aeroform_external PRIVATE aeroform_flags)
if(AEROFORM_SANITIZE OR AEROFORM_FUZZ)
  # toml++ header-only, so that the sanitizers and the fuzzer's coverage reach the parser (Debian ships
  # it compiled; the .inl files it also ships make the header-only build)
  get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(aeroform_scene SYSTEM PRIVATE ${toml_include})
  target_compile_definitions(aeroform_scene PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(aeroform_scene PRIVATE tomlplusplus::tomlplusplus)
endif()
