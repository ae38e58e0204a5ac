aeroform_test(render_cli_test LABEL cli SOURCES cli/cli_test.cc LIBS)
add_dependencies(render_cli_test aeroform)
