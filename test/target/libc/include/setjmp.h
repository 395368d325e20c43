/* <setjmp.h> of the freestanding RV32 test images (test/target/libc/setjmp.S): saves ra, sp
 * and s0-s11 (integer ABI only: the images are built without the F extension). */
#ifndef IMUQ_SHIM_SETJMP_H
#define IMUQ_SHIM_SETJMP_H

#if defined(__riscv_flen)
#error "setjmp shim: floating-point registers are not saved"
#endif

typedef unsigned long jmp_buf[14];

int setjmp(jmp_buf env) __attribute__((returns_twice));
void longjmp(jmp_buf env, int val) __attribute__((noreturn));

#endif /* IMUQ_SHIM_SETJMP_H */
