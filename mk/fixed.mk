# mk/fixed.mk -- integer-only fixed-point math (issue 4). Owner: H2.
#
#   make fixed-report   build build/bin/imuq-fixed-report, print the measured error table of
#                       every fixed-point operation (>= 100,000 random inputs each + boundary
#                       lists, against double references) and write it into docs/fixed-point.md
#                       between the FIXED-REPORT markers.

IMUQ_FIXED_ERR_OBJ := $(BUILD)/obj/test/fixed_err.o
IMUQ_TEST_EXTRA_test_fixed := $(IMUQ_FIXED_ERR_OBJ)
IMUQ_TEST_EXTRA_test_quat_q30 := $(IMUQ_FIXED_ERR_OBJ)

tools: $(BUILD)/bin/imuq-fixed-report

$(BUILD)/bin/imuq-fixed-report: test/fixed_report.c $(IMUQ_FIXED_ERR_OBJ) $(IMUQ_LIB)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -Itest $(LDFLAGS_ALL) -o $@ $< $(IMUQ_FIXED_ERR_OBJ) $(IMUQ_LIB) $(LDLIBS_ALL)

.PHONY: fixed-report
fixed-report: $(BUILD)/bin/imuq-fixed-report
	$(BUILD)/bin/imuq-fixed-report --doc docs/fixed-point.md
-include $(IMUQ_FIXED_ERR_OBJ:.o=.d)
