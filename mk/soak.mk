# mk/soak.mk -- long run.
#
#   make soak [SOAK_N=10000000]   10^7 updates of each filter (float and fixed Madgwick, and
#                                 the robust filter when its sources are listed) on random
#                                 physical motion with noise; checks the norm after every
#                                 update and the error against truth (bounds in test/soak/soak.c).
SOAK_N ?= 10000000
SOAK_BIN := $(BUILD)/bin/imuq-soak
SOAK_DEFS := $(if $(strip $(IMUQ_SRCS_ROBUST)),-DSOAK_ROBUST_F32) \
	     $(if $(strip $(IMUQ_SRCS_ROBUST_FIXED)),-DSOAK_ROBUST_Q30)

.PHONY: soak

$(SOAK_BIN): test/soak/soak.c $(IMUQ_LIB) sources.mk
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(SOAK_DEFS) $(LDFLAGS_ALL) -o $@ $< $(IMUQ_LIB) $(LDLIBS_ALL)

soak: $(SOAK_BIN)
	@$(SOAK_BIN) $(SOAK_N)
