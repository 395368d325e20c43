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
        fprintf(stderr, "mkcpio: cannot open %s: %s\n", src, strerror(errno));
        return -1;
    }
    if (fseek(in, 0L, SEEK_END) != 0 || (size = ftell(in)) < 0 || fseek(in, 0L, SEEK_SET) != 0) {
        fprintf(stderr, "mkcpio: cannot size %s\n", src);
        fclose(in);
        return -1;
    }
    if (write_header(out, name, 0100000UL | mode, uid, gid, (unsigned long)size, 0U, 0U) != 0) {
        fclose(in);
        return -1;
    }
    while ((n = fread(buf, 1U, sizeof buf, in)) > 0U) {
        if (fwrite(buf, 1U, n, out) != n) {
            fclose(in);
            return -1;
        }
        total += (unsigned long)n;
    }
    fclose(in);
    if (total != (unsigned long)size) {
        fprintf(stderr, "mkcpio: %s changed while reading\n", src);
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

int main(int argc, char **argv)
{
    FILE *spec;
    FILE *out;
    char line[4096];
    int lineno = 0;
    int rc = 0;
    if (argc != 3) {
        fprintf(stderr, "usage: mkcpio SPEC OUT\n");
        return 2;
    }
    spec = fopen(argv[1], "r");
    if (spec == NULL) {
        fprintf(stderr, "mkcpio: cannot open %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    out = fopen(argv[2], "wb");
    if (out == NULL) {
        fprintf(stderr, "mkcpio: cannot create %s: %s\n", argv[2], strerror(errno));
        fclose(spec);
        return 1;
    }
    while (rc == 0 && fgets(line, sizeof line, spec) != NULL) {
        char kind[16], name[1024], a[1024], t[4];
        unsigned long mode, uid, gid, maj, min;
        ++lineno;
        if (line[0] == '#' || line[0] == '\n') {
            continue;
        }
        if (sscanf(line, "%15s", kind) != 1) {
            continue;
        }
        if (strcmp(kind, "dir") == 0 &&
            sscanf(line, "%*s %1023s %lo %lu %lu", name, &mode, &uid, &gid) == 4) {
            rc = write_header(out, name, 0040000UL | mode, uid, gid, 0U, 0U, 0U);
        } else if (strcmp(kind, "file") == 0 &&
                   sscanf(line, "%*s %1023s %1023s %lo %lu %lu", name, a, &mode, &uid, &gid) ==
                       5) {
            rc = add_file(out, name, a, mode, uid, gid);
        } else if (strcmp(kind, "nod") == 0 &&
                   sscanf(line, "%*s %1023s %lo %lu %lu %3s %lu %lu", name, &mode, &uid, &gid, t,
                          &maj, &min) == 7) {
            unsigned long type = (t[0] == 'b') ? 0060000UL : 0020000UL;
            rc = write_header(out, name, type | mode, uid, gid, 0U, maj, min);
        } else if (strcmp(kind, "slink") == 0 &&
                   sscanf(line, "%*s %1023s %1023s %lo %lu %lu", name, a, &mode, &uid, &gid) ==
                       5) {
            rc = add_slink(out, name, a, mode, uid, gid);
        } else {
            fprintf(stderr, "mkcpio: %s:%d: cannot parse: %s", argv[1], lineno, line);
            rc = -1;
        }
    }
    if (rc == 0) {
        rc = write_header(out, "TRAILER!!!", 0U, 0U, 0U, 0U, 0U, 0U);
    }
    fclose(spec);
    if (fclose(out) != 0) {
        rc = -1;
    }
    return (rc == 0) ? 0 : 1;
}
