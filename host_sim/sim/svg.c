/* host_sim: a small SVG line-plot writer. */
#define _POSIX_C_SOURCE 200809L // NOLINT(bugprone-reserved-identifier,cert-dcl37-c,cert-dcl51-cpp): POSIX feature test macro

#include <errno.h>
#include <math.h>
#include <string.h>

#include "sim/svg.h"

#define MARGIN_LEFT 70.0
#define MARGIN_RIGHT 20.0
#define MARGIN_TOP 40.0
#define MARGIN_BOTTOM 45.0
#define PANEL_GAP 18.0

double imuq_svg_nice_step(double range, int target)
{
    double raw;
    double mag;
    double norm;
    if (!(range > 0.0) || !isfinite(range) || target < 1) {
        return 1.0;
    }
    raw = range / (double)target;
    mag = pow(10.0, floor(log10(raw)));
    norm = raw / mag;
    if (norm < 1.5) {
        return mag;
    }
    if (norm < 3.5) {
        return 2.0 * mag;
    }
    if (norm < 7.5) {
        return 5.0 * mag;
    }
    return 10.0 * mag;
}

static void put_escaped(FILE *out, const char *s)
{
    for (; s != NULL && *s != '\0'; ++s) {
        switch (*s) {
        case '&':
            (void)fputs("&amp;", out);
            break;
        case '<':
            (void)fputs("&lt;", out);
            break;
        case '>':
            (void)fputs("&gt;", out);
            break;
        case '"':
            (void)fputs("&quot;", out);
            break;
        default:
            (void)fputc(*s, out);
            break;
        }
    }
}

/* Formats a tick value without trailing noise ("-0" becomes "0"). */
static void put_tick_label(FILE *out, double v, double step)
{
    int decimals = 0;
    if (fabs(v) < step * 1e-6) {
        v = 0.0;
    }
    while (decimals < 6 && fabs(step * pow(10.0, decimals) - floor(step * pow(10.0, decimals) + 0.5)) > 1e-6) {
        ++decimals;
    }
    (void)fprintf(out, "%.*f", decimals, v);
}

typedef struct frame_box {
    double x0, x1, y0, y1; /* pixel box: x0 left, y0 top */
    double xmin, xmax, ymin, ymax;
} frame_box_t;

static double px_x(const frame_box_t *b, double x)
{
    return b->x0 + (x - b->xmin) / (b->xmax - b->xmin) * (b->x1 - b->x0);
}

static double px_y(const frame_box_t *b, double y)
{
    double v = b->y1 - (y - b->ymin) / (b->ymax - b->ymin) * (b->y1 - b->y0);
    /* keep out-of-range values on the frame edge */
    if (v < b->y0) {
        v = b->y0;
    }
    if (v > b->y1) {
        v = b->y1;
    }
    return v;
}

static void data_range(const imuq_svg_panel_t *p, bool want_x, double *lo, double *hi)
{
    size_t s;
    size_t i;
    *lo = HUGE_VAL;
    *hi = -HUGE_VAL;
    for (s = 0U; s < p->nseries; ++s) {
        const double *v = want_x ? p->series[s].x : p->series[s].y;
        for (i = 0U; v != NULL && i < p->series[s].n; ++i) {
            if (isfinite(v[i]) && isfinite(p->series[s].x[i])) {
                *lo = (v[i] < *lo) ? v[i] : *lo;
                *hi = (v[i] > *hi) ? v[i] : *hi;
            }
        }
    }
    if (!(*lo <= *hi)) {
        *lo = 0.0;
        *hi = 1.0;
    }
    if (*hi - *lo < 1e-12) {
        *lo -= 1.0;
        *hi += 1.0;
    }
}

static void begin_line(FILE *out, const imuq_svg_series_t *s)
{
    (void)fprintf(out, "<polyline fill=\"none\" stroke=\"");
    put_escaped(out, (s->color != NULL) ? s->color : "#000");
    (void)fprintf(out, "\" stroke-width=\"1.4\"%s points=\"",
            s->dashed ? " stroke-dasharray=\"5,3\"" : "");
}

