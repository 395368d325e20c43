/* main.c -- imuq example firmware for the Netduino Plus 2 (STM32F405, Cortex-M4F at 168 MHz).
 *
 * A timer ticks at the IMU's sample rate; at each tick the next sample of a recording in flash
 * (recording.c, what an IMU driver would deliver) goes through imuq's robust filter, and every
 * PRINT_EVERY-th estimate is printed on USART1 (115200 8N1):
 *
 *     q <sample> <w> <x> <y> <z> <yaw> <pitch> <roll>
 *
 * the unit quaternion sensor -> earth (ENU) with 7 decimals, then Euler ZYX angles in degrees.
 * No printf and no heap: besides imuq the image takes only atan2f, sinf, cosf (libm) and
 * memcpy/memset from newlib, and no double-precision helper (`make example-firmware` checks).
 *
 * Build and run under QEMU: `make example-firmware` at the top of the repository (see
 * examples/firmware/README.md). EXAMPLE_QEMU_EXIT ends the program through semihosting so
 * that QEMU exits; leave it undefined on the board. */
#include <stdint.h>

#include "imuq/robust_f32.h"
#include "recording.h"

#define PRINT_EVERY 5u

#define SYSCLK_HZ 168000000u
#define APB2_HZ (SYSCLK_HZ / 2u)
#define UART_BAUD 115200u

/* ---- registers (STM32F405 reference manual RM0090, Cortex-M4 generic user guide) ---------- */
#define REG(addr) (*(volatile uint32_t *)(addr))
#define RCC_APB2ENR REG(0x40023844u)
#define RCC_APB2ENR_USART1EN (1u << 4)
#define USART1_SR REG(0x40011000u)
#define USART1_DR REG(0x40011004u)
#define USART1_BRR REG(0x40011008u)
#define USART1_CR1 REG(0x4001100Cu)
#define USART_SR_TXE (1u << 7)
#define USART_CR1_UE (1u << 13)
#define USART_CR1_TE (1u << 3)
#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)
#define SYST_CSR_ENABLE_TICKINT_CPUCLK 0x7u

void systick_handler(void);
void example_halt(uint32_t code);

/* Incremented by the SysTick interrupt: the "data ready" event of a real IMU. */
static volatile uint32_t ticks;

void systick_handler(void)
{
    ticks = ticks + 1u;
}

static void uart_init(void)
{
    RCC_APB2ENR |= RCC_APB2ENR_USART1EN;
    USART1_BRR = (APB2_HZ + UART_BAUD / 2u) / UART_BAUD; /* 16x oversampling */
    USART1_CR1 = USART_CR1_UE | USART_CR1_TE;
}

static void uart_putc(char c)
{
    while ((USART1_SR & USART_SR_TXE) == 0u) {
    }
    USART1_DR = (uint32_t)(unsigned char)c;
}

static void uart_puts(const char *s)
{
    while (*s != '\0') {
        uart_putc(*s++);
    }
}

static void uart_put_uint(uint32_t v)
{
    char buf[10];
    unsigned n = 0u;
    do {
        buf[n++] = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    while (n > 0u) {
        uart_putc(buf[--n]);
    }
}

/* v with `decimals` decimals (scale = 10^decimals), rounded; |v| * scale must stay below 2^31. */
static void uart_put_fixed(float v, uint32_t scale, unsigned decimals)
{
    float a = (v < 0.0f) ? -v : v;
    uint32_t n = (uint32_t)(a * (float)scale + 0.5f);
    uint32_t frac = n % scale;
    uint32_t div = scale / 10u;
    unsigned i;
    uart_putc(' ');
    if (v < 0.0f && n != 0u) {
        uart_putc('-');
    }
    uart_put_uint(n / scale);
    uart_putc('.');
    for (i = 0u; i < decimals; ++i) { /* leading zeros of the fraction included */
        uart_putc((char)('0' + (char)((frac / div) % 10u)));
        div = (div > 1u) ? div / 10u : 1u;
    }
}

void example_halt(uint32_t code)
{
#ifdef EXAMPLE_QEMU_EXIT
    /* Semihosting SYS_EXIT_EXTENDED: QEMU exits with `code` as its status. */
    uint32_t block[2] = {0x20026u, code};
    register uint32_t r0 __asm__("r0") = 0x20u;
    register uint32_t *r1 __asm__("r1") = block;
    __asm__ volatile("bkpt 0xab" : : "r"(r0), "r"(r1) : "memory");
#else
    (void)code;
#endif
    for (;;) {
        __asm__ volatile("wfi");
    }
}

static imuq_vec3_f32_t vec3(const float v[3])
{
    imuq_vec3_f32_t r;
    r.x = v[0];
    r.y = v[1];
    r.z = v[2];
    return r;
}

#define RAD_TO_DEG 57.2957795f

int main(void)
{
    imuq_robust_f32_t filter; /* the caller owns the state: here, main's stack */
    const float dt_s = 1.0f / EXAMPLE_SAMPLE_RATE_HZ;
    uint32_t k;
    uint32_t seen;

    uart_init();
    uart_puts("imuq example firmware: robust filter, ");
    uart_put_uint(EXAMPLE_RECORDING_LEN);
    uart_puts(" samples at " EXAMPLE_SAMPLE_RATE_TEXT " Hz\r\n");
    if (imuq_robust_init_f32(&filter, &imuq_robust_default_params_f32) != IMUQ_OK) {
        uart_puts("error: filter init\r\n");
        return 1;
    }

    /* SysTick from the 168 MHz core clock, one interrupt per sample period. */
    SYST_RVR = SYSCLK_HZ / 1000000u * EXAMPLE_SAMPLE_PERIOD_US - 1u;
    SYST_CVR = 0u;
    SYST_CSR = SYST_CSR_ENABLE_TICKINT_CPUCLK;

    seen = ticks;
    for (k = 0u; k < EXAMPLE_RECORDING_LEN; ++k) {
        const example_sample_t *s = &example_recording[k];
        imuq_status_t st;
        while (ticks == seen) { /* sleep until the next sample is due */
            __asm__ volatile("wfi");
        }
        seen = ticks;

        st = imuq_robust_update_marg_f32(&filter, vec3(s->gyr_rad_s), vec3(s->acc_m_s2),
                                         vec3(s->mag_ut), dt_s);
        if (st < 0) { /* a rejected sample leaves the state unchanged: report and go on */
            uart_puts("sample ");
            uart_put_uint(k);
            uart_puts(" rejected: ");
            uart_puts(imuq_status_str(st));
            uart_puts("\r\n");
        }
        if (k % PRINT_EVERY == 0u || k + 1u == EXAMPLE_RECORDING_LEN) {
            const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&filter);
            imuq_euler_f32_t e;
            (void)imuq_robust_get_euler_f32(&filter, &e);
            uart_puts("q ");
            uart_put_uint(k);
            uart_put_fixed(q.w, 10000000u, 7u);
            uart_put_fixed(q.x, 10000000u, 7u);
            uart_put_fixed(q.y, 10000000u, 7u);
            uart_put_fixed(q.z, 10000000u, 7u);
            uart_put_fixed(e.yaw * RAD_TO_DEG, 100u, 2u);
            uart_put_fixed(e.pitch * RAD_TO_DEG, 100u, 2u);
            uart_put_fixed(e.roll * RAD_TO_DEG, 100u, 2u);
            uart_puts("\r\n");
        }
    }
    SYST_CSR = 0u;
    uart_puts("done\r\n");
    return 0;
}
