#version 300 es
// Vertex shader of every lit object. Matrices are column-major; positions and normals go to the fragment
// shader in WORLD space: the position includes the model's translation, and the normal is transformed by the
// normal matrix (inverse-transpose of the model's upper 3x3), so rotated and scaled objects stay correctly lit.
layout(location = 0) in vec3 vPosition;
layout(location = 1) in vec3 vNormal;

uniform mat4 uModelMatrix;
uniform mat4 uViewMatrix;
uniform mat4 uProjMatrix;
uniform mat3 uNormalMatrix;

out vec3 currentPos;
out vec3 currentNormal;

void main() {
    vec4 worldPos = uModelMatrix * vec4(vPosition, 1.0);
    currentPos = worldPos.xyz;
    currentNormal = uNormalMatrix * vNormal;
    gl_Position = uProjMatrix * uViewMatrix * worldPos;
}