static void draw_series(FILE *out, const frame_box_t *b, const imuq_svg_series_t *s)
{
    size_t stride = 1U;
    size_t i;
    bool open = false;
    bool broken = false;
    bool have_prev = false;
    double prev_y = 0.0;
    if (s->x == NULL || s->y == NULL || s->n == 0U) {
        return;
    }
    if (s->n > IMUQ_SVG_MAX_POINTS) {
        stride = (s->n + IMUQ_SVG_MAX_POINTS - 1U) / IMUQ_SVG_MAX_POINTS;
    }
    for (i = 0U; i < s->n; ++i) {
        if (!isfinite(s->y[i]) || !isfinite(s->x[i])) {
            broken = true;
            have_prev = false;
            continue;
        }
        if (s->break_jump > 0.0 && have_prev && fabs(s->y[i] - prev_y) > s->break_jump) {
            broken = true;
        }
        prev_y = s->y[i];
        have_prev = true;
        /* every stride-th sample, the last one, and the first one after a break */
        if (!(i % stride == 0U || i + 1U == s->n || broken || !open)) {
            continue;
        }
        if (broken && open) {
            (void)fputs("\"/>\n", out);
            open = false;
        }
        broken = false;
        if (!open) {
            begin_line(out, s);
            open = true;
        } else {
            (void)fputc(' ', out);
        }
        (void)fprintf(out, "%.1f,%.1f", px_x(b, s->x[i]), px_y(b, s->y[i]));
    }
    if (open) {
        (void)fputs("\"/>\n", out);
    }
}

/* Grid lines and tick labels of one panel; x labels only on the last panel. */
static void draw_grid(FILE *out, const frame_box_t *b, double xstep, double ystep,
                      bool x_labels)
{
    long k;
    long k0 = (long)ceil(b->ymin / ystep - 1e-9);
    long k1 = (long)floor(b->ymax / ystep + 1e-9);
    for (k = k0; k <= k1; ++k) {
        double v = (double)k * ystep;
        double y = px_y(b, v);
        (void)fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n",
                      b->x0, y, b->x1, y);
        (void)fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">", b->x0 - 6.0, y + 4.0);
        put_tick_label(out, v, ystep);
        (void)fputs("</text>\n", out);
    }
    k0 = (long)ceil(b->xmin / xstep - 1e-9);
    k1 = (long)floor(b->xmax / xstep + 1e-9);
    for (k = k0; k <= k1; ++k) {
        double v = (double)k * xstep;
        double x = px_x(b, v);
        (void)fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#ddd\"/>\n",
                      x, b->y0, x, b->y1);
        if (x_labels) {
            (void)fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">", x,
                          b->y1 + 16.0);
            put_tick_label(out, v, xstep);
            (void)fputs("</text>\n", out);
        }
    }
}

/* Legend, top right inside the panel. */
static void draw_legend(FILE *out, const frame_box_t *b, const imuq_svg_panel_t *pan)
{
    size_t s;
    for (s = 0U; s < pan->nseries; ++s) {
        const imuq_svg_series_t *se = &pan->series[s];
        double lx = b->x1 - 150.0;
        double ly = b->y0 + 14.0 + 15.0 * (double)s;
        (void)fprintf(out, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"", lx,
                      ly - 4.0, lx + 24.0, ly - 4.0);
        put_escaped(out, (se->color != NULL) ? se->color : "#000");
        (void)fprintf(out, "\" stroke-width=\"2\"%s/>\n",
                      se->dashed ? " stroke-dasharray=\"5,3\"" : "");
        (void)fprintf(out, "<text x=\"%.1f\" y=\"%.1f\">", lx + 30.0, ly);
        put_escaped(out, se->label);
        (void)fputs("</text>\n", out);
    }
}

