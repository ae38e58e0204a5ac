# libFuzzer targets (AEROFORM_FUZZ, clang): scene parsing and compilation
add_executable(aeroform_scene_fuzz scene_fuzz.cc)
target_include_directories(aeroform_scene_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_scene_fuzz PRIVATE aeroform_scene aeroform_study aeroform_flags)
target_link_options(aeroform_scene_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(aeroform_scene_parse_fuzz scene_parse_fuzz.cc)
target_include_directories(aeroform_scene_parse_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_scene_parse_fuzz PRIVATE aeroform_scene aeroform_flags)
target_link_options(aeroform_scene_parse_fuzz PRIVATE -fsanitize=fuzzer)

# a study and its base as one input (two files)
add_executable(aeroform_study_fuzz study_fuzz.cc)
target_include_directories(aeroform_study_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_study_fuzz PRIVATE aeroform_scene aeroform_study aeroform_flags)
target_link_options(aeroform_study_fuzz PRIVATE -fsanitize=fuzzer)

# the command line of every subcommand, in process
add_executable(aeroform_cli_fuzz cli_fuzz.cc)
target_include_directories(aeroform_cli_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_cli_fuzz PRIVATE aeroform_cli aeroform_flags)
target_link_options(aeroform_cli_fuzz PRIVATE -fsanitize=fuzzer)
