/* host_sim transports: candump -L format and parser, pcap writer (against hand-written
 * expected bytes), line-numbered errors for malformed log lines, in-memory bus, SocketCAN
 * (skipped, with the reason, where the kernel has no AF_CAN), SLCAN lines and an SLCAN
 * session over a pseudo-terminal. */
#define _DEFAULT_SOURCE /* cfmakeraw */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <termios.h>
#include <poll.h>
#include <unistd.h>

#include "imuq_test.h"
#include "transport/transport.h"

void setUp(void) {}
void tearDown(void) {}

static imuq_can_frame_t make_frame(uint32_t id, bool ext, bool fd, uint8_t len,
                                   const uint8_t *data)
{
    imuq_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.extended = ext;
    f.fd = fd;
    f.len = len;
    if (data != NULL) {
        memcpy(f.data, data, len);
    }
    return f;
}

static void assert_str(const char *expected, const char *actual, int line)
{
    if (strcmp(expected, actual) != 0) {
        imuq_test_printf("line %d:\n  expected \"%s\"\n  actual   \"%s\"\n", line, expected,
                         actual);
    }
    imuq_test_assert(strcmp(expected, actual) == 0, "strings equal", __FILE__, line);
}
#define ASSERT_STR(e, a) assert_str((e), (a), __LINE__)

/* ---- candump format ------------------------------------------------------------------------ */

static void test_candumpFormat_StandardFrame_MatchesCandumpL(void)
{
    static const uint8_t d[8] = {0xE8, 0x03, 0xF0, 0xFF, 0xD0, 0x07, 0x30, 0xF8};
    imuq_can_frame_t f = make_frame(0x123U, false, false, 8U, d);
    char line[256];
    size_t n = imuq_candump_format(line, sizeof line, &f, 1700000000000000ULL, "vcan0");
    ASSERT_STR("(1700000000.000000) vcan0 123#E803F0FFD00730F8", line);
    TEST_ASSERT_EQUAL_UINT(strlen(line), n);
}

static void test_candumpFormat_ExtendedShortAndEmptyFrames(void)
{
    static const uint8_t d[2] = {0x01, 0x02};
    imuq_can_frame_t f = make_frame(0x18FF0102U, true, false, 2U, d);
    imuq_can_frame_t e = make_frame(0x00AU, false, false, 0U, NULL);
    char line[256];
    (void)imuq_candump_format(line, sizeof line, &f, 1700000000005000ULL, "vcan0");
    ASSERT_STR("(1700000000.005000) vcan0 18FF0102#0102", line);
    (void)imuq_candump_format(line, sizeof line, &e, 12ULL, "can1");
    ASSERT_STR("(0.000012) can1 00A#", line);
}

static void test_candumpFormat_FdFrame_UsesDoubleHashAndFlagsNibble(void)
{
    uint8_t d[12];
    imuq_can_frame_t f;
    char line[256];
    uint8_t i;
    for (i = 0U; i < 12U; ++i) {
        d[i] = (uint8_t)(0xA0U + i);
    }
    f = make_frame(0x150U, false, true, 12U, d);
    (void)imuq_candump_format(line, sizeof line, &f, 1700000000010000ULL, "vcan0");
    ASSERT_STR("(1700000000.010000) vcan0 150##0A0A1A2A3A4A5A6A7A8A9AAAB", line);
}

static void test_candumpFormat_InvalidFrameOrSmallBuffer_ReturnsZero(void)
{
    imuq_can_frame_t bad_id = make_frame(0x800U, false, false, 0U, NULL);
    imuq_can_frame_t bad_len = make_frame(0x100U, false, false, 9U, NULL);
    imuq_can_frame_t bad_fd = make_frame(0x100U, false, true, 13U, NULL);
    imuq_can_frame_t ok = make_frame(0x100U, false, false, 8U, NULL);
    char line[64];
    TEST_ASSERT_EQUAL_UINT(0U, imuq_candump_format(line, sizeof line, &bad_id, 0U, "vcan0"));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_candump_format(line, sizeof line, &bad_len, 0U, "vcan0"));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_candump_format(line, sizeof line, &bad_fd, 0U, "vcan0"));
    TEST_ASSERT_EQUAL_UINT(0U, imuq_candump_format(line, 20U, &ok, 0U, "vcan0"));
}

