# the thrust family's parts of the frame, into the dashboard's table of family views
# (render/dashboard/family_view.h)
target_sources(aeroform_dashboard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/view.cc)
target_link_libraries(aeroform_dashboard PUBLIC aeroform_thrust)
