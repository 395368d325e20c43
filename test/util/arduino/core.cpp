/* The minimal Arduino core behind test/util/arduino/Arduino.h (test support): time is
 * simulated (delay() advances it by its argument plus 1 ms of work per loop), and main() runs
 * setup() and then loop() ARDUINO_TEST_LOOPS times. Serial goes, on ARM, through semihosting
 * (test/target/target_io.c), which also ends the run; on AVR (the Uno's ATmega328P under
 * qemu-system-avr) through USART0, and the run ends in a sleep after an "end" line, since
 * QEMU's AVR boards have no exit device. Output is checked by test/scripts/arduino_sketches.sh. */
#include <Arduino.h>

#if defined(__AVR__)
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
static void out_init(void)
{
    UBRR0 = 16u; /* 115200 baud at 16 MHz (U2X0 = 1) */
    UCSR0A = (uint8_t)(1u << U2X0);
    UCSR0B = (uint8_t)(1u << TXEN0);
}
static void out_putc(char c)
{
    while ((UCSR0A & (1u << UDRE0)) == 0u) {
    }
    UDR0 = (uint8_t)c;
}
static void out_end(void)
{
    const char *s = "end\r\n";
    while (*s != '\0') {
        out_putc(*s++);
    }
    cli();
    for (;;) {
        sleep_mode();
    }
}
#else
extern "C" {
#include "target_io.h"
}
static void out_init(void) {}
static void out_putc(char c) { imuq_target_putc(c); }
static void out_end(void)
{
    imuq_target_flush();
    imuq_target_exit(0);
}
#endif

#ifndef ARDUINO_TEST_LOOPS
#define ARDUINO_TEST_LOOPS 300
#endif

static unsigned long g_now_us = 1000u;

unsigned long micros(void) { return g_now_us; }
unsigned long millis(void) { return g_now_us / 1000u; }
void delay(unsigned long ms) { g_now_us += ms * 1000u; }

HardwareSerial Serial;

void HardwareSerial::begin(unsigned long baud) { (void)baud; }

size_t Print::write(uint8_t c)
{
    out_putc((char)c);
    return 1;
}

size_t Print::print(const char s[])
{
    size_t n = 0;
    while (s[n] != '\0') {
        write((uint8_t)s[n]);
        ++n;
    }
    return n;
}

size_t Print::print(char c) { return write((uint8_t)c); }

size_t Print::print(unsigned long v, int base)
{
    char buf[33];
    int i = 0;
    const unsigned long b = (base < 2) ? 10u : (unsigned long)base;
    do {
        const unsigned long d = v % b;
        buf[i++] = (char)(d < 10u ? '0' + (char)d : 'A' + (char)(d - 10u));
        v /= b;
    } while (v != 0u);
    size_t n = (size_t)i;
    while (i > 0) {
        write((uint8_t)buf[--i]);
    }
    return n;
}

size_t Print::print(long v, int base)
{
    if (v < 0 && base == DEC) {
        write('-');
        return 1u + print(0ul - (unsigned long)v, base);
    }
    return print((unsigned long)v, base);
}

size_t Print::print(unsigned char v, int base) { return print((unsigned long)v, base); }
size_t Print::print(int v, int base) { return print((long)v, base); }
size_t Print::print(unsigned int v, int base) { return print((unsigned long)v, base); }

/* As the official cores: "nan", "inf", "ovf" for what does not fit, else rounded digits. */
size_t Print::print(double v, int digits)
{
    if (v != v) return print("nan");
    if (v > 4294967040.0 || v < -4294967040.0) return print("ovf");
    size_t n = 0;
    if (v < 0.0) {
        n += write('-');
        v = -v;
    }
    double rounding = 0.5;
    for (int i = 0; i < digits; ++i) rounding /= 10.0;
    v += rounding;
    const unsigned long ip = (unsigned long)v;
    n += print(ip);
    double rest = v - (double)ip;
    if (digits > 0) n += write('.');
    while (digits-- > 0) {
        rest *= 10.0;
        const unsigned d = (unsigned)rest;
        n += write((uint8_t)('0' + d));
        rest -= d;
    }
    return n;
}

size_t Print::println(void) { return print("\r\n"); }
size_t Print::println(const char s[]) { return print(s) + println(); }
size_t Print::println(char c) { return print(c) + println(); }
size_t Print::println(int v, int base) { return print(v, base) + println(); }
size_t Print::println(unsigned int v, int base) { return print(v, base) + println(); }
size_t Print::println(long v, int base) { return print(v, base) + println(); }
size_t Print::println(unsigned long v, int base) { return print(v, base) + println(); }
size_t Print::println(double v, int digits) { return print(v, digits) + println(); }

int main(void)
{
    out_init();
    setup();
    g_now_us += 1000u; /* setup's own time */
    for (int i = 0; i < ARDUINO_TEST_LOOPS; ++i) {
        loop();
        g_now_us += 1000u; /* the loop's own work */
    }
    out_end();
    return 0;
}
