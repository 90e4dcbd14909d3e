# CAN contract tests: codec round trips (double and float), golden byte
# vectors, E2E fault classes.
CAN_TEST_CFLAGS := -I$(O)/gen/test 

$(eval $(call static_lib,pssm_can_testtab_rig,$(patsubst %,$(O)/gen/test/rig/pssm_can_%_testtab.c,$(CAN_DBC_STEMS)),$(CAN_TEST_CFLAGS)))
$(eval $(call static_lib,pssm_can_testtab_fw,$(patsubst %,$(O)/gen/test/fw/pssm_can_%_testtab.c,$(CAN_DBC_STEMS)),$(CAN_TEST_CFLAGS)))
$(patsubst %,$(O)/gen/test/rig/pssm_can_%_testtab.c,$(CAN_DBC_STEMS)) \
$(patsubst %,$(O)/gen/test/fw/pssm_can_%_testtab.c,$(CAN_DBC_STEMS)) $(O)/gen/test/pssm_can_testtab.h: $(CAN_GEN_STAMP)
	@:
GEN_HEADERS += $(O)/gen/test/pssm_can_testtab.h

$(eval $(call unit_test,test_can_codec,tests/unit/can/test_can_codec.c,pssm_can_testtab_rig pssm_can_rig,-lm))
$(eval $(call unit_test,test_can_codec_fw,tests/unit/can/test_can_codec_fw.c,pssm_can_testtab_fw pssm_can_fw,-lm))
$(call objs,tests/unit/can/test_can_codec.c tests/unit/can/test_can_codec_fw.c): EXTRA_CFLAGS := $(CAN_TEST_CFLAGS)
