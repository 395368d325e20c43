/* imuq-fixed-report: the measured error table of the fixed-point path (`make fixed-report`).
 *
 *   imuq-fixed-report [--n N] [--doc FILE]
 *
 * Measures every operation of test/util/fixed_err.c over N random inputs (default 100000, fixed
 * seeds) plus its boundary list against double references, prints a Markdown table, and with
 * --doc replaces the text between the FIXED-REPORT markers of FILE (written to FILE.tmp and
 * renamed, so a failed run never leaves a half-written file). Exit status 0 when every bound
 * holds, 1 when one does not, 2 on usage or I/O errors. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/fixed_err.h"

#define BEGIN_MARK "<!-- FIXED-REPORT:BEGIN -->"
#define END_MARK "<!-- FIXED-REPORT:END -->"
#define TABLE_MAX 16384

static int append(char *buf, size_t *len, const char *text)
{
    const size_t n = strlen(text);
    if (*len + n + 1u > TABLE_MAX) {
        return -1;
    }
    memcpy(buf + *len, text, n + 1u);
    *len += n;
    return 0;
}

static int replace_in_file(const char *path, const char *table)
{
    FILE *f = fopen(path, "rb");
    char *doc;
    long size;
    char *b;
    char *e;
    char tmp[1024];
    FILE *o;
    if (f == NULL) {
        fprintf(stderr, "imuq-fixed-report: cannot open %s\n", path);
        return 2;
    }
    if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return 2;
    }
    doc = (char *)malloc((size_t)size + 1u);
    if (doc == NULL || fread(doc, 1u, (size_t)size, f) != (size_t)size) {
        fclose(f);
        free(doc);
        return 2;
    }
    fclose(f);
    doc[size] = '\0';
    b = strstr(doc, BEGIN_MARK);
    e = b != NULL ? strstr(b, END_MARK) : NULL;
    if (b == NULL || e == NULL) {
        fprintf(stderr, "imuq-fixed-report: %s has no %s ... %s markers\n", path, BEGIN_MARK,
                END_MARK);
        free(doc);
        return 2;
    }
    if ((size_t)snprintf(tmp, sizeof tmp, "%s.tmp", path) >= sizeof tmp) {
        free(doc);
        return 2;
    }
    o = fopen(tmp, "wb");
    if (o == NULL) {
        free(doc);
        return 2;
    }
    b += strlen(BEGIN_MARK);
    fwrite(doc, 1u, (size_t)(b - doc), o);
    fputs("\n", o);
    fputs(table, o);
    fputs(e, o);
    free(doc);
    if (fclose(o) != 0 || rename(tmp, path) != 0) {
        remove(tmp);
        fprintf(stderr, "imuq-fixed-report: cannot write %s\n", path);
        return 2;
    }
    return 0;
}

/* Copies text into out (size n) with '|' escaped for a Markdown table cell. */
static const char *cell(const char *text, char *out, size_t n)
{
    size_t k = 0u;
    for (; *text != '\0' && k + 3u < n; ++text) {
        if (*text == '|') {
            out[k++] = '\\';
        }
        out[k++] = *text;
    }
    out[k] = '\0';
    return out;
}

int main(int argc, char **argv)
{
    unsigned long n = 100000u;
    const char *doc = NULL;
    size_t count;
    size_t i;
    const fxe_op_t *ops = fxe_ops(&count);
    static char table[TABLE_MAX];
    size_t len = 0u;
    char line[512];
    int bad = 0;
    int k;
    for (k = 1; k < argc; ++k) {
        if (strcmp(argv[k], "--n") == 0 && k + 1 < argc) {
            n = strtoul(argv[++k], NULL, 10);
        } else if (strcmp(argv[k], "--doc") == 0 && k + 1 < argc) {
            doc = argv[++k];
        } else {
            fprintf(stderr, "usage: imuq-fixed-report [--n N] [--doc FILE]\n");
            return 2;
        }
    }
    snprintf(line, sizeof line,
             "Measured by `make fixed-report` (build/bin/imuq-fixed-report, %lu random inputs "
             "per operation with fixed seeds, plus boundary lists; references in double).\n\n",
             n);
    append(table, &len, line);
    append(table, &len, "| operation | inputs | cases | max error | RMS error | bound | unit | ok |\n");
    append(table, &len, "|---|---|---:|---:|---:|---:|---|---|\n");
    for (i = 0u; i < count; ++i) {
        fxe_stats_t st;
        int ok;
        char c_name[128];
        char c_domain[160];
        char c_unit[64];
        fxe_measure(&ops[i], &st, n);
        ok = st.max_err <= ops[i].bound && st.failures == 0u && st.n > 0u;
        bad |= !ok;
        snprintf(line, sizeof line, "| `%s` | %s | %lu | %.3g | %.3g | %.3g | %s | %s |\n",
                 cell(ops[i].name, c_name, sizeof c_name),
                 cell(ops[i].domain, c_domain, sizeof c_domain), st.cases, st.max_err,
                 fxe_rms(&st), ops[i].bound, cell(ops[i].unit, c_unit, sizeof c_unit),
                 ok ? "yes" : "**NO**");
        if (append(table, &len, line) != 0) {
            fprintf(stderr, "imuq-fixed-report: table too long\n");
            return 2;
        }
    }
    fputs(table, stdout);
    if (doc != NULL) {
        const int r = replace_in_file(doc, table);
        if (r != 0) {
            return r;
        }
        printf("\nimuq-fixed-report: table written to %s\n", doc);
    }
    return bad ? 1 : 0;
}
