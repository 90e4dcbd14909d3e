/* Heap allocation counter for the static-memory tests.
 *
 * Plain build: malloc, calloc, realloc and the aligned variants are
 * interposed for the whole process (calls from libc and libraries are caught
 * too) and forwarded to glibc's __libc_* entry points.  Sanitizer build:
 * ASan owns malloc, so its allocation hook counts instead
 * (test_alloc_install() must run first). */
#ifndef TEST_ALLOC_COUNTER_H
#define TEST_ALLOC_COUNTER_H

#if defined(__SANITIZE_ADDRESS__)
#define TEST_ALLOC_INTERPOSED 0
#else
#define TEST_ALLOC_INTERPOSED 1
#endif

/* Install the counter (needed in the ASan build; harmless otherwise). */
void test_alloc_install(void);
/* Allocations seen since the process started (or since install, ASan). */
long test_alloc_count(void);

#endif
