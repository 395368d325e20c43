/* Names of the status codes. */
#include "imuq/status.h"

const char *imuq_status_str(imuq_status_t status)
{
    switch (status) {
    case IMUQ_OK: return "IMUQ_OK";
    case IMUQ_INFO_GIMBAL_LOCK: return "IMUQ_INFO_GIMBAL_LOCK";
    case IMUQ_INFO_SATURATED: return "IMUQ_INFO_SATURATED";
    case IMUQ_INFO_PENDING: return "IMUQ_INFO_PENDING";
    case IMUQ_INFO_REPLACED: return "IMUQ_INFO_REPLACED";
    case IMUQ_INFO_SEQUENCE: return "IMUQ_INFO_SEQUENCE";
    case IMUQ_ERR_NULL: return "IMUQ_ERR_NULL";
    case IMUQ_ERR_NOT_FINITE: return "IMUQ_ERR_NOT_FINITE";
    case IMUQ_ERR_DEGENERATE: return "IMUQ_ERR_DEGENERATE";
    case IMUQ_ERR_RANGE: return "IMUQ_ERR_RANGE";
    case IMUQ_ERR_CONFIG: return "IMUQ_ERR_CONFIG";
    case IMUQ_ERR_NOT_INIT: return "IMUQ_ERR_NOT_INIT";
    case IMUQ_ERR_LENGTH: return "IMUQ_ERR_LENGTH";
    case IMUQ_ERR_CRC: return "IMUQ_ERR_CRC";
    case IMUQ_ERR_UNKNOWN_ID: return "IMUQ_ERR_UNKNOWN_ID";
    case IMUQ_ERR_SEQUENCE: return "IMUQ_ERR_SEQUENCE";
    default: return "unknown";
    }
}
