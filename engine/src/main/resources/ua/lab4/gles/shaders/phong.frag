#version 300 es
// Phong reflection (the assignment's formula), one variant per mode, chosen by #define lines the engine inserts
// after #version (LightingVariant):
//   USE_DIFFUSE      adds Kd * cos(theta) * C * Cp
//   USE_SPECULAR     adds Ks * cos(alpha)^p * C   (the highlight has the light's colour, not the surface's)
//   USE_ATTENUATION  multiplies everything by F(D) = 1 / (1 + kq * D^2), D = distance to the light
//   HIGHP            highp floats (tests); without it mediump, as in the assignment and on most phones
// C = F(D) * (Ka * Ca * Cp + Kd * cos(theta) * C * Cp + Ks * cos(alpha)^p * C); cosines clamped at 0;
// alpha is between the eye direction and the reflected light ray; no highlight when the light is behind the face.
#ifdef HIGHP
precision highp float;
#else
precision mediump float;
#endif

in vec3 currentPos;
in vec3 currentNormal;

uniform vec3 vColor;        // Cp, the surface colour
uniform vec3 vLightPos;     // world position of the point light
uniform vec3 vLightColor;   // C, the light's colour times its intensity
uniform vec3 vAmbientColor; // Ca
uniform float uKa;
#ifdef USE_DIFFUSE
uniform float uKd;
#endif
#ifdef USE_SPECULAR
uniform vec3 vEyePos;
uniform float uKs;
uniform float uShininess;   // p
#endif
#ifdef USE_ATTENUATION
uniform float uAttenuation; // kq in F(D) = 1 / (1 + kq * D^2)
#endif

out vec4 resultColor;

void main() {
    vec3 norm = normalize(currentNormal);
    vec3 toLight = vLightPos - currentPos;
    vec3 lightDir = normalize(toLight);
    float cosTheta = max(dot(norm, lightDir), 0.0);

    vec3 color = uKa * vAmbientColor * vColor;
#ifdef USE_DIFFUSE
    color += uKd * cosTheta * vLightColor * vColor;
#endif
#ifdef USE_SPECULAR
    vec3 reflectDir = reflect(-lightDir, norm);
    vec3 eyeDir = normalize(vEyePos - currentPos);
    float cosAlpha = cosTheta > 0.0 ? max(dot(eyeDir, reflectDir), 0.0) : 0.0;
    color += uKs * pow(cosAlpha, uShininess) * vLightColor;
#endif
#ifdef USE_ATTENUATION
    float distanceSquared = dot(toLight, toLight);
    color *= 1.0 / (1.0 + uAttenuation * distanceSquared);
#endif
    resultColor = vec4(color, 1.0);
}
