# aeroform_lqr: LQR formation control with drag and lift (thesis chapter 2); Eigen, and
# Boost.Math's root finder inside allocation.cc (header-only, so not a dependency of consumers)
add_library(aeroform_lqr STATIC compile.cc allocation.cc feature.cc lqr.cc lqr_controller.cc)
target_link_libraries(aeroform_lqr PUBLIC aeroform_core aeroform_output aeroform_scene_base PRIVATE aeroform_flags $<BUILD_INTERFACE:Boost::headers>)
aeroform_engine_family(aeroform_lqr engine/lqr/family.h aeroform::kLqrFamily)
