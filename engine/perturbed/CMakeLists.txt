# aeroform_perturbed: the inertial truth model with J2 and the GOST density, integrated by CVODE
add_library(aeroform_perturbed STATIC cvode.cc orbit.cc perturbed.cc)
target_link_libraries(aeroform_perturbed PUBLIC aeroform_engine aeroform_atmosphere
                      PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial aeroform_flags)
