# A team's tool using the installed package through its driver library (robot/ is the firmware side).
cmake_minimum_required(VERSION 3.25)
project(setplay_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(setplay 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE setplay::driver)
