#version 320 compatibility
void main() {
}