/* ---- candump parser ------------------------------------------------------------------------ */

static void test_candumpParse_StandardFrame_GivesIdDataAndTime(void)
{
    static const uint8_t d[8] = {0xE8, 0x03, 0xF0, 0xFF, 0xD0, 0x07, 0x30, 0xF8};
    static const uint8_t zeros[64] = {0};
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    char iface[16];
    char err[128];
    int rc = imuq_candump_parse_line("(1700000000.250000) vcan0 123#E803F0FFD00730F8\n", &f,
                                     &ts, iface, sizeof iface, err, sizeof err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, rc);
    TEST_ASSERT_EQUAL_HEX(0x123U, f.id);
    TEST_ASSERT_FALSE(f.extended);
    TEST_ASSERT_FALSE(f.fd);
    TEST_ASSERT_EQUAL_UINT(8U, f.len);
    TEST_ASSERT_EQUAL_MEMORY(d, f.data, 8U);
    TEST_ASSERT_EQUAL_MEMORY(zeros, f.data + 8, 56U);
    TEST_ASSERT_EQUAL_UINT(1700000000250000ULL, ts);
    ASSERT_STR("vcan0", iface);
}

static void test_candumpParse_ExtendedFdLowercaseAndDots_AreAccepted(void)
{
    static const uint8_t d12[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
    static const uint8_t d3[3] = {0xAB, 0xCD, 0xEF};
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    char err[128];
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK,
                          imuq_candump_parse_line(
                              "(1.5) can0 18FF0102##1000102030405060708090A0B\r\n", &f, &ts,
                              NULL, 0U, err, sizeof err));
    TEST_ASSERT_TRUE(f.extended);
    TEST_ASSERT_TRUE(f.fd);
    TEST_ASSERT_EQUAL_HEX(0x18FF0102U, f.id);
    TEST_ASSERT_EQUAL_UINT(12U, f.len);
    TEST_ASSERT_EQUAL_MEMORY(d12, f.data, 12U);
    TEST_ASSERT_EQUAL_UINT(1500000ULL, ts);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK,
                          imuq_candump_parse_line("(0.000001) can0 7ff#ab.cd.ef", &f, &ts, NULL,
                                                  0U, err, sizeof err));
    TEST_ASSERT_EQUAL_HEX(0x7FFU, f.id);
    TEST_ASSERT_EQUAL_UINT(3U, f.len);
    TEST_ASSERT_EQUAL_MEMORY(d3, f.data, 3U);
    TEST_ASSERT_EQUAL_UINT(1ULL, ts);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_candump_parse_line("(0.000000) can0 100#", &f, &ts,
                                                              NULL, 0U, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(0U, f.len);
}

static void test_candumpParse_FormatOutput_RoundTrips(void)
{
    imuq_can_frame_t in;
    imuq_can_frame_t out;
    char line[256];
    uint64_t ts = 0U;
    char err[128];
    uint8_t len;
    uint8_t i;
    for (len = 0U; len <= 64U; ++len) {
        in = make_frame(0x1ABCDEF0U + len, true, true, len, NULL);
        if (!imuq_can_frame_valid(&in)) {
            continue;
        }
        for (i = 0U; i < len; ++i) {
            in.data[i] = (uint8_t)(i * 37U + len);
        }
        TEST_ASSERT_TRUE(imuq_candump_format(line, sizeof line, &in, 123456789ULL, "x") > 0U);
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK,
                              imuq_candump_parse_line(line, &out, &ts, NULL, 0U, err, sizeof err));
        TEST_ASSERT_EQUAL_MEMORY(&in.data, &out.data, sizeof in.data);
        TEST_ASSERT_EQUAL_UINT(in.id, out.id);
        TEST_ASSERT_EQUAL_UINT(in.len, out.len);
        TEST_ASSERT_TRUE(out.fd && out.extended);
        TEST_ASSERT_EQUAL_UINT(123456789ULL, ts);
    }
}

