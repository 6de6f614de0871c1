# An outside project using an installed hexgap through find_package
# (tests/consumer_install.sh builds it against a fresh install).
cmake_minimum_required(VERSION 3.20)
project(hexgap_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hexgap 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexgap::hexgap)
