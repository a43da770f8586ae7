# Installs the CLI, the public headers (with the header-only embedded reader
# and the generated setplay/version.hpp), the static libraries, an exported
# CMake package (`find_package(setplay)`, `setplay::frontend`, ...,
# `setplay::driver` (lint, fmt, convert, encode as library calls),
# `setplay::runtime` (the engine robots link), `setplay::embedded`) and relocatable pkg-config files.
include(CMakePackageConfigHelpers)

set(SETPLAY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/setplay)

install(TARGETS setplaytool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS setplay_diagnostics setplay_ir setplay_geometry setplay_frontend setplay_semantic setplay_backends
                setplay_driver setplay_runtime setplay_embedded
        EXPORT setplayTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(dir diagnostics ir geometry frontend semantic backends driver runtime)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/setplay/embedded DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/setplay)
install(FILES ${SETPLAY_GENERATED_INCLUDE}/setplay/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/setplay)
install(EXPORT setplayTargets NAMESPACE setplay:: DESTINATION ${SETPLAY_CMAKE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/setplayConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/setplayConfig.cmake
                              INSTALL_DESTINATION ${SETPLAY_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/setplayConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/setplayConfig.cmake ${PROJECT_BINARY_DIR}/setplayConfigVersion.cmake
        DESTINATION ${SETPLAY_CMAKE_DIR})

# pkg-config files that find the prefix from their own place (${pcfiledir}),
# so that an install moved or made with `--prefix` elsewhere still works.
set(SETPLAY_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${SETPLAY_PC_DIR}")
  message(FATAL_ERROR "CMAKE_INSTALL_LIBDIR must be relative to the prefix for the relocatable setplay.pc")
endif()
file(RELATIVE_PATH SETPLAY_PC_TO_PREFIX /prefix/${SETPLAY_PC_DIR} /prefix)
string(REGEX REPLACE "/$" "" SETPLAY_PC_TO_PREFIX "${SETPLAY_PC_TO_PREFIX}")
foreach(pc setplay setplay-embedded)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${PROJECT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/${pc}.pc DESTINATION ${SETPLAY_PC_DIR})
endforeach()
