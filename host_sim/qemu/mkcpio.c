/* host_sim/qemu: a tiny initramfs writer (cpio "newc"), so `make test-socketcan` needs no
 * cpio package. Reads a spec in the format of the kernel's gen_init_cpio from a file:
 *
 *   dir   <name> <mode> <uid> <gid>
 *   file  <name> <source> <mode> <uid> <gid>
 *   nod   <name> <mode> <uid> <gid> <c|b> <major> <minor>
 *   slink <name> <target> <mode> <uid> <gid>
 *
 * (mode in octal; '#' starts a comment) and writes an uncompressed archive, which the kernel
 * accepts as an initrd. Usage: mkcpio SPEC OUT */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned long g_ino = 721U;

static int write_pad(FILE *out, unsigned long written)
{
    static const char zeros[4] = {0, 0, 0, 0};
    size_t pad = (size_t)((4U - (written & 3U)) & 3U);
    return (fwrite(zeros, 1U, pad, out) == pad) ? 0 : -1;
}

/* One header + name (+ padding). */
static int write_header(FILE *out, const char *name, unsigned long mode, unsigned long uid,
                        unsigned long gid, unsigned long size, unsigned long rmaj,
                        unsigned long rmin)
{
    char hdr[111];
    const char *n = (name[0] == '/') ? name + 1 : name; /* archive names are relative */
    unsigned long namesize = (unsigned long)strlen(n) + 1U;
    int k = snprintf(hdr, sizeof hdr,
                     "070701%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX%08lX",
                     g_ino++, mode, uid, gid, 1UL, 0UL, size, 0UL, 0UL, rmaj, rmin, namesize,
                     0UL);
    if (k != 110) {
        return -1;
    }
    if (fwrite(hdr, 1U, 110U, out) != 110U || fwrite(n, 1U, namesize, out) != namesize) {
        return -1;
    }
    return write_pad(out, 110UL + namesize);
}

static int add_file(FILE *out, const char *name, const char *src, unsigned long mode,
                    unsigned long uid, unsigned long gid)
{
    FILE *in = fopen(src, "rb");
    char buf[65536];
    long size;
    size_t n;
    unsigned long total = 0U;
    if (in == NULL) {
        (void)fprintf(stderr, "mkcpio: cannot open %s: %s\n", src, strerror(errno));
        return -1;
    }
    if (fseek(in, 0L, SEEK_END) != 0 || (size = ftell(in)) < 0 || fseek(in, 0L, SEEK_SET) != 0) {
        (void)fprintf(stderr, "mkcpio: cannot size %s\n", src);
        (void)fclose(in); /* opened for reading: nothing to lose */
        return -1;
    }
    if (write_header(out, name, 0100000UL | mode, uid, gid, (unsigned long)size, 0U, 0U) != 0) {
        (void)fclose(in);
        return -1;
    }
    while ((n = fread(buf, 1U, sizeof buf, in)) > 0U) {
        if (fwrite(buf, 1U, n, out) != n) {
            (void)fclose(in);
            return -1;
        }
        total += (unsigned long)n;
    }
    (void)fclose(in);
    if (total != (unsigned long)size) {
        (void)fprintf(stderr, "mkcpio: %s changed while reading\n", src);
        return -1;
    }
    return write_pad(out, total);
}

static int add_slink(FILE *out, const char *name, const char *target, unsigned long mode,
                     unsigned long uid, unsigned long gid)
{
    unsigned long len = (unsigned long)strlen(target);
    if (write_header(out, name, 0120000UL | mode, uid, gid, len, 0U, 0U) != 0 ||
        fwrite(target, 1U, (size_t)len, out) != (size_t)len) {
        return -1;
    }
    return write_pad(out, len);
}

/* Splits line at blanks into at most max tokens (in place); returns their number. Tokens
 * beyond max are ignored, as sscanf ignored trailing fields. */
static size_t split_fields(char *line, char **tok, size_t max)
{
    static const char blanks[] = " \t\r\n\v\f";
    size_t n = 0U;
    char *p = line;
    while (n < max) {
        p += strspn(p, blanks);
        if (*p == '\0') {
            break;
        }
        tok[n++] = p;
        p += strcspn(p, blanks);
        if (*p != '\0') {
            *p++ = '\0';
        }
    }
    return n;
}

