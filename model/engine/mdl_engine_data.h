/*
 * Engine data file loader (libconfig format, Debian libconfig-dev).
 * Parses a file into mdl_engine_data_t at init; the model itself never reads
 * files.  Every error names file, line and key.  Format: docs/engine.md.
 */
#ifndef MDL_ENGINE_DATA_H
#define MDL_ENGINE_DATA_H

#include <stddef.h>

#include "mdl_engine.h"

/* Load an engine file (which names its map and schedule files, relative to
 * its own folder).  0 on success; otherwise err holds "file:line: message". */
int mdl_engine_data_load(const char *path, mdl_engine_data_t *d, char *err, size_t err_len);

/* Load a schedules file alone (used by the firmware generator and tests). */
int mdl_sched_load(const char *path, mdl_sched_t *s, char *err, size_t err_len);

/* Load one map file. */
int mdl_map_load(const char *path, mdl_map_t *m, char *err, size_t err_len);

#endif
