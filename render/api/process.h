// render::api process-wide settings. gridlight keeps no global state of its own; it changes exactly these
// process settings, once, and they are documented here:
//
// - glibc heap tuning for Vulkan: the malloc trim threshold is raised to 1 GiB and the mmap threshold to
//   32 MiB (mallopt). lavapipe allocates and frees per frame, and returning that memory to the OS each time
//   slows it 3-5x. Applied by Renderer::create (through render::vk::Context::create); idempotent.
// - No floating-point modes: the GPU renderer behind this API leaves every thread's MXCSR alone. (The CPU
//   mirror, which this API does not expose, sets flush-to-zero/denormals-are-zero on the threads that run its
//   Embree loops, as Embree recommends.)
//
// An engine that tunes its allocator itself may call this earlier; calling it again does nothing new.
#pragma once

namespace render::api {

void apply_process_settings();

}  // namespace render::api
