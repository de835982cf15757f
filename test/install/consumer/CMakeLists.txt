# SPDX-License-Identifier: GPL-3.0-or-later
# A project of its own that finds the installed divsep and links divsep::divsep.
cmake_minimum_required(VERSION 3.16)
project(consumer CXX)
find_package(divsep REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE divsep::divsep)
