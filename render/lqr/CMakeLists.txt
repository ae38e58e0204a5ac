# the LQR family's outputs: the admissible region of the allocation (render/dashboard/family_view.h)
add_library(aeroform_lqr_view STATIC view.cc region_chart.cc)
target_link_libraries(aeroform_lqr_view PUBLIC aeroform_dashboard_kit aeroform_lqr PRIVATE aeroform_flags)
aeroform_view_family(aeroform_lqr_view render/lqr/view.h aeroform::dashboard::kLqrView)
