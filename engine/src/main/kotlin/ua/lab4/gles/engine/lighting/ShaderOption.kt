package ua.lab4.gles.engine.lighting

/**
 * A value of one of the lighting model's options past its terms: the enums below, one per option declared in
 * [ModelOption] (a new option adds its enum here). Each value names the `#define` that selects it in the shaders
 * ([define], null for the assignment's own choice, which needs none).
 */
public sealed interface ShaderOption {
    /** The `#define` that selects this value, or null for the default (no define). */
    public val define: String?

    /** Its enum constant's name (`BLINN_PHONG`): the variant's name and `shots`' JSON use it. */
    public val name: String
}

/** How the highlight's cosine is taken: the assignment's reflected ray, or the half vector (OpenGL's old default). */
public enum class ReflectionModel(override val define: String?) : ShaderOption {
    /** cosα = V·R with R = reflect(−L, N) (the assignment's). */
    PHONG(null),

    /** cosα = N·H with H = normalize(L + V) (Blinn-Phong: OpenGL's fixed pipeline, three.js, most engines). */
    BLINN_PHONG("USE_BLINN")
}

/** Where the formula is evaluated. */
public enum class ShadingRate(override val define: String?) : ShaderOption {
    /** In the fragment shader, at every pixel (the assignment's shaders). */
    PER_FRAGMENT(null),

    /** In the vertex shader, at the vertices; the fragment shader interpolates the colour (Gouraud). */
    PER_VERTEX("PER_VERTEX")
}

/** Whether F(D) dims the ambient term too. Matters only for an attenuated variant. */
public enum class AmbientPlacement(override val define: String?) : ShaderOption {
    /** I = F(D)·(Ia·Ka + I·(Kd·cosθ + Ks·cosᵖα)): the ambient term dims too (the assignment's one-source form). */
    INSIDE_F(null),

    /** I = Ia·Ka + I·F(D)·(Kd·cosθ + Ks·cosᵖα): the ambient term is not dimmed (the assignment's first form). */
    OUTSIDE_F("AMBIENT_OUTSIDE_F")
}
