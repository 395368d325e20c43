/* Cortex-M startup for the QEMU test and benchmark images (test support, not library code).
 *
 * A 16-entry vector table placed at address 0 (link with -Wl,--section-start=.vectors=0 and
 * -Wl,--undefined=imuq_target_vectors). The reset handler enables the FPU when the build has
 * one, copies .data when its load and run addresses differ (a flash-based board such as the
 * micro:bit), and hands over to newlib's _start, which zeroes .bss, sets up semihosting,
 * runs main and calls exit. Every fault exits through semihosting SYS_EXIT_EXTENDED with
 * code 0xF0 + vector number, so a fault reads as a failure and not as a hang. */
#include <stdint.h>

#include "target_io.h"

#ifndef IMUQ_TARGET_STACK_TOP
#define IMUQ_TARGET_STACK_TOP 0x20004000u
#endif

extern void _start(void) __attribute__((noreturn));

/* From cm_sections.ld: the load address of .data and its run range. */
extern uint32_t __data_load__[];
extern uint32_t __data_start__[];
extern uint32_t __data_end__[];

void imuq_target_reset(void) __attribute__((noreturn));
void imuq_target_fault(void) __attribute__((noreturn));

void imuq_target_reset(void)
{
#if defined(__ARM_FP)
    /* CPACR: full access to CP10 and CP11. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm volatile("dsb\n\tisb" ::: "memory");
#endif
    const uint32_t *src = &__data_load__[0];
    uint32_t *dst = &__data_start__[0];
    if (src != dst) {
        while (dst < &__data_end__[0]) {
            *dst++ = *src++;
        }
    }
    _start();
}

/* The active vector number is in the low 9 bits of IPSR. */
void imuq_target_fault(void)
{
    uint32_t ipsr;
    __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
    imuq_target_exit((int)(0xF0u + (ipsr & 0x0Fu)));
}

typedef void (*imuq_vector_fn)(void);

__attribute__((section(".vectors"), used)) const imuq_vector_fn imuq_target_vectors[16] = {
    (imuq_vector_fn)IMUQ_TARGET_STACK_TOP, /* initial SP */
    imuq_target_reset,                     /* 1 reset */
    imuq_target_fault,                     /* 2 NMI */
    imuq_target_fault,                     /* 3 HardFault */
    imuq_target_fault,                     /* 4 MemManage */
    imuq_target_fault,                     /* 5 BusFault */
    imuq_target_fault,                     /* 6 UsageFault */
    imuq_target_fault,                     /* 7 reserved */
    imuq_target_fault,                     /* 8 reserved */
    imuq_target_fault,                     /* 9 reserved */
    imuq_target_fault,                     /* 10 reserved */
    imuq_target_fault,                     /* 11 SVCall */
    imuq_target_fault,                     /* 12 debug monitor */
    imuq_target_fault,                     /* 13 reserved */
    imuq_target_fault,                     /* 14 PendSV */
    imuq_target_fault,                     /* 15 SysTick */
};
