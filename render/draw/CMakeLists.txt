# aeroform_draw: the plain draw list between the dashboard and GL (Eigen only)
add_library(aeroform_draw STATIC draw_list.cc overlap.cc simplify.cc)
target_include_directories(aeroform_draw PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
target_link_libraries(aeroform_draw PUBLIC Eigen3::Eigen PRIVATE aeroform_flags)