static void test_candumpParse_MalformedLines_AreRejectedWithAReason(void)
{
    static const char *const bad[][2] = {
        {"1700000000.000000 vcan0 123#00", "expected '('"},
        {"(17x) vcan0 123#00", "bad timestamp"},
        {"(1.) vcan0 123#00", "bad timestamp"},
        {"(1.000000)vcan0 123#00", "expected a space"},
        {"(1.000000) vcan0", "missing interface name or frame"},
        {"(1.000000) vcan0 #00", "missing CAN ID"},
        {"(1.000000) vcan0 1234#00", "3 (standard) or 8 (extended)"},
        {"(1.000000) vcan0 123456789#00", "3 (standard) or 8 (extended)"},
        {"(1.000000) vcan0 800#00", "above 0x7FF"},
        {"(1.000000) vcan0 20000000#00", "above 0x1FFFFFFF"},
        {"(1.000000) vcan0 12G#00", "expected '#'"},
        {"(1.000000) vcan0 123#0", "odd number"},
        {"(1.000000) vcan0 123#000102030405060708", "longer than 8"},
        {"(1.000000) vcan0 123##0000102030405060708", "not a valid CAN FD length"},
        {"(1.000000) vcan0 123##", "flags nibble"},
        {"(1.000000) vcan0 123#R", "remote"},
        {"(1.000000) vcan0 123#00 zz", "unexpected characters"},
        {"(1.000000) vcan0 123#0011_9", "DLC suffix"},
    };
    size_t i;
    for (i = 0U; i < sizeof bad / sizeof bad[0]; ++i) {
        imuq_can_frame_t f = make_frame(0x55U, false, false, 1U, NULL);
        uint64_t ts = 77U;
        char err[128] = "";
        int rc = imuq_candump_parse_line(bad[i][0], &f, &ts, NULL, 0U, err, sizeof err);
        if (rc != IMUQ_TR_MALFORMED || strstr(err, bad[i][1]) == NULL) {
            imuq_test_printf("line \"%s\": rc %d, error \"%s\", expected \"%s\"\n", bad[i][0], rc,
                             err, bad[i][1]);
        }
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, rc);
        TEST_ASSERT_NOT_NULL(strstr(err, bad[i][1]));
        TEST_ASSERT_EQUAL_HEX(0x55U, f.id); /* outputs untouched */
        TEST_ASSERT_EQUAL_UINT(77U, ts);
    }
}

static void test_candumpReader_MalformedLines_GiveLineNumberedErrorsAndGoOn(void)
{
    imuq_transport_t t;
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    const char *path = "test/data/host_candump_malformed.log";
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_candump_open_read(&t, path));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_UINT(8U, f.len);
    TEST_ASSERT_EQUAL_UINT(1700000000000000ULL, ts);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_UINT(3U, f.len);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_malformed.log:5: CAN ID must have 3 (standard) or 8 "
               "(extended) hex digits",
               t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_malformed.log:6: expected '(' and a timestamp at the "
               "start of the line",
               t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_TRUE(f.fd && f.extended);
    TEST_ASSERT_EQUAL_UINT(12U, f.len);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_malformed.log:8: odd number of hex digits in the data",
               t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_END, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_UINT(3U, t.received);
    imuq_transport_close(&t);
    imuq_transport_close(&t); /* twice is harmless */
}

/* A NUL byte costs its own line only ("NUL byte in the line"): the reader used to take it for
 * the end of a too-long line, swallowed the next line (its valid frame was lost) and reported
 * every later error one line too early. A line over 511 bytes likewise costs only itself. */
static void test_candumpReader_NulByteOrLongLine_CostsThatLineOnly(void)
{
    imuq_transport_t t;
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    const char *path = "test/data/host_candump_nul.log";
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_candump_open_read(&t, path));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_nul.log:1: NUL byte in the line", t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_HEX(0x125U, f.id);
    TEST_ASSERT_EQUAL_UINT(8U, f.len);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_nul.log:3: expected '(' and a timestamp at the start of "
               "the line",
               t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED, imuq_transport_recv(&t, &f, &ts, 0));
    ASSERT_STR("test/data/host_candump_nul.log:4: line too long", t.err);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_HEX(0x126U, f.id);
    TEST_ASSERT_EQUAL_UINT(2U, f.len);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_END, imuq_transport_recv(&t, &f, &ts, 0));
    TEST_ASSERT_EQUAL_UINT(2U, t.received);
    imuq_transport_close(&t);
}

