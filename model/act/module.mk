# model/act: actuators MFMU, ABFCU, VACU, NACU -> libmodel_act.a
MODEL_ACT_SRCS := model/act/mdl_act_common.c model/act/mdl_mfmu.c model/act/mdl_abfcu.c \
                  model/act/mdl_vacu.c model/act/mdl_nacu.c
$(eval $(call static_lib,model_act,$(MODEL_ACT_SRCS),-Imodel/act))
