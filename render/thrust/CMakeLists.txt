# the thrust family's parts of the frame (render/dashboard/family_view.h)
add_library(aeroform_thrust_view STATIC view.cc)
target_link_libraries(aeroform_thrust_view PUBLIC aeroform_dashboard_kit aeroform_thrust PRIVATE aeroform_flags)
aeroform_view_family(aeroform_thrust_view render/thrust/view.h aeroform::dashboard::kThrustView)
