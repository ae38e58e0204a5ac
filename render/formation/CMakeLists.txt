# the LQR family's outputs, into the dashboard's table of family views (render/dashboard/family_view.h)
target_sources(aeroform_dashboard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/view.cc ${CMAKE_CURRENT_SOURCE_DIR}/region_chart.cc)
