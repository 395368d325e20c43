# mk/host_sim.mk -- host simulator (issue 6, host side). Owner: H4.
#
#   make tools            build/bin/imuq-sim, build/bin/imuq-canrx (with plain `make`)
#   make run [CAN=vcan0]  the built-in scenario -> build/run/{imuq.log,imuq.pcap,
#                         orientation.svg,orientation.csv}, decoded again by imuq-canrx
#   make test-socketcan   the real SocketCAN round trip (classic + FD) on vcan0: directly
#                         where the host has AF_CAN and vcan, else inside a QEMU-booted
#                         Debian kernel (see docs/host-sim.md)

IMUQ_TEST_HOST_test_host_transport := 1
