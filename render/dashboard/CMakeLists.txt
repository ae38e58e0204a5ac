# aeroform_dashboard_kit: what a controller family's view draws with (plots.h's PlotInput and the
# common charts; the palette, the painter and the page are headers)
add_library(aeroform_dashboard_kit STATIC plots.cc)
target_link_libraries(aeroform_dashboard_kit PUBLIC aeroform_core aeroform_draw aeroform_text aeroform_chart
                      PRIVATE aeroform_flags)

# aeroform_dashboard: snapshots → draw lists (frames), study tables → draw lists (chart.png); links
# every registered family view (aeroform_link_families, in render/CMakeLists.txt)
add_library(aeroform_dashboard STATIC dashboard.cc family_views.cc labels.cc study_chart.cc)
target_link_libraries(aeroform_dashboard PUBLIC aeroform_dashboard_kit aeroform_core aeroform_study aeroform_draw
                      aeroform_text aeroform_chart PRIVATE aeroform_flags)
