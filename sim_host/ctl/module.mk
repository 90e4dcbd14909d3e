# sim_host/ctl: pssm-ctl, the command-line client of the rig's instructor
# interface (docs/instructor.md)
$(eval $(call program,pssm-ctl,sim_host/ctl/pssm_ctl.c sim_host/sim_out.c,,,))
$(call objs,sim_host/ctl/pssm_ctl.c): EXTRA_CFLAGS := -Isim_host
