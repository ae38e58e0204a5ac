# libFuzzer targets (AEROFORM_FUZZ, clang): scene parsing and compilation
add_executable(aeroform_scene_fuzz scene_fuzz.cc)
target_include_directories(aeroform_scene_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_scene_fuzz PRIVATE aeroform_scene aeroform_study aeroform_flags)
target_link_options(aeroform_scene_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(aeroform_scene_parse_fuzz scene_parse_fuzz.cc)
target_include_directories(aeroform_scene_parse_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_scene_parse_fuzz PRIVATE aeroform_scene aeroform_flags)
target_link_options(aeroform_scene_parse_fuzz PRIVATE -fsanitize=fuzzer)
