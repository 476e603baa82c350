#version 330 core
// The pixel stage of depth-only passes (the shadow map): the rasterizer's depth is all they keep,
// so nothing is computed here, and the linker may drop every vertex output but the position.

void main() {}
