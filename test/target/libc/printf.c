/* vsnprintf and friends for the test images (test support, not library code).
 *
 * Used on every target: the RV32 images have no C library, and newlib as Debian builds it
 * lacks %zu (and newlib-nano %lld), which the harness and suites use. Conversions:
 * d i u o x X c s p n %, flags - + space # 0, width and precision (also *), length hh h l ll
 * z j t L; e E f F g G print up to 17 significant digits, rounded in double arithmetic
 * (the last of 17 digits may differ from glibc's exact conversion). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct {
    char *buf;
    size_t size;
    size_t len;
} out_t;

static void put(out_t *o, char c)
{
    if (o->len + 1U < o->size) {
        o->buf[o->len] = c;
    }
    ++o->len;
}

static void put_rep(out_t *o, char c, int n)
{
    while (n-- > 0) {
        put(o, c);
    }
}

typedef struct {
    int left;
    int plus;
    int space;
    int alt;
    int zero;
    int width;
    int prec; /* -1: none */
} spec_t;

/* Writes prefix + body with padding per the spec (zero padding goes after the prefix). */
static void emit(out_t *o, const spec_t *sp, const char *prefix, const char *body, int body_len,
                 int zeros)
{
    int plen = 0;
    int pad;
    while (prefix[plen] != '\0') {
        ++plen;
    }
    pad = sp->width - plen - zeros - body_len;
    if (pad < 0) {
        pad = 0;
    }
    if (!sp->left && !sp->zero) {
        put_rep(o, ' ', pad);
    }
    while (*prefix != '\0') {
        put(o, *prefix++);
    }
    if (!sp->left && sp->zero) {
        put_rep(o, '0', pad);
    }
    put_rep(o, '0', zeros);
    while (body_len-- > 0) {
        put(o, *body++);
    }
    if (sp->left) {
        put_rep(o, ' ', pad);
    }
}

static void fmt_uint(out_t *o, spec_t sp, unsigned long long v, unsigned base, int upper,
                     const char *sign)
{
    char tmp[24];
    int n = 0;
    char prefix[4];
    int pl = 0;
    const char *digits = upper ? "0123456789ABCDEF" : "0123456789abcdef";
    int zeros;
    while (v != 0U) {
        tmp[sizeof tmp - 1U - (size_t)n] = digits[v % base];
        v /= base;
        ++n;
    }
    if (sp.prec >= 0) {
        sp.zero = 0;
    } else if (n == 0) {
        sp.prec = 1;
    }
    zeros = (sp.prec > n) ? sp.prec - n : 0;
    while (*sign != '\0') {
        prefix[pl++] = *sign++;
    }
    if (sp.alt && base == 16U && n > 0) {
        prefix[pl++] = '0';
        prefix[pl++] = upper ? 'X' : 'x';
    } else if (sp.alt && base == 8U && zeros == 0) {
        zeros = 1;
    }
    prefix[pl] = '\0';
    emit(o, &sp, prefix, tmp + sizeof tmp - (size_t)n, n, zeros);
}

static double pow10_pos(int k)
{
    static const double p[9] = {1e1, 1e2, 1e4, 1e8, 1e16, 1e32, 1e64, 1e128, 1e256};
    double r = 1.0;
    int i;
    for (i = 0; i < 9 && k != 0; ++i, k >>= 1) {
        if ((k & 1) != 0) {
            r *= p[i];
        }
    }
    return r;
}

static double scale10(double v, int k)
{
    if (k > 300) {
        return (v * 1e300) * pow10_pos(k - 300);
    }
    return (k >= 0) ? v * pow10_pos(k) : v / pow10_pos(-k);
}

/* v > 0 finite: n significant digits (n >= 1) into d, returns the decimal exponent of the
 * first digit. The scaled value v * 10^k is rounded once (exact when it is representable,
 * so that ties round to even as in an exact conversion), then to an integer, half to even. */
static int gen_digits(double v, int n, char *d)
{
    const int nd = (n > 17) ? 17 : n;
    unsigned long long lim = 1U;
    unsigned long long u;
    int e2 = 0;
    int e10;
    int i;
    int tries;
    double x = v;
    for (i = 0; i < nd; ++i) {
        lim *= 10U;
    }
    while (x >= 0x1p64) {
        x *= 0x1p-64;
        e2 += 64;
    }
    while (x < 0x1p-64) {
        x *= 0x1p64;
        e2 -= 64;
    }
    while (x >= 2.0) {
        x *= 0.5;
        ++e2;
    }
    while (x < 1.0) {
        x *= 2.0;
        --e2;
    }
    e10 = (e2 >= 0) ? (e2 * 30103) / 100000 : -(((-e2) * 30103 + 99999) / 100000);
    for (tries = 0;; ++tries) {
        const double sc = scale10(v, nd - 1 - e10);
        double frac;
        if (tries < 4 && sc >= (double)lim) {
            ++e10;
            continue;
        }
        if (tries < 4 && sc < (double)(lim / 10U)) {
            --e10;
            continue;
        }
        u = (unsigned long long)sc;
        frac = sc - (double)u;
        if (frac > 0.5 || (!(frac < 0.5) && (u & 1U) != 0U)) {
            ++u;
        }
        if (u >= lim) { /* rounded up to 10^nd: the digits are 1000... */
            u /= 10U;
            ++e10;
        }
        break;
    }
    for (i = nd - 1; i >= 0; --i) {
        d[i] = (char)('0' + (int)(u % 10U));
        u /= 10U;
    }
    for (i = nd; i < n; ++i) {
        d[i] = '0';
    }
    return e10;
}

