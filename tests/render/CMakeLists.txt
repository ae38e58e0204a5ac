aeroform_test(render_cli_test LABEL cli COST 20 SOURCES cli/cli_test.cc LIBS aeroform_image nlohmann_json::nlohmann_json)
add_dependencies(render_cli_test aeroform)
aeroform_test(render_gl_test LABEL gl SOURCES gl/renderer_test.cc LIBS aeroform_gl)
aeroform_test(render_prepaint_test LABEL unit SOURCES gl/prepaint_test.cc LIBS aeroform_gl)
find_package(ZLIB REQUIRED)  # a second look at the PNGs' image data
aeroform_test(render_image_test LABEL unit SOURCES image/image_test.cc image/compare_test.cc LIBS aeroform_image ZLIB::ZLIB)
aeroform_test(render_frames_test LABEL unit SOURCES frames/frame_sink_test.cc LIBS aeroform_frames aeroform_text)
aeroform_test(render_golden_test LABEL golden COST 20 SOURCES golden/golden_test.cc LIBS)
add_dependencies(render_golden_test aeroform)
aeroform_test(render_dashboard_test LABEL unit SOURCES dashboard/dashboard_test.cc lqr/region_chart_test.cc
              dashboard/study_chart_test.cc dashboard/labels_test.cc
              LIBS aeroform_dashboard aeroform_scene)
aeroform_test(render_draw_test LABEL unit SOURCES draw/draw_list_test.cc draw/overlap_test.cc draw/simplify_test.cc
              LIBS aeroform_draw)
aeroform_test(render_chart_test LABEL unit SOURCES chart/chart_test.cc LIBS aeroform_chart)
aeroform_test(render_bad_input_test LABEL cli SOURCES cli/bad_input_test.cc LIBS)
add_dependencies(render_bad_input_test aeroform)
aeroform_test(render_text_test LABEL unit SOURCES text/text_test.cc LIBS aeroform_text)
aeroform_test(render_mutation_test LABEL golden SOURCES golden/mutation_test.cc
              LIBS aeroform_scene aeroform_dashboard aeroform_gl aeroform_image)
aeroform_test(render_reduced_test LABEL golden COST 30 SOURCES golden/reduced_test.cc
              LIBS aeroform_scene aeroform_dashboard aeroform_gl aeroform_image)
aeroform_test(render_scene_overlap_test LABEL golden COST 300 SOURCES dashboard/scene_overlap_test.cc
              LIBS aeroform_scene aeroform_dashboard)
aeroform_test(render_picture_overlap_test LABEL golden COST 400 SOURCES dashboard/picture_overlap_test.cc
              LIBS aeroform_run aeroform_dashboard aeroform_frames)
aeroform_test(render_compose_test LABEL unit COST 60 SOURCES dashboard/compose_test.cc LIBS aeroform_dashboard aeroform_scene)
aeroform_test(render_review_test LABEL cli COST 10 SOURCES review/review_test.cc LIBS aeroform_review)
add_dependencies(render_review_test aeroform)
