/* <errno.h> of the freestanding RV32 test images. */
#ifndef IMUQ_SHIM_ERRNO_H
#define IMUQ_SHIM_ERRNO_H
extern int errno;
#define EDOM 33
#define ERANGE 34
#define EINVAL 22
#endif
