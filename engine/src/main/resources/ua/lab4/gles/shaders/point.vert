#version 300 es
// The light source, drawn as one GL_POINTS vertex at the model's origin (the model matrix moves it to the light).
layout(location = 0) in vec3 vPosition;

uniform mat4 uModelMatrix;
uniform mat4 uViewMatrix;
uniform mat4 uProjMatrix;

void main() {
    gl_Position = uProjMatrix * uViewMatrix * uModelMatrix * vec4(vPosition, 1.0);
    gl_PointSize = 15.0;
}
