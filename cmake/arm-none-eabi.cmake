# Toolchain: Debian's gcc-arm-none-eabi (GCC 12) with picolibc, bare metal, for a Cortex-R
# with a double-precision FPU. RTPLAN_ARM_CPU: cortex-r52 (-mfpu=neon-fp-armv8; runs on
# qemu-system-arm -M virt -cpu max) or cortex-r5 (-mfpu=vfpv3-d16; -M none -cpu cortex-r5f).
# -mfpu=fp-armv8 would link single-precision-only libraries: doubles become __aeabi_d* calls.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(RTPLAN_ARM_CPU "cortex-r52" CACHE STRING "cortex-r52 or cortex-r5")
if(RTPLAN_ARM_CPU STREQUAL "cortex-r52")
  set(rtplan_fpu neon-fp-armv8)
else()
  set(rtplan_fpu vfpv3-d16)
endif()
# -Wno-psabi: GCC notes that std::span parameter passing changed in GCC 7.1 (no mixed-ABI code here).
set(CMAKE_CXX_FLAGS_INIT "-mcpu=${RTPLAN_ARM_CPU} -mfpu=${rtplan_fpu} -mfloat-abi=hard --specs=picolibcpp.specs -Wno-psabi")
set(CMAKE_C_FLAGS_INIT "${CMAKE_CXX_FLAGS_INIT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
