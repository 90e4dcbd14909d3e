/* Shared fixture of the engine unit tests (engine_fixture.h). */
#include "engine_fixture.h"

#include <stdio.h>
#include <stdlib.h>

const char *engine_fixture_root(void)
{
    const char *r = getenv("PSSM_ROOT");
    return r && *r ? r : ".";
}

void engine_fixture_path(char *out, size_t n, const char *rel)
{
    snprintf(out, n, "%s/%s", engine_fixture_root(), rel);
}

int engine_fixture_open(const char *rel, mdl_engine_data_t *d, mdl_engine_t *e)
{
    char p[700], err[512];
    engine_fixture_path(p, sizeof p, rel);
    if (mdl_engine_data_load(p, d, err, sizeof err) != 0) {
        fprintf(stderr, "load: %s\n", err);
        return -1;
    }
    if (mdl_engine_init(e, d, err, sizeof err) != 0) {
        fprintf(stderr, "init: %s\n", err);
        return -1;
    }
    return 0;
}
