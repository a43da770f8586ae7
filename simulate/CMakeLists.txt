# `setplaytool simulate`'s world: a deterministic kinematic preview (not a
# physics engine), scenario files (TOML) and episodes of one engine per robot
# talking through a lossy channel. Tests and benchmarks link it too.
add_library(setplay_simulate STATIC src/world.cpp src/behaviour.cpp src/episode.cpp src/scenario.cpp)
target_include_directories(setplay_simulate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_simulate PUBLIC setplay::runtime PRIVATE setplay_toml)
setplay_warnings(setplay_simulate)
