package ua.lab4.gles.engine.render

import ua.lab4.gles.engine.lighting.LightingVariant

/**
 * The one list of a [LitProgram]'s uniforms past the camera's ([CameraProgram.CAMERA_UNIFORMS]): each entry's GLSL
 * name (lighting.glsl, lit.vert) and which variants declare it. The program looks up exactly these names at link
 * time and sends only these values: an entry a variant's shader does not use fails at link time (ShaderProgram
 * names it); a uniform the shaders declare and this list lacks would link and stay 0, so ShaderNamesTest holds the
 * two equal both ways. The light entries are one pair per light up to LightingVariant.MAX_LIGHTS (ShaderNamesTest).
 * A vec3 entry's [UniformCache] slot is its [slot] among the vec3s, a float's among the floats.
 */
internal enum class LitUniform(val glslName: String, val kind: Kind, val declaredIn: (LightingVariant) -> Boolean) {
    NORMAL_MATRIX("uNormalMatrix", Kind.MAT3, { true }),
    SURFACE_COLOR("vColor", Kind.VEC3, { true }),
    LIGHT_POSITION("vLightPos[0]", Kind.VEC3, { true }),
    LIGHT_COLOR("vLightColor[0]", Kind.VEC3, { true }),
    LIGHT_POSITION_2("vLightPos[1]", Kind.VEC3, { it.lights >= 2 }),
    LIGHT_COLOR_2("vLightColor[1]", Kind.VEC3, { it.lights >= 2 }),
    LIGHT_POSITION_3("vLightPos[2]", Kind.VEC3, { it.lights >= 3 }),
    LIGHT_COLOR_3("vLightColor[2]", Kind.VEC3, { it.lights >= 3 }),
    LIGHT_POSITION_4("vLightPos[3]", Kind.VEC3, { it.lights >= 4 }),
    LIGHT_COLOR_4("vLightColor[3]", Kind.VEC3, { it.lights >= 4 }),
    AMBIENT_COLOR("vAmbientColor", Kind.VEC3, { true }),
    KA("uKa", Kind.FLOAT, { true }),
    KD("uKd", Kind.FLOAT, { it.diffuse }),
    EYE("vEyePos", Kind.VEC3, { it.specular }),
    KS("uKs", Kind.FLOAT, { it.specular }),
    SHININESS("uShininess", Kind.FLOAT, { it.specular }),
    ATTENUATION("uAttenuation", Kind.FLOAT, { it.attenuated });

    /** GLSL type class (the cache keeps one slot array per kind). */
    enum class Kind { MAT3, VEC3, FLOAT }

    /** This entry's slot among the entries of its [kind]. */
    val slot: Int get() = SLOTS[ordinal]

    companion object {
        /** Light j's position and colour entries (index j = 0..MAX_LIGHTS-1). */
        val LIGHT_POSITIONS: Array<LitUniform> =
            arrayOf(LIGHT_POSITION, LIGHT_POSITION_2, LIGHT_POSITION_3, LIGHT_POSITION_4)
        val LIGHT_COLORS: Array<LitUniform> = arrayOf(LIGHT_COLOR, LIGHT_COLOR_2, LIGHT_COLOR_3, LIGHT_COLOR_4)

        private val SLOTS: IntArray = IntArray(entries.size).also { slots ->
            val next = IntArray(Kind.entries.size)
            for (u in entries) slots[u.ordinal] = next[u.kind.ordinal]++
        }

        /** The names [variant]'s program declares, in table order. */
        fun namesFor(variant: LightingVariant): List<String> =
            entries.filter { it.declaredIn(variant) }.map { it.glslName }
    }
}
