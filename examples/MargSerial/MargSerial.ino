// MargSerial -- imuq's robust filter with gyroscope, accelerometer and magnetometer (MARG),
// printing the orientation as a quaternion and as Euler angles on Serial.
//
// read_marg() stands in for your sensor driver (rad/s, m/s^2, any magnetometer unit): it
// reports a sensor at rest turning about the vertical in a field pointing north and down.
// The robust filter learns the gyro bias at rest and rejects magnetic disturbances.
#include <imuq.h>

static imuq_robust_f32_t filter;
static unsigned long last_us;
static unsigned long last_print_ms;

static void read_marg(imuq_vec3_f32_t *gyr_rad_s, imuq_vec3_f32_t *acc_m_s2,
                      imuq_vec3_f32_t *mag_ut) {
  gyr_rad_s->x = 0.0f;
  gyr_rad_s->y = 0.0f;
  gyr_rad_s->z = 0.1f;
  acc_m_s2->x = 0.0f;
  acc_m_s2->y = 0.0f;
  acc_m_s2->z = 9.81f;
  mag_ut->x = 0.0f;   // ENU sensor frame aligned with the earth: north is +y
  mag_ut->y = 20.0f;
  mag_ut->z = -40.0f;
}

void setup() {
  Serial.begin(115200);
  if (imuq_robust_init_f32(&filter, &imuq_robust_default_params_f32) != IMUQ_OK) {
    Serial.println("imuq: filter init failed");
  }
  last_us = micros();
}

void loop() {
  imuq_vec3_f32_t gyr, acc, mag;
  const unsigned long now_us = micros();
  const float dt_s = (float)(now_us - last_us) * 1e-6f;
  last_us = now_us;

  read_marg(&gyr, &acc, &mag);
  (void)imuq_robust_update_marg_f32(&filter, gyr, acc, mag, dt_s);

  if (millis() - last_print_ms >= 200u) {
    last_print_ms = millis();
    const imuq_quat_f32_t q = imuq_robust_get_quat_f32(&filter);
    imuq_euler_f32_t e;
    (void)imuq_robust_get_euler_f32(&filter, &e);
    const float deg = 57.29578f;
    Serial.print("q ");
    Serial.print(q.w, 4);
    Serial.print(' ');
    Serial.print(q.x, 4);
    Serial.print(' ');
    Serial.print(q.y, 4);
    Serial.print(' ');
    Serial.print(q.z, 4);
    Serial.print("  yaw ");
    Serial.print(e.yaw * deg, 1);
    Serial.print(" pitch ");
    Serial.print(e.pitch * deg, 1);
    Serial.print(" roll ");
    Serial.println(e.roll * deg, 1);
  }
  delay(10);
}
