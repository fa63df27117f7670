# A project outside srs that finds the installed package and links srs::core.
cmake_minimum_required(VERSION 3.25)
project(srs_consumer LANGUAGES C CXX)
find_package(srs REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE srs::core)
