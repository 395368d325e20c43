# A tiny application that uses an installed imuq through find_package (CI's install check).
cmake_minimum_required(VERSION 3.16)
project(imuq_consumer LANGUAGES C)
find_package(imuq 0.1 CONFIG REQUIRED)
add_executable(app main.c)
target_link_libraries(app PRIVATE imuq::imuq)
