# Quality gates (issue 7): make check, make format, make format-check,
# make coverage.  The machinery is tests/gates/gates.py; see docs/contributing.md.
.PHONY: check format format-check coverage
GATES_PY := $(PYTHON) tests/gates/gates.py

check:
	$(Q)BUILD=$(BUILD) $(GATES_PY) check

format:
	$(Q)BUILD=$(BUILD) $(GATES_PY) format

format-check:
	$(Q)BUILD=$(BUILD) $(GATES_PY) format-check

coverage:
	$(Q)BUILD=$(BUILD) $(GATES_PY) coverage

SCRIPT_TESTS += tests/gates/test_gates.sh
