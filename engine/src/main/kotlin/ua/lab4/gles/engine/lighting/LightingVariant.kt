package ua.lab4.gles.engine.lighting

/**
 * Which shader a [Lighting] is drawn with, as one value: the terms of the Phong formula the variant has (ambient is
 * always on) and its options ([ShaderOption]s: the [reflection] model, the [shading] rate, where the [ambient] term
 * stands). [defines] turns it into the `#define` lines of lit.vert, phong.frag and lighting.glsl, the one place the
 * shaders learn it; the renderer builds one program per distinct value it meets (an equal value, the same program).
 * The three term sets the modes use are [AMBIENT_DIFFUSE_ATTENUATED], [AMBIENT_SPECULAR] and
 * [FULL_PHONG_ATTENUATED], each with the assignment's options (Phong, per fragment, ambient inside F(D)).
 */
public data class LightingVariant(
    /** Adds Kd·cosθ·C·Cp. */
    val diffuse: Boolean,
    /** Adds Ks·cosᵖα·C. */
    val specular: Boolean,
    /** Multiplies by F(D) = 1 / (1 + kq·D²) (the ambient term too, unless [ambient] is OUTSIDE_F). */
    val attenuated: Boolean,
    /** Its options past the terms, one value of each [ModelOption] (all at the assignment's choice by default). */
    val options: ModelChoices = ModelChoices.DEFAULT,
    /** How many point lights the shader sums over, 1..[MAX_LIGHTS] (`LIGHT_COUNT`; 1 is the assignment's). */
    val lights: Int = 1
) {
    init {
        require(lights in 1..MAX_LIGHTS) { "1-$MAX_LIGHTS lights (got $lights)" }
    }

    /** The highlight's cosine (the [options]' [ModelOption.REFLECTION]). */
    public val reflection: ReflectionModel get() = options[ModelOption.REFLECTION]

    /** Where the formula is evaluated ([ModelOption.SHADING]). */
    public val shading: ShadingRate get() = options[ModelOption.SHADING]

    /** Whether F(D) dims the ambient term ([ModelOption.AMBIENT]). */
    public val ambient: AmbientPlacement get() = options[ModelOption.AMBIENT]

    /** This variant with [value] for its option. */
    public fun with(value: ShaderOption): LightingVariant = copy(options = options.with(value))

    /**
     * A stable name: the term set's (`AMBIENT_DIFFUSE_ATTENUATED`, ...; `AMBIENT_DIFFUSE` etc. for the sets no mode
     * uses by default) followed by each non-default option's name and the light count past one, e.g.
     * `FULL_PHONG_ATTENUATED+BLINN_PHONG+LIGHTS_2`.
     */
    public val name: String
        get() = (
            listOf(termsName()) + options.values.filter { it.define != null }.map { it.name } +
                (if (lights > 1) listOf("LIGHTS_$lights") else emptyList())
            ).joinToString("+")

    /** The `#define` names for the lit shaders; [highPrecision] adds HIGHP (everything highp: the tests). */
    public fun defines(highPrecision: Boolean): List<String> = ArrayList<String>().apply {
        if (diffuse) add("USE_DIFFUSE")
        if (specular) add("USE_SPECULAR")
        if (attenuated) add("USE_ATTENUATION")
        options.values.mapNotNullTo(this) { it.define }
        if (lights > 1) add("LIGHT_COUNT $lights")
        if (highPrecision) add("HIGHP")
    }

    private fun termsName(): String = when {
        diffuse && specular -> "FULL_PHONG"
        diffuse -> "AMBIENT_DIFFUSE"
        specular -> "AMBIENT_SPECULAR"
        else -> "AMBIENT"
    } + if (attenuated) "_ATTENUATED" else ""

    public companion object {
        /** The most point lights a scene has (the workbench's cap). */
        public const val MAX_LIGHTS: Int = 4

        /** Ambient + diffuse, times F(D) (Diffuse lighting and Nine Cubes). */
        public val AMBIENT_DIFFUSE_ATTENUATED: LightingVariant =
            LightingVariant(diffuse = true, specular = false, attenuated = true)

        /** Ambient + specular, no attenuation (Specular lighting). */
        public val AMBIENT_SPECULAR: LightingVariant =
            LightingVariant(diffuse = false, specular = true, attenuated = false)

        /** Ambient + diffuse + specular, times F(D) (Pyramid). */
        public val FULL_PHONG_ATTENUATED: LightingVariant =
            LightingVariant(diffuse = true, specular = true, attenuated = true)

        /** The term sets the modes draw with by default (each has its own shader). */
        public val TERM_SETS: List<LightingVariant> =
            listOf(AMBIENT_DIFFUSE_ATTENUATED, AMBIENT_SPECULAR, FULL_PHONG_ATTENUATED)

        /** [TERM_SETS] with every combination of options: every program a workbench switch can reach. */
        public val ALL: List<LightingVariant> = ModelOption.ALL.fold(TERM_SETS) { variants, option ->
            variants.flatMap { v -> option.values.map { v.with(it) } }
        }.map { it.normalized() }.distinct()

        /** [ALL] at every light count 1..[MAX_LIGHTS]: every program the workbench can reach with lights added. */
        public val ALL_LIGHT_COUNTS: List<LightingVariant> =
            ALL.flatMap { v -> (1..MAX_LIGHTS).map { v.copy(lights = it).normalized() } }.distinct()
    }

    /**
     * The programs one workbench switch away from this one (normalized, without this one): each [ModelOption]
     * flipped, and one light more. What the renderer warms up ahead.
     */
    public fun neighbours(): List<LightingVariant> = (
        ModelOption.ALL.map { with(it.next(options[it])) } +
            listOfNotNull(if (lights < MAX_LIGHTS) copy(lights = lights + 1) else null)
        ).map { it.normalized() }.distinct().filter { it != normalized() }

    /**
     * The same picture with the fewest distinct programs: each option as [ModelOption.drawn] says (one that does
     * not matter for these terms back at its default; the one several lights force).
     */
    public fun normalized(): LightingVariant =
        copy(options = options.map { o, v -> o.drawnValue(v, diffuse, specular, attenuated, lights) })
}
