// GLSL-only helpers for compute dispatches (render::vk::Cmd::dispatch_linear folds 1D ranges into 2D grids).
//
// linear_invocation_index() is a macro, not a function: gl_WorkGroupSize is only the shader's local size after the
// `layout(local_size_x = ...) in;` declaration, and glslang compiles a function defined before it (this header is
// usually included first) with a size of 1 — silently, so every row of a folded dispatch beyond the first would
// overlap the first and threads past 65 x 65535 would never run. A macro expands inside main(), after the layout.
#ifndef GRID_DISPATCH_GLSL
#define GRID_DISPATCH_GLSL

#define linear_invocation_index() \
    (gl_GlobalInvocationID.x + gl_GlobalInvocationID.y * gl_NumWorkGroups.x * gl_WorkGroupSize.x)

#endif
