/* <stdio.h> of the freestanding RV32 test images: formatting (test/target/libc/printf.c)
 * and output to the semihosting console; no files. */
#ifndef IMUQ_SHIM_STDIO_H
#define IMUQ_SHIM_STDIO_H

#include <stdarg.h>
#include <stddef.h>

#define EOF (-1)

int vsnprintf(char *buf, size_t size, const char *fmt, va_list ap);
int snprintf(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
int vsprintf(char *buf, const char *fmt, va_list ap);
int sprintf(char *buf, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
int vprintf(const char *fmt, va_list ap);
int printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
int putchar(int c);
int puts(const char *s);

#endif /* IMUQ_SHIM_STDIO_H */
