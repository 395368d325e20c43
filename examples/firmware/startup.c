/* startup.c -- vector table and reset handler for the STM32F405 (Cortex-M4F). No C library
 * start-up code is used: the reset handler does its work and calls main(). */
#include <stdint.h>

extern uint32_t _stack_top, _data_start, _data_end, _data_load, _bss_start, _bss_end;

int main(void);
void reset_handler(void);
void fault_handler(void);
void systick_handler(void);     /* main.c */
void example_halt(uint32_t code); /* main.c */

/* The first 16 entries (the core's exceptions); the STM32's peripheral interrupts, which this
 * example does not enable, would follow. */
__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&_stack_top,
    reset_handler,
    fault_handler, /* NMI */
    fault_handler, /* HardFault */
    fault_handler, /* MemManage */
    fault_handler, /* BusFault */
    fault_handler, /* UsageFault */
    0, 0, 0, 0,
    fault_handler, /* SVCall */
    fault_handler, /* DebugMon */
    0,
    fault_handler, /* PendSV */
    systick_handler,
};

void reset_handler(void)
{
    uint32_t *dst;
    const uint32_t *src;
    /* Full access to the FPU (CP10, CP11) before any floating-point instruction. */
    *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    for (src = &_data_load, dst = &_data_start; dst < &_data_end;) {
        *dst++ = *src++;
    }
    for (dst = &_bss_start; dst < &_bss_end;) {
        *dst++ = 0u;
    }
    example_halt((uint32_t)main());
}

/* Any fault stops here (under QEMU: exits with status 0xF0; on the board: a debugger shows
 * the stacked PC). */
void fault_handler(void)
{
    example_halt(0xF0u);
}
