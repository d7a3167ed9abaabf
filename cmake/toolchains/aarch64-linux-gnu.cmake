# Toolchain for the arm64 companion board (docs/ARM64.md): Debian's cross compiler
# (crossbuild-essential-arm64) against the arm64 sysroot of scripts/cross_arm64.sh;
# programs and tests run on the host under qemu-user.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# No fused multiply-add contraction: GCC contracts a*b+c into one FMA on arm64, never
# on baseline x86-64, so without this the arm64 build computes other last bits than
# the x86 ground station (and than the tests' expected values, docs/ARM64.md).
set(CMAKE_C_FLAGS_INIT "-ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")

# The sysroot: -DPASILLO_ARM64_SYSROOT=..., else $PASILLO_ARM64_SYSROOT, else out/sysroot-arm64.
if(NOT PASILLO_ARM64_SYSROOT)
  if(DEFINED ENV{PASILLO_ARM64_SYSROOT})
    set(PASILLO_ARM64_SYSROOT "$ENV{PASILLO_ARM64_SYSROOT}")
  else()
    get_filename_component(PASILLO_ARM64_SYSROOT "${CMAKE_CURRENT_LIST_DIR}/../../out/sysroot-arm64" ABSOLUTE)
  endif()
endif()
set(PASILLO_ARM64_SYSROOT "${PASILLO_ARM64_SYSROOT}" CACHE PATH "The arm64 sysroot (scripts/cross_arm64.sh)")
# try_compile projects see the same sysroot.
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PASILLO_ARM64_SYSROOT)
set(CMAKE_SYSROOT "${PASILLO_ARM64_SYSROOT}")

# Libraries, headers and CMake packages from the sysroot only; programs
# (fastddsgen, python3, openssl) from the host.
set(CMAKE_FIND_ROOT_PATH "${PASILLO_ARM64_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# pkg-config (libzstd, liblz4, libnetfilter_queue) reads the sysroot's .pc files.
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${PASILLO_ARM64_SYSROOT}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${PASILLO_ARM64_SYSROOT}/usr/lib/aarch64-linux-gnu/pkgconfig:${PASILLO_ARM64_SYSROOT}/usr/share/pkgconfig")

# Tests and test discovery run the arm64 binaries under qemu-user, the
# sysroot's loader and libraries in place of the host's.
find_program(PASILLO_QEMU_AARCH64 qemu-aarch64-static REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR "${PASILLO_QEMU_AARCH64};-L;${PASILLO_ARM64_SYSROOT}")
