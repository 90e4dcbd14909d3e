# tests/unit/sens: sensor unit tests (cmocka)
$(eval $(call unit_test,test_sens,tests/unit/sens/test_sens.c,model_sens,-lm))
$(call objs,tests/unit/sens/test_sens.c): EXTRA_CFLAGS := -Imodel/sens