static void test_candumpReader_MissingFile_GivesClearError(void)
{
    imuq_transport_t t;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_candump_open_read(&t, "test/data/no-such.log"));
    TEST_ASSERT_NOT_NULL(strstr(t.err, "test/data/no-such.log: cannot open"));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_transport_recv(&t, NULL, NULL, 0));
    imuq_transport_close(&t);
}

/* Writes frames through a file transport and reads the whole file back. */
static size_t slurp(const char *path, uint8_t *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t n;
    if (f == NULL) {
        return 0U;
    }
    n = fread(buf, 1U, cap, f);
    fclose(f);
    return n;
}

static void temp_path(char *buf, size_t len, const char *suffix)
{
    int fd;
    (void)snprintf(buf, len, "/tmp/imuq_test_XXXXXX");
    fd = mkstemp(buf);
    TEST_ASSERT_TRUE(fd >= 0);
    (void)close(fd);
    (void)unlink(buf);
    (void)strncat(buf, suffix, len - strlen(buf) - 1U);
}

static void test_candumpWriter_File_HoldsOneLinePerFrame(void)
{
    static const uint8_t d[2] = {0x01, 0x02};
    imuq_can_frame_t a = make_frame(0x123U, false, false, 2U, d);
    imuq_can_frame_t b = make_frame(0x18FF0102U, true, false, 2U, d);
    const char expected[] = "(1700000000.000000) vcan0 123#0102\n"
                            "(1700000000.005000) vcan0 18FF0102#0102\n";
    char path[64];
    uint8_t buf[256];
    imuq_transport_t t;
    temp_path(path, sizeof path, ".log");
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_candump_open_write(&t, path, "vcan0"));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&t, &a, 1700000000000000ULL));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&t, &b, 1700000000005000ULL));
    a.len = 9U;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_transport_send(&t, &a, 0U)); /* invalid frame */
    TEST_ASSERT_EQUAL_UINT(2U, t.sent);
    imuq_transport_close(&t);
    TEST_ASSERT_EQUAL_UINT(sizeof expected - 1U, slurp(path, buf, sizeof buf));
    TEST_ASSERT_EQUAL_MEMORY(expected, buf, sizeof expected - 1U);
    (void)unlink(path);
}

/* ---- pcap ---------------------------------------------------------------------------------- */

static const uint8_t k_pcap_global[24] = {0xD4, 0xC3, 0xB2, 0xA1, 0x02, 0x00, 0x04, 0x00,
                                          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                                          0xFF, 0xFF, 0x00, 0x00, 0xE3, 0x00, 0x00, 0x00};

/* 1700000000 s = 0x6553F100, 250000 us = 0x0003D090 */
static const uint8_t k_pcap_std[32] = {
    0x00, 0xF1, 0x53, 0x65, 0x90, 0xD0, 0x03, 0x00, 0x10, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00,
    0x00, /* record header */
    0x00, 0x00, 0x01, 0x23, 0x03, 0x00, 0x00, 0x00, 0xAA, 0xBB, 0xCC, 0x00, 0x00, 0x00, 0x00,
    0x00};
static const uint8_t k_pcap_ext[32] = {
    0x00, 0xF1, 0x53, 0x65, 0x91, 0xD0, 0x03, 0x00, 0x10, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00,
    0x00, 0x98, 0xFF, 0x01, 0x02, 0x08, 0x00, 0x00, 0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06,
    0x07, 0x08};

static void test_pcapGlobalHeader_IsLinkType227LittleEndian(void)
{
    uint8_t h[24];
    imuq_pcap_global_header(h);
    TEST_ASSERT_EQUAL_MEMORY(k_pcap_global, h, 24U);
}

