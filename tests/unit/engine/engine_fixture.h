/*
 * Shared fixture of the engine unit tests: engine data files are found under
 * $PSSM_ROOT (the test runner sets it; "." otherwise), loaded and the engine
 * initialised, with the loader's or the sizing's message on failure.
 */
#ifndef ENGINE_FIXTURE_H
#define ENGINE_FIXTURE_H

#include <stddef.h>

#include "mdl_engine.h"
#include "mdl_engine_data.h"

/* the repository root the tests read data from */
const char *engine_fixture_root(void);
/* root-relative path -> absolute path in out */
void engine_fixture_path(char *out, size_t n, const char *rel);
/* load rel (e.g. "data/engines/ej200_class.cfg") into d and initialise e;
 * 0 ok, -1 with the message on stderr */
int engine_fixture_open(const char *rel, mdl_engine_data_t *d, mdl_engine_t *e);

#endif
