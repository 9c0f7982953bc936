package ua.lab4.gles.engine.lighting

import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * The coefficients of one mode's lighting: C = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C),
 * F(D) = 1 / (1 + [attenuation]·D²) when the variant is attenuated, else 1. Colours are linear RGB;
 * [lightColor] may exceed 1 (it is the light's colour times its intensity I).
 */
data class Lighting(
    val variant: LightingVariant,
    val ka: Float,
    val kd: Float = 0f,
    val ks: Float = 0f,
    /** The Phong exponent p. */
    val shininess: Float = 1f,
    /** The quadratic coefficient kq of F(D); 1 gives the assignment's 1/(1 + D²). */
    val attenuation: Float = 1f,
    val lightColor: Vector3fc = Vector3f(1f),
    val ambientColor: Vector3fc = Vector3f(1f)
) {
    init {
        require(ka >= 0f && kd >= 0f && ks >= 0f && shininess >= 1f && attenuation >= 0f) { "bad coefficients: $this" }
    }

    companion object {
        /** Diffuse lighting: the assignment's 0.3 ambient, 0.7 diffuse, F(D) = 1/(1 + D²). */
        val DIFFUSE = Lighting(LightingVariant.AMBIENT_DIFFUSE_ATTENUATED, ka = 0.3f, kd = 0.7f, attenuation = 1f)

        /** Specular lighting: the assignment's 0.3 ambient, 0.7 specular, p = 200, no attenuation. */
        val SPECULAR = Lighting(LightingVariant.AMBIENT_SPECULAR, ka = 0.3f, ks = 0.7f, shininess = 200f)

        /**
         * Pyramid: the assignment's 0.3 / 0.4 / 0.3 with p = 200 and F(D) = 1/(1 + D²); the light has intensity
         * 5 so that the attenuated scene, about 1.5 units from the light, is not dim and the highlights stand out.
         */
        val PYRAMID = Lighting(
            LightingVariant.FULL_PHONG_ATTENUATED,
            ka = 0.3f,
            kd = 0.4f,
            ks = 0.3f,
            shininess = 200f,
            attenuation = 1f,
            lightColor = Vector3f(5f)
        )

        /**
         * Nine Cubes: ambient fades with the distance too, F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp). From the start view the
         * nearest cube face is about 5.6 units from the eye (= the light) and the farthest about 12.5: kq = 0.1
         * gives F = 0.24 and 0.06, and a light of intensity 3.6 turns that into a bright near cube and a dark far one
         * (F alone 4 times less; the rendered lit faces differ about 6 times, SceneRenderTest).
         */
        val NINE_CUBES = Lighting(
            LightingVariant.AMBIENT_DIFFUSE_ATTENUATED,
            ka = 0.3f,
            kd = 0.7f,
            attenuation = 0.1f,
            lightColor = Vector3f(3.6f),
            ambientColor = Vector3f(3.6f)
        )
    }
}
