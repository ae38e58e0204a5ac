find_package(Threads REQUIRED)
# aeroform_study: studies, every point a run of a base scene (threads); study.csv
add_library(aeroform_study STATIC study.cc)
target_link_libraries(aeroform_study PUBLIC aeroform_scene PRIVATE aeroform_output nlohmann_json::nlohmann_json
                      Threads::Threads aeroform_flags)
