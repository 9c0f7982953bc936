package ua.lab4.gles.engine.lighting

/**
 * A value of one of the lighting model's options past its terms: the enums beside each option's declaration in
 * ModelOption.kt ([ModelOption]). Each value names the `#define` that selects it in the shaders ([define], null for
 * the assignment's own choice, which needs none).
 */
public sealed interface ShaderOption {
    /** The `#define` that selects this value, or null for the default (no define). */
    public val define: String?

    /** Its enum constant's name (`BLINN_PHONG`): the variant's name and `shots`' JSON use it. */
    public val name: String
}
