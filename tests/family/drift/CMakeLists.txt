# A toy controller family in the tests only (docs/development.md, "Adding a controller"): its
# engine part and view in one library, registered by the test program itself (drift_test.cc).
add_library(aeroform_test_drift STATIC family.cc view.cc)
target_link_libraries(aeroform_test_drift PUBLIC aeroform_scene_base aeroform_dashboard_kit
                      PRIVATE nlohmann_json::nlohmann_json aeroform_flags)
aeroform_test(family_drift_test LABEL unit SOURCES drift_test.cc LIBS aeroform_test_drift aeroform_run)
