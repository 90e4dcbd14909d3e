# tests/unit/act: actuator unit tests (cmocka)
$(eval $(call unit_test,test_act,tests/unit/act/test_act.c tests/act/act_cases.c,model_act,-lm))
$(call objs,tests/unit/act/test_act.c): EXTRA_CFLAGS := -Imodel/act -Itests/act
