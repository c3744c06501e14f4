#version 430
void main() {
  EmitVertex();
}
