/* RV32 startup for the QEMU virt test and benchmark images (-bios none: the hart starts at
 * 0x80000000 in M-mode). Sets gp and sp, installs a trap handler that exits through
 * semihosting with 0xF0 + mcause (so a fault reads as a failure, not a hang), enables the
 * FPU first when the build has one (mstatus.FS), zeroes .bss, runs main and exits with its
 * return value. */
    .section .text.start, "ax"
    .globl _start
_start:
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    la sp, __stack_top
    la t0, imuq_rv_trap
    csrw mtvec, t0
#if defined(__riscv_flen)
    li t0, 0x2000
    csrs mstatus, t0
    fscsr x0
#endif
    la t0, __bss_start
    la t1, __bss_end
1:  bgeu t0, t1, 2f
    sw zero, 0(t0)
    addi t0, t0, 4
    j 1b
2:  li a0, 0
    li a1, 0
    call main
    call imuq_target_exit

    .balign 4
imuq_rv_trap:
    csrr a0, mcause
    andi a0, a0, 0x0f
    addi a0, a0, 0xf0
    la sp, __stack_top
    call imuq_target_exit
