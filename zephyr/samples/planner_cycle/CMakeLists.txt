# Sample: the planning cycle in a fixed-priority Zephyr thread on the built-in scene.
cmake_minimum_required(VERSION 3.20.0)
find_package(Zephyr REQUIRED HINTS $ENV{ZEPHYR_BASE})
project(rtplan_planner_cycle LANGUAGES CXX)
target_sources(app PRIVATE src/main.cpp)
