/* CANopen device (include/imuq/canopen.h): every NMT transition, boot-up and heartbeat,
 * expedited SDO uploads and downloads, every SDO abort path, TPDO content, event timers,
 * SYNC transmission types, remapping by the CiA 301 procedure, values_from_f32. Black box:
 * frames in, frames out. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "imuq/imuq.h"
#include "imuq_test.h"

void setUp(void) {}
void tearDown(void) {}

#define NODE 10U

static imuq_canopen_device_t dev;
static imuq_can_frame_t out[8];
static size_t nout;

static void dev_setup(void)
{
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_init(&dev, &imuq_canopen_default_config));
}

static imuq_canopen_values_t vals(void)
{
    const imuq_canopen_values_t v = {{16000, -200, 300, -400}, {1, -2, 3}, {4, -5, 981},
                                     {-100, 200, -300}, 0x1234U, 7U, 0U};
    return v;
}

static imuq_status_t step(uint64_t t_us)
{
    const imuq_canopen_values_t v = vals();
    return imuq_canopen_step(&dev, t_us, &v, out, 8U, &nout);
}

static imuq_status_t nmt(uint8_t cmd, uint8_t node)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = IMUQ_CANOPEN_COB_NMT;
    f.len = 2U;
    f.data[0] = cmd;
    f.data[1] = node;
    return imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &nout);
}

/* One SDO request; returns the answer frame (len 0 when none). */
static imuq_can_frame_t sdo(uint8_t cmd, uint16_t index, uint8_t sub, uint32_t data)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = IMUQ_CANOPEN_COB_SDO_RX + NODE;
    f.len = 8U;
    f.data[0] = cmd;
    f.data[1] = (uint8_t)index;
    f.data[2] = (uint8_t)(index >> 8);
    f.data[3] = sub;
    for (unsigned i = 0U; i < 4U; i++) {
        f.data[4U + i] = (uint8_t)(data >> (8U * i));
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &nout));
    imuq_can_frame_t r;
    memset(&r, 0, sizeof r);
    if (nout == 1U) {
        r = out[0];
    }
    return r;
}

static uint32_t le32(const uint8_t *d)
{
    return (uint32_t)d[0] | ((uint32_t)d[1] << 8) | ((uint32_t)d[2] << 16) | ((uint32_t)d[3] << 24);
}

/* Abort code of an answer, 0 when it is not an abort. */
static uint32_t abort_of(const imuq_can_frame_t *r)
{
    return (r->len == 8U && r->data[0] == 0x80U) ? le32(&r->data[4]) : 0U;
}

static void expect_abort(uint8_t cmd, uint16_t index, uint8_t sub, uint32_t data, uint32_t code)
{
    const imuq_can_frame_t r = sdo(cmd, index, sub, data);
    TEST_ASSERT_EQUAL_HEX(IMUQ_CANOPEN_COB_SDO_TX + NODE, r.id);
    TEST_ASSERT_EQUAL_HEX(code, abort_of(&r));
    TEST_ASSERT_EQUAL_HEX(index, (uint32_t)r.data[1] | ((uint32_t)r.data[2] << 8));
    TEST_ASSERT_EQUAL_UINT(sub, r.data[3]);
    TEST_ASSERT_EQUAL_HEX(code, dev.last_abort);
}

static void expect_write_ok(uint8_t cmd, uint16_t index, uint8_t sub, uint32_t data)
{
    const imuq_can_frame_t r = sdo(cmd, index, sub, data);
    TEST_ASSERT_EQUAL_HEX(0x60U, r.data[0]);
    TEST_ASSERT_EQUAL_UINT(8U, r.len);
}

static uint32_t read_ok(uint16_t index, uint8_t sub, uint8_t expect_cmd)
{
    const imuq_can_frame_t r = sdo(0x40U, index, sub, 0U);
    TEST_ASSERT_EQUAL_HEX(expect_cmd, r.data[0]);
    return le32(&r.data[4]);
}

/* ---- NMT -------------------------------------------------------------------------------------- */

