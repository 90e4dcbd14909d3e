# clang-tidy 14 check set of `make check` (tests/gates/gates.py tidy).
# Every finding fails the gate.  Exclusions and why:
#  - bugprone-easily-swappable-parameters: flags every function with two
#    adjacent parameters of one type (t41_k, p3_pa, dt_s ...); physics code is
#    full of them and the names carry the units, which is our guard.
#  - bugprone-reserved-identifier: fires on POSIX feature-test macros
#    (_GNU_SOURCE, _POSIX_C_SOURCE) that the HAL backends must define and on
#    the glibc hooks (__libc_malloc ...) the zero-allocation test interposes;
#    the naming check below ignores exactly those two patterns.
#  - clang-diagnostic-*: compiler warnings are gcc's job (-Wall -Wextra
#    -Werror and more); clang's own, slightly different set would only
#    duplicate them.  Parse errors are still reported.
# Names (readability-identifier-naming): lower_case functions, variables,
# parameters, members and tags; typedefs lower_case with the _t suffix;
# enum constants and macros UPPER_CASE (see docs/contributing.md).  External names we
# do not choose are exempt: glibc's __libc_* and the Fortran LAPACK entry points
# dgetrf_ / dgetri_ declared in model/engine/mdl_engine_cond.c.
Checks: >-
  -*,
  bugprone-*,
  -bugprone-easily-swappable-parameters,
  -bugprone-reserved-identifier,
  performance-*,
  readability-identifier-naming,
  -clang-diagnostic-*
WarningsAsErrors: ''
HeaderFilterRegex: '.*'
FormatStyle: none
CheckOptions:
  - { key: readability-identifier-naming.FunctionCase,        value: lower_case }
  - { key: readability-identifier-naming.VariableCase,        value: lower_case }
  - { key: readability-identifier-naming.ParameterCase,       value: lower_case }
  - { key: readability-identifier-naming.MemberCase,          value: lower_case }
  - { key: readability-identifier-naming.StructCase,          value: lower_case }
  - { key: readability-identifier-naming.UnionCase,           value: lower_case }
  - { key: readability-identifier-naming.EnumCase,            value: lower_case }
  - { key: readability-identifier-naming.TypedefCase,         value: lower_case }
  - { key: readability-identifier-naming.TypedefSuffix,       value: _t }
  - { key: readability-identifier-naming.EnumConstantCase,    value: UPPER_CASE }
  - { key: readability-identifier-naming.MacroDefinitionCase, value: UPPER_CASE }
  - { key: readability-identifier-naming.MacroDefinitionIgnoredRegexp, value: '^_[A-Z0-9_]+_SOURCE$' }
  - { key: readability-identifier-naming.FunctionIgnoredRegexp, value: '^(__libc_[a-z_]+|dget(rf|ri)_)$' }
