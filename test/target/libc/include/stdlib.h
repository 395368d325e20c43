/* <stdlib.h> of the freestanding RV32 test images (test/target/libc/stdlib.c); no heap. */
#ifndef IMUQ_SHIM_STDLIB_H
#define IMUQ_SHIM_STDLIB_H

#include <stddef.h>

#define EXIT_SUCCESS 0
#define EXIT_FAILURE 1
#define RAND_MAX 0x7fffffff

void exit(int code) __attribute__((noreturn));
void abort(void) __attribute__((noreturn));
int abs(int v);
long labs(long v);
long long llabs(long long v);
int rand(void);
void srand(unsigned seed);
long strtol(const char *s, char **end, int base);
unsigned long strtoul(const char *s, char **end, int base);
int atoi(const char *s);
void qsort(void *base, size_t n, size_t size, int (*cmp)(const void *, const void *));

#endif /* IMUQ_SHIM_STDLIB_H */
