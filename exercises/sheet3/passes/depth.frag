#version 330 core
// The shadow pass keeps the depth only.
void main() {}
