/* Internal: memcpy for hosted and freestanding builds (a freestanding RV32 toolchain has no
 * <string.h>; the builtin compiles to inline moves or a memcpy call the final link provides).
 * Used only to read the bits of a float into an integer, never to put bytes on the wire.
 * A statement, not a value: memcpy's result (dst) is discarded explicitly (MISRA 17.7). */
#ifndef IMUQ_INTERNAL_MEM_H
#define IMUQ_INTERNAL_MEM_H

#if __STDC_HOSTED__
#include <string.h>
#define IMUQ_MEMCPY(dst, src, n) ((void)memcpy((dst), (src), (n)))
#else
#define IMUQ_MEMCPY(dst, src, n) ((void)__builtin_memcpy((dst), (src), (n)))
#endif

#endif /* IMUQ_INTERNAL_MEM_H */
