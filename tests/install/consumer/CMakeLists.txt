# A downstream project: find_package(throwkit) from an install prefix and use throwkit::robots.
cmake_minimum_required(VERSION 3.16)
project(throwkit_consumer LANGUAGES CXX)
find_package(throwkit REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE throwkit::robots)
