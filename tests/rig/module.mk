# Rig tests: DECU image and rig as separate processes over a real bus.
SCRIPT_TESTS += tests/rig/test_rig_uxbus.sh
SCRIPT_TESTS += tests/rig/test_rig_vcan.sh
SCRIPT_TESTS += tests/rig/test_decu_realtime.sh
