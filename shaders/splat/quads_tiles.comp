#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// lgh-splat-quads with tile culling: quads.glsl with the quads culled and shrunk against lgh-splat-tiles'
// receiver boxes (SPLAT_TILE_CULL).
#define SPLAT_TILE_CULL
#include "quads.glsl"
