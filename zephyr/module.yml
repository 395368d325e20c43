# imuq as a Zephyr module: list it in your west.yml (see README.md, "Install"), then set
# CONFIG_IMUQ=y in prj.conf.
name: imuq
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