/* A whole token as an unsigned number in base (8: modes, 10: ids and device numbers). */
static int parse_ulong(const char *s, int base, unsigned long *v)
{
    char *end = NULL;
    errno = 0;
    *v = strtoul(s, &end, base);
    return (errno == 0 && end != s && *end == '\0') ? 0 : -1;
}

/* mode uid gid from tok[0..2]. */
static int parse_mode_ids(char *const *tok, unsigned long *mode, unsigned long *uid,
                          unsigned long *gid)
{
    if (parse_ulong(tok[0], 8, mode) != 0 || parse_ulong(tok[1], 10, uid) != 0 ||
        parse_ulong(tok[2], 10, gid) != 0) {
        return -1;
    }
    return 0;
}

/* nod <name> <mode> <uid> <gid> <c|b> <major> <minor> (tok[0] is "nod"). */
static int add_nod(FILE *out, char *const *tok)
{
    unsigned long mode = 0U;
    unsigned long uid = 0U;
    unsigned long gid = 0U;
    unsigned long maj = 0U;
    unsigned long min = 0U;
    unsigned long type = 0U;
    if (parse_mode_ids(tok + 2, &mode, &uid, &gid) != 0 || parse_ulong(tok[6], 10, &maj) != 0 ||
        parse_ulong(tok[7], 10, &min) != 0) {
        return 1;
    }
    type = (tok[5][0] == 'b') ? 0060000UL : 0020000UL;
    return write_header(out, tok[1], type | mode, uid, gid, 0U, maj, min);
}

/* One spec line: 0 written (or nothing to do), -1 write error, 1 cannot parse. */
static int add_entry(FILE *out, char *line)
{
    char *tok[8];
    size_t n = 0U;
    unsigned long mode = 0U;
    unsigned long uid = 0U;
    unsigned long gid = 0U;
    if (line[0] == '#') {
        return 0;
    }
    n = split_fields(line, tok, sizeof tok / sizeof tok[0]);
    if (n == 0U) {
        return 0;
    }
    if (strcmp(tok[0], "dir") == 0 && n >= 5U) {
        return (parse_mode_ids(tok + 2, &mode, &uid, &gid) != 0)
                   ? 1
                   : write_header(out, tok[1], 0040000UL | mode, uid, gid, 0U, 0U, 0U);
    }
    if (strcmp(tok[0], "file") == 0 && n >= 6U) {
        return (parse_mode_ids(tok + 3, &mode, &uid, &gid) != 0)
                   ? 1
                   : add_file(out, tok[1], tok[2], mode, uid, gid);
    }
    if (strcmp(tok[0], "nod") == 0 && n >= 8U) {
        return add_nod(out, tok);
    }
    if (strcmp(tok[0], "slink") == 0 && n >= 6U) {
        return (parse_mode_ids(tok + 3, &mode, &uid, &gid) != 0)
                   ? 1
                   : add_slink(out, tok[1], tok[2], mode, uid, gid);
    }
    return 1;
}

int main(int argc, char **argv)
{
    FILE *spec = NULL;
    FILE *out = NULL;
    char line[4096];
    int lineno = 0;
    int rc = 0;
    if (argc != 3) {
        (void)fprintf(stderr, "usage: mkcpio SPEC OUT\n");
        return 2;
    }
    spec = fopen(argv[1], "r");
    if (spec == NULL) {
        (void)fprintf(stderr, "mkcpio: cannot open %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    out = fopen(argv[2], "wb");
    if (out == NULL) {
        (void)fprintf(stderr, "mkcpio: cannot create %s: %s\n", argv[2], strerror(errno));
        (void)fclose(spec);
        return 1;
    }
    while (rc == 0 && fgets(line, sizeof line, spec) != NULL) {
        char copy[sizeof line];
        ++lineno;
        memcpy(copy, line, strlen(line) + 1U); /* add_entry splits line in place */
        rc = add_entry(out, line);
        if (rc > 0) {
            (void)fprintf(stderr, "mkcpio: %s:%d: cannot parse: %s", argv[1], lineno, copy);
            rc = -1;
        }
    }
    if (rc == 0) {
        rc = write_header(out, "TRAILER!!!", 0U, 0U, 0U, 0U, 0U, 0U);
    }
    (void)fclose(spec); /* opened for reading: nothing to lose */
    if (fclose(out) != 0) {
        rc = -1;
    }
    return (rc == 0) ? 0 : 1;
}
