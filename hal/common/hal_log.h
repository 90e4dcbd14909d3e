/* HAL diagnostics: one line on stderr, prefixed "hal: ".  Used for the clear
 * error messages that accompany HAL_E_NOBUS, HAL_E_IO and friends. */
#ifndef HAL_LOG_H
#define HAL_LOG_H

void hal_log(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#endif /* HAL_LOG_H */
