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
    val reflection: ReflectionModel = ReflectionModel.PHONG,
    val shading: ShadingRate = ShadingRate.PER_FRAGMENT,
    val ambient: AmbientPlacement = AmbientPlacement.INSIDE_F,
    /** How many point lights the shader sums over, 1..[MAX_LIGHTS] (`LIGHT_COUNT`; 1 is the assignment's). */
    val lights: Int = 1
) {
    init {
        require(lights in 1..MAX_LIGHTS) { "1-$MAX_LIGHTS lights (got $lights)" }
    }

    /** Every option of this variant, in the order their `#define`s are written. */
    public val options: List<ShaderOption> get() = listOf(reflection, shading, ambient)

    /**
     * A stable name: the term set's (`AMBIENT_DIFFUSE_ATTENUATED`, ...; `AMBIENT_DIFFUSE` etc. for the sets no mode
     * uses by default) followed by each non-default option's name and the light count past one, e.g.
     * `FULL_PHONG_ATTENUATED+BLINN_PHONG+LIGHTS_2`.
     */
    public val name: String
        get() = (
            listOf(termsName()) + options.filter { it.define != null }.map { (it as Enum<*>).name } +
                (if (lights > 1) listOf("LIGHTS_$lights") else emptyList())
            ).joinToString("+")

    /** The `#define` names for the lit shaders; [highPrecision] adds HIGHP (everything highp: the tests). */
    public fun defines(highPrecision: Boolean): List<String> = ArrayList<String>().apply {
        if (diffuse) add("USE_DIFFUSE")
        if (specular) add("USE_SPECULAR")
        if (attenuated) add("USE_ATTENUATION")
        options.mapNotNullTo(this) { it.define }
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
        public val ALL: List<LightingVariant> = TERM_SETS.flatMap { terms ->
            ReflectionModel.entries.flatMap { r ->
                ShadingRate.entries.flatMap { s ->
                    AmbientPlacement.entries.map { a -> terms.copy(reflection = r, shading = s, ambient = a) }
                }
            }
        }.map { it.normalized() }.distinct()

        /** [ALL] at every light count 1..[MAX_LIGHTS]: every program the workbench can reach with lights added. */
        public val ALL_LIGHT_COUNTS: List<LightingVariant> =
            ALL.flatMap { v -> (1..MAX_LIGHTS).map { v.copy(lights = it).normalized() } }.distinct()
    }

    /**
     * The programs one workbench switch away from this one (normalized, without this one): the reflection model, the
     * shading rate and the ambient placement each flipped, and one light more. What the renderer warms up ahead.
     */
    public fun neighbours(): List<LightingVariant> = listOfNotNull(
        copy(reflection = ReflectionModel.entries.first { it != reflection }),
        copy(shading = ShadingRate.entries.first { it != shading }),
        copy(ambient = AmbientPlacement.entries.first { it != ambient }),
        if (lights < MAX_LIGHTS) copy(lights = lights + 1) else null
    ).map { it.normalized() }.distinct().filter { it != normalized() }

    /**
     * The same picture with the fewest distinct programs: the reflection model only matters with a specular term,
     * the ambient placement only with F(D); otherwise each goes back to its default. With several lights the ambient
     * term stands outside F(D) (each light has its own D; the assignment's formula for several sources).
     */
    public fun normalized(): LightingVariant = copy(
        reflection = if (specular) reflection else ReflectionModel.PHONG,
        ambient = when {
            !attenuated -> AmbientPlacement.INSIDE_F
            lights > 1 -> AmbientPlacement.OUTSIDE_F
            else -> ambient
        }
    )
}
