// ImuOnly -- imuq's Madgwick filter in IMU mode (gyroscope + accelerometer), any board.
//
// read_imu() stands in for your sensor driver: it reports the sensor lying still while it
// turns slowly about its z axis, so the sketch runs without hardware. Replace it by your
// driver's read, converted to rad/s and m/s^2. Heading is free in IMU mode (no magnetometer).
#include <imuq.h>

static imuq_madgwick_f32_t filter; // the filter's state: yours, no allocation inside imuq
static unsigned long last_us;
static unsigned long last_print_ms;

static void read_imu(imuq_vec3_f32_t *gyr_rad_s, imuq_vec3_f32_t *acc_m_s2) {
  gyr_rad_s->x = 0.0f;
  gyr_rad_s->y = 0.0f;
  gyr_rad_s->z = 0.2f;  // rad/s
  acc_m_s2->x = 0.0f;
  acc_m_s2->y = 0.0f;
  acc_m_s2->z = 9.81f;  // at rest: the accelerometer reads "up"
}

void setup() {
  Serial.begin(115200);
  if (imuq_madgwick_init_f32(&filter, &imuq_madgwick_default_config_f32) != IMUQ_OK) {
    Serial.println("imuq: filter init failed");
  }
  last_us = micros();
}

void loop() {
  imuq_vec3_f32_t gyr, acc;
  const unsigned long now_us = micros();
  const float dt_s = (float)(now_us - last_us) * 1e-6f;  // time in seconds, never samples
  last_us = now_us;

  read_imu(&gyr, &acc);
  const imuq_status_t st = imuq_madgwick_update_imu_f32(&filter, gyr, acc, dt_s);
  if (st < 0) {
    Serial.print("rejected: ");
    Serial.println(imuq_status_str(st));
  }

  if (millis() - last_print_ms >= 100u) {
    last_print_ms = millis();
    const imuq_quat_f32_t q = imuq_madgwick_get_quat_f32(&filter);
    Serial.print("q ");
    Serial.print(q.w, 4);
    Serial.print(' ');
    Serial.print(q.x, 4);
    Serial.print(' ');
    Serial.print(q.y, 4);
    Serial.print(' ');
    Serial.println(q.z, 4);
  }
  delay(10);  // about 100 Hz
}
