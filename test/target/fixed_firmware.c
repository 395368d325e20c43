/* A minimal integer-only firmware for the link check of `make cross` (mk/target.mk is not
 * involved: this image is linked, never run): the Madgwick Q1.30 filter fed from a sensor
 * register block, and the classic imuq frames from imuq_can_encode_q30, sent to a CAN mailbox.
 * Linked for Cortex-M0 with --gc-sections; test/scripts/check_firmware.sh fails when the
 * image contains any float or double helper (__aeabi_f*, __aeabi_d*, libm). The registers are
 * volatile objects at fixed places in a real part; here they are plain volatile objects. */
#include <stdint.h>

#include "imuq/can_q30.h"
#include "imuq/madgwick_q30.h"

void imuq_fw_main(void);

/* Stand-ins for the IMU's data registers and the CAN controller's transmit mailbox. */
volatile int32_t imuq_fw_sensor[9];
volatile uint8_t imuq_fw_mailbox[IMUQ_CAN_CLASSIC_LEN];
volatile uint32_t imuq_fw_mailbox_id;

static void send(const imuq_can_frame_t *f)
{
    imuq_fw_mailbox_id = f->id;
    for (unsigned i = 0U; i < (unsigned)f->len && i < IMUQ_CAN_CLASSIC_LEN; i++) {
        imuq_fw_mailbox[i] = f->data[i];
    }
}

void imuq_fw_main(void)
{
    imuq_madgwick_q30_t filter;
    imuq_can_addr_t addr = {IMUQ_CAN_DEFAULT_BASE_ID, false, 0U};
    imuq_can_values_q30_t values = {{0, 0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0U, 0U, 0U, 0U};
    (void)imuq_madgwick_init_q30(&filter, &imuq_madgwick_default_config_q30);
    for (uint32_t n = 0U;; n++) {
        const imuq_vec3_q25_t gyr = {imuq_fw_sensor[0], imuq_fw_sensor[1], imuq_fw_sensor[2]};
        const imuq_vec3_q16_t acc = {imuq_fw_sensor[3], imuq_fw_sensor[4], imuq_fw_sensor[5]};
        const imuq_vec3_q16_t mag = {imuq_fw_sensor[6], imuq_fw_sensor[7], imuq_fw_sensor[8]};
        const imuq_status_t st = imuq_madgwick_update_marg_q30(&filter, gyr, acc, mag,
                                                              (imuq_dt_q32_t)(UINT32_MAX / 200U));
        values.quat = imuq_madgwick_get_quat_q30(&filter);
        (void)imuq_madgwick_get_euler_q30(&filter, &values.euler);
        values.gyr_rad_s = gyr;
        values.acc_m_s2 = acc;
        values.errors += (st < IMUQ_OK) ? 1U : 0U;
        values.sample_count = n;
        for (unsigned m = 0U; m < (unsigned)IMUQ_CAN_MSG_FD_STATE; m++) {
            imuq_can_frame_t f;
            if (imuq_can_encode_q30(&addr, (imuq_can_msg_t)m, (uint8_t)n, &values, &f) >= IMUQ_OK) {
                send(&f);
            }
        }
    }
}
