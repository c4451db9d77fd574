# A downstream project: finds the installed naokick and links naokick::naokick.
cmake_minimum_required(VERSION 3.25)
project(naokick_consumer CXX)
find_package(naokick 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE naokick::naokick)
