/* DECU image version record: printed by --version, sent on the bus at
 * start-up and at 1 Hz (DECU_VERSION, DECU_VERSION_REV). */
#ifndef DECU_VERSION_H
#define DECU_VERSION_H

#include <stdint.h>

typedef struct {
    uint8_t major;
    uint8_t minor;
    uint8_t patch;
    uint8_t dirty;           /* 1: built from a modified working tree */
    uint32_t git_rev;        /* first 8 hex digits of the commit */
    uint32_t dbc_hash;       /* PSSM_CAN_DBC_HASH of the DBC the codecs came from */
    const char *version_str; /* "major.minor.patch" */
    const char *git_rev_str; /* "1a2b3c4d" or "1a2b3c4d+dirty" */
    const char *board;       /* BOARD_NAME */
} decu_version_t;

extern const decu_version_t decu_version;

#endif /* DECU_VERSION_H */
