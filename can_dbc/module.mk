# can_dbc: the DBC files (single source of every CAN message and signal) and
# the generator that turns them into C codecs, node tables and filters.
#
# Outputs (never in the source tree), regenerated when a DBC or the
# generator changes:
#   $(O)/gen/pssm_can_common.h            shared types, PSSM_CAN_DBC_HASH
#   $(O)/gen/pssm_can_<db>.h              per DBC: structs, macros, prototypes
#   $(O)/gen/fw/pssm_can_<db>.c           float build  -> libpssm_can_fw  (app/)
#   $(O)/gen/rig/pssm_can_<db>.c          double build -> libpssm_can_rig (sim_host/)
#   $(O)/gen/pssm_e2e.h                   E2E protection API (copy of can_dbc/pssm_e2e.h)
# Users of pssm_can_fw must compile with -DPSSM_CAN_REAL_FLOAT (PSSM_CAN_FW_CFLAGS).

CAN_DBC_FILES   := can_dbc/pssm_aircraft.dbc can_dbc/pssm_engine_io.dbc
CAN_DBC_STEMS   := $(patsubst pssm_%,%,$(basename $(notdir $(CAN_DBC_FILES))))
CAN_DBC_GEN     := $(PYTHON) can_dbc/dbcgen.py
CAN_GEN_STAMP   := $(O)/gen/.pssm_can.stamp
CAN_GEN_HEADERS := $(O)/gen/pssm_can_common.h $(patsubst %,$(O)/gen/pssm_can_%.h,$(CAN_DBC_STEMS))
CAN_GEN_SRC_FW  := $(patsubst %,$(O)/gen/fw/pssm_can_%.c,$(CAN_DBC_STEMS))
CAN_GEN_SRC_RIG := $(patsubst %,$(O)/gen/rig/pssm_can_%.c,$(CAN_DBC_STEMS))
PSSM_CAN_FW_CFLAGS := -DPSSM_CAN_REAL_FLOAT=1

$(CAN_GEN_STAMP): $(CAN_DBC_FILES) can_dbc/dbcgen.py
	@mkdir -p $(@D)
	@echo "  DBCGEN  $(CAN_DBC_FILES)"
	$(Q)$(CAN_DBC_GEN) gen --out $(O)/gen $(CAN_DBC_FILES)
	$(Q)touch $@

$(CAN_GEN_HEADERS) $(CAN_GEN_SRC_FW) $(CAN_GEN_SRC_RIG): $(CAN_GEN_STAMP)
	@:

$(O)/gen/pssm_e2e.h: can_dbc/pssm_e2e.h
	@mkdir -p $(@D)
	$(Q)cp $< $@

GEN_HEADERS += $(CAN_GEN_HEADERS) $(O)/gen/pssm_e2e.h

$(eval $(call static_lib,pssm_can_fw,$(CAN_GEN_SRC_FW) can_dbc/pssm_e2e.c,$(CFLAGS_FW)))
$(eval $(call static_lib,pssm_can_rig,$(CAN_GEN_SRC_RIG) can_dbc/pssm_e2e.c,$(CFLAGS_FW)))
ALL_TARGETS += $(LIB_pssm_can_fw) $(LIB_pssm_can_rig)
