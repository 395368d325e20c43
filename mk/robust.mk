# mk/robust.mk -- the robust filter (issue 9): library objects, test suites, cross objects.
#
# The top-level Makefile does not (yet) put IMUQ_SRCS_ROBUST / IMUQ_SRCS_ROBUST_FIXED into
# libimuq.a nor IMUQ_TESTS_ROBUST into `make test` (CMakeLists.txt does). Until it does, add
# them here; each block switches itself off once the Makefile lists the files itself.
ROBUST_LIB_SRCS := $(IMUQ_SRCS_ROBUST) $(IMUQ_SRCS_ROBUST_FIXED)

ifeq ($(filter src/robust_f32.c,$(IMUQ_LIB_SRCS)),)
ROBUST_LIB_OBJS := $(ROBUST_LIB_SRCS:%.c=$(BUILD)/obj/%.o)
$(IMUQ_LIB): $(ROBUST_LIB_OBJS)
$(foreach t,$(CROSS_TARGETS),$(eval cross-$(t): $(ROBUST_LIB_SRCS:%.c=$(BUILD)/cross/$(t)/%.o)))
-include $(ROBUST_LIB_OBJS:.o=.d)
endif

ifeq ($(filter $(firstword $(IMUQ_TESTS_ROBUST)),$(IMUQ_TESTS)),)
ROBUST_TEST_BINS := $(IMUQ_TESTS_ROBUST:%=$(BUILD)/test/%)
IMUQ_TEST_BINS += $(ROBUST_TEST_BINS)
test: $(ROBUST_TEST_BINS)
endif
