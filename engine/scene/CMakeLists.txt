# aeroform_scene_base: what a controller family's compile step uses of the scene: the spec, its
# checker, its number formats and the perturbed truth's start (engine/scene/family.h)
add_library(aeroform_scene_base STATIC checker.cc format.cc truth.cc)
target_link_libraries(aeroform_scene_base PUBLIC aeroform_core aeroform_perturbed PRIVATE aeroform_flags)

# aeroform_scene: scene files (toml++) → SceneSpec → const Model; links every registered family
# (aeroform_link_families, at the end of engine/CMakeLists.txt)
add_library(aeroform_scene STATIC
  compile.cc
  families.cc
  reader.cc
  study.cc
  writer.cc)
target_link_libraries(aeroform_scene PUBLIC aeroform_scene_base aeroform_core aeroform_atmosphere aeroform_perturbed
                      aeroform_external PRIVATE aeroform_flags)
if(AEROFORM_SANITIZE OR AEROFORM_FUZZ)
  # toml++ header-only, so that the sanitizers and the fuzzer's coverage reach the parser (Debian ships
  # it compiled; the .inl files it also ships make the header-only build)
  get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(aeroform_scene SYSTEM PRIVATE ${toml_include})
  target_compile_definitions(aeroform_scene PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(aeroform_scene PRIVATE tomlplusplus::tomlplusplus)
endif()
