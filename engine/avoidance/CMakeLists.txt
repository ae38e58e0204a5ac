# aeroform_avoidance: collision avoidance by differential drag (thesis chapter 1); its results go
# into summary.json through aeroform_output
add_library(aeroform_avoidance STATIC avoidance.cc controller.cc feature.cc)
target_link_libraries(aeroform_avoidance PUBLIC aeroform_core aeroform_output PRIVATE aeroform_flags)
# its compile step, from [controller.*] to the model (engine/scene/controllers.h)
target_sources(aeroform_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/compile.cc)
