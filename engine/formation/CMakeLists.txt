# aeroform_formation: LQR formation control with drag and lift (thesis chapter 2); Eigen, and
# Boost.Math's root finder inside allocation.cc (header-only, so not a dependency of consumers)
add_library(aeroform_formation STATIC allocation.cc feature.cc lqr.cc lqr_controller.cc)
target_link_libraries(aeroform_formation PUBLIC aeroform_core aeroform_output PRIVATE aeroform_flags $<BUILD_INTERFACE:Boost::headers>)
# its compile step, from [controller.*] to the model (engine/scene/controllers.h)
target_sources(aeroform_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/compile.cc)
