#version 300 es
// Phong reflection (the assignment's formula), one variant per mode, chosen by #define lines the engine inserts
// after #version (LightingVariant):
//   USE_DIFFUSE      adds Kd * cos(theta) * C * Cp
//   USE_SPECULAR     adds Ks * cos(alpha)^p * C   (the highlight has the light's colour, not the surface's)
//   USE_ATTENUATION  multiplies everything by F(D) = 1 / (1 + kq * D^2), D = distance to the light
//   HIGHP            everything highp (the reference tests); without it colours are mediump, as in the assignment
// Geometry is highp in every variant: positions, directions and the specular cosine need more than FP16
// (in mediump the p = 200 highlight showed blocky bands, up to 49/255 off the formula). ES 3.0 guarantees
// highp in fragment shaders.
// C = F(D) * (Ka * Ca * Cp + Kd * cos(theta) * C * Cp + Ks * cos(alpha)^p * C); cosines clamped at 0;
// alpha is between the eye direction and the reflected light ray; no highlight when the light is behind the face.
#ifdef HIGHP
precision highp float;
#else
precision mediump float;
#endif

in highp vec3 currentPos;
in highp vec3 currentNormal;

uniform vec3 vColor;        // Cp, the surface colour
uniform highp vec3 vLightPos; // world position of the point light
uniform vec3 vLightColor;   // C, the light's colour times its intensity
uniform vec3 vAmbientColor; // Ca
uniform float uKa;
#ifdef USE_DIFFUSE
uniform float uKd;
#endif
#ifdef USE_SPECULAR
uniform highp vec3 vEyePos;
uniform float uKs;
uniform float uShininess;   // p
#endif
#ifdef USE_ATTENUATION
uniform float uAttenuation; // kq in F(D) = 1 / (1 + kq * D^2)
#endif

out vec4 resultColor;

void main() {
    highp vec3 norm = normalize(currentNormal);
    highp vec3 toLight = vLightPos - currentPos;
    highp vec3 lightDir = normalize(toLight);
    highp float cosTheta = max(dot(norm, lightDir), 0.0);

    vec3 color = uKa * vAmbientColor * vColor;
#ifdef USE_DIFFUSE
    color += uKd * cosTheta * vLightColor * vColor;
#endif
#ifdef USE_SPECULAR
    highp vec3 reflectDir = reflect(-lightDir, norm);
    highp vec3 eyeDir = normalize(vEyePos - currentPos);
    highp float cosAlpha = cosTheta > 0.0 ? max(dot(eyeDir, reflectDir), 0.0) : 0.0;
    color += uKs * pow(cosAlpha, uShininess) * vLightColor;
#endif
#ifdef USE_ATTENUATION
    highp float distanceSquared = dot(toLight, toLight);
    color *= 1.0 / (1.0 + uAttenuation * distanceSquared);
#endif
    resultColor = vec4(color, 1.0);
}
