// FixedPoint -- imuq's robust filter on the integer-only path (Q formats, no floating point),
// for boards without an FPU: Cortex-M0/M0+ (Zero, Nano 33 IoT, RP2040; about 27 KB of flash)
// and AVR boards with more than 64 KB of flash (Mega 2560: about 62 KB, as 32-bit arithmetic
// is long on an 8-bit core). On an Uno or Nano (32 KB) use ImuOnly: float fits in 16 KB.
//
// The filter takes gyro rates in Q6.25 rad/s, accelerations in Q15.16 m/s^2 and the time step
// in UQ0.32 seconds, and returns a Q1.30 quaternion (IMUQ_Q30_ONE is 1.0). read_imu() stands
// in for your driver: scale its raw counts to these formats with integer multiplies.
#include <imuq.h>

static imuq_robust_q30_t filter;
static unsigned long last_us;
static unsigned long last_print_ms;

static void read_imu(imuq_vec3_q25_t *gyr, imuq_vec3_q16_t *acc) {
  gyr->x = 0;
  gyr->y = 0;
  gyr->z = IMUQ_RATE_Q25_ONE / 5;  // 0.2 rad/s
  acc->x = 0;
  acc->y = 0;
  acc->z = 642908;                 // 9.81 m/s^2 * 65536
}

// Microseconds to UQ0.32 seconds, rounded: us * 2^32 / 10^6 (a step of 1 s or more saturates,
// and the filter rejects it as too long).
static imuq_dt_q32_t dt_from_us(unsigned long us) {
  if (us >= 1000000u) return 0xFFFFFFFFu;
  return (imuq_dt_q32_t)((((uint64_t)us << 32) + 500000u) / 1000000u);
}

// A Q1.30 value printed with 4 decimals using integers only.
static void print_q30(imuq_q30_t v) {
  int32_t scaled = (int32_t)(((int64_t)v * 10000 + (1L << 29)) >> 30);
  if (scaled < 0) {
    Serial.print('-');
    scaled = -scaled;
  }
  Serial.print((long)(scaled / 10000));
  Serial.print('.');
  const long frac = (long)(scaled % 10000);
  if (frac < 1000) Serial.print('0');
  if (frac < 100) Serial.print('0');
  if (frac < 10) Serial.print('0');
  Serial.print(frac);
}

void setup() {
  Serial.begin(115200);
  if (imuq_robust_init_q30(&filter, &imuq_robust_default_params_q30) != IMUQ_OK) {
    Serial.println("imuq: filter init failed");
  }
  last_us = micros();
}

void loop() {
  imuq_vec3_q25_t gyr;
  imuq_vec3_q16_t acc;
  const unsigned long now_us = micros();
  const imuq_dt_q32_t dt = dt_from_us(now_us - last_us);
  last_us = now_us;

  read_imu(&gyr, &acc);
  (void)imuq_robust_update_imu_q30(&filter, gyr, acc, dt);

  if (millis() - last_print_ms >= 100u) {
    last_print_ms = millis();
    const imuq_quat_q30_t q = imuq_robust_get_quat_q30(&filter);
    Serial.print("q ");
    print_q30(q.w);
    Serial.print(' ');
    print_q30(q.x);
    Serial.print(' ');
    print_q30(q.y);
    Serial.print(' ');
    print_q30(q.z);
    Serial.println();
  }
  delay(10);
}
