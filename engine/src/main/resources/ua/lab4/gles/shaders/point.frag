#version 300 es
// A bright, flat colour for the light point.
precision mediump float;

uniform vec3 vColor;

out vec4 resultColor;

void main() {
    resultColor = vec4(vColor, 1.0);
}