static void test_pcapRecord_ClassicFrames_MatchHandWrittenBytes(void)
{
    static const uint8_t abc[3] = {0xAA, 0xBB, 0xCC};
    static const uint8_t d8[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    imuq_can_frame_t s = make_frame(0x123U, false, false, 3U, abc);
    imuq_can_frame_t e = make_frame(0x18FF0102U, true, false, 8U, d8);
    uint8_t rec[100];
    memset(rec, 0xEE, sizeof rec);
    TEST_ASSERT_EQUAL_UINT(32U, imuq_pcap_record(rec, sizeof rec, &s, 1700000000250000ULL));
    TEST_ASSERT_EQUAL_MEMORY(k_pcap_std, rec, 32U);
    TEST_ASSERT_EQUAL_HEX(0xEEU, rec[32]); /* nothing written past the record */
    TEST_ASSERT_EQUAL_UINT(32U, imuq_pcap_record(rec, sizeof rec, &e, 1700000000250001ULL));
    TEST_ASSERT_EQUAL_MEMORY(k_pcap_ext, rec, 32U);
    TEST_ASSERT_EQUAL_UINT(0U, imuq_pcap_record(rec, 31U, &e, 0U)); /* too small */
}

static void test_pcapRecord_FdFrame_Is72BytesWithFdfFlag(void)
{
    uint8_t d[12];
    uint8_t expected[88];
    uint8_t rec[100];
    imuq_can_frame_t f;
    uint8_t i;
    for (i = 0U; i < 12U; ++i) {
        d[i] = (uint8_t)(0x10U + i);
    }
    f = make_frame(0x150U, false, true, 12U, d);
    memset(expected, 0, sizeof expected);
    expected[0] = 0x01U; /* ts 1.000002 */
    expected[4] = 0x02U;
    expected[8] = 72U;
    expected[12] = 72U;
    expected[16] = 0x00U;
    expected[17] = 0x00U;
    expected[18] = 0x01U;
    expected[19] = 0x50U;
    expected[20] = 12U;
    expected[21] = 0x04U; /* CANFD_FDF */
    memcpy(expected + 24, d, 12U);
    TEST_ASSERT_EQUAL_UINT(88U, imuq_pcap_record(rec, sizeof rec, &f, 1000002ULL));
    TEST_ASSERT_EQUAL_MEMORY(expected, rec, 88U);
}

static void test_pcapWriter_File_IsHeaderThenRecords(void)
{
    static const uint8_t abc[3] = {0xAA, 0xBB, 0xCC};
    imuq_can_frame_t s = make_frame(0x123U, false, false, 3U, abc);
    char path[64];
    uint8_t buf[256];
    imuq_transport_t t;
    temp_path(path, sizeof path, ".pcap");
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_pcap_open_write(&t, path));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&t, &s, 1700000000250000ULL));
    imuq_transport_close(&t);
    TEST_ASSERT_EQUAL_UINT(24U + 32U, slurp(path, buf, sizeof buf));
    TEST_ASSERT_EQUAL_MEMORY(k_pcap_global, buf, 24U);
    TEST_ASSERT_EQUAL_MEMORY(k_pcap_std, buf + 24, 32U);
    (void)unlink(path);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_pcap_open_write(&t, "/nonexistent-dir/x.pcap"));
    TEST_ASSERT_NOT_NULL(strstr(t.err, "cannot create"));
}

/* ---- in-memory bus ------------------------------------------------------------------------- */

static void test_memBus_RoundTrip_KeepsOrderAndCountsDropsWhenFull(void)
{
    imuq_can_frame_t store[4];
    uint64_t ts_store[4];
    imuq_mem_bus_t bus;
    imuq_transport_t tx;
    imuq_transport_t rx;
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    uint32_t i;
    imuq_mem_bus_init(&bus, store, ts_store, 4U);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_mem_open(&tx, &bus));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_mem_open(&rx, &bus));
    for (i = 0U; i < 5U; ++i) {
        uint8_t d[1];
        d[0] = (uint8_t)i;
        f = make_frame(0x100U + i, false, false, 1U, d);
        TEST_ASSERT_EQUAL_INT(i < 4U ? IMUQ_TR_OK : IMUQ_TR_DROPPED,
                              imuq_transport_send(&tx, &f, 1000U * i));
    }
    TEST_ASSERT_EQUAL_UINT(4U, tx.sent);
    TEST_ASSERT_EQUAL_UINT(1U, tx.dropped);
    for (i = 0U; i < 2U; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&rx, &f, &ts, 0));
        TEST_ASSERT_EQUAL_HEX(0x100U + i, f.id);
        TEST_ASSERT_EQUAL_UINT(i, f.data[0]);
        TEST_ASSERT_EQUAL_UINT(1000U * i, ts);
    }
    /* wrap around the ring */
    f = make_frame(0x7FFU, false, false, 0U, NULL);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&tx, &f, 9U));
    for (i = 2U; i < 4U; ++i) {
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&rx, &f, &ts, 0));
        TEST_ASSERT_EQUAL_HEX(0x100U + i, f.id);
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&rx, &f, &ts, 0));
    TEST_ASSERT_EQUAL_HEX(0x7FFU, f.id);
    TEST_ASSERT_EQUAL_UINT(9U, ts);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_END, imuq_transport_recv(&rx, &f, &ts, 0));
    TEST_ASSERT_EQUAL_UINT(5U, rx.received);
    imuq_transport_close(&tx);
    imuq_transport_close(&rx);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_transport_send(&tx, &f, 0U)); /* closed */
}

