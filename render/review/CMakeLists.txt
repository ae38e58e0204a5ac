# aeroform_review: a run folder's review page (HTML with uPlot, assets/review/), from its files alone
add_library(aeroform_review STATIC base64.cc page.cc run_folder.cc)
target_include_directories(aeroform_review PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
target_link_libraries(aeroform_review PUBLIC aeroform_scene aeroform_io nlohmann_json::nlohmann_json
                      PRIVATE aeroform_dashboard aeroform_frames aeroform_image aeroform_flags $<BUILD_INTERFACE:Boost::headers>)
