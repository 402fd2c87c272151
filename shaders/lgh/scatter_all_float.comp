#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_float : require
#define LGH_FIXED 0
#include "lgh/common.glsl"
#include "lgh/scatter_all.glsl"