static void test_memBus_NoStorage_IsAnError(void)
{
    imuq_mem_bus_t bus;
    imuq_transport_t t;
    imuq_mem_bus_init(&bus, NULL, NULL, 8U);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_mem_open(&t, &bus));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_mem_open(&t, NULL));
}

static void test_frameHelpers_LengthCodesAndValidity(void)
{
    static const uint8_t lens[16] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
    uint8_t dlc;
    imuq_can_frame_t f = make_frame(0x1FFFFFFFU, true, true, 64U, NULL);
    for (dlc = 0U; dlc < 16U; ++dlc) {
        TEST_ASSERT_EQUAL_UINT(lens[dlc], imuq_can_dlc_to_len(dlc));
        TEST_ASSERT_EQUAL_UINT(dlc, imuq_can_len_to_dlc(lens[dlc]));
    }
    TEST_ASSERT_TRUE(imuq_can_frame_valid(&f));
    f.id = 0x20000000U;
    TEST_ASSERT_FALSE(imuq_can_frame_valid(&f));
    f = make_frame(0x7FFU, false, true, 20U, NULL);
    TEST_ASSERT_TRUE(imuq_can_frame_valid(&f));
    f.len = 21U;
    TEST_ASSERT_FALSE(imuq_can_frame_valid(&f));
    f.fd = false;
    f.len = 8U;
    TEST_ASSERT_TRUE(imuq_can_frame_valid(&f));
    TEST_ASSERT_FALSE(imuq_can_frame_valid(NULL));
}

/* ---- SocketCAN ----------------------------------------------------------------------------- */

static void test_socketcan_RoundTripOnVcan0_OrSkippedWithTheReason(void)
{
    char reason[128];
    imuq_transport_t tx;
    imuq_transport_t rx;
    imuq_can_frame_t f;
    imuq_can_frame_t g;
    uint64_t ts = 0U;
    uint8_t d[64];
    uint8_t i;
    if (!imuq_socketcan_available(reason, sizeof reason)) {
        /* The clear error the tools print, then skip: make test-socketcan runs the real round
         * trip inside a QEMU-booted kernel with vcan. */
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_socketcan_open(&tx, "vcan0", false));
        ASSERT_STR("SocketCAN unavailable: this kernel has no AF_CAN support", tx.err);
        TEST_IGNORE_MESSAGE("SocketCAN unavailable: this kernel has no AF_CAN support "
                            "(make test-socketcan runs the round trip under QEMU)");
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_socketcan_open(&tx, "imuqnone9", false));
    ASSERT_STR("interface imuqnone9 not found \xE2\x80\x94 create it with: ip link add dev "
               "imuqnone9 type vcan && ip link set up imuqnone9",
               tx.err);
    if (imuq_socketcan_open(&rx, "vcan0", false) != IMUQ_TR_OK) {
        TEST_IGNORE_MESSAGE("AF_CAN present but no vcan0 interface: round trip skipped");
    }
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_socketcan_open(&tx, "vcan0", false));
    for (i = 0U; i < 8U; ++i) {
        d[i] = (uint8_t)(0xC0U + i);
    }
    f = make_frame(0x1234567U, true, false, 8U, d);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&tx, &f, 0U));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&rx, &g, &ts, 1000));
    TEST_ASSERT_EQUAL_MEMORY(&f.data, &g.data, sizeof f.data);
    TEST_ASSERT_EQUAL_UINT(f.id, g.id);
    TEST_ASSERT_TRUE(g.extended && !g.fd);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_TIMEOUT, imuq_transport_recv(&rx, &g, &ts, 10));
    imuq_transport_close(&tx);
    imuq_transport_close(&rx);
}

