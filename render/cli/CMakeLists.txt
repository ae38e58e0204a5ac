# the aeroform program (CLI11): thin glue over engine/ and render/; aeroform_cli is all of it but
# main(), for the program and the command-line fuzzer
add_library(aeroform_cli STATIC main.cc common.cc compare_command.cc density_command.cc options.cc pipeline.cc
                                review_command.cc run_command.cc study_command.cc)
target_link_libraries(aeroform_cli PUBLIC aeroform_scene aeroform_study aeroform_output aeroform_dashboard aeroform_offscreen aeroform_gl
                      aeroform_frames aeroform_image aeroform_atmosphere aeroform_review nlohmann_json::nlohmann_json
                      CLI11::CLI11 PRIVATE aeroform_flags)
add_executable(aeroform aeroform.cc)
target_link_libraries(aeroform PRIVATE aeroform_cli aeroform_flags)
