# aeroform_external: a controller the engine calls back (the Python module's), with the model's
# slew law, forces and truth model applied as for its own
add_library(aeroform_external STATIC external_controller.cc)
target_link_libraries(aeroform_external PUBLIC aeroform_core PRIVATE aeroform_flags)
