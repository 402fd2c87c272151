#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
#define SPLAT_COUNT
#define SPLAT_SELECT 4
#include "splat/splat_frag.glsl"
