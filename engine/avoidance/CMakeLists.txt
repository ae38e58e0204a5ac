# aeroform_avoidance: collision avoidance by differential drag (thesis chapter 1); Eigen only
add_library(aeroform_avoidance STATIC avoidance.cc controller.cc)
target_link_libraries(aeroform_avoidance PUBLIC aeroform_engine PRIVATE aeroform_flags)
