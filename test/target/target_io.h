/* Output and exit for the QEMU test and benchmark images, over semihosting (test support).
 *
 * imuq_target_putc buffers one line and writes it with SYS_WRITE0 at each '\n' (or when the
 * buffer is full); imuq_target_exit flushes and ends the emulation with SYS_EXIT_EXTENDED,
 * whose code becomes QEMU's exit status. Both work on Cortex-M (bkpt 0xab) and RISC-V (the
 * slli/ebreak/srai sequence). */
#ifndef IMUQ_TARGET_IO_H
#define IMUQ_TARGET_IO_H

void imuq_target_putc(char c);
void imuq_target_puts(const char *s);
void imuq_target_flush(void);
void imuq_target_exit(int code) __attribute__((noreturn));

/* Whole-file read and write on the host through semihosting (path relative to QEMU's
 * working directory). Return 0 on success (read: exactly n bytes), -1 otherwise. */
int imuq_target_file_read(const char *path, void *buf, unsigned n);
int imuq_target_file_write(const char *path, const void *buf, unsigned n);

#endif /* IMUQ_TARGET_IO_H */
