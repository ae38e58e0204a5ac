# aeroform_dashboard: snapshots → draw lists
add_library(aeroform_dashboard STATIC dashboard.cc)
target_link_libraries(aeroform_dashboard PUBLIC aeroform_engine aeroform_draw aeroform_text aeroform_chart PRIVATE aeroform_flags)
