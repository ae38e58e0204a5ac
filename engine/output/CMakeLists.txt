# aeroform_output: telemetry.csv, summary.json (nlohmann_json), written through engine/io
add_library(aeroform_output STATIC
  oem.cc
  summary.cc
  telemetry.cc)
target_link_libraries(aeroform_output PUBLIC aeroform_engine aeroform_atmosphere aeroform_avoidance aeroform_formation aeroform_thrust
                      PRIVATE nlohmann_json::nlohmann_json aeroform_flags)
