/* A minimal Arduino.h for compiling imuq's example sketches without an Arduino core (test
 * support). It declares the part of the Arduino API the sketches use, with the signatures of
 * the official cores (ArduinoCore-API: Print, millis/micros/delay); core.cpp implements them
 * over semihosting with a simulated clock that delay() advances. */
#ifndef IMUQ_TEST_ARDUINO_H
#define IMUQ_TEST_ARDUINO_H

#include <stddef.h>
#include <stdint.h>

#define DEC 10
#define HEX 16

unsigned long millis(void);
unsigned long micros(void);
void delay(unsigned long ms);

class Print {
public:
    size_t write(uint8_t c);
    size_t print(const char s[]);
    size_t print(char c);
    size_t print(unsigned char v, int base = DEC);
    size_t print(int v, int base = DEC);
    size_t print(unsigned int v, int base = DEC);
    size_t print(long v, int base = DEC);
    size_t print(unsigned long v, int base = DEC);
    size_t print(double v, int digits = 2);
    size_t println(void);
    size_t println(const char s[]);
    size_t println(char c);
    size_t println(int v, int base = DEC);
    size_t println(unsigned int v, int base = DEC);
    size_t println(long v, int base = DEC);
    size_t println(unsigned long v, int base = DEC);
    size_t println(double v, int digits = 2);
};

class HardwareSerial : public Print {
public:
    void begin(unsigned long baud);
};

extern HardwareSerial Serial;

void setup(void);
void loop(void);

#endif
