# Compiler warnings for psd's own targets (never for system headers).
add_library(psd_warnings INTERFACE)
target_compile_options(psd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict -Wno-maybe-uninitialized)
if(PSD_WERROR)
  target_compile_options(psd_warnings INTERFACE -Werror)
endif()