/* ---- SLCAN ---------------------------------------------------------------------------------- */

static void test_slcan_FormatAndParse_RoundTrip(void)
{
    imuq_can_frame_t f;
    imuq_can_frame_t g;
    char line[40];
    char err[128];
    memset(&f, 0, sizeof f);
    f.id = 0x1003E82AU;
    f.extended = true;
    f.len = 8U;
    for (uint8_t i = 0U; i < 8U; i++) {
        f.data[i] = (uint8_t)(0xA0U + i);
    }
    TEST_ASSERT_EQUAL_UINT(27U, imuq_slcan_format(line, sizeof line, &f));
    TEST_ASSERT_TRUE(strcmp(line, "T1003E82A8A0A1A2A3A4A5A6A7\r") == 0);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_slcan_parse_line(line, 26U, &g, err, sizeof err));
    TEST_ASSERT_EQUAL_HEX(f.id, g.id);
    TEST_ASSERT_TRUE(g.extended);
    TEST_ASSERT_EQUAL_MEMORY(f.data, g.data, 8U);
    f.id = 0x70AU;
    f.extended = false;
    f.len = 1U;
    f.data[0] = 0x7FU;
    TEST_ASSERT_EQUAL_UINT(8U, imuq_slcan_format(line, sizeof line, &f));
    TEST_ASSERT_TRUE(strcmp(line, "t70A17F\r") == 0);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_slcan_parse_line("t70A17F1234", 11U, &g, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(1U, g.len); /* time stamp ignored */
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_slcan_parse_line("t0000", 5U, &g, err, sizeof err));
    TEST_ASSERT_EQUAL_UINT(0U, g.len);
    /* FD frames and small buffers: 0. */
    f.fd = true;
    TEST_ASSERT_EQUAL_UINT(0U, imuq_slcan_format(line, sizeof line, &f));
    f.fd = false;
    TEST_ASSERT_EQUAL_UINT(0U, imuq_slcan_format(line, 7U, &f));
}

static void test_slcan_BadLines_AreMalformedAndCommandsSkipped(void)
{
    imuq_can_frame_t g;
    char err[128];
    const char *bad[] = {"t12", "t12G1AA", "t1239AABBCCDDEEFF001122", "t1232AA", "t1231AAB",
                         "T2000000010", "t8001AA", "t1231ZZ", "t1231AA12G4"};
    for (size_t i = 0U; i < sizeof bad / sizeof bad[0]; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_MALFORMED,
                              imuq_slcan_parse_line(bad[i], strlen(bad[i]), &g, err, sizeof err));
        TEST_ASSERT_TRUE(err[0] != '\0');
    }
    const char *skip[] = {"", "S6", "O", "C", "z", "Z", "V0101", "F00"};
    for (size_t i = 0U; i < sizeof skip / sizeof skip[0]; i++) {
        TEST_ASSERT_EQUAL_INT(IMUQ_TR_END,
                              imuq_slcan_parse_line(skip[i], strlen(skip[i]), &g, err, sizeof err));
    }
    imuq_transport_t t;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_slcan_open(&t, "pty:/nonexistent-dir/x", 500000U));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_slcan_open(&t, "/nonexistent-tty", 500000U));
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_slcan_open(&t, "pty:x", 123U));
}

/* Reads from fd until n bytes or 1 s. */
static size_t read_some(int fd, char *buf, size_t n)
{
    size_t got = 0U;
    while (got < n) {
        struct pollfd p = {fd, POLLIN, 0};
        if (poll(&p, 1U, 1000) <= 0) {
            break;
        }
        const ssize_t r = read(fd, buf + got, n - got);
        if (r <= 0) {
            break;
        }
        got += (size_t)r;
    }
    return got;
}

