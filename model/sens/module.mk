# model/sens: plant sensors (lags, noise, failures) -> libmodel_sens.a
MODEL_SENS_SRCS := model/sens/mdl_sens_prng.c model/sens/mdl_sens.c
$(eval $(call static_lib,model_sens,$(MODEL_SENS_SRCS),-Imodel/sens))
