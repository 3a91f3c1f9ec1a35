# mingw-w64.cmake: CMake toolchain for Debian's MinGW-w64 cross compiler (g++-mingw-w64-x86-64-posix, the posix
# thread model that std::thread needs). Used by the `windows` preset; the binaries run under Wine
# (Tools/Terramechanics/windows_tests.sh). Nothing is searched in the host's /usr/include or /usr/lib.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(ACRES_MINGW_TRIPLE x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${ACRES_MINGW_TRIPLE}-gcc-posix)
set(CMAKE_CXX_COMPILER ${ACRES_MINGW_TRIPLE}-g++-posix)
set(CMAKE_RC_COMPILER ${ACRES_MINGW_TRIPLE}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${ACRES_MINGW_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Static runtime: the test binary runs under Wine without the MinGW DLLs beside it.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static -static-libgcc -static-libstdc++")