static void test_slcan_PseudoTerminal_CarriesFramesAndAnswersCommands(void)
{
    char link[64];
    imuq_transport_t t;
    (void)snprintf(link, sizeof link, "/tmp/imuq-slcan-test-%ld", (long)getpid());
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_slcan_open(&t, link, 500000U)); /* no such tty */
    char dev[80];
    (void)snprintf(dev, sizeof dev, "pty:%s", link);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_slcan_open(&t, dev, 500000U));
    const int peer = open(link, O_RDWR | O_NOCTTY);
    TEST_ASSERT_TRUE(peer >= 0);
    struct termios tio;
    if (tcgetattr(peer, &tio) == 0) {
        cfmakeraw(&tio);
        (void)tcsetattr(peer, TCSANOW, &tio);
    }
    char buf[64];
    TEST_ASSERT_EQUAL_UINT(7U, read_some(peer, buf, 7U)); /* the adapter set-up */
    TEST_ASSERT_EQUAL_MEMORY("C\rS6\rO\r", buf, 7U);
    /* Commands are acknowledged; frames are delivered. */
    const char in[] = "S6\rF\rt70A100\r";
    TEST_ASSERT_EQUAL_INT((int)strlen(in), (int)write(peer, in, strlen(in)));
    imuq_can_frame_t f;
    uint64_t ts = 0U;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_recv(&t, &f, &ts, 1000));
    TEST_ASSERT_EQUAL_HEX(0x70AU, f.id);
    TEST_ASSERT_EQUAL_UINT(1U, f.len);
    TEST_ASSERT_EQUAL_UINT(2U, t.ignored);
    TEST_ASSERT_EQUAL_UINT(5U, read_some(peer, buf, 5U));
    TEST_ASSERT_EQUAL_MEMORY("\rF00\r", buf, 5U);
    f.id = 0x18AU;
    f.len = 2U;
    f.data[0] = 0x12U;
    f.data[1] = 0x34U;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_OK, imuq_transport_send(&t, &f, 0U));
    TEST_ASSERT_EQUAL_UINT(10U, read_some(peer, buf, 10U));
    TEST_ASSERT_EQUAL_MEMORY("t18A21234\r", buf, 10U);
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_TIMEOUT, imuq_transport_recv(&t, &f, &ts, 0));
    f.fd = true;
    f.len = 12U;
    TEST_ASSERT_EQUAL_INT(IMUQ_TR_ERROR, imuq_transport_send(&t, &f, 0U));
    (void)close(peer);
    imuq_transport_close(&t);
    (void)unlink(link);
}

int main(void)
{
    imuq_test_begin("test_host_transport");
    RUN_TEST(test_candumpFormat_StandardFrame_MatchesCandumpL);
    RUN_TEST(test_candumpFormat_ExtendedShortAndEmptyFrames);
    RUN_TEST(test_candumpFormat_FdFrame_UsesDoubleHashAndFlagsNibble);
    RUN_TEST(test_candumpFormat_InvalidFrameOrSmallBuffer_ReturnsZero);
    RUN_TEST(test_candumpParse_StandardFrame_GivesIdDataAndTime);
    RUN_TEST(test_candumpParse_ExtendedFdLowercaseAndDots_AreAccepted);
    RUN_TEST(test_candumpParse_FormatOutput_RoundTrips);
    RUN_TEST(test_candumpParse_MalformedLines_AreRejectedWithAReason);
    RUN_TEST(test_candumpReader_MalformedLines_GiveLineNumberedErrorsAndGoOn);
    RUN_TEST(test_candumpReader_NulByteOrLongLine_CostsThatLineOnly);
    RUN_TEST(test_candumpReader_MissingFile_GivesClearError);
    RUN_TEST(test_candumpWriter_File_HoldsOneLinePerFrame);
    RUN_TEST(test_pcapGlobalHeader_IsLinkType227LittleEndian);
    RUN_TEST(test_pcapRecord_ClassicFrames_MatchHandWrittenBytes);
    RUN_TEST(test_pcapRecord_FdFrame_Is72BytesWithFdfFlag);
    RUN_TEST(test_pcapWriter_File_IsHeaderThenRecords);
    RUN_TEST(test_memBus_RoundTrip_KeepsOrderAndCountsDropsWhenFull);
    RUN_TEST(test_memBus_NoStorage_IsAnError);
    RUN_TEST(test_frameHelpers_LengthCodesAndValidity);
    RUN_TEST(test_socketcan_RoundTripOnVcan0_OrSkippedWithTheReason);
    RUN_TEST(test_slcan_FormatAndParse_RoundTrip);
    RUN_TEST(test_slcan_BadLines_AreMalformedAndCommandsSkipped);
    RUN_TEST(test_slcan_PseudoTerminal_CarriesFramesAndAnswersCommands);
    return imuq_test_end();
}
