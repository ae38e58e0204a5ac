# aeroform_thrust: time-optimal relative manoeuvres with a finite-thrust engine (article [C]); its
# results go into summary.json through aeroform_output
add_library(aeroform_thrust STATIC controller.cc feature.cc min_time.cc model.cc)
target_link_libraries(aeroform_thrust PUBLIC aeroform_core aeroform_output PRIVATE aeroform_flags)
# its compile step, from [controller.*] to the model (engine/scene/controllers.h)
target_sources(aeroform_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/compile.cc)
