/* Heap allocation counter for tests (see alloc_counter.h). */
#include "alloc_counter.h"

#include <stddef.h>

static volatile long g_allocs;

long test_alloc_count(void)
{
    return g_allocs;
}

#if TEST_ALLOC_INTERPOSED
extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
extern void __libc_free(void *p);
extern void *__libc_memalign(size_t a, size_t n);
void *malloc(size_t n);
void *calloc(size_t n, size_t m);
void *realloc(void *p, size_t n);
void free(void *p);
void *memalign(size_t a, size_t n);
void *aligned_alloc(size_t a, size_t n);
int posix_memalign(void **pp, size_t a, size_t n);

void test_alloc_install(void)
{
}
void *malloc(size_t n)
{
    g_allocs++;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    g_allocs++;
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n)
{
    g_allocs++;
    return __libc_realloc(p, n);
}
void free(void *p)
{
    __libc_free(p);
}
void *memalign(size_t a, size_t n)
{
    g_allocs++;
    return __libc_memalign(a, n);
}
void *aligned_alloc(size_t a, size_t n)
{
    g_allocs++;
    return __libc_memalign(a, n);
}
int posix_memalign(void **pp, size_t a, size_t n)
{
    g_allocs++;
    *pp = __libc_memalign(a, n);
    return (*pp == NULL) ? 12 : 0; /* ENOMEM */
}
#else
void __sanitizer_install_malloc_and_free_hooks(void (*m)(const volatile void *, size_t),
                                               void (*f)(const volatile void *));
static void hook_malloc(const volatile void *p, size_t n)
{
    (void)p;
    (void)n;
    g_allocs++;
}
static void hook_free(const volatile void *p)
{
    (void)p;
}
void test_alloc_install(void)
{
    __sanitizer_install_malloc_and_free_hooks(hook_malloc, hook_free);
}
#endif
