# aeroform_draw: the plain draw list between the dashboard and GL (Eigen only)
add_library(aeroform_draw STATIC draw_list.cc)
target_include_directories(aeroform_draw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroform_draw PUBLIC Eigen3::Eigen PRIVATE aeroform_flags)
