#version 460
#extension GL_GOOGLE_include_directive : require
#define LGH_FIXED 0
#define MODE 3
#include "lgh/common.glsl"
#include "lgh/level1.glsl"
