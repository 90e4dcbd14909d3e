# tests/act: Fig. 3 / Fig. 4 plot artifacts (script test) and the actuator +
# sensor benchmark.
$(eval $(call program,act_plots,tests/act/act_plots.c tests/act/act_cases.c,model_act,-lm))
$(eval $(call program,bench_act,tests/act/bench_act.c,model_act model_sens,-lm))
$(call objs,tests/act/act_plots.c tests/act/act_cases.c tests/act/bench_act.c): EXTRA_CFLAGS := -Imodel/act -Imodel/sens -Itests/act
SCRIPT_TESTS += tests/act/test_act_plots.sh
BENCHES += tests/act/bench_act.sh
