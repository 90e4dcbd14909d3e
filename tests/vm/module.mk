# tests/vm: the SocketCAN VM harness (docs/vm.md).
SCRIPT_TESTS += tests/vm/test_vm_vcan_smoke.sh
SCRIPT_TESTS += tests/vm/test_vm_harness.sh
