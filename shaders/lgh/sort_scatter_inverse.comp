#version 460
#extension GL_GOOGLE_include_directive : require
#define INVERSE 1
#include "lgh/common.glsl"
#include "lgh/sort_scatter.glsl"
