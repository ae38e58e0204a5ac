# aeroform_io: where the assets are, output files that are complete or absent, and the values that
# say why something failed (the standard library only), for the engine and the renderer alike
add_library(aeroform_io STATIC assets.cc files.cc result.cc)
target_include_directories(aeroform_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
target_link_libraries(aeroform_io PRIVATE aeroform_flags)
target_compile_definitions(aeroform_io PRIVATE AEROFORM_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
