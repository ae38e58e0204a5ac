aeroform_test(engine_core_test LABEL unit
  SOURCES core/hcw_test.cc core/relative_model_test.cc core/number_text_test.cc core/plate_test.cc core/slew_test.cc core/sim_test.cc core/zone_test.cc
  LIBS aeroform_core)
aeroform_test(engine_scene_test LABEL unit
  SOURCES scene/scene_test.cc scene/fuzz_corpus_test.cc
  LIBS aeroform_scene)
aeroform_test(engine_output_test LABEL unit
  SOURCES output/output_test.cc
  LIBS aeroform_output aeroform_scene)
aeroform_test(engine_atmosphere_test LABEL unit
  SOURCES atmosphere/gost2004_test.cc
  LIBS aeroform_atmosphere)
aeroform_test(engine_avoidance_test LABEL unit
  SOURCES avoidance/avoidance_test.cc
  LIBS aeroform_avoidance)
aeroform_test(engine_study_test LABEL unit COST 100
  SOURCES study/study_test.cc
  LIBS aeroform_study aeroform_avoidance nlohmann_json::nlohmann_json)
aeroform_test(engine_lqr_test LABEL unit
  SOURCES lqr/lqr_test.cc lqr/allocation_test.cc
  LIBS aeroform_lqr)
aeroform_test(engine_lqr_loop_test LABEL unit
  SOURCES lqr/closed_loop_test.cc
  LIBS aeroform_scene aeroform_output aeroform_lqr)
aeroform_test(engine_perturbed_test LABEL unit
  SOURCES perturbed/perturbed_test.cc perturbed/mean_model_test.cc
  LIBS aeroform_scene aeroform_perturbed aeroform_output)
aeroform_test(engine_thrust_test LABEL unit
  SOURCES thrust/thrust_test.cc
  LIBS aeroform_thrust)
