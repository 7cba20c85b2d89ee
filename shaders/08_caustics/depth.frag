#version 330 core
// The shadow maps' pass: only the depth is written.
void main() {}
