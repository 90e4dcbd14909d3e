# Board: x86_uxbus - the same x86 box, for hosts whose kernel has no CAN:
# buses are UNIX-domain datagram sockets (hal/uxbus), byte-identical
# struct can_frame on the wire, several processes per named bus.
BOARD_HAL_CAN    := uxbus
BOARD_CFLAGS     := -DBOARD_X86_UXBUS=1
BOARD_FW_LDFLAGS := -static -Wl,-Map=$(O)/bin/decu.map
BOARD_STACK_BUDGET_BYTES := 16384