#define FBUF 400

static void fmt_float(out_t *o, spec_t sp, double v, char conv)
{
    char body[FBUF];
    char dig[FBUF];
    int bl = 0;
    const int upper = (conv == 'E' || conv == 'F' || conv == 'G');
    char lc = (char)(upper ? conv - 'A' + 'a' : conv);
    const char *sign = "";
    int prec = (sp.prec < 0) ? 6 : sp.prec;
    int strip = 0;
    uint64_t bits;
    int e10 = 0;
    int i;
    __builtin_memcpy(&bits, &v, sizeof bits);
    if ((bits >> 63) != 0U) {
        sign = "-";
        v = -v;
    } else if (sp.plus) {
        sign = "+";
    } else if (sp.space) {
        sign = " ";
    }
    if (((bits >> 52) & 0x7ffU) == 0x7ffU) { /* NaN or infinity */
        const int is_nan = (bits & 0x000fffffffffffffULL) != 0U;
        const char *t = is_nan ? (upper ? "NAN" : "nan") : (upper ? "INF" : "inf");
        sp.zero = 0;
        emit(o, &sp, sign, t, 3, 0);
        return;
    }
    if (prec > 300) {
        prec = 300;
    }
    if (lc == 'g') {
        const int p = (prec == 0) ? 1 : prec;
        if (v > 0.0) {
            e10 = gen_digits(v, p, dig);
        }
        if (e10 < p && e10 >= -4) {
            lc = 'f';
            prec = p - 1 - e10;
        } else {
            lc = 'e';
            prec = p - 1;
        }
        strip = !sp.alt;
    }
    if (lc == 'e') {
        int ae;
        if (v > 0.0) {
            e10 = gen_digits(v, prec + 1, dig);
        } else {
            for (i = 0; i <= prec; ++i) {
                dig[i] = '0';
            }
            e10 = 0;
        }
        body[bl++] = dig[0];
        if (prec > 0 || sp.alt) {
            body[bl++] = '.';
        }
        for (i = 1; i <= prec; ++i) {
            body[bl++] = dig[i];
        }
        if (strip) {
            while (bl > 1 && body[bl - 1] == '0') {
                --bl;
            }
            if (body[bl - 1] == '.') {
                --bl;
            }
        }
        body[bl++] = upper ? 'E' : 'e';
        body[bl++] = (e10 < 0) ? '-' : '+';
        ae = (e10 < 0) ? -e10 : e10;
        if (ae >= 100) {
            body[bl++] = (char)('0' + ae / 100);
        }
        body[bl++] = (char)('0' + (ae / 10) % 10);
        body[bl++] = (char)('0' + ae % 10);
    } else {
        /* fixed: digits from 10^e10 down to 10^-prec */
        int n;
        int first; /* decimal exponent of dig[0] */
        if (v > 0.0 && v >= 1e-300) {
            e10 = gen_digits(v, 17, dig); /* position of the leading digit */
            n = e10 + 1 + prec;
            if (n > FBUF - 10) {
                n = FBUF - 10;
            }
            if (n >= 1) {
                first = gen_digits(v, n, dig);
                if (first > e10) { /* rounding carried into a new leading digit */
                    ++n;
                    dig[n - 1] = '0';
                }
            } else {
                /* below half a unit of the last place: zero, else one unit */
                first = -prec;
                n = 1;
                dig[0] = (scale10(v, prec) > 0.5) ? '1' : '0'; /* a tie goes to even 0 */
            }
        } else {
            first = 0;
            n = 1;
            dig[0] = '0';
        }
        /* integer part */
        if (first < 0) {
            body[bl++] = '0';
        } else {
            for (i = 0; i <= first && bl < FBUF - 2; ++i) {
                body[bl++] = (i < n) ? dig[i] : '0';
            }
        }
        if (prec > 0 || sp.alt) {
            body[bl++] = '.';
        }
        for (i = 1; i <= prec && bl < FBUF - 1; ++i) {
            const int idx = first + i; /* digit for 10^-i */
            body[bl++] = (idx >= 0 && idx < n) ? dig[idx] : '0';
        }
        if (strip && prec > 0) {
            while (body[bl - 1] == '0') {
                --bl;
            }
            if (body[bl - 1] == '.') {
                --bl;
            }
        }
    }
    emit(o, &sp, sign, body, bl, 0);
}

