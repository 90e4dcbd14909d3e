# sim_host/: the rig process and simulator tools.
RIG_LIB_SRCS := sim_host/rig_canlog.c sim_host/rig_bus.c
$(eval $(call static_lib,rig_core,$(RIG_LIB_SRCS),))
$(eval $(call program,rig,sim_host/rig_main.c,rig_core $(HAL_LIB) pssm_can_rig,-lm,))
