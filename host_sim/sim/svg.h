/* host_sim: a small SVG line-plot writer (no plotting dependency).
 *
 * A plot is a column of panels sharing one x axis; each panel holds line series drawn as
 * polylines, with "nice" axis ticks, a grid, a legend and labels. Series values that are not
 * finite break the line, as does a jump larger than series.break_jump (e.g. a yaw angle
 * wrapping from +180 to -180 degrees). Long series are thinned to about
 * IMUQ_SVG_MAX_POINTS points (every k-th sample) so that the file stays small. Text is XML-escaped. Host code (stdio). */
#ifndef IMUQ_HOST_SVG_H
#define IMUQ_HOST_SVG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define IMUQ_SVG_MAX_POINTS 2000U

typedef struct imuq_svg_series {
    const char *label;  /* legend text */
    const char *color;  /* SVG colour, e.g. "#1f77b4" */
    const double *x;    /* n values (shared x axis) */
    const double *y;    /* n values */
    size_t n;
    bool dashed;        /* dashed line (e.g. the truth) */
    double break_jump;  /* > 0: start a new line where |y[i] - y[i-1]| exceeds it */
} imuq_svg_series_t;

typedef struct imuq_svg_panel {
    const char *y_label;             /* e.g. "roll (deg)" */
    const imuq_svg_series_t *series; /* nseries entries */
    size_t nseries;
    double y_min; /* y_min >= y_max: range from the data */
    double y_max;
} imuq_svg_panel_t;

typedef struct imuq_svg_plot {
    const char *title;
    const char *x_label;
    const imuq_svg_panel_t *panels;
    size_t npanels;
    int width;        /* px, >= 200 */
    int panel_height; /* px, >= 80 */
} imuq_svg_plot_t;

/* Writes the whole SVG document to out. Returns 0, or -1 when the plot is empty, a size is
 * too small or the write failed. */
int imuq_svg_write(FILE *out, const imuq_svg_plot_t *plot);

/* Same, to a file. Returns 0 or -1 (err holds the reason). */
int imuq_svg_write_file(const char *path, const imuq_svg_plot_t *plot, char *err,
                        size_t err_len);

/* "Nice" tick step for a range: 1, 2 or 5 times a power of ten, giving about `target`
 * ticks. Returns 1 for an empty or invalid range. */
double imuq_svg_nice_step(double range, int target);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_SVG_H */
