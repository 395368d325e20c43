/* host_sim: the orientation viewer, one self-contained HTML file (host code; allocates).
 *
 * imuq-sim --html and imuq-replay --html write it: a 3-D body showing the estimate (the truth
 * as a ghost when known), a time slider with play/pause and speed, roll/pitch/yaw and error-
 * angle plots and the filter flags as a timeline. The page is the template
 * host_sim/sim/viewer.html (compiled in by host_sim/tools/embed_text.sh) with the run's data
 * in place of its IMUQ_DATA line; it loads nothing from anywhere. */
#ifndef IMUQ_HOST_VIEWER_H
#define IMUQ_HOST_VIEWER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A flags bit the viewer adds to a filter's flags word: a sensor channel clipped at its
 * full scale in this sample (the simulator's scenario knows; replays do not). */
#define IMUQ_VIEWER_FLAG_CLIPPED ((uint32_t)1u << 31)

/* Points the page keeps by default: longer runs are decimated (every k-th sample, flags
 * OR-ed over the k samples), which keeps a 20 s run well below 5 MB. */
#define IMUQ_VIEWER_DEFAULT_POINTS 20000U

typedef struct imuq_viewer_sample {
    double t_s;        /* sample time, s */
    double est_q[4];   /* estimate (w, x, y, z), sensor -> earth */
    double truth_q[4]; /* truth, or NaN in [0] when unknown */
    uint32_t flags;    /* the filter's flags word (| IMUQ_VIEWER_FLAG_CLIPPED) */
} imuq_viewer_sample_t;

typedef struct imuq_viewer_input {
    const char *title;  /* one line: what ran on what input */
    const char *filter; /* adapter name ("robust", "madgwick-fixed", ...): names the flag bits */
    const char *earth;  /* "enu", "ned" or "nwu" */
    size_t n;           /* samples */
    void (*get)(const void *ctx, size_t i, imuq_viewer_sample_t *out); /* sample i of n */
    const void *ctx;
    size_t max_points;  /* 0: IMUQ_VIEWER_DEFAULT_POINTS */
} imuq_viewer_input_t;

/* Writes the page to path (through a temporary file renamed when complete). Returns 0, or -1
 * with a message in err (bad input, I/O error). */
int imuq_viewer_write_html(const char *path, const imuq_viewer_input_t *in, char *err,
                           size_t err_len);

#ifdef __cplusplus
}
#endif

#endif /* IMUQ_HOST_VIEWER_H */
