# the aeroform program (CLI11): thin glue over engine/ and render/
add_executable(aeroform main.cc)
target_compile_definitions(aeroform PRIVATE AEROFORM_VERSION="${PROJECT_VERSION}")
target_link_libraries(aeroform PRIVATE aeroform_scene aeroform_output CLI11::CLI11 aeroform_flags)
