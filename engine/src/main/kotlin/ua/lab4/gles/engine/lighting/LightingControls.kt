package ua.lab4.gles.engine.lighting

import org.joml.Vector3f
import org.joml.Vector3fc

/**
 * What the workbench panel sets, one set per mode: the coefficients, an on/off switch per term, and the colours.
 * A term that is switched off keeps its coefficient (switching it on again brings it back) but adds nothing:
 * [toLighting] gives it 0. [lightColor] is the light's hue (channels 0-1), [intensity] is I, so the shader's C is
 * lightColor × I; [surfaceColor] replaces every object's own colour Cp when not null. Values outside their ranges
 * ([Coefficient]'s; colour channels 0-1) are rejected with an IllegalArgumentException naming the value (the panel
 * keeps what it had, `shots` prints the message as one line and exits with 2).
 */
public data class LightingControls(
    val ka: Float,
    val kd: Float,
    val ks: Float,
    /** The Phong exponent p (its range is [Coefficient.SHININESS]'s, as every coefficient's). */
    val shininess: Float,
    /** kq of F(D) = 1 / (1 + kq·D²); 0 is the same as no dimming. */
    val kq: Float,
    /** The light's intensity I. */
    val intensity: Float,
    val ambientOn: Boolean,
    val diffuseOn: Boolean,
    val specularOn: Boolean,
    val attenuationOn: Boolean,
    val lightColor: Vector3fc = WHITE,
    val surfaceColor: Vector3fc? = null,
    /** Nine Cubes: the ambient light is the light's own (Ca = C·I) and fades with it; elsewhere Ca is white. */
    val ambientFollowsLight: Boolean = false,
    /** The model's options past its terms, one value of each [ModelOption] (the assignment's by default). */
    val options: ModelChoices = ModelChoices.DEFAULT
) {
    /** Phong (V·R, the assignment's) or Blinn-Phong (N·H) highlight. */
    val reflection: ReflectionModel get() = options[ModelOption.REFLECTION]

    /** Per fragment (the assignment's) or per vertex (Gouraud). */
    val shading: ShadingRate get() = options[ModelOption.SHADING]

    /** Whether F(D) dims the ambient term (INSIDE_F, every mode's default) or not (OUTSIDE_F). */
    val ambientPlacement: AmbientPlacement get() = options[ModelOption.AMBIENT]

    /** These controls with [value] for its option. */
    public fun with(value: ShaderOption): LightingControls = copy(options = options.with(value))

    init {
        // The ranges are the coefficients' own (Coefficient): one home for the panel, the keys and `shots`.
        for (c in Coefficient.entries) require(c.accepts(c.of(this))) { c.refusal(c.of(this)) }
        require(isColor(lightColor)) { "the light colour's channels must be 0-1 (got $lightColor)" }
        require(surfaceColor == null || isColor(surfaceColor)) {
            "the surface colour's channels must be 0-1 (got $surfaceColor)"
        }
    }

    /** Ka, Kd, Ks as they reach the shader: 0 for a term switched off. */
    val effectiveKa: Float get() = if (ambientOn) ka else 0f
    val effectiveKd: Float get() = if (diffuseOn) kd else 0f
    val effectiveKs: Float get() = if (specularOn) ks else 0f

    /** kq as it reaches the shader: 0 (F = 1) when F(D) is switched off. */
    val effectiveKq: Float get() = if (attenuationOn) kq else 0f

    /**
     * The [Lighting] the renderer draws with [lights] point lights (the variant's sum; light 0's C is
     * lightColor × I). The variant is the one with exactly the switched-on terms when there is one
     * (so each mode's defaults draw with its own shader, as before the workbench); any other combination draws with
     * the full shader and 0 for the terms that are off, which is the same formula.
     */
    public fun toLighting(lights: Int = 1): Lighting {
        val exact = LightingVariant.TERM_SETS.firstOrNull {
            it.diffuse == diffuseOn && it.specular == specularOn && it.attenuated == attenuationOn
        }
        val terms = exact ?: LightingVariant.FULL_PHONG_ATTENUATED
        val variant = terms.copy(options = options, lights = lights).normalized()
        val c = Vector3f(lightColor).mul(intensity)
        return Lighting(
            variant,
            ka = effectiveKa,
            kd = effectiveKd,
            ks = effectiveKs,
            shininess = shininess,
            attenuation = effectiveKq,
            lightColor = c,
            ambientColor = if (ambientFollowsLight) Vector3f(c) else WHITE
        )
    }

    public companion object {
        public val WHITE: Vector3fc = Vector3f(1f)

        /**
         * The controls that draw exactly [lighting] (a mode's defaults). Terms the mode lacks are switched off but
         * get values that show at once when switched on: the Pyramid's Kd, Ks and p ([Lighting.PYRAMID], the one
         * mode with all three), and kq 1 (the assignment's 1/(1 + D²)).
         */
        public fun of(lighting: Lighting): LightingControls {
            val v = lighting.variant
            val intensity = maxOf(lighting.lightColor.x(), lighting.lightColor.y(), lighting.lightColor.z())
            return LightingControls(
                ka = lighting.ka,
                kd = if (v.diffuse) lighting.kd else Lighting.PYRAMID.kd,
                ks = if (v.specular) lighting.ks else Lighting.PYRAMID.ks,
                shininess = if (v.specular) lighting.shininess else Lighting.PYRAMID.shininess,
                kq = if (v.attenuated) lighting.attenuation else 1f,
                intensity = intensity,
                ambientOn = true,
                diffuseOn = v.diffuse,
                specularOn = v.specular,
                attenuationOn = v.attenuated,
                lightColor = lighting.pointColor,
                // Nine Cubes' ambient is the light's own (not plain white): it keeps following the light.
                ambientFollowsLight = lighting.ambientColor != WHITE && lighting.ambientColor == lighting.lightColor
            )
        }

        /** Whether [x] is a colour channel the controls take: a number 0-1. */
        public fun isChannel(x: Float): Boolean = x.isFinite() && x in 0f..1f

        /** Whether every channel of [rgb] is 0-1: a light or surface colour the controls take. */
        public fun isColor(rgb: Vector3fc): Boolean = isChannel(rgb.x()) && isChannel(rgb.y()) && isChannel(rgb.z())
    }
}
