package ua.lab4.gles.engine.lighting

import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * The coefficients of one mode's lighting: C = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C),
 * F(D) = 1 / (1 + [attenuation]·D²) when the variant is attenuated, else 1. Colours are linear RGB;
 * [lightColor] may exceed 1 (it is the light's colour times its intensity I).
 */
public data class Lighting(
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
        require(ka >= 0f && kd >= 0f && ks >= 0f && shininess >= Coefficient.SHININESS.min && attenuation >= 0f) {
            "bad coefficients: $this"
        }
    }

    /**
     * The light's own colour at full brightness (its largest channel 1): what the light point is drawn in. A light
     * turned down to nothing (I = 0) is drawn dim grey, so its position stays visible.
     */
    val pointColor: Vector3fc = LightSet.pointColorOf(lightColor, Vector3f())

    public companion object {
        /** Diffuse lighting: the assignment's 0.3 ambient, 0.7 diffuse, F(D) = 1/(1 + D²). */
        public val DIFFUSE: Lighting =
            Lighting(LightingVariant.AMBIENT_DIFFUSE_ATTENUATED, ka = 0.3f, kd = 0.7f, attenuation = 1f)

        /** Specular lighting: the assignment's 0.3 ambient, 0.7 specular, p = 200, no attenuation. */
        public val SPECULAR: Lighting =
            Lighting(LightingVariant.AMBIENT_SPECULAR, ka = 0.3f, ks = 0.7f, shininess = 200f)

        /**
         * Pyramid: the assignment's 0.3 / 0.4 / 0.3 with p = 200, times F(D) = 1/(1 + kq·D²).
         * Intensity I = 2 keeps every non-highlight pixel below white wherever the light is in its box: without the
         * highlight a pixel is at most F·Cp·(Ka + Kd·I) = F·Cp·1.1, below 1 for the brightest surface (Cp 0.9),
         * since F <= 1; the highlight adds Ks·I·F = 0.6·F of white on top, so it still stands out (ClippingSweepTest,
         * SceneRenderTest). (I = 5 made the weights 0.3 : 2.0 : 1.5 and clipped ~16k board pixels with the light low.)
         * In 1/(1 + kq·D²) kq only sets the unit of length, F falls to 1/2 at D = 1/√kq: kq = 0.2 puts that at
         * 2.2 units, about the board's half-diagonal, so the far corners still fade without going black.
         */
        public val PYRAMID: Lighting = Lighting(
            LightingVariant.FULL_PHONG_ATTENUATED,
            ka = 0.3f,
            kd = 0.4f,
            ks = 0.3f,
            shininess = 200f,
            attenuation = 0.2f,
            lightColor = Vector3f(2f)
        )

        /**
         * Nine Cubes: ambient fades with the distance too, F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp). From the framed start view
         * the nearest lit face is about 4.3-5.3 units from the eye (= the light) and the farthest about 12: kq = 0.1
         * gives F ≈ 0.35-0.26 and 0.065, and a light of intensity 2.8 turns that into a bright but unclipped near cube
         * (at most 0.35 · 2.8 · Cp 0.92 = 0.9) and a dark far one: F alone differs 4-5 times (SceneRenderTest).
         */
        public val NINE_CUBES: Lighting = Lighting(
            LightingVariant.AMBIENT_DIFFUSE_ATTENUATED,
            ka = 0.3f,
            kd = 0.7f,
            attenuation = 0.1f,
            lightColor = Vector3f(2.8f),
            ambientColor = Vector3f(2.8f)
        )
    }
}
