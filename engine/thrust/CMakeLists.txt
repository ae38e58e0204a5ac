# aeroform_thrust: time-optimal relative manoeuvres with a finite-thrust engine (article [C]); its
# results go into summary.json through aeroform_output
add_library(aeroform_thrust STATIC compile.cc controller.cc feature.cc min_time.cc model.cc)
target_link_libraries(aeroform_thrust PUBLIC aeroform_core aeroform_output aeroform_scene_base PRIVATE aeroform_flags)
aeroform_engine_family(aeroform_thrust engine/thrust/family.h aeroform::kThrustFamily)
