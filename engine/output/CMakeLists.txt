# aeroform_output: telemetry.csv, summary.json (nlohmann_json), written through engine/io
add_library(aeroform_output STATIC
  oem.cc
  row_writer.cc
  summary.cc
  telemetry.cc)
# (the features write their own results through engine/core/feature.h, so it names none of them)
find_package(Threads REQUIRED)
target_link_libraries(aeroform_output PUBLIC aeroform_core Threads::Threads aeroform_atmosphere nlohmann_json::nlohmann_json PRIVATE aeroform_flags)
