# libFuzzer targets (AEROFORM_FUZZ, clang): scene parsing and compilation, a study with its base,
# and the command line
function(aeroform_fuzzer name source)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} aeroform_flags)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

aeroform_fuzzer(aeroform_scene_fuzz scene_fuzz.cc aeroform_scene aeroform_study)
aeroform_fuzzer(aeroform_scene_parse_fuzz scene_parse_fuzz.cc aeroform_scene)
aeroform_fuzzer(aeroform_study_fuzz study_fuzz.cc aeroform_scene aeroform_study)  # a study and its base (two files)
aeroform_fuzzer(aeroform_cli_fuzz cli_fuzz.cc aeroform_cli)                        # every subcommand, in process
