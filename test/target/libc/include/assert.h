/* <assert.h> of the freestanding RV32 test images. */
#ifndef IMUQ_SHIM_ASSERT_H
#define IMUQ_SHIM_ASSERT_H
void imuq_shim_assert_fail(const char *expr, const char *file, int line) __attribute__((noreturn));
#endif
#undef assert
#ifdef NDEBUG
#define assert(e) ((void)0)
#else
#define assert(e) ((e) ? (void)0 : imuq_shim_assert_fail(#e, __FILE__, __LINE__))
#endif