static void test_nmt_BootUpThenPreOperational(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_INITIALISING, dev.state);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    TEST_ASSERT_EQUAL_UINT(1U, nout);
    TEST_ASSERT_EQUAL_HEX(0x700U + NODE, out[0].id);
    TEST_ASSERT_EQUAL_UINT(1U, out[0].len);
    TEST_ASSERT_EQUAL_HEX(0x00U, out[0].data[0]);
    TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_PRE_OPERATIONAL, dev.state);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(1000U));
    TEST_ASSERT_EQUAL_UINT(0U, nout); /* no TPDO before operational */
}

static void test_nmt_EveryTransition_FollowsCia301(void)
{
    const uint8_t cmds[] = {IMUQ_CANOPEN_NMT_START, IMUQ_CANOPEN_NMT_STOP,
                            IMUQ_CANOPEN_NMT_PRE_OPERATIONAL, IMUQ_CANOPEN_NMT_RESET_NODE,
                            IMUQ_CANOPEN_NMT_RESET_COMM};
    const imuq_canopen_state_t from[] = {IMUQ_CANOPEN_STATE_PRE_OPERATIONAL,
                                         IMUQ_CANOPEN_STATE_OPERATIONAL,
                                         IMUQ_CANOPEN_STATE_STOPPED};
    const imuq_canopen_state_t to[] = {IMUQ_CANOPEN_STATE_OPERATIONAL,
                                       IMUQ_CANOPEN_STATE_STOPPED,
                                       IMUQ_CANOPEN_STATE_PRE_OPERATIONAL,
                                       IMUQ_CANOPEN_STATE_PRE_OPERATIONAL,
                                       IMUQ_CANOPEN_STATE_PRE_OPERATIONAL};
    const uint8_t reach[] = {0U, IMUQ_CANOPEN_NMT_START, IMUQ_CANOPEN_NMT_STOP};
    for (size_t s = 0U; s < 3U; s++) {
        for (size_t c = 0U; c < 5U; c++) {
            for (uint8_t addr = 0U; addr <= NODE; addr = (uint8_t)(addr + NODE)) {
                dev_setup();
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
                if (reach[s] != 0U) {
                    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(reach[s], NODE));
                }
                TEST_ASSERT_EQUAL_INT(from[s], dev.state);
                TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(cmds[c], addr));
                TEST_ASSERT_EQUAL_INT(to[c], dev.state);
                const bool reset = (cmds[c] == IMUQ_CANOPEN_NMT_RESET_NODE) ||
                                   (cmds[c] == IMUQ_CANOPEN_NMT_RESET_COMM);
                TEST_ASSERT_EQUAL_UINT(reset ? 1U : 0U, nout);
                if (reset) {
                    TEST_ASSERT_EQUAL_HEX(0x700U + NODE, out[0].id);
                    TEST_ASSERT_EQUAL_HEX(0U, out[0].data[0]); /* boot-up */
                }
            }
        }
    }
    /* Another node's command changes nothing; an unknown command is refused. */
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_START, NODE + 1U));
    TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_PRE_OPERATIONAL, dev.state);
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_RANGE, nmt(0x03U, NODE));
    TEST_ASSERT_EQUAL_INT(IMUQ_CANOPEN_STATE_PRE_OPERATIONAL, dev.state);
}

static void test_nmt_Reset_RestoresCommunicationParameters(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    expect_write_ok(0x2BU, 0x1017U, 0U, 250U);
    TEST_ASSERT_EQUAL_UINT(250U, read_ok(0x1017U, 0U, 0x4BU));
    expect_write_ok(0x2FU, 0x1800U, 2U, 1U);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_RESET_COMM, 0U));
    TEST_ASSERT_EQUAL_UINT(1000U, read_ok(0x1017U, 0U, 0x4BU));
    TEST_ASSERT_EQUAL_UINT(255U, read_ok(0x1800U, 2U, 0x4FU));
}

