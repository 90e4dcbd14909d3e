# Board: x86_box - the DECU target box. An x86-64 Linux computer with CAN
# interfaces driven through SocketCAN (can0.., vcan0.. in tests).
BOARD_HAL_CAN    := socketcan
BOARD_CFLAGS     := -DBOARD_X86_BOX=1
# The image must run on any x86-64 Linux box with nothing installed.
BOARD_FW_LDFLAGS := -static -Wl,-Map=$(O)/bin/decu.map
# Worst call path stack budget for the firmware, bytes (checked by make check).
BOARD_STACK_BUDGET_BYTES := 16384
