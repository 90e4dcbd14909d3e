/* Checked output for the sim_host tools (pssm_deck, pssm_transient; the
 * strict numbers also for the rig and pssm-ctl): an
 * output file whose every write is checked, standard output checked, and
 * strict command-line numbers.  A full file system, a closed pipe or
 * /dev/full gives a clear message and a non-zero exit instead of a
 * half-written file (issue 11 item 13); "0x10", " -1", "1e3m", "inf" are
 * refused as numbers (item 14).  Messages start with the tool name given to
 * sim_out_set_tool(). */
#ifndef SIM_OUT_H
#define SIM_OUT_H

#include <stdio.h>

typedef struct {
    FILE *f;
    char path[1200];
    int err; /* errno of the first failed write, 0 while all went well */
} sim_out_t;

/* Name printed at the start of every message (default "sim"). */
void sim_out_set_tool(const char *tool);
/* Open PATH for writing; 0, or -1 with a message. */
int sim_out_open(sim_out_t *o, const char *path);
/* Formatted write; the first failure is kept and reported by sim_out_close. */
__attribute__((format(printf, 2, 3))) void sim_out_printf(sim_out_t *o, const char *fmt, ...);
/* Flush and close; 0, or -1 with the message when any write failed. */
int sim_out_close(sim_out_t *o);
/* 1 when standard output took every write so far, else 0 with a message. */
int sim_out_stdout_ok(void);
/* A number from the command line, strictly: a plain decimal (optional sign,
 * digits, point, exponent), nothing else, within [LO, HI] of UNIT.
 * 0, or -1 with a message naming OPT. */
int sim_cli_num(const char *opt, const char *s, double lo, double hi, const char *unit, double *v);
/* A whole number from the command line, strictly: decimal digits only (no
 * sign, space, point, exponent or hex; at most 18 digits), within [LO, HI]
 * of UNIT.  0, or -1 with a message naming OPT ("not a whole decimal
 * number" / "outside LO..HI UNIT").  The rig and pssm-ctl use it. */
int sim_cli_uint(const char *opt, const char *s, unsigned long long lo, unsigned long long hi,
                 const char *unit, unsigned long long *v);

#endif /* SIM_OUT_H */