static void test_nmt_Stopped_AnswersOnlyNmt(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_STOP, NODE));
    const imuq_can_frame_t r = sdo(0x40U, 0x1000U, 0U, 0U);
    TEST_ASSERT_EQUAL_UINT(0U, r.len);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(100000U));
    TEST_ASSERT_EQUAL_UINT(0U, nout); /* no TPDO */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(1000000U));
    TEST_ASSERT_EQUAL_UINT(1U, nout); /* heartbeat still */
    TEST_ASSERT_EQUAL_HEX(0x04U, out[0].data[0]);
}

static void test_heartbeat_PeriodStateAndOff(void)
{
    dev_setup();
    int beats = 0;
    for (uint64_t t = 0U; t <= 5000000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        for (size_t i = 0U; i < nout; i++) {
            if (out[i].id == 0x700U + NODE && out[i].data[0] != 0U) {
                TEST_ASSERT_EQUAL_HEX(0x7FU, out[i].data[0]);
                TEST_ASSERT_EQUAL_UINT(0U, t % 1000000U);
                beats++;
            }
        }
    }
    TEST_ASSERT_EQUAL_INT(5, beats);
    expect_write_ok(0x2BU, 0x1017U, 0U, 0U); /* off */
    for (uint64_t t = 5005000U; t <= 8000000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        TEST_ASSERT_EQUAL_UINT(0U, nout);
    }
    expect_write_ok(0x2BU, 0x1017U, 0U, 100U); /* 100 ms, from the next step on */
    beats = 0;
    for (uint64_t t = 8005000U; t <= 9005000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        beats += (int)nout;
    }
    TEST_ASSERT_EQUAL_INT(10, beats);
}

/* ---- SDO ---------------------------------------------------------------------------------------- */

