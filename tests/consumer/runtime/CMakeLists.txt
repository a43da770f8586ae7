# A team's agent linking the installed execution engine (docs/runtime.md).
cmake_minimum_required(VERSION 3.25)
project(setplay_runtime_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(setplay 0.1 REQUIRED COMPONENTS frontend runtime)
add_executable(agent agent.cpp)
target_link_libraries(agent PRIVATE setplay::frontend setplay::runtime)
