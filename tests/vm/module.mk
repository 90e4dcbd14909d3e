# tests/vm: the SocketCAN VM harness (docs/vm.md).
SCRIPT_TESTS += tests/vm/test_vm_vcan_smoke.sh
SCRIPT_TESTS += tests/vm/test_vm_harness.sh
SCRIPT_TESTS += tests/vm/test_vm_fetch_kernel.sh

# Round-trip cost of CAN traffic in the VM against native (tests/vm/bench_vm.sh).
ifeq ($(BOARD),host)
$(eval $(call program,vm_pingpong,tests/vm/vm_pingpong.c,,,))
endif
BENCHES += tests/vm/bench_vm.sh
