# aeroform_chart: charts (axes, ticks, legend, series) as draw-list items
add_library(aeroform_chart STATIC chart.cc)
target_link_libraries(aeroform_chart PUBLIC aeroform_draw aeroform_text PRIVATE aeroform_flags)
