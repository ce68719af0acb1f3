#version 460
// Depth-only pass: no colour output.
void main() {}
