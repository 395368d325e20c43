/* Semihosting output and exit: see target_io.h. */
#include "target_io.h"

#include <stdint.h>

#define SYS_OPEN 0x01u
#define SYS_CLOSE 0x02u
#define SYS_WRITE0 0x04u
#define SYS_WRITE 0x05u
#define SYS_READ 0x06u
#define SYS_EXIT_EXTENDED 0x20u
#define ADP_STOPPED_APPLICATION_EXIT 0x20026u

static uintptr_t semihost(uintptr_t op, const void *arg)
{
#if defined(__arm__)
    register uintptr_t r0 __asm("r0") = op;
    register const void *r1 __asm("r1") = arg;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
#elif defined(__riscv)
    register uintptr_t a0 __asm("a0") = op;
    register const void *a1 __asm("a1") = arg;
    /* The semihosting trap: these three uncompressed instructions, in one 16-byte line. */
    __asm volatile(".option push\n\t"
                   ".option norvc\n\t"
                   ".balign 16\n\t"
                   "slli x0, x0, 0x1f\n\t"
                   "ebreak\n\t"
                   "srai x0, x0, 7\n\t"
                   ".option pop"
                   : "+r"(a0)
                   : "r"(a1)
                   : "memory");
    return a0;
#else
#error "target_io.c: no semihosting call for this architecture"
#endif
}

static char g_line[128];
static unsigned g_len;

void imuq_target_flush(void)
{
    if (g_len > 0U) {
        g_line[g_len] = '\0';
        (void)semihost(SYS_WRITE0, g_line);
        g_len = 0U;
    }
}

void imuq_target_putc(char c)
{
    g_line[g_len++] = c;
    if (c == '\n' || g_len + 1U >= sizeof g_line) {
        imuq_target_flush();
    }
}

void imuq_target_puts(const char *s)
{
    while (*s != '\0') {
        imuq_target_putc(*s);
        ++s;
    }
}

static unsigned str_len(const char *s)
{
    unsigned n = 0U;
    while (s[n] != '\0') {
        ++n;
    }
    return n;
}

/* mode: 1 "rb", 5 "wb" (the semihosting fopen mode numbers) */
static intptr_t file_open(const char *path, uintptr_t mode)
{
    uintptr_t block[3];
    block[0] = (uintptr_t)path;
    block[1] = mode;
    block[2] = str_len(path);
    return (intptr_t)semihost(SYS_OPEN, block);
}

static void file_close(intptr_t fd)
{
    uintptr_t block[1];
    block[0] = (uintptr_t)fd;
    (void)semihost(SYS_CLOSE, block);
}

int imuq_target_file_read(const char *path, void *buf, unsigned n)
{
    uintptr_t block[3];
    uintptr_t left;
    const intptr_t fd = file_open(path, 1U);
    if (fd < 0) {
        return -1;
    }
    block[0] = (uintptr_t)fd;
    block[1] = (uintptr_t)buf;
    block[2] = n;
    left = semihost(SYS_READ, block); /* bytes NOT read */
    file_close(fd);
    return (left == 0U) ? 0 : -1;
}

int imuq_target_file_write(const char *path, const void *buf, unsigned n)
{
    uintptr_t block[3];
    uintptr_t left;
    const intptr_t fd = file_open(path, 5U);
    if (fd < 0) {
        return -1;
    }
    block[0] = (uintptr_t)fd;
    block[1] = (uintptr_t)buf;
    block[2] = n;
    left = semihost(SYS_WRITE, block); /* bytes NOT written */
    file_close(fd);
    return (left == 0U) ? 0 : -1;
}

void imuq_target_exit(int code)
{
    uint32_t block[2];
    imuq_target_flush();
    block[0] = ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (uint32_t)code;
    for (;;) {
        (void)semihost(SYS_EXIT_EXTENDED, block);
    }
}

#if defined(__arm__)
/* newlib's exit runs destructors before it stops: flush a last unterminated line. */
static void flush_at_exit(void) __attribute__((destructor));
static void flush_at_exit(void) { imuq_target_flush(); }
#endif
