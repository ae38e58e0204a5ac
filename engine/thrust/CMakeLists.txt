# aeroform_thrust: time-optimal relative manoeuvres with a finite-thrust engine (article [C]); Eigen only
add_library(aeroform_thrust STATIC controller.cc min_time.cc model.cc)
target_link_libraries(aeroform_thrust PUBLIC aeroform_engine PRIVATE aeroform_flags)
