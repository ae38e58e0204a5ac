# the run service: scenes flown into their folders, studies, merges, the density query; what the
# program (render/cli/) and the Python module (python/) are adapters over
add_library(aeroform_run STATIC density.cc pipeline.cc report.cc run.cc study.cc)
target_link_libraries(aeroform_run PUBLIC aeroform_scene aeroform_study aeroform_output aeroform_external
                      aeroform_dashboard aeroform_offscreen aeroform_gl aeroform_frames aeroform_image
                      aeroform_atmosphere aeroform_review nlohmann_json::nlohmann_json PRIVATE aeroform_flags)