static void draw_panel(FILE *out, const imuq_svg_plot_t *plot, size_t p, double xmin,
                       double xmax, double xstep)
{
    const imuq_svg_panel_t *pan = &plot->panels[p];
    frame_box_t b;
    size_t s;
    b.x0 = MARGIN_LEFT;
    b.x1 = (double)plot->width - MARGIN_RIGHT;
    b.y0 = MARGIN_TOP + (double)p * ((double)plot->panel_height + PANEL_GAP);
    b.y1 = b.y0 + (double)plot->panel_height;
    b.xmin = xmin;
    b.xmax = xmax;
    if (pan->y_min < pan->y_max) {
        b.ymin = pan->y_min;
        b.ymax = pan->y_max;
    } else {
        double step;
        data_range(pan, false, &b.ymin, &b.ymax);
        step = imuq_svg_nice_step(b.ymax - b.ymin, 4);
        b.ymin = floor(b.ymin / step) * step;
        b.ymax = ceil(b.ymax / step) * step;
    }
    (void)fprintf(out, "<g>\n<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" "
                       "fill=\"#fafafa\" stroke=\"#888\"/>\n",
                  b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
    draw_grid(out, &b, xstep, imuq_svg_nice_step(b.ymax - b.ymin, 4), p + 1U == plot->npanels);
    (void)fprintf(out, "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" "
                       "text-anchor=\"middle\">",
                  16.0, (b.y0 + b.y1) / 2.0);
    put_escaped(out, pan->y_label);
    (void)fputs("</text>\n", out);
    for (s = 0U; s < pan->nseries; ++s) {
        draw_series(out, &b, &pan->series[s]);
    }
    draw_legend(out, &b, pan);
    (void)fputs("</g>\n", out);
}

int imuq_svg_write(FILE *out, const imuq_svg_plot_t *plot)
{
    double xmin = HUGE_VAL;
    double xmax = -HUGE_VAL;
    double height;
    size_t p;
    if (out == NULL || plot == NULL || plot->panels == NULL || plot->npanels == 0U ||
        plot->width < 200 || plot->panel_height < 80) {
        return -1;
    }
    for (p = 0U; p < plot->npanels; ++p) {
        double lo;
        double hi;
        data_range(&plot->panels[p], true, &lo, &hi);
        xmin = (lo < xmin) ? lo : xmin;
        xmax = (hi > xmax) ? hi : xmax;
    }
    height = MARGIN_TOP + MARGIN_BOTTOM + (double)plot->npanels * (double)plot->panel_height +
             (double)(plot->npanels - 1U) * PANEL_GAP;
    (void)fprintf(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    (void)fprintf(out,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%.0f\" "
                  "viewBox=\"0 0 %d %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n",
                  plot->width, height, plot->width, height);
    (void)fprintf(out, "<rect x=\"0\" y=\"0\" width=\"%d\" height=\"%.0f\" fill=\"#ffffff\"/>\n",
                  plot->width, height);
    (void)fprintf(out, "<text x=\"%.1f\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">",
                  (double)plot->width / 2.0);
    put_escaped(out, plot->title);
    (void)fputs("</text>\n", out);
    for (p = 0U; p < plot->npanels; ++p) {
        draw_panel(out, plot, p, xmin, xmax, imuq_svg_nice_step(xmax - xmin, 10));
    }
    (void)fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">",
                  (MARGIN_LEFT + (double)plot->width - MARGIN_RIGHT) / 2.0, height - 8.0);
    put_escaped(out, plot->x_label);
    (void)fputs("</text>\n</svg>\n", out);
    return ferror(out) ? -1 : 0;
}

int imuq_svg_write_file(const char *path, const imuq_svg_plot_t *plot, char *err,
                        size_t err_len)
{
    FILE *f = fopen(path, "w");
    int rc;
    if (f == NULL) {
        (void)snprintf(err, err_len, "%s: cannot create: %s", path, strerror(errno));
        return -1;
    }
    rc = imuq_svg_write(f, plot);
    if (fclose(f) != 0) {
        rc = -1;
    }
    if (rc != 0) {
        (void)snprintf(err, err_len, "%s: cannot write the plot", path);
    }
    return rc;
}
