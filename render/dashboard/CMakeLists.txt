# aeroform_dashboard: snapshots → draw lists (frames), study tables → draw lists (chart.png)
add_library(aeroform_dashboard STATIC dashboard.cc labels.cc plots.cc region_chart.cc study_chart.cc)
target_link_libraries(aeroform_dashboard PUBLIC aeroform_core aeroform_study aeroform_formation aeroform_draw aeroform_text
                      aeroform_chart PRIVATE aeroform_flags)
