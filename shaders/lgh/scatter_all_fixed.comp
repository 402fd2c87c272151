#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_int64 : require
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/scatter_all.glsl"
