/* <stdlib.h>, <ctype.h>, <assert.h> and <stdio.h> output of the freestanding RV32 test
 * images (test support). exit() ends the emulation through semihosting. */
#include <assert.h>
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "target_io.h"

int errno;

void exit(int code) { imuq_target_exit(code); }
void abort(void) { imuq_target_exit(134); }

void imuq_shim_assert_fail(const char *expr, const char *file, int line)
{
    (void)printf("%s:%d: assertion failed: %s\n", file, line, expr);
    abort();
}

int abs(int v) { return (v < 0) ? -v : v; }
long labs(long v) { return (v < 0) ? -v : v; }
long long llabs(long long v) { return (v < 0) ? -v : v; }

/* The C standard's example generator (as newlib's rand is not the same, suites must not
 * depend on the exact sequence). */
static uint32_t g_rand_state = 1U;
int rand(void)
{
    g_rand_state = g_rand_state * 1103515245U + 12345U;
    return (int)((g_rand_state >> 1) & 0x7fffffffU);
}
void srand(unsigned seed) { g_rand_state = seed; }

int isdigit(int c) { return c >= '0' && c <= '9'; }
int isxdigit(int c) { return isdigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
int isspace(int c) { return c == ' ' || (c >= '\t' && c <= '\r'); }
int isupper(int c) { return c >= 'A' && c <= 'Z'; }
int islower(int c) { return c >= 'a' && c <= 'z'; }
int isalpha(int c) { return isupper(c) || islower(c); }
int isalnum(int c) { return isalpha(c) || isdigit(c); }
int isprint(int c) { return c >= 0x20 && c < 0x7f; }
int toupper(int c) { return islower(c) ? c - 'a' + 'A' : c; }
int tolower(int c) { return isupper(c) ? c - 'A' + 'a' : c; }

unsigned long strtoul(const char *s, char **end, int base)
{
    unsigned long v = 0U;
    int neg = 0;
    while (isspace((unsigned char)*s)) {
        ++s;
    }
    if (*s == '-' || *s == '+') {
        neg = (*s == '-');
        ++s;
    }
    if ((base == 0 || base == 16) && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        s += 2;
        base = 16;
    } else if (base == 0) {
        base = (s[0] == '0') ? 8 : 10;
    }
    for (;; ++s) {
        int d;
        if (isdigit((unsigned char)*s)) {
            d = *s - '0';
        } else if (isalpha((unsigned char)*s)) {
            d = tolower((unsigned char)*s) - 'a' + 10;
        } else {
            break;
        }
        if (d >= base) {
            break;
        }
        v = v * (unsigned long)base + (unsigned long)d;
    }
    if (end != NULL) {
        *end = (char *)(uintptr_t)s;
    }
    return neg ? (0UL - v) : v;
}

long strtol(const char *s, char **end, int base) { return (long)strtoul(s, end, base); }
int atoi(const char *s) { return (int)strtol(s, NULL, 10); }

static void swap_bytes(unsigned char *a, unsigned char *b, size_t n)
{
    while (n-- > 0U) {
        const unsigned char t = *a;
        *a++ = *b;
        *b++ = t;
    }
}

/* Insertion sort: the suites sort a few elements at most. */
void qsort(void *base, size_t n, size_t size, int (*cmp)(const void *, const void *))
{
    unsigned char *b = (unsigned char *)base;
    size_t i;
    for (i = 1U; i < n; ++i) {
        size_t j = i;
        while (j > 0U && cmp(b + (j - 1U) * size, b + j * size) > 0) {
            swap_bytes(b + (j - 1U) * size, b + j * size, size);
            --j;
        }
    }
}

int putchar(int c)
{
    imuq_target_putc((char)c);
    return c;
}

int puts(const char *s)
{
    imuq_target_puts(s);
    imuq_target_putc('\n');
    return 0;
}

int vprintf(const char *fmt, va_list ap)
{
    char buf[256];
    const int n = vsnprintf(buf, sizeof buf, fmt, ap);
    imuq_target_puts(buf);
    return n;
}

int printf(const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vprintf(fmt, ap);
    va_end(ap);
    return n;
}
