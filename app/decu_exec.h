/* DECU cyclic executive: a const schedule table of tasks released on a
 * 140 Hz minor frame (70 Hz major frame = every second minor frame).
 *
 * The executive owns no clock policy: the application releases frames either
 * from the monotonic clock (real time, decu_exec_deadline_ns) or from the
 * rig's SYNC frames (lockstep), and calls decu_exec_run_frame() for each
 * released frame.  Timing statistics (per task and per frame execution time,
 * release jitter histogram, overruns and skipped frames) are kept here.
 */
#ifndef DECU_EXEC_H
#define DECU_EXEC_H

#include <stdbool.h>
#include <stdint.h>

#define DECU_MINOR_HZ       140u
#define DECU_MAJOR_DIV      2u /* minor frames per 70 Hz major frame */
#define DECU_MAX_TASKS      16u
#define DECU_JITTER_BUCKETS 10u

/* One periodic task: runs in frame k when (k % rate_div) == phase. */
typedef void (*decu_task_fn_t)(void *ctx, uint64_t frame_k);

typedef struct {
    const char *name;
    decu_task_fn_t fn;
    uint16_t rate_div; /* minor frames per run: 1 = 140 Hz, 2 = 70 Hz, 14 = 10 Hz */
    uint16_t phase;    /* 0 .. rate_div-1 */
} decu_task_def_t;

typedef struct {
    uint64_t min_ns;
    uint64_t max_ns;
    uint64_t sum_ns;
    uint64_t n;
} decu_timing_t;

typedef enum {
    DECU_EXEC_OK = 0,
    DECU_EXEC_E_EMPTY = -1,    /* no tasks */
    DECU_EXEC_E_TOO_MANY = -2, /* more than DECU_MAX_TASKS */
    DECU_EXEC_E_RATE = -3,     /* rate_div 0 or not a divisor of 140 */
    DECU_EXEC_E_PHASE = -4,    /* phase >= rate_div */
    DECU_EXEC_E_NULL = -5      /* NULL task function or name */
} decu_exec_status_t;

typedef struct {
    const decu_task_def_t *tasks;
    uint32_t n_tasks;
    decu_timing_t task_time[DECU_MAX_TASKS];
    decu_timing_t frame_time;
    /* Release lateness histogram; bucket upper bounds in decu_exec_jitter_bounds_ns. */
    uint32_t jitter_hist[DECU_JITTER_BUCKETS];
    uint64_t jitter_max_ns;
    uint64_t frames_run;     /* frames executed */
    uint64_t overruns;       /* frames whose execution ended after the next release */
    uint64_t frames_skipped; /* releases missed (late by whole frames) and not run */
    uint64_t last_frame_k;
    bool any_frame;
} decu_exec_t;

extern const uint64_t decu_exec_jitter_bounds_ns[DECU_JITTER_BUCKETS];

/* Check the table (rates divide 140, phases in range) and reset statistics. */
decu_exec_status_t decu_exec_init(decu_exec_t *ex, const decu_task_def_t *tasks, uint32_t n_tasks);
const char *decu_exec_status_str(decu_exec_status_t st);

/* Absolute release time of minor frame k: t0 + k * 1e9 / 140 ns, exact over
 * any run length (integer arithmetic on the tick count, no accumulated period). */
uint64_t decu_exec_deadline_ns(uint64_t t0_ns, uint64_t k);

/* Run every task due in frame k; records execution times. Returns the frame
 * execution time in ns. */
uint64_t decu_exec_run_frame(decu_exec_t *ex, uint64_t k, void *ctx);

/* Record how late a release was (ns; 0 when on time). */
void decu_exec_note_release(decu_exec_t *ex, uint64_t lateness_ns);
void decu_exec_note_overrun(decu_exec_t *ex);
void decu_exec_note_skipped(decu_exec_t *ex, uint64_t n_frames);

/* Empty a timing record / add one sample (ns). */
void decu_timing_reset(decu_timing_t *t);
void decu_timing_add(decu_timing_t *t, uint64_t ns);
/* Mean of a timing record in ns (0 when empty). */
uint64_t decu_timing_mean_ns(const decu_timing_t *t);

#endif /* DECU_EXEC_H */