static void test_sdo_Uploads_UseTheObjectSize(void)
{
    imuq_canopen_config_t c = imuq_canopen_default_config;
    c.vendor_id = 0x12345678U;
    c.serial = 0xCAFEF00DU;
    c.device_type = 0x00010000U;
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, imuq_canopen_init(&dev, &c));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    TEST_ASSERT_EQUAL_HEX(0x00010000U, read_ok(0x1000U, 0U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0U, read_ok(0x1001U, 0U, 0x4FU));
    TEST_ASSERT_EQUAL_HEX(0x80U, read_ok(0x1005U, 0U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(4U, read_ok(0x1018U, 0U, 0x4FU));
    TEST_ASSERT_EQUAL_HEX(0x12345678U, read_ok(0x1018U, 1U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0x494D5551U, read_ok(0x1018U, 2U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0xCAFEF00DU, read_ok(0x1018U, 4U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0x18AU, read_ok(0x1800U, 1U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0x48AU, read_ok(0x1803U, 1U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(5U, read_ok(0x1800U, 0U, 0x4FU));
    TEST_ASSERT_EQUAL_HEX(10U, read_ok(0x1800U, 5U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX(0U, read_ok(0x1800U, 3U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX(4U, read_ok(0x1A00U, 0U, 0x4FU));
    TEST_ASSERT_EQUAL_HEX(0x20010110U, read_ok(0x1A00U, 1U, 0x43U));
    TEST_ASSERT_EQUAL_HEX(0x20050110U, read_ok(0x1A03U, 4U, 0x43U));
    /* Process data, after a step with values. */
    TEST_ASSERT_EQUAL_HEX((uint16_t)16000, read_ok(0x2001U, 1U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX((uint16_t)-400, read_ok(0x2001U, 4U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX(981U, read_ok(0x2003U, 3U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX(0x1234U, read_ok(0x2005U, 1U, 0x4BU));
    TEST_ASSERT_EQUAL_HEX(3U, read_ok(0x2004U, 0U, 0x4FU));
    /* Answers go to 0x580 + node with index and sub echoed. */
    const imuq_can_frame_t r = sdo(0x40U, 0x1018U, 2U, 0U);
    TEST_ASSERT_EQUAL_HEX(0x580U + NODE, r.id);
    TEST_ASSERT_EQUAL_HEX(0x18U, r.data[1]);
    TEST_ASSERT_EQUAL_HEX(0x10U, r.data[2]);
    TEST_ASSERT_EQUAL_HEX(2U, r.data[3]);
}

static void test_sdo_EveryAbortPath_SendsItsCode(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    /* command specifier */
    expect_abort(0x21U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* segmented download */
    expect_abort(0x60U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* upload segment */
    expect_abort(0xA0U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* block download */
    expect_abort(0xC0U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* block upload */
    expect_abort(0x00U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* download segment */
    expect_abort(0x41U, 0x1017U, 0U, 0U, IMUQ_CANOPEN_ABORT_COMMAND); /* upload with bits */
    /* objects and sub-indices */
    expect_abort(0x40U, 0x3000U, 0U, 0U, IMUQ_CANOPEN_ABORT_NO_OBJECT);
    expect_abort(0x2BU, 0x3000U, 0U, 0U, IMUQ_CANOPEN_ABORT_NO_OBJECT);
    expect_abort(0x40U, 0x1804U, 1U, 0U, IMUQ_CANOPEN_ABORT_NO_OBJECT);
    expect_abort(0x40U, 0x1000U, 1U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x1018U, 5U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x1800U, 4U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x1800U, 6U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x1A00U, 9U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x2001U, 5U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x40U, 0x2005U, 4U, 0U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    /* access */
    expect_abort(0x23U, 0x1000U, 0U, 1U, IMUQ_CANOPEN_ABORT_READ_ONLY);
    expect_abort(0x2FU, 0x1018U, 0U, 1U, IMUQ_CANOPEN_ABORT_READ_ONLY);
    expect_abort(0x2FU, 0x1800U, 0U, 5U, IMUQ_CANOPEN_ABORT_READ_ONLY);
    expect_abort(0x2BU, 0x2001U, 1U, 1U, IMUQ_CANOPEN_ABORT_READ_ONLY);
    /* length */
    expect_abort(0x23U, 0x1017U, 0U, 100U, IMUQ_CANOPEN_ABORT_LENGTH_HIGH);
    expect_abort(0x27U, 0x1017U, 0U, 100U, IMUQ_CANOPEN_ABORT_LENGTH_HIGH);
    expect_abort(0x2FU, 0x1017U, 0U, 100U, IMUQ_CANOPEN_ABORT_LENGTH_LOW);
    expect_abort(0x2BU, 0x1800U, 1U, 0x18AU, IMUQ_CANOPEN_ABORT_LENGTH_LOW);
    /* values */
    expect_abort(0x2FU, 0x1800U, 2U, 241U, IMUQ_CANOPEN_ABORT_VALUE);
    expect_abort(0x2FU, 0x1800U, 2U, 253U, IMUQ_CANOPEN_ABORT_VALUE);
    expect_abort(0x23U, 0x1800U, 1U, 0x2000018AU, IMUQ_CANOPEN_ABORT_VALUE); /* 29-bit */
    expect_abort(0x23U, 0x1800U, 1U, 0x80000000U, IMUQ_CANOPEN_ABORT_VALUE); /* ID 0 */
    expect_abort(0x23U, 0x1800U, 1U, 0x19AU, IMUQ_CANOPEN_ABORT_VALUE);      /* valid: change */
    /* mapping while the PDO is valid; inhibit time while valid */
    expect_abort(0x2FU, 0x1A00U, 0U, 0U, IMUQ_CANOPEN_ABORT_UNSUPPORTED);
    expect_abort(0x23U, 0x1A00U, 1U, 0x20020110U, IMUQ_CANOPEN_ABORT_UNSUPPORTED);
    expect_abort(0x2BU, 0x1800U, 3U, 10U, IMUQ_CANOPEN_ABORT_UNSUPPORTED);
    /* disable TPDO1, then the mapping checks */
    expect_write_ok(0x23U, 0x1800U, 1U, 0x8000018AU);
    expect_abort(0x23U, 0x1A00U, 1U, 0x20020110U, IMUQ_CANOPEN_ABORT_UNSUPPORTED); /* count != 0 */
    expect_write_ok(0x2FU, 0x1A00U, 0U, 0U);
    expect_abort(0x23U, 0x1A00U, 1U, 0x10000020U, IMUQ_CANOPEN_ABORT_NOT_MAPPABLE);
    expect_abort(0x23U, 0x1A00U, 1U, 0x20010108U, IMUQ_CANOPEN_ABORT_VALUE); /* 8 bits of 16 */
    expect_abort(0x23U, 0x1A00U, 1U, 0x30000110U, IMUQ_CANOPEN_ABORT_NO_OBJECT);
    expect_abort(0x23U, 0x1A00U, 1U, 0x20010510U, IMUQ_CANOPEN_ABORT_NO_SUBINDEX);
    expect_abort(0x2FU, 0x1A00U, 0U, 9U, IMUQ_CANOPEN_ABORT_VALUE_HIGH);
    for (uint8_t s = 1U; s <= 5U; s++) {
        expect_write_ok(0x23U, 0x1A00U, s, 0x20020110U);
    }
    expect_abort(0x2FU, 0x1A00U, 0U, 5U, IMUQ_CANOPEN_ABORT_PDO_LENGTH);
    expect_write_ok(0x2FU, 0x1A00U, 0U, 4U);
    TEST_ASSERT_EQUAL_UINT(4U, read_ok(0x1A00U, 0U, 0x4FU));
    /* an entry of 0 is a valid way to clear it */
    expect_write_ok(0x2FU, 0x1A00U, 0U, 0U);
    expect_write_ok(0x23U, 0x1A00U, 2U, 0U);
    /* counters */
    TEST_ASSERT_TRUE(dev.sdo_aborts >= 35U);
    /* A client abort is not answered. */
    const imuq_can_frame_t r = sdo(0x80U, 0x1017U, 0U, 0x05040000U);
    TEST_ASSERT_EQUAL_UINT(0U, r.len);
}

static void test_sdo_DownloadWithoutSize_TakesTheObjectSize(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    expect_write_ok(0x22U, 0x1017U, 0U, 0xFFFF0123U); /* size not indicated: low 2 bytes */
    TEST_ASSERT_EQUAL_HEX(0x0123U, read_ok(0x1017U, 0U, 0x4BU));
}

/* ---- TPDOs -------------------------------------------------------------------------------------- */

static void test_tpdo_EventTimers_GiveTheConfiguredRates_AndContent(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_START, NODE));
    unsigned count[4] = {0U, 0U, 0U, 0U};
    for (uint64_t t = 5000U; t < 1005000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        for (size_t i = 0U; i < nout; i++) {
            const uint32_t base = out[i].id - NODE;
            if (base >= 0x180U && base <= 0x480U && (base & 0x7FU) == 0U) {
                count[(base - 0x180U) / 0x100U]++;
            }
            if (out[i].id == 0x18AU) {
                const uint8_t want[8] = {0x80, 0x3E, 0x38, 0xFF, 0x2C, 0x01, 0x70, 0xFE};
                TEST_ASSERT_EQUAL_UINT(8U, out[i].len);
                TEST_ASSERT_EQUAL_MEMORY(want, out[i].data, 8U);
            }
            if (out[i].id == 0x48AU) {
                const uint8_t want[8] = {0x9C, 0xFF, 0xC8, 0x00, 0xD4, 0xFE, 0x34, 0x12};
                TEST_ASSERT_EQUAL_MEMORY(want, out[i].data, 8U);
            }
            if (out[i].id == 0x28AU) {
                TEST_ASSERT_EQUAL_UINT(6U, out[i].len);
            }
        }
    }
    TEST_ASSERT_EQUAL_UINT(100U, count[0]); /* 10 ms over 1 s */
    TEST_ASSERT_EQUAL_UINT(50U, count[1]);
    TEST_ASSERT_EQUAL_UINT(50U, count[2]);
    TEST_ASSERT_EQUAL_UINT(10U, count[3]);
    /* Pre-operational: none. */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_PRE_OPERATIONAL, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(1100000U));
    TEST_ASSERT_EQUAL_UINT(0U, nout);
}

static imuq_status_t sync_frame(void)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = IMUQ_CANOPEN_COB_SYNC;
    return imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &nout);
}

static void test_tpdo_SyncTypes_SendEveryNthSync(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    expect_write_ok(0x2FU, 0x1800U, 2U, 1U);  /* TPDO1 every SYNC */
    expect_write_ok(0x2FU, 0x1801U, 2U, 3U);  /* TPDO2 every third */
    expect_write_ok(0x2FU, 0x1802U, 2U, 0U);  /* TPDO3 acyclic synchronous: every SYNC */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, sync_frame());
    TEST_ASSERT_EQUAL_UINT(0U, nout); /* pre-operational */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_START, NODE));
    unsigned n1 = 0U;
    unsigned n2 = 0U;
    unsigned n3 = 0U;
    for (int i = 0; i < 9; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, sync_frame());
        for (size_t k = 0U; k < nout; k++) {
            n1 += (out[k].id == 0x18AU) ? 1U : 0U;
            n2 += (out[k].id == 0x28AU) ? 1U : 0U;
            n3 += (out[k].id == 0x38AU) ? 1U : 0U;
        }
    }
    TEST_ASSERT_EQUAL_UINT(9U, n1);
    TEST_ASSERT_EQUAL_UINT(3U, n2);
    TEST_ASSERT_EQUAL_UINT(9U, n3);
    /* Synchronous PDOs are not sent by the event timer. */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(500000U));
    for (size_t k = 0U; k < nout; k++) {
        TEST_ASSERT_TRUE(out[k].id != 0x18AU && out[k].id != 0x28AU && out[k].id != 0x38AU);
    }
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = IMUQ_CANOPEN_COB_SYNC;
    f.len = 2U;
    TEST_ASSERT_EQUAL_INT(IMUQ_ERR_LENGTH, imuq_canopen_handle_frame(&dev, &f, 0U, out, 8U, &nout));
}

static void test_tpdo_RemapByTheCia301Procedure_ChangesTheContent(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    expect_write_ok(0x23U, 0x1800U, 1U, 0x8000018AU); /* invalidate */
    expect_write_ok(0x2FU, 0x1A00U, 0U, 0U);
    expect_write_ok(0x23U, 0x1A00U, 1U, 0x20050110U); /* flags */
    expect_write_ok(0x23U, 0x1A00U, 2U, 0x20030310U); /* acc z */
    expect_write_ok(0x2FU, 0x1A00U, 0U, 2U);
    expect_write_ok(0x2BU, 0x1800U, 3U, 0U);
    expect_write_ok(0x23U, 0x1800U, 1U, 0x1AAU); /* new ID while invalid, and valid again */
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_START, NODE));
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(5000U));
    bool seen = false;
    for (size_t i = 0U; i < nout; i++) {
        if (out[i].id == 0x1AAU) {
            const uint8_t want[4] = {0x34, 0x12, 0xD5, 0x03};
            TEST_ASSERT_EQUAL_UINT(4U, out[i].len);
            TEST_ASSERT_EQUAL_MEMORY(want, out[i].data, 4U);
            seen = true;
        }
        TEST_ASSERT_TRUE(out[i].id != 0x18AU);
    }
    TEST_ASSERT_TRUE(seen);
    /* Disabled PDO: not sent. */
    expect_write_ok(0x23U, 0x1800U, 1U, 0x800001AAU);
    for (uint64_t t = 10000U; t < 100000U; t += 5000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        for (size_t i = 0U; i < nout; i++) {
            TEST_ASSERT_TRUE(out[i].id != 0x1AAU);
        }
    }
}

static void test_tpdo_InhibitTime_SpacesEventPdos(void)
{
    dev_setup();
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(0U));
    expect_write_ok(0x23U, 0x1800U, 1U, 0x8000018AU);
    expect_write_ok(0x2BU, 0x1800U, 5U, 0U);    /* event timer off: every step */
    expect_write_ok(0x2BU, 0x1800U, 3U, 200U);  /* inhibit 20 ms */
    expect_write_ok(0x23U, 0x1800U, 1U, 0x18AU);
    TEST_ASSERT_EQUAL_INT(IMUQ_OK, nmt(IMUQ_CANOPEN_NMT_START, NODE));
    unsigned n = 0U;
    for (uint64_t t = 1000U; t <= 100000U; t += 1000U) {
        TEST_ASSERT_EQUAL_INT(IMUQ_OK, step(t));
        for (size_t i = 0U; i < nout; i++) {
            n += (out[i].id == 0x18AU) ? 1U : 0U;
        }
    }
    TEST_ASSERT_EQUAL_UINT(5U, n); /* 1, 21, 41, 61, 81 ms */
}

/* ---- values ---------------------------------------------------------------------------------- */

static void test_valuesFromF32_RoundsSaturatesAndReplaces(void)
{
    imuq_canopen_values_t v;
    const float q[4] = {1.0f, -0.5f, 0.25f / 16384.0f * 16384.0f, 1.5f / 16384.0f};
    const float e[3] = {0.1f, -0.2f, 3.0f};
    const float g[3] = {0.0015f, -40.0f, 0.0f};
    const float a[3] = {9.81f, -0.005f, 400.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_SATURATED,
                          imuq_canopen_values_from_f32(&v, q, e, g, a, 0x12345U, 70000U, 3U));
    TEST_ASSERT_EQUAL_INT(16384, v.quat[0]);
    TEST_ASSERT_EQUAL_INT(-8192, v.quat[1]);
    TEST_ASSERT_EQUAL_INT(2, v.quat[3]);     /* 1.5 LSB: ties away from zero */
    TEST_ASSERT_EQUAL_INT(2, v.gyr[0]);      /* 1.5 mrad/s */
    TEST_ASSERT_EQUAL_INT(-32767, v.gyr[1]); /* saturated */
    TEST_ASSERT_EQUAL_INT(981, v.acc[0]);
    TEST_ASSERT_EQUAL_INT(32767, v.acc[2]);
    TEST_ASSERT_EQUAL_INT(573, v.euler[0]);  /* 5.7296 deg */
    TEST_ASSERT_EQUAL_INT(17189, v.euler[2]);
    TEST_ASSERT_EQUAL_HEX(0x2345U, v.flags);
    TEST_ASSERT_EQUAL_UINT(65535U, v.rejected);
    const float qn[4] = {NAN, 0.0f, 0.0f, 0.0f};
    const float gn[3] = {INFINITY, 1.0f, 0.0f};
    TEST_ASSERT_EQUAL_INT(IMUQ_INFO_REPLACED,
                          imuq_canopen_values_from_f32(&v, qn, e, gn, a, 0U, 0U, 0U));
    TEST_ASSERT_EQUAL_INT(16384, v.quat[0]);
    TEST_ASSERT_EQUAL_INT(0, v.quat[1]);
    TEST_ASSERT_EQUAL_INT(0, v.gyr[0]);
    TEST_ASSERT_EQUAL_INT(1000, v.gyr[1]);
}

int main(void)
{
    imuq_test_begin("test_canopen");
    RUN_TEST(test_nmt_BootUpThenPreOperational);
    RUN_TEST(test_nmt_EveryTransition_FollowsCia301);
    RUN_TEST(test_nmt_Reset_RestoresCommunicationParameters);
    RUN_TEST(test_nmt_Stopped_AnswersOnlyNmt);
    RUN_TEST(test_heartbeat_PeriodStateAndOff);
    RUN_TEST(test_sdo_Uploads_UseTheObjectSize);
    RUN_TEST(test_sdo_EveryAbortPath_SendsItsCode);
    RUN_TEST(test_sdo_DownloadWithoutSize_TakesTheObjectSize);
    RUN_TEST(test_tpdo_EventTimers_GiveTheConfiguredRates_AndContent);
    RUN_TEST(test_tpdo_SyncTypes_SendEveryNthSync);
    RUN_TEST(test_tpdo_RemapByTheCia301Procedure_ChangesTheContent);
    RUN_TEST(test_tpdo_InhibitTime_SpacesEventPdos);
    RUN_TEST(test_valuesFromF32_RoundsSaturatesAndReplaces);
    return imuq_test_end();
}
