# Options for gridlight's own targets (never applied to third-party code).
add_library(gridlight_options INTERFACE)
add_library(gridlight::options ALIAS gridlight_options)
target_compile_options(gridlight_options INTERFACE
  -Wall -Wextra
  # `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};` zero-initialises the rest, which is the point.
  -Wno-missing-field-initializers
  # GCC 12 at -O3 reports impossible std::string copies as overlapping (GCC bug 105651): a false positive.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # The CPU mirror evaluates the shared shader math (shaders/shared) bit-identically to the GPU only
  # when the compiler does not fuse a*b+c into an FMA behind our back.
  -ffp-contract=off)
if(GRIDLIGHT_WERROR)
  target_compile_options(gridlight_options INTERFACE -Werror)
endif()
if(GRIDLIGHT_SANITIZE)
  target_compile_options(gridlight_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(gridlight_options INTERFACE -fsanitize=address,undefined)
endif()
if(GRIDLIGHT_FUZZ)
  # Coverage instrumentation for libFuzzer plus ASan and UBSan on gridlight's own code; the fuzz targets
  # (tests/fuzz) link the fuzzer runtime themselves. Third-party libraries stay uninstrumented.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRIDLIGHT_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  target_compile_options(gridlight_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined)
  target_link_options(gridlight_options INTERFACE -fsanitize=address,undefined)
endif()
# GLM: radians everywhere, depth range [0, 1] as in Vulkan.
target_compile_definitions(gridlight_options INTERFACE GLM_FORCE_RADIANS GLM_FORCE_DEPTH_ZERO_TO_ONE)
