# the aeroform program (CLI11): the command line's words into requests of the run library
# (render/run/) and its reports into messages and exit codes; aeroform_cli is all of it but
# main(), for the program and the command-line fuzzer
add_library(aeroform_cli STATIC main.cc common.cc compare_command.cc density_command.cc options.cc
                                review_command.cc run_command.cc)
target_link_libraries(aeroform_cli PUBLIC aeroform_run CLI11::CLI11 PRIVATE aeroform_flags)
add_executable(aeroform aeroform.cc)
target_link_libraries(aeroform PRIVATE aeroform_cli aeroform_flags)
