# Board: host - unit and contract tests on the development host: in-process
# loopback CAN (hal/loopback), clock under test control (manual or lockstep).
BOARD_HAL_CAN    := loopback
BOARD_CFLAGS     := -DBOARD_HOST=1
BOARD_FW_LDFLAGS :=
BOARD_STACK_BUDGET_BYTES := 16384
