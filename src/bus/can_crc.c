/* The E2E checksums of the CAN message set: CRC-8/SAE-J1850 and CRC-32/AUTOSAR (P4).
 *
 * Bitwise implementations: at the message rates of an IMU (a few hundred frames per second,
 * at most 66 bytes each) the table-free loop costs well under 1% of a Cortex-M0 and saves
 * the 256 (CRC-8) and 1024 (CRC-32) bytes of flash a table would take. Integer-only. */
#include "imuq/can.h"

#define CRC8_POLY 0x1DU
#define CRC8_INIT 0xFFU
#define CRC8_XOROUT 0xFFU
/* 0xF4ACFB13 bit-reversed: the reflected algorithm shifts right. U, not UL: the values are
 * uint32_t (UL is 64 bits on LP64 hosts: MISRA 10.3), and a U constant that does not fit an
 * unsigned int becomes unsigned long by itself. */
#define CRC32_POLY_REFLECTED 0xC8DF352FU
#define CRC32_INIT 0xFFFFFFFFU
#define CRC32_XOROUT 0xFFFFFFFFU

/* data == NULL is read as an empty message (the header's contract): no byte is touched. */
static size_t bytes_to_read(const uint8_t *data, size_t len)
{
    return (data == NULL) ? 0U : len;
}

uint8_t imuq_crc8_sae_j1850(const uint8_t *data, size_t len)
{
    const size_t n = bytes_to_read(data, len);
    uint32_t crc = CRC8_INIT;
    for (size_t i = 0U; i < n; i++) {
        crc ^= data[i];
        for (unsigned bit = 0U; bit < 8U; bit++) {
            crc = ((crc & 0x80U) != 0U) ? (((crc << 1) ^ CRC8_POLY) & 0xFFU) : ((crc << 1) & 0xFFU);
        }
    }
    return (uint8_t)((crc ^ CRC8_XOROUT) & 0xFFU);
}

uint32_t imuq_crc32_autosar(const uint8_t *data, size_t len)
{
    const size_t n = bytes_to_read(data, len);
    uint32_t crc = CRC32_INIT;
    for (size_t i = 0U; i < n; i++) {
        crc ^= data[i];
        for (unsigned bit = 0U; bit < 8U; bit++) {
            crc = ((crc & 1U) != 0U) ? ((crc >> 1) ^ CRC32_POLY_REFLECTED) : (crc >> 1);
        }
    }
    return crc ^ CRC32_XOROUT;
}
