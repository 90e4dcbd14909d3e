# Rig tests: the plant library (cmocka, no bus), and the DECU image and rig as
# separate processes over a real bus (scripts).
$(eval $(call unit_test,test_rig_plant,tests/rig/test_rig_plant.c tests/unit/engine/engine_fixture.c tests/unit/alloc_counter.c,$(RIG_PLANT_LIBS),$(RIG_PLANT_LDLIBS)))
$(call objs,tests/rig/test_rig_plant.c): EXTRA_CFLAGS := $(RIG_MODEL_CFLAGS) -Isim_host -Itests/unit -Itests/unit/engine
# The malfunction catalogue and its insert / clear API (rig_malf.c, no bus).
$(eval $(call unit_test,test_rig_malf,tests/rig/test_rig_malf.c,rig_core $(RIG_PLANT_LIBS),$(RIG_PLANT_LDLIBS)))
$(call objs,tests/rig/test_rig_malf.c): EXTRA_CFLAGS := $(RIG_MODEL_CFLAGS) -Isim_host
SCRIPT_TESTS += tests/rig/test_rig_scenario.sh
SCRIPT_TESTS += tests/rig/test_rig_wires.sh
SCRIPT_TESTS += tests/rig/test_rig_subsys.sh
SCRIPT_TESTS += tests/rig/test_rig_emu.sh
SCRIPT_TESTS += tests/rig/test_rig_malf.sh
SCRIPT_TESTS += tests/rig/test_rig_fig78.sh
SCRIPT_TESTS += tests/rig/test_rig_abuse.sh
SCRIPT_TESTS += tests/rig/test_rig_uxbus.sh
SCRIPT_TESTS += tests/rig/test_rig_load.sh
SCRIPT_TESTS += tests/rig/test_rig_accept.sh
SCRIPT_TESTS += tests/rig/test_rig_start_slam.sh
# The closed loop with the DECU image and the rig under ASan + UBSan (SAN=1 build).
SCRIPT_TESTS += tests/rig/test_rig_san.sh
SCRIPT_TESTS += tests/rig/test_rig_reheat.sh
SCRIPT_TESTS += tests/rig/test_rig_vcan.sh
SCRIPT_TESTS += tests/rig/test_decu_realtime.sh
# SIGTERM: clean stop with the report while waiting for SYNC, in real time, mid-run.
SCRIPT_TESTS += tests/rig/test_decu_sigterm.sh
SCRIPT_TESTS += tests/rig/test_rig_qs_realtime.sh
# Scripted stand-in DECU for the rig's own bus tests (not a controller).
$(eval $(call program,rig_test_decu,tests/rig/rig_test_decu.c,$(HAL_LIB) pssm_can_rig,-lm,))
BENCHES += tests/rig/bench_rig.sh
# Monitoring tests (MON lane): fault-memory reader, reset and fuzz node.
$(eval $(call program,mon_client,tests/rig/mon_client.c,$(HAL_LIB) pssm_can_rig,-lm,))
SCRIPT_TESTS += tests/rig/test_rig_mon_sensors.sh
SCRIPT_TESTS += tests/rig/test_rig_mon_events.sh
SCRIPT_TESTS += tests/rig/test_rig_mon_prot.sh
SCRIPT_TESTS += tests/rig/test_rig_mon_fig78.sh
SCRIPT_TESTS += tests/rig/test_rig_mon_comms.sh
SCRIPT_TESTS += tests/rig/test_rig_mon_fuzz.sh
