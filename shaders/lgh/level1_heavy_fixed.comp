#version 460
#extension GL_GOOGLE_include_directive : require
#define LGH_HEADER_WRITE
#define LGH_FIXED 1
#define MODE 1
#include "lgh/common.glsl"
#include "lgh/level1.glsl"
