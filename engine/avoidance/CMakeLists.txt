# aeroform_avoidance: collision avoidance by differential drag (thesis chapter 1); its results go
# into summary.json through aeroform_output
add_library(aeroform_avoidance STATIC compile.cc avoidance.cc controller.cc feature.cc)
target_link_libraries(aeroform_avoidance PUBLIC aeroform_core aeroform_output aeroform_scene_base PRIVATE aeroform_flags)
aeroform_engine_family(aeroform_avoidance engine/avoidance/family.h aeroform::kAvoidanceFamily)
