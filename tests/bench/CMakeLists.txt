# benchmarks (Google Benchmark): not tests; run build/tests/bench/aeroform_bench
find_package(benchmark REQUIRED)
add_executable(aeroform_bench loop_bench.cc)
target_link_libraries(aeroform_bench PRIVATE aeroform_scene aeroform_study aeroform_output aeroform_lqr
                      benchmark::benchmark aeroform_flags)
target_compile_definitions(aeroform_bench PRIVATE AEROFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(aeroform_render_bench render_bench.cc)
target_link_libraries(aeroform_render_bench PRIVATE aeroform_scene aeroform_dashboard aeroform_gl
                      aeroform_image benchmark::benchmark aeroform_flags)
target_compile_definitions(aeroform_render_bench PRIVATE AEROFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
