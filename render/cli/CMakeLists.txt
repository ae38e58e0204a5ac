# the aeroform program (CLI11): thin glue over engine/ and render/
add_executable(aeroform main.cc common.cc options.cc pipeline.cc run_command.cc study_command.cc)
target_link_libraries(aeroform PRIVATE aeroform_scene aeroform_study aeroform_output aeroform_dashboard aeroform_gl
                      aeroform_frames aeroform_image aeroform_atmosphere nlohmann_json::nlohmann_json
                      CLI11::CLI11 aeroform_flags)
