#version 460
#extension GL_GOOGLE_include_directive : require
#define LGH_FIXED 1
#define LGH_GATHER_DIRTY 1
#include "lgh/common.glsl"
#include "lgh/gather.glsl"
