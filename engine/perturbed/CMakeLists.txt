# aeroform_perturbed: the inertial truth model with J2 and the GOST density, integrated by CVODE
# (Adams) or ARKODE (explicit Runge–Kutta)
add_library(aeroform_perturbed STATIC cvode.cc mean_model.cc orbit.cc perturbed.cc)
target_link_libraries(aeroform_perturbed PUBLIC aeroform_core aeroform_atmosphere
                      PRIVATE SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial aeroform_flags)