int vsnprintf(char *buf, size_t size, const char *fmt, va_list ap)
{
    out_t o;
    o.buf = buf;
    o.size = size;
    o.len = 0U;
    while (*fmt != '\0') {
        spec_t sp = {0, 0, 0, 0, 0, 0, -1};
        int len = 0; /* -2 hh, -1 h, 1 l, 2 ll, 3 size_t/ptrdiff_t, 4 intmax */
        char c = *fmt++;
        if (c != '%') {
            put(&o, c);
            continue;
        }
        for (;; ++fmt) {
            if (*fmt == '-') {
                sp.left = 1;
            } else if (*fmt == '+') {
                sp.plus = 1;
            } else if (*fmt == ' ') {
                sp.space = 1;
            } else if (*fmt == '#') {
                sp.alt = 1;
            } else if (*fmt == '0') {
                sp.zero = 1;
            } else {
                break;
            }
        }
        if (*fmt == '*') {
            sp.width = va_arg(ap, int);
            if (sp.width < 0) {
                sp.left = 1;
                sp.width = -sp.width;
            }
            ++fmt;
        } else {
            while (*fmt >= '0' && *fmt <= '9') {
                sp.width = sp.width * 10 + (*fmt++ - '0');
            }
        }
        if (*fmt == '.') {
            ++fmt;
            sp.prec = 0;
            if (*fmt == '*') {
                sp.prec = va_arg(ap, int);
                if (sp.prec < 0) {
                    sp.prec = -1;
                }
                ++fmt;
            } else {
                while (*fmt >= '0' && *fmt <= '9') {
                    sp.prec = sp.prec * 10 + (*fmt++ - '0');
                }
            }
        }
        if (sp.left) {
            sp.zero = 0;
        }
        for (;; ++fmt) {
            if (*fmt == 'h') {
                len = (len == -1) ? -2 : -1;
            } else if (*fmt == 'l') {
                len = (len == 1) ? 2 : 1;
            } else if (*fmt == 'z' || *fmt == 't') {
                len = 3;
            } else if (*fmt == 'j') {
                len = 4;
            } else if (*fmt == 'L') {
                len = 5;
            } else {
                break;
            }
        }
        c = *fmt;
        if (c == '\0') {
            break;
        }
        ++fmt;
        switch (c) {
        case 'd':
        case 'i': {
            long long v;
            if (len == 2 || len == 4) {
                v = va_arg(ap, long long);
            } else if (len == 1) {
                v = va_arg(ap, long);
            } else if (len == 3) {
                v = va_arg(ap, ptrdiff_t);
            } else {
                v = va_arg(ap, int);
                if (len == -1) {
                    v = (short)v;
                } else if (len == -2) {
                    v = (signed char)v;
                }
            }
            fmt_uint(&o, sp, (v < 0) ? 0ULL - (unsigned long long)v : (unsigned long long)v,
                     10U, 0, (v < 0) ? "-" : (sp.plus ? "+" : (sp.space ? " " : "")));
            break;
        }
        case 'u':
        case 'o':
        case 'x':
        case 'X': {
            unsigned long long v;
            if (len == 2 || len == 4) {
                v = va_arg(ap, unsigned long long);
            } else if (len == 1) {
                v = va_arg(ap, unsigned long);
            } else if (len == 3) {
                v = va_arg(ap, size_t);
            } else {
                v = va_arg(ap, unsigned);
                if (len == -1) {
                    v = (unsigned short)v;
                } else if (len == -2) {
                    v = (unsigned char)v;
                }
            }
            fmt_uint(&o, sp, v, (c == 'u') ? 10U : ((c == 'o') ? 8U : 16U), c == 'X', "");
            break;
        }
        case 'p': {
            const uintptr_t v = (uintptr_t)va_arg(ap, void *);
            sp.alt = 1;
            fmt_uint(&o, sp, (unsigned long long)v, 16U, 0, "");
            break;
        }
        case 'c': {
            const char ch = (char)va_arg(ap, int);
            sp.zero = 0;
            emit(&o, &sp, "", &ch, 1, 0);
            break;
        }
        case 's': {
            const char *s = va_arg(ap, const char *);
            int n = 0;
            if (s == NULL) {
                s = "(null)";
            }
            while (s[n] != '\0' && (sp.prec < 0 || n < sp.prec)) {
                ++n;
            }
            sp.zero = 0;
            emit(&o, &sp, "", s, n, 0);
            break;
        }
        case 'e':
        case 'E':
        case 'f':
        case 'F':
        case 'g':
        case 'G': {
            const double v = (len == 5) ? (double)va_arg(ap, long double) : va_arg(ap, double);
            fmt_float(&o, sp, v, c);
            break;
        }
        case 'n':
            *va_arg(ap, int *) = (int)o.len;
            break;
        default:
            put(&o, c);
            break;
        }
    }
    if (o.size > 0U) {
        o.buf[(o.len < o.size) ? o.len : o.size - 1U] = '\0';
    }
    return (int)o.len;
}

int snprintf(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(buf, size, fmt, ap);
    va_end(ap);
    return n;
}

int vsprintf(char *buf, const char *fmt, va_list ap) { return vsnprintf(buf, (size_t)-1 / 2U, fmt, ap); }

int sprintf(char *buf, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsprintf(buf, fmt, ap);
    va_end(ap);
    return n;
}
