# aeroform_dashboard: snapshots → draw lists (frames), study tables → draw lists (chart.png)
# the families' own parts (render/<family>/) add their sources to it
add_library(aeroform_dashboard STATIC dashboard.cc family_views.cc labels.cc plots.cc study_chart.cc)
target_link_libraries(aeroform_dashboard PUBLIC aeroform_core aeroform_study aeroform_formation aeroform_draw aeroform_text
                      aeroform_chart PRIVATE aeroform_flags)
