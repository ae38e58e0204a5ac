# aeroform_image: PNG encode/decode (libpng; frames deflated by libdeflate) and snapshot comparison
add_library(aeroform_image STATIC image.cc compare.cc)
target_include_directories(aeroform_image PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aeroform>)
target_link_libraries(aeroform_image PRIVATE PkgConfig::PNG PkgConfig::Deflate aeroform_flags)
