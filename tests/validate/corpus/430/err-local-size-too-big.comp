#version 430
layout(local_size_x = 4096) in;

void main() {
}
