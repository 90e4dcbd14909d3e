/* HAL status codes: zero is success, every failure is a named negative value.
 * Functions returning hal_status_t are HAL_MUST_CHECK, so the compiler warns
 * (and -Werror fails the build) when a caller ignores a status. */
#ifndef HAL_STATUS_H
#define HAL_STATUS_H

#define HAL_MUST_CHECK __attribute__((warn_unused_result))

typedef enum {
    HAL_OK = 0,
    HAL_E_INVAL = -1,    /* an argument is out of range or NULL */
    HAL_E_NOBUS = -2,    /* unknown interface, or bus handle not open */
    HAL_E_AGAIN = -3,    /* nothing to receive now / transmit path full */
    HAL_E_BUSOFF = -4,   /* controller is bus-off: frame not sent */
    HAL_E_IO = -5,       /* operating-system call failed (errno logged) */
    HAL_E_TIMEOUT = -6,  /* wait ended without the event */
    HAL_E_FULL = -7,     /* a static table is full (buses, filters) */
    HAL_E_STATE = -8,    /* call not allowed in this state (filter after start) */
    HAL_E_OVERFLOW = -9, /* receive queue overflowed: frames were lost */
    HAL_E_NOTSUP = -10   /* not supported by this backend */
} hal_status_t;

/* Short constant name of a status, e.g. "HAL_E_AGAIN"; never NULL. */
const char *hal_status_str(hal_status_t st);

#endif /* HAL_STATUS_H */
