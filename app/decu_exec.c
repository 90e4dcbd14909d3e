/* DECU cyclic executive (see decu_exec.h). */
#include "decu_exec.h"

#include <stddef.h>

#include "hal_time.h"

/* Upper bounds of the release-lateness buckets; the last is open-ended. */
const uint64_t decu_exec_jitter_bounds_ns[DECU_JITTER_BUCKETS] = {
    10000u, 20000u, 50000u, 100000u, 200000u, 500000u, 1000000u, 2000000u, 5000000u, UINT64_MAX,
};

void decu_timing_reset(decu_timing_t *t)
{
    t->min_ns = UINT64_MAX;
    t->max_ns = 0u;
    t->sum_ns = 0u;
    t->n = 0u;
}

void decu_timing_add(decu_timing_t *t, uint64_t ns)
{
    if (ns < t->min_ns) {
        t->min_ns = ns;
    }
    if (ns > t->max_ns) {
        t->max_ns = ns;
    }
    t->sum_ns += ns;
    t->n++;
}

uint64_t decu_timing_mean_ns(const decu_timing_t *t)
{
    return (t->n == 0u) ? 0u : (t->sum_ns / t->n);
}

const char *decu_exec_status_str(decu_exec_status_t st)
{
    switch (st) {
    case DECU_EXEC_OK:
        return "DECU_EXEC_OK";
    case DECU_EXEC_E_EMPTY:
        return "DECU_EXEC_E_EMPTY";
    case DECU_EXEC_E_TOO_MANY:
        return "DECU_EXEC_E_TOO_MANY";
    case DECU_EXEC_E_RATE:
        return "DECU_EXEC_E_RATE";
    case DECU_EXEC_E_PHASE:
        return "DECU_EXEC_E_PHASE";
    case DECU_EXEC_E_NULL:
        return "DECU_EXEC_E_NULL";
    default:
        return "DECU_EXEC_E_?";
    }
}

decu_exec_status_t decu_exec_init(decu_exec_t *ex, const decu_task_def_t *tasks, uint32_t n_tasks)
{
    if ((tasks == NULL) || (n_tasks == 0u)) {
        return DECU_EXEC_E_EMPTY;
    }
    if (n_tasks > DECU_MAX_TASKS) {
        return DECU_EXEC_E_TOO_MANY;
    }
    for (uint32_t i = 0u; i < n_tasks; i++) {
        const decu_task_def_t *t = &tasks[i];
        if ((t->fn == NULL) || (t->name == NULL)) {
            return DECU_EXEC_E_NULL;
        }
        if ((t->rate_div == 0u) || ((DECU_MINOR_HZ % t->rate_div) != 0u)) {
            return DECU_EXEC_E_RATE;
        }
        if (t->phase >= t->rate_div) {
            return DECU_EXEC_E_PHASE;
        }
    }
    ex->tasks = tasks;
    ex->n_tasks = n_tasks;
    for (uint32_t i = 0u; i < DECU_MAX_TASKS; i++) {
        decu_timing_reset(&ex->task_time[i]);
    }
    decu_timing_reset(&ex->frame_time);
    for (uint32_t i = 0u; i < DECU_JITTER_BUCKETS; i++) {
        ex->jitter_hist[i] = 0u;
    }
    ex->jitter_max_ns = 0u;
    ex->frames_run = 0u;
    ex->overruns = 0u;
    ex->frames_skipped = 0u;
    ex->last_frame_k = 0u;
    ex->any_frame = false;
    return DECU_EXEC_OK;
}

uint64_t decu_exec_deadline_ns(uint64_t t0_ns, uint64_t k)
{
    /* k * 1e9 / 140 split into whole seconds and the remainder so the product
     * cannot overflow for any realistic k (2^64 ns is 584 years). */
    const uint64_t whole_s = k / DECU_MINOR_HZ;
    const uint64_t rem = k % DECU_MINOR_HZ;
    return t0_ns + (whole_s * HAL_NS_PER_S) + ((rem * HAL_NS_PER_S) / DECU_MINOR_HZ);
}

uint64_t decu_exec_run_frame(decu_exec_t *ex, uint64_t k, void *ctx)
{
    const uint64_t f0 = hal_time_mono_ns();
    for (uint32_t i = 0u; i < ex->n_tasks; i++) {
        const decu_task_def_t *t = &ex->tasks[i];
        if ((k % t->rate_div) == t->phase) {
            const uint64_t s = hal_time_mono_ns();
            t->fn(ctx, k);
            decu_timing_add(&ex->task_time[i], hal_time_mono_ns() - s);
        }
    }
    const uint64_t dt = hal_time_mono_ns() - f0;
    decu_timing_add(&ex->frame_time, dt);
    ex->frames_run++;
    ex->last_frame_k = k;
    ex->any_frame = true;
    return dt;
}

void decu_exec_note_release(decu_exec_t *ex, uint64_t lateness_ns)
{
    uint32_t b = 0u;
    while ((b < (DECU_JITTER_BUCKETS - 1u)) && (lateness_ns >= decu_exec_jitter_bounds_ns[b])) {
        b++;
    }
    ex->jitter_hist[b]++;
    if (lateness_ns > ex->jitter_max_ns) {
        ex->jitter_max_ns = lateness_ns;
    }
}

void decu_exec_note_overrun(decu_exec_t *ex)
{
    ex->overruns++;
}

void decu_exec_note_skipped(decu_exec_t *ex, uint64_t n_frames)
{
    ex->frames_skipped += n_frames;
}
