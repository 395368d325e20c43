# ESP-IDF component manifest (idf-component-manager). The build entry point is the
# idf_component_register branch of CMakeLists.txt, taken when ESP_PLATFORM is defined.
version: "0.1.0"
description: "Quaternion math (float32 and Q1.30), Madgwick and robust orientation filters (IMU, MARG) and CAN orientation frames for IMU firmware; C99, no malloc, no globals"
url: "https://github.com/imuq/imuq"
repository: "https://github.com/imuq/imuq.git"
license: "MIT"
tags:
  - imu
  - ahrs
  - quaternion
  - orientation
  - sensor-fusion
dependencies:
  idf: ">=4.4"
files:
  # what a component needs: CMakeLists.txt, sources.mk, cmake/, include/, src/ (and the docs)
  exclude:
    - "build*/**/*"
    - ".ci/**/*"
    - "host_sim/**/*"
    - "python/**/*"
    - "test/**/*"
    - "examples/**/*"
    - "zephyr/**/*"
    - "mk/**/*"
    - "Makefile"
    - "library.json"
    - "library.properties"
    - ".clang-tidy"
    - ".gitignore"
