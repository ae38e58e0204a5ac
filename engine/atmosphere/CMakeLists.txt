# aeroform_atmosphere: GOST R 25645.166-2004 density, the Sun, WGS-84 geodesy (Eigen only)
add_library(aeroform_atmosphere STATIC density.cc geodesy.cc gost2004.cc sun.cc)
target_link_libraries(aeroform_atmosphere PUBLIC aeroform_core PRIVATE aeroform_flags)
