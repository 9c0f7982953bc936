// The lighting formula, shared by phong.frag (per fragment) and lit.vert (PER_VERTEX), included by ShaderSource.
// Its variant comes from #define lines the engine inserts after #version (LightingVariant.defines):
//   USE_DIFFUSE        adds Kd * cos(theta) * C * Cp
//   USE_SPECULAR       adds Ks * cos(alpha)^p * C   (the highlight has the light's colour, not the surface's)
//   USE_ATTENUATION    multiplies by F(D) = 1 / (1 + kq * D^2), D = distance to the light
//   AMBIENT_OUTSIDE_F  leaves the ambient term out of F(D): Ka * Ca * Cp + F(D) * (...) (the assignment's first form)
//   USE_BLINN          cos(alpha) = N.H, H = normalize(L + V) (Blinn-Phong) instead of V.R
//   LIGHT_COUNT n      sums over n point lights j (1 without it); the engine sets AMBIENT_OUTSIDE_F when n > 1
// C = F(D) * (Ka * Ca * Cp + Kd * cos(theta) * C * Cp + Ks * cos(alpha)^p * C); cosines clamped at 0;
// alpha is between the eye direction and the reflected light ray; no highlight when the light is behind the face.
// With n lights: C = Ka * Ca * Cp + sum over j of F(D_j) * (Kd * cos(theta_j) * C_j * Cp + Ks * cos(alpha_j)^p * C_j).
// Geometry is highp in every variant: positions, directions and the specular cosine need more than FP16
// (in mediump the p = 200 highlight showed blocky bands, up to 49/255 off the formula).

#ifndef LIGHT_COUNT
#define LIGHT_COUNT 1
#endif

uniform vec3 vColor;                       // Cp, the surface colour
uniform highp vec3 vLightPos[LIGHT_COUNT]; // world position of each point light
uniform vec3 vLightColor[LIGHT_COUNT];     // C_j, each light's colour times its intensity
uniform vec3 vAmbientColor;                // Ca
uniform float uKa;
#ifdef USE_DIFFUSE
uniform float uKd;
#endif
#ifdef USE_SPECULAR
uniform highp vec3 vEyePos;
uniform float uKs;
uniform float uShininess;     // p
#endif
#ifdef USE_ATTENUATION
uniform float uAttenuation;   // kq in F(D) = 1 / (1 + kq * D^2)
#endif

// Light j's share at world point pos with the unit normal norm: Kd * cos(theta) * C * Cp + Ks * cos(alpha)^p * C,
// and F(D) for that light in attenuation (1 without USE_ATTENUATION).
vec3 lightTerms(int j, highp vec3 pos, highp vec3 norm, out highp float attenuation) {
    highp vec3 toLight = vLightPos[j] - pos;
    highp vec3 lightDir = normalize(toLight);
    highp float cosTheta = max(dot(norm, lightDir), 0.0);
    vec3 color = vec3(0.0);
#ifdef USE_DIFFUSE
    color += uKd * cosTheta * vLightColor[j] * vColor;
#endif
#ifdef USE_SPECULAR
    highp vec3 eyeDir = normalize(vEyePos - pos);
#ifdef USE_BLINN
    highp float cosine = dot(norm, normalize(lightDir + eyeDir));
#else
    highp float cosine = dot(eyeDir, reflect(-lightDir, norm));
#endif
    highp float cosAlpha = cosTheta > 0.0 ? max(cosine, 0.0) : 0.0;
    color += uKs * pow(cosAlpha, uShininess) * vLightColor[j];
#endif
#ifdef USE_ATTENUATION
    attenuation = 1.0 / (1.0 + uAttenuation * dot(toLight, toLight));
#else
    attenuation = 1.0;
#endif
    return color;
}

// The colour at world point pos with the (not necessarily unit) world normal.
vec3 litColor(highp vec3 pos, highp vec3 normal) {
    highp vec3 norm = normalize(normal);
    vec3 ambient = uKa * vAmbientColor * vColor;
    highp float attenuation;
#if LIGHT_COUNT == 1
    vec3 color = lightTerms(0, pos, norm, attenuation);
#if defined(USE_ATTENUATION) && !defined(AMBIENT_OUTSIDE_F)
    return (ambient + color) * attenuation;
#else
    return ambient + color * attenuation;
#endif
#else
    vec3 color = ambient;
    for (int j = 0; j < LIGHT_COUNT; ++j) {
        vec3 share = lightTerms(j, pos, norm, attenuation);
        color += share * attenuation;
    }
    return color;
#endif
}
